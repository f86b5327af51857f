#include "core/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/limits.h"

namespace periskin {

void check_readable_file(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw Error("no such file", {path.string()});
  if (fs::is_directory(st)) throw Error("is a directory, not a file", {path.string()});
  if (!fs::is_regular_file(st)) throw Error("is not a regular file", {path.string()});
  const auto size = fs::file_size(path, ec);
  if (ec) throw Error("cannot read its size: " + ec.message(), {path.string()});
  if (size > limits::kMaxFileBytes)
    throw Error("is " + std::to_string(size >> 20) + " MiB, more than the " +
                    std::to_string(limits::kMaxFileBytes >> 20) + " MiB Periskin reads",
                {path.string()});
  if (::access(path.c_str(), R_OK) != 0)
    throw Error(std::string("cannot be read: ") + std::strerror(errno), {path.string()});
}

std::string read_text_file(const std::filesystem::path& path) {
  check_readable_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open file for reading", {path.string()});
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error("read error", {path.string()});
  return ss.str();
}

namespace {

std::filesystem::path parent_of(const std::filesystem::path& path) {
  return path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
}

// Creates ".<name>.tmp.XXXXXX" beside `path` (and the missing directories); returns the
// open descriptor and fills `tmpl` with the name.
int create_temporary(const std::filesystem::path& path, std::string& tmpl) {
  const std::filesystem::path parent = parent_of(path);
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec)
    throw Error("cannot create directory " + parent.string() + ": " + ec.message(),
                {path.string()});
  std::string tmp_name = path.filename().string();
  tmp_name.insert(0, 1, '.');
  tmp_name.append(".tmp.XXXXXX");
  tmpl = (parent / tmp_name).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0)
    throw Error(std::string("cannot create temporary file: ") + std::strerror(errno),
                {path.string()});
  return fd;
}

// Renames the complete temporary file over `path` and makes the rename durable.
void install(const std::string& tmpl, const std::filesystem::path& path) {
  if (::rename(tmpl.c_str(), path.c_str()) != 0) {
    const std::string reason = std::string("rename failed: ") + std::strerror(errno);
    ::unlink(tmpl.c_str());
    throw Error(reason, {path.string()});
  }
  const int dfd = ::open(parent_of(path).c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view contents) {
  std::string tmpl;
  const int fd = create_temporary(path, tmpl);

  auto fail = [&](const char* what) {
    const std::string reason = std::string(what) + ": " + std::strerror(errno);
    ::close(fd);
    ::unlink(tmpl.c_str());
    throw Error(reason, {path.string()});
  };
  const char* p = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, 0644) != 0) fail("chmod failed");
  if (::fsync(fd) != 0) fail("fsync failed");
  if (::close(fd) != 0) {
    ::unlink(tmpl.c_str());
    throw Error(std::string("close failed: ") + std::strerror(errno), {path.string()});
  }
  install(tmpl, path);
}

AtomicFileStream::AtomicFileStream(std::filesystem::path path) : path_(std::move(path)) {
  std::string tmpl;
  const int fd = create_temporary(path_, tmpl);
  ::fchmod(fd, 0644);
  ::close(fd);
  tmp_ = tmpl;
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    ::unlink(tmpl.c_str());
    throw Error("cannot open the temporary file " + tmpl, {path_.string()});
  }
}

AtomicFileStream::~AtomicFileStream() {
  if (committed_) return;
  out_.close();
  ::unlink(tmp_.c_str());
}

void AtomicFileStream::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || out_.fail()) {
    ::unlink(tmp_.c_str());
    committed_ = true;
    throw Error("write failed", {path_.string()});
  }
  const int fd = ::open(tmp_.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  committed_ = true;
  install(tmp_.string(), path_);
}

}  // namespace periskin
