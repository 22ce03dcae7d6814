#pragma once
/// The sample files shipped with the program (assets/ of the source tree: trajectories),
/// found relative to the executable so that an installed or unpacked copy finds its own.
#include <filesystem>

namespace hexaglide::app {

/// The assets folder: `<dir>/../share/hexaglide/assets` where <dir> is the folder of the
/// running executable (/proc/self/exe; the installed layout, as `cmake --install` and the
/// Debian package make it), else `<dir>/assets` (the build tree, where the build links it to
/// the source's assets/). Neither existing, the first (messages then name a path that says
/// where the files were expected).
std::filesystem::path assets_directory();

}  // namespace hexaglide::app
