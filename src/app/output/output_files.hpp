#pragma once
/// Output files written whole or not at all (docs/interface.md "Files"): each file is written to a
/// temporary file in the same directory and renamed over its name when complete, so a failed
/// run leaves no truncated file behind; a folder of files (an animation's frames) is written
/// to a temporary folder that replaces it when complete. Every committed file is listed, and
/// announced as `Wrote PATH` (a folder's files in one line) once its command is done, after the
/// report (announcing_written).
#include <cstddef>
#include <filesystem>
#include <functional>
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

  /// Flushes the file to the disk (fsync), closes it, renames it to its final path, flushes the
  /// folder, then announces it. Throws OutputError (and removes the temporary file) when that
  /// fails.
  void commit();

 private:
  friend class OutputDir;
  AtomicFile(OutputDir& owner, std::filesystem::path final_path, std::filesystem::path temp_path,
             ScopedTempPath watched, int fd);
  void discard() noexcept;

  OutputDir* owner_;
  std::filesystem::path final_path_;
  std::filesystem::path temp_path_;
  ScopedTempPath watched_;  // removed if the run is interrupted before commit()
  int fd_;
  std::size_t written_ = 0;      // bytes written so far
  std::size_t flushing_to_ = 0;  // bytes handed to the disk's write-back (sync_file_range)
};

/// A folder of files written whole or not at all (the frames of an animation): the files go
/// into a hidden temporary folder beside it, which takes its place in one step on commit(), so
/// that a failure or an interruption before then leaves the folder as it was. Move-only; the
/// temporary folder is removed unless commit() succeeds.
class AtomicFolder {
 public:
  AtomicFolder(AtomicFolder&& other) noexcept;
  AtomicFolder& operator=(AtomicFolder&&) = delete;
  AtomicFolder(const AtomicFolder&) = delete;
  ~AtomicFolder();

  /// Writes `bytes` as the file `name` (a plain name, no '/') of the new folder. Throws
  /// OutputError naming the file's final path. From one thread at a time.
  void write_file(const std::string& name, std::string_view bytes);

  /// The path the file `name` has once the folder is committed (as announced: DIR/FOLDER/name).
  std::filesystem::path final_path(const std::string& name) const { return final_path_ / name; }

  /// Puts the new folder in place of the old one, if any, in one step (Linux renameat2
  /// RENAME_EXCHANGE where the file system has it). Of the old folder's entries, those for
  /// which `replaced(name)` is true (an earlier animation's frames) go; the others (the user's
  /// own files) stay in the new folder, unless it has a file of the same name. Lists the files
  /// written (JSON `files`) and announces them as the one line `Wrote <summary>`. Returns how
  /// many entries of the old folder were replaced. Throws OutputError.
  int commit(const std::function<bool(std::string_view name)>& replaced, std::string_view summary);

 private:
  friend class OutputDir;
  AtomicFolder(OutputDir& owner, std::filesystem::path final_path, std::filesystem::path temp_path,
               ScopedTempPath watched);
  void discard() noexcept;

  OutputDir* owner_;
  std::filesystem::path final_path_;
  std::filesystem::path temp_path_;
  ScopedTempPath watched_;  // the temporary folder, removed if the run is interrupted
  std::vector<std::string> names_;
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

  /// Starts the folder `name` (relative to the directory, e.g. "video"): see AtomicFolder.
  /// Throws OutputError naming the path when its temporary folder cannot be created.
  AtomicFolder open_folder(const std::filesystem::path& name);

  /// Writes the `Wrote PATH` lines of the files committed since the last call, in the order
  /// they were committed (nothing with --json). announcing_written calls it.
  void announce_written();

  const std::filesystem::path& dir() const { return dir_; }
  /// Paths written so far (as announced: the output directory joined with the name).
  const std::vector<std::string>& written() const { return written_; }

 private:
  friend class AtomicFile;
  friend class AtomicFolder;
  void committed(const std::filesystem::path& path);
  void committed_together(const std::vector<std::filesystem::path>& paths, std::string_view summary);
  /// A hidden name beside `final_path`, unique within the run: ".NAME.tmp.PID.SERIAL".
  std::filesystem::path temporary_name(const std::filesystem::path& final_path, const char* kind);

  std::filesystem::path dir_;
  std::ostream* announce_;
  std::vector<std::string> written_;
  std::vector<std::string> unannounced_;  // what the next announce_written() names
  unsigned serial_ = 0;                   // makes temporary names unique within the run
};

/// Runs `body` (a command, a menu option) and then announces the files it wrote, also when it
/// throws: the one place that puts the `Wrote` lines after the report, for every command and
/// menu option alike (docs/interface.md "Files").
template <class Body>
auto announcing_written(OutputDir& dir, Body&& body) {
  struct AtEnd {
    OutputDir& dir;
    ~AtEnd() { dir.announce_written(); }
  } at_end{dir};
  return body();
}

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
