// The menu's line handling on arbitrary bytes, piped (docs/interface.md "The menu"): the Prompter
// reads and echoes lines, the menu parses the choice, each option asks its prompts and runs
// its command (with --no-images: nothing is drawn or written). However the bytes come (NUL,
// '\r', no final newline, 100 kB lines, invalid UTF-8), the run ends with a status of
// docs/interface.md "Exit status" (0, 1, 2 or 3), never an internal error.
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "context.hpp"
#include "exit_status.hpp"
#include "fuzz_check.hpp"
#include "input/prompt.hpp"
#include "menu.hpp"

namespace {

namespace fs = std::filesystem;

/// A stream that throws away what it is given.
class NullStream : public std::ostream {
 public:
  NullStream() : std::ostream(&buffer_) {}

 private:
  class Buffer : public std::streambuf {
   protected:
    int overflow(int c) override { return c; }
    std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
  } buffer_;
};

/// An output folder of its own, in case a command writes after all.
const fs::path& output_dir() {
  static const fs::path dir = fs::temp_directory_path() / ("hexaglide_fuzz_menu_" + std::to_string(::getpid()));
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(hexaglide::fuzz::as_text(data, size)));
  std::ostringstream out;
  NullStream err;
  hexaglide::app::CommonOptions common;
  common.output_dir = output_dir();
  common.no_images = true;
  hexaglide::app::Context ctx(hexaglide::Robot(), common, out, err);
  hexaglide::app::Prompter prompter(in, ctx.out, ctx.err, /*interactive=*/false);
  const hexaglide::app::ExitStatus status =
      hexaglide::app::run_guarded(err, [&] { return hexaglide::app::run_menu(ctx, prompter); });
  HEXAGLIDE_FUZZ_CHECK(status != hexaglide::app::ExitStatus::internal);
  // The transcript starts with the menu, whatever the input.
  HEXAGLIDE_FUZZ_CHECK(out.str().compare(0, hexaglide::app::kMenuText.size(), hexaglide::app::kMenuText) == 0);
  return 0;
}
