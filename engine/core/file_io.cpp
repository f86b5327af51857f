#include "core/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace periskin {

std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open file for reading", {path.string()});
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error("read error", {path.string()});
  return ss.str();
}

void write_file_atomic(const std::filesystem::path& path, std::string_view contents) {
  namespace fs = std::filesystem;
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw Error("cannot create directory " + parent.string() + ": " + ec.message(), {path.string()});

  std::string tmp_name = path.filename().string();
  tmp_name.insert(0, 1, '.');
  tmp_name.append(".tmp.XXXXXX");
  std::string tmpl = (parent / tmp_name).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) throw Error(std::string("cannot create temporary file: ") + std::strerror(errno), {path.string()});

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
  if (::rename(tmpl.c_str(), path.c_str()) != 0) {
    const std::string reason = std::string("rename failed: ") + std::strerror(errno);
    ::unlink(tmpl.c_str());
    throw Error(reason, {path.string()});
  }
  // Make the rename itself durable.
  const int dfd = ::open(parent.c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace periskin
