#pragma once
/// Output files written whole or not at all (interface.md "Files"): each file is written to a
/// temporary file in the same directory and renamed over its name when complete, so a failed
/// run leaves no truncated file behind. Every committed file is announced as `Wrote PATH`.
#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "output/interrupt_cleanup.hpp"

namespace hexaglide::app {

class OutputDir;

/// One output file being written. The temporary file is removed unless commit() succeeds
/// (also when an exception unwinds past it). Move-only.
class AtomicFile {
 public:
  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&&) = delete;
  AtomicFile(const AtomicFile&) = delete;
  ~AtomicFile();

  /// Appends bytes to the temporary file. Throws OutputError naming the final path.
  void write(const char* data, std::size_t size);
  void write(std::string_view text) { write(text.data(), text.size()); }

  /// The temporary file, for a library that writes to a path itself (e.g. a PNG encoder):
  /// write there, then call commit(). Do not mix with write().
  const std::filesystem::path& temp_path() const { return temp_path_; }
  /// The name the file gets on commit().
  const std::filesystem::path& final_path() const { return final_path_; }

  /// Closes the file and renames it to its final path, then announces it. Throws OutputError
  /// (and removes the temporary file) when that fails.
  void commit();

 private:
  friend class OutputDir;
  AtomicFile(OutputDir& owner, std::filesystem::path final_path, std::filesystem::path temp_path, int fd);
  void discard() noexcept;

  OutputDir* owner_;
  std::filesystem::path final_path_;
  std::filesystem::path temp_path_;
  ScopedTempPath watched_;  // removed if the run is interrupted before commit()
  int fd_;
};

/// The output directory of one run (`-o, --output-dir`, default `hexaglide_output`). Creates
/// it on the first file, and keeps the list of files written (the JSON key `files`).
class OutputDir {
 public:
  /// `announce`: where `Wrote PATH` lines go (nullptr with --json, where `files` lists them).
  OutputDir(std::filesystem::path dir, std::ostream* announce);

  /// Starts the file `name` (relative to the directory; may contain subdirectories, e.g.
  /// "video/frame_0001.png"). Throws OutputError naming the path when it cannot be created.
  AtomicFile open(const std::filesystem::path& name);

  /// Writes `bytes` as the whole file `name` atomically.
  void write_file(const std::filesystem::path& name, std::string_view bytes);

  const std::filesystem::path& dir() const { return dir_; }
  /// Paths written so far (as announced: the output directory joined with the name).
  const std::vector<std::string>& written() const { return written_; }

 private:
  friend class AtomicFile;
  void committed(const std::filesystem::path& path);

  std::filesystem::path dir_;
  std::ostream* announce_;
  std::vector<std::string> written_;
  unsigned serial_ = 0;  // makes temporary names unique within the run
};

/// Writes through a large buffer into an AtomicFile, for the streaming CSV writers: one write
/// system call per `capacity` bytes. Call flush() before committing the file.
class BufferedWriter {
 public:
  /// `capacity` bytes of buffer (64 at the least).
  explicit BufferedWriter(AtomicFile& file, std::size_t capacity = std::size_t{1} << 20);
  void put(std::string_view text);
  void put(char c);
  /// Appends the shortest text that reads back as exactly `value` (std::to_chars).
  void put(double value);
  void put(int value);
  void flush();

 private:
  void make_room(std::size_t n);

  AtomicFile& file_;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
};

}  // namespace hexaglide::app
