// File I/O with the guarantees the project promises: clear errors naming the
// file, and atomic writes so that state already learned is never lost.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace periskin {

// The whole file as a string. Throws Error naming the file when it cannot be read.
std::string read_text_file(const std::filesystem::path& path);

// Writes `contents` to `path` atomically: a temporary file in the same
// directory is written, flushed to disk and renamed over `path`. A crash
// at any point leaves either the old file or the new one, never a mix.
// Creates missing parent directories. Throws Error on failure (the old file,
// if any, is untouched).
void write_file_atomic(const std::filesystem::path& path, std::string_view contents);

}  // namespace periskin
