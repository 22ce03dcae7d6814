#include "output/output_files.hpp"

#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <ostream>
#include <system_error>
#include <utility>

#include <sys/stat.h>

#include "exit_status.hpp"
#include "io/report_format.hpp"

namespace hexaglide::app {
namespace fs = std::filesystem;

namespace {

std::string quoted_path(const fs::path& p) {
  // Appended piece by piece: `"'" + p.string()` trips GCC 12's false -Wrestrict (PR 105329).
  std::string s(1, '\'');
  s += p.string();
  s += '\'';
  return s;
}

[[noreturn]] void throw_output_error(const std::string& what, const fs::path& path, int error) {
  throw OutputError("cannot write " + quoted_path(path) + ": " + what + ": " + std::strerror(error));
}

/// Makes the folder holding `path` durable (the rename in it); a folder that cannot be synced
/// (some file systems refuse) is left as it is: the file itself is already on the disk.
void sync_folder_of(const fs::path& path) {
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

AtomicFile::AtomicFile(OutputDir& owner, fs::path final_path, fs::path temp_path, ScopedTempPath watched, int fd)
    : owner_(&owner),
      final_path_(std::move(final_path)),
      temp_path_(std::move(temp_path)),
      watched_(std::move(watched)),
      fd_(fd) {}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : owner_(other.owner_),
      final_path_(std::move(other.final_path_)),
      temp_path_(std::move(other.temp_path_)),
      watched_(std::move(other.watched_)),
      fd_(std::exchange(other.fd_, -1)),
      written_(other.written_),
      flushing_to_(other.flushing_to_) {
  other.owner_ = nullptr;
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() noexcept {
  if (owner_ == nullptr) return;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  std::error_code ignored;
  fs::remove(temp_path_, ignored);
  watched_.release();
  owner_ = nullptr;
}

void AtomicFile::write(const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd_, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      discard();
      throw_output_error("write failed", final_path_, error);
    }
    data += n;
    size -= static_cast<std::size_t>(n);
    written_ += static_cast<std::size_t>(n);
  }
  // Every few MB, the disk starts writing what came so far (without waiting), so that commit()'s
  // fsync waits for the tail only: for a 12 MB ik_actuators.csv it adds a few ms, not 40.
  constexpr std::size_t kWriteBackChunk = std::size_t{4} << 20;
  if (written_ - flushing_to_ >= kWriteBackChunk) {
    ::sync_file_range(fd_, static_cast<off_t>(flushing_to_), static_cast<off_t>(written_ - flushing_to_),
                      SYNC_FILE_RANGE_WRITE);
    flushing_to_ = written_;
  }
}

void AtomicFile::commit() {
  if (owner_ == nullptr)
    throw OutputError("cannot write " + quoted_path(final_path_) + ": the file was already closed");
  // The data reaches the disk before the name does (fsync, then rename, then fsync the folder,
  // as SQLite does): after a power loss the file is the old one or the whole new one, never a
  // new name on missing data. close() reports delayed write errors (e.g. a full disk on NFS).
  const int fd = std::exchange(fd_, -1);
  const char* failed = nullptr;
  int error = 0;
  if (::fsync(fd) != 0 && errno != EINVAL) {  // EINVAL: a file that cannot be synced at all
    failed = "fsync failed";
    error = errno;
  }
  if (::close(fd) != 0 && failed == nullptr) {
    failed = "close failed";
    error = errno;
  }
  if (failed != nullptr) {
    discard();
    throw_output_error(failed, final_path_, error);
  }
  if (std::rename(temp_path_.c_str(), final_path_.c_str()) != 0) {
    error = errno;
    discard();
    throw_output_error("rename failed", final_path_, error);
  }
  sync_folder_of(final_path_);
  watched_.release();
  OutputDir& owner = *owner_;
  owner_ = nullptr;
  owner.committed(final_path_);
}

AtomicFolder::AtomicFolder(OutputDir& owner, fs::path final_path, fs::path temp_path, ScopedTempPath watched)
    : owner_(&owner),
      final_path_(std::move(final_path)),
      temp_path_(std::move(temp_path)),
      watched_(std::move(watched)) {}

AtomicFolder::AtomicFolder(AtomicFolder&& other) noexcept
    : owner_(std::exchange(other.owner_, nullptr)),
      final_path_(std::move(other.final_path_)),
      temp_path_(std::move(other.temp_path_)),
      watched_(std::move(other.watched_)),
      names_(std::move(other.names_)) {}

AtomicFolder::~AtomicFolder() { discard(); }

void AtomicFolder::discard() noexcept {
  if (owner_ == nullptr) return;
  std::error_code ignored;
  fs::remove_all(temp_path_, ignored);
  watched_.release();
  owner_ = nullptr;
}

void AtomicFolder::write_file(const std::string& name, std::string_view bytes) {
  const fs::path shown = final_path(name);
  if (owner_ == nullptr) throw OutputError("cannot write " + quoted_path(shown) + ": the folder was already closed");
  // Straight into the temporary folder: the whole folder is the unit that appears or not.
  const fs::path path = temp_path_ / name;
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw_output_error("cannot create a file in its directory", shown, errno);
  names_.push_back(name);
  for (const char* data = bytes.data(); !bytes.empty();) {
    const ssize_t n = ::write(fd, data, bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      throw_output_error("write failed", shown, error);
    }
    data += n;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  if (::close(fd) != 0) throw_output_error("close failed", shown, errno);
}

int AtomicFolder::commit(const std::function<bool(std::string_view)>& replaced, std::string_view summary) {
  if (owner_ == nullptr)
    throw OutputError("cannot write " + quoted_path(final_path_) + ": the folder was already closed");
  std::error_code ec;
  const bool had_folder = fs::is_directory(fs::symlink_status(final_path_, ec));
  int replaced_count = 0;
  // The user's own files of the old folder join the new one first as hard links, so that they
  // are in both and no interruption can lose them; what cannot be linked (a folder, a file
  // system without links) is moved over after the exchange.
  std::vector<std::string> move_after;
  if (had_folder) {
    std::vector<std::string> ours(names_);
    std::sort(ours.begin(), ours.end());
    for (fs::directory_iterator it(final_path_, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (replaced(name) || std::binary_search(ours.begin(), ours.end(), name)) {
        ++replaced_count;
        continue;
      }
      if (::link(it->path().c_str(), (temp_path_ / name).c_str()) != 0) move_after.push_back(name);
    }
    if (ec) throw OutputError("cannot list " + quoted_path(final_path_) + ": " + ec.message());
  }
  // From the swap on, a failure leaves the old folder where it is (hidden), never removed.
  OutputDir* owner = owner_;
  fs::path old = temp_path_;
  if (!had_folder) {
    if (std::rename(temp_path_.c_str(), final_path_.c_str()) != 0)
      throw_output_error("cannot rename the new folder into place", final_path_, errno);
    owner_ = nullptr;
    watched_.release();
  } else if (::renameat2(AT_FDCWD, temp_path_.c_str(), AT_FDCWD, final_path_.c_str(), RENAME_EXCHANGE) == 0) {
    // The temporary name now holds the old folder, still registered for removal: the earlier
    // frames and links to files that are also in the new folder, unless some must be moved.
    owner_ = nullptr;
    if (!move_after.empty()) watched_.release();
  } else {
    // No exchange on this file system: the old folder steps aside, the new one takes its
    // name (a moment without the folder), and the old one is then removed as below.
    old = owner->temporary_name(final_path_, "old");
    if (std::rename(final_path_.c_str(), old.c_str()) != 0)
      throw_output_error("cannot move the old folder aside", final_path_, errno);
    if (std::rename(temp_path_.c_str(), final_path_.c_str()) != 0) {
      const int error = errno;
      std::rename(old.c_str(), final_path_.c_str());
      throw_output_error("cannot rename the new folder into place", final_path_, error);
    }
    owner_ = nullptr;
    watched_.release();
  }
  for (const std::string& name : move_after)
    if (std::rename((old / name).c_str(), (final_path_ / name).c_str()) != 0)
      throw_output_error("cannot keep " + quoted_path(old / name) + " in the new folder", final_path_ / name, errno);
  // The folder's new name is made durable; its frames are not synced one by one (a video of
  // 100,000 frames would wait on as many disk flushes): they are pictures a run makes again.
  sync_folder_of(final_path_);
  if (had_folder) {
    fs::remove_all(old, ec);
    if (ec) throw OutputError("cannot remove the earlier folder " + quoted_path(old) + ": " + ec.message());
  }
  watched_.release();
  std::vector<fs::path> files;
  files.reserve(names_.size());
  for (const std::string& name : names_) files.push_back(final_path_ / name);
  owner->committed_together(files, summary);
  return replaced_count;
}

OutputDir::OutputDir(fs::path dir, std::ostream* announce) : dir_(std::move(dir)), announce_(announce) {}

fs::path OutputDir::temporary_name(const fs::path& final_path, const char* kind) {
  std::string name(1, '.');
  name += final_path.filename().string();
  name += '.';
  name += kind;
  name += '.' + std::to_string(::getpid()) + '.' + std::to_string(serial_++);
  return final_path.parent_path() / name;
}

namespace {

/// Creates `dir` and its parents, or throws OutputError naming it.
void create_output_directory(const fs::path& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create the output directory " + quoted_path(dir) + ": " + ec.message());
}

}  // namespace

AtomicFile OutputDir::open(const fs::path& name) {
  const fs::path final_path = dir_ / name;
  create_output_directory(final_path.parent_path());
  for (;;) {
    // Hidden, unique, beside the final name (same file system, so rename() is atomic), and
    // registered for removal on interruption before it exists.
    const fs::path temp_path = temporary_name(final_path, "tmp");
    ScopedTempPath watched(temp_path);
    // 0666 minus the umask, like any file the user's tools write.
    const int fd = ::open(temp_path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) return AtomicFile(*this, final_path, temp_path, std::move(watched), fd);
    // A temporary left by a killed run of the same process id: take the next name.
    if (errno != EEXIST) throw_output_error("cannot create a file in its directory", final_path, errno);
  }
}

AtomicFolder OutputDir::open_folder(const fs::path& name) {
  const fs::path final_path = dir_ / name;
  create_output_directory(final_path.parent_path());
  for (;;) {
    const fs::path temp_path = temporary_name(final_path, "tmp");
    ScopedTempPath watched(temp_path, ScopedTempPath::Kind::folder);
    if (::mkdir(temp_path.c_str(), 0777) == 0) return AtomicFolder(*this, final_path, temp_path, std::move(watched));
    if (errno != EEXIST) throw_output_error("cannot create a folder beside it", final_path, errno);
  }
}

void OutputDir::write_file(const fs::path& name, std::string_view bytes) {
  AtomicFile file = open(name);
  file.write(bytes);
  file.commit();
}

void OutputDir::committed(const fs::path& path) {
  written_.push_back(path.string());
  unannounced_.push_back(path.string());
}

void OutputDir::committed_together(const std::vector<fs::path>& paths, std::string_view summary) {
  for (const fs::path& p : paths) written_.push_back(p.string());
  unannounced_.emplace_back(summary);
}

void OutputDir::announce_written() {
  if (announce_ != nullptr)
    for (const std::string& line : unannounced_) *announce_ << "Wrote " << line << '\n';
  unannounced_.clear();
}

// At least room for one number, so that put(double) and put(int) always fit after a flush.
BufferedWriter::BufferedWriter(AtomicFile& file, std::size_t capacity)
    : file_(file), buffer_(std::max<std::size_t>(capacity, 64)) {}

void BufferedWriter::make_room(std::size_t n) {
  if (buffer_.size() - used_ < n) flush();
}

void BufferedWriter::flush() {
  file_.write(buffer_.data(), used_);
  used_ = 0;
}

void BufferedWriter::put(std::string_view text) {
  if (text.size() > buffer_.size()) {
    flush();
    file_.write(text);
    return;
  }
  make_room(text.size());
  std::memcpy(buffer_.data() + used_, text.data(), text.size());
  used_ += text.size();
}

void BufferedWriter::put(char c) {
  make_room(1);
  buffer_[used_++] = c;
}

void BufferedWriter::put(double value) {
  make_room(kShortestChars);
  used_ = static_cast<std::size_t>(write_shortest(buffer_.data() + used_, value) - buffer_.data());
}

void BufferedWriter::put(int value) {
  make_room(16);
  const auto result = std::to_chars(buffer_.data() + used_, buffer_.data() + used_ + 16, value);
  used_ = static_cast<std::size_t>(result.ptr - buffer_.data());
}

}  // namespace hexaglide::app
