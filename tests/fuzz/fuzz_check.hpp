#pragma once
// What every harness shares: the libFuzzer entry point's declaration and a check that reports
// a broken property as a finding (an abort the fuzzer keeps as a crash, the replay test as a
// failure). Harnesses are built twice: with clang and -fsanitize=fuzzer (scripts/fuzz.sh),
// and as plain programs that replay the corpora (replay_main.cpp) in the test suite.
#include <fcntl.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace hexaglide::fuzz {

/// The input as text (bytes as they come: NUL, invalid UTF-8 and all).
inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

[[noreturn]] inline void finding(const char* what, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: property broken: %s\n", file, line, what);
  std::abort();
}

}  // namespace hexaglide::fuzz

/// Aborts (a finding) when `condition` is false: a property every input must keep.
#define HEXAGLIDE_FUZZ_CHECK(condition) \
  ((condition) ? void(0) : ::hexaglide::fuzz::finding(#condition, __FILE__, __LINE__))

namespace hexaglide::fuzz {

/// The scratch file of this process for the readers that take a path:
/// `hexaglide_fuzz_<stem>_<pid>.csv` in the temporary folder, rewritten for each input.
inline std::filesystem::path scratch_file_path(const char* stem) {
  return std::filesystem::temp_directory_path() /
         ("hexaglide_fuzz_" + std::string(stem) + "_" + std::to_string(::getpid()) + ".csv");
}

/// Replaces the contents of `path` by `bytes`.
inline void write_file(const std::filesystem::path& path, std::string_view bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  HEXAGLIDE_FUZZ_CHECK(fd >= 0);
  HEXAGLIDE_FUZZ_CHECK(::write(fd, bytes.data(), bytes.size()) == static_cast<ssize_t>(bytes.size()));
  ::close(fd);
}

}  // namespace hexaglide::fuzz
