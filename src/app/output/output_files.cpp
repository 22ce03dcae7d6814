#include "output/output_files.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <ostream>
#include <system_error>
#include <utility>

#include "exit_status.hpp"

namespace hexaglide::app {
namespace fs = std::filesystem;

namespace {

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

[[noreturn]] void throw_output_error(const std::string& what, const fs::path& path, int error) {
  throw OutputError("cannot write " + quoted(path) + ": " + what + ": " + std::strerror(error));
}

}  // namespace

AtomicFile::AtomicFile(OutputDir& owner, fs::path final_path, fs::path temp_path, int fd)
    : owner_(&owner),
      final_path_(std::move(final_path)),
      temp_path_(std::move(temp_path)),
      watched_(temp_path_),
      fd_(fd) {}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : owner_(other.owner_),
      final_path_(std::move(other.final_path_)),
      temp_path_(std::move(other.temp_path_)),
      watched_(std::move(other.watched_)),
      fd_(std::exchange(other.fd_, -1)) {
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
  }
}

void AtomicFile::commit() {
  if (owner_ == nullptr) throw OutputError("cannot write " + quoted(final_path_) + ": the file was already closed");
  // close() reports delayed write errors (e.g. a full disk on NFS); only then rename.
  const int fd = std::exchange(fd_, -1);
  if (::close(fd) != 0) {
    const int error = errno;
    discard();
    throw_output_error("close failed", final_path_, error);
  }
  if (std::rename(temp_path_.c_str(), final_path_.c_str()) != 0) {
    const int error = errno;
    discard();
    throw_output_error("rename failed", final_path_, error);
  }
  watched_.release();
  OutputDir& owner = *owner_;
  owner_ = nullptr;
  owner.committed(final_path_);
}

OutputDir::OutputDir(fs::path dir, std::ostream* announce) : dir_(std::move(dir)), announce_(announce) {}

AtomicFile OutputDir::open(const fs::path& name) {
  const fs::path final_path = dir_ / name;
  const fs::path parent = final_path.parent_path();
  std::error_code ec;
  if (!parent.empty()) {
    fs::create_directories(parent, ec);
    if (ec) throw OutputError("cannot create the output directory " + quoted(parent) + ": " + ec.message());
  }
  // Hidden, unique, beside the final name (same file system, so rename() is atomic).
  std::string temp_name(1, '.');
  temp_name += final_path.filename().string();
  temp_name += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(serial_++);
  const fs::path temp_path = parent / temp_name;
  // 0666 minus the umask, like any file the user's tools write.
  const int fd = ::open(temp_path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw_output_error("cannot create a file in its directory", final_path, errno);
  return AtomicFile(*this, final_path, temp_path, fd);
}

void OutputDir::write_file(const fs::path& name, std::string_view bytes) {
  AtomicFile file = open(name);
  file.write(bytes);
  file.commit();
}

void OutputDir::committed(const fs::path& path) {
  written_.push_back(path.string());
  if (announce_ != nullptr) *announce_ << "Wrote " << path.string() << '\n';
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
  // 32 bytes hold any shortest round-trip double ("-2.2250738585072014e-308" is 24).
  make_room(32);
  const auto result = std::to_chars(buffer_.data() + used_, buffer_.data() + used_ + 32, value);
  used_ = static_cast<std::size_t>(result.ptr - buffer_.data());
}

void BufferedWriter::put(int value) {
  make_room(16);
  const auto result = std::to_chars(buffer_.data() + used_, buffer_.data() + used_ + 16, value);
  used_ = static_cast<std::size_t>(result.ptr - buffer_.data());
}

}  // namespace hexaglide::app
