// GLSL sources as files: `#include "file.glsl"` expansion and mapping of the
// compiler's messages back to the file and line they are about. Pure text
// work (no GL), so it is tested without a context.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"

namespace periskin {

struct ShaderSource {
  // Ready for glShaderSource: the main file's `#version` line first, then
  // `#line` markers that number the lines of file k from k * kShaderLineStride,
  // so a compiler message's line alone tells the file and the line in it.
  // (Source-string numbers would be the textbook way, but Mesa drops them
  // from many messages; every compiler keeps line numbers.)
  std::string text;
  // files[k] is the k-th file; files[0] is the main file.
  std::vector<std::filesystem::path> files;
};

inline constexpr int kShaderLineStride = 100000;  // no shader file is that long

// Reads `path` and expands its `#include "name"` lines (relative to the
// including file, nested up to 8 deep, each file at most once). Throws Error
// naming the file and line of a missing include, a cycle, or a main file that
// does not start with #version. Each of `defines` becomes a `#define` line right
// after #version (variants of one file, e.g. "PERISKIN_FAST"); a define that is
// not a plain identifier (optionally followed by a space and a value) throws.
ShaderSource load_shader_source(const std::filesystem::path& path,
                                const std::vector<std::string>& defines = {});

// The first error location in a GLSL info log, in the formats of Mesa
// ("0:12(5): error: ..."), NVIDIA ("0(12) : error C1008: ...") and AMD/Intel
// ("ERROR: 0:12: ..."), mapped to the file and line of `source`. The main
// file alone (line 0) when the log names no line.
SourceLocation locate_shader_error(const std::string& log, const ShaderSource& source);

}  // namespace periskin
