#include "input/assets.hpp"

namespace hexaglide::app {

std::filesystem::path assets_directory() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path dir = ec ? fs::current_path(ec) : exe.parent_path();
  const fs::path installed = (dir / ".." / "share" / "hexaglide" / "assets").lexically_normal();
  if (fs::is_directory(installed, ec)) return installed;
  const fs::path build_tree = dir / "assets";
  if (fs::is_directory(build_tree, ec)) return build_tree;
  return installed;
}

}  // namespace hexaglide::app
