// File I/O with the guarantees the project promises: clear errors naming the
// file, and atomic writes so that state already learned is never lost.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace periskin {

// Throws Error naming the file when it is missing, not a regular file (a directory),
// unreadable or larger than limits::kMaxFileBytes.
void check_readable_file(const std::filesystem::path& path);

// The whole file as a string. Throws Error naming the file when it cannot be read
// (check_readable_file).
std::string read_text_file(const std::filesystem::path& path);

// Writes `contents` to `path` atomically: a temporary file in the same
// directory is written, flushed to disk and renamed over `path`. A crash
// at any point leaves either the old file or the new one, never a mix.
// Creates missing parent directories. Throws Error on failure (the old file,
// if any, is untouched).
void write_file_atomic(const std::filesystem::path& path, std::string_view contents);

// A file written piece by piece (a long log) that appears under its name only when
// complete: the pieces go to a temporary file with a unique name beside it (two writers
// of the same path never collide), commit() flushes it to disk and renames it over
// `path`. Destroyed without commit(), it removes the temporary file.
class AtomicFileStream {
 public:
  explicit AtomicFileStream(std::filesystem::path path);  // throws Error naming `path`
  ~AtomicFileStream();
  AtomicFileStream(const AtomicFileStream&) = delete;
  AtomicFileStream& operator=(const AtomicFileStream&) = delete;

  std::ostream& stream() { return out_; }
  const std::filesystem::path& temporary() const { return tmp_; }
  // Throws Error naming `path` (the temporary file is removed, the old file untouched).
  void commit();

 private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace periskin
