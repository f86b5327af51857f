#include "render/shader_source.h"

#include <algorithm>
#include <cctype>
#include <regex>
#include <sstream>

#include "core/file_io.h"

namespace periskin {

namespace fs = std::filesystem;

namespace {

constexpr int kMaxIncludeDepth = 8;

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

// `#include "name"` -> name; false for any other line.
bool parse_include(const std::string& line, std::string& name, bool& malformed) {
  malformed = false;
  std::size_t i = line.find_first_not_of(" \t");
  if (i == std::string::npos || line[i] != '#') return false;
  i = line.find_first_not_of(" \t", i + 1);
  if (i == std::string::npos || line.compare(i, 7, "include") != 0) return false;
  const std::size_t open = line.find('"', i + 7);
  const std::size_t close = open == std::string::npos ? open : line.find('"', open + 1);
  if (open == std::string::npos || close == std::string::npos || close == open + 1) {
    malformed = true;
    return true;
  }
  name = line.substr(open + 1, close - open - 1);
  return true;
}

bool is_version_line(const std::string& line) {
  const std::size_t i = line.find_first_not_of(" \t");
  return i != std::string::npos && line.compare(i, 8, "#version") == 0;
}

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// "NAME" or "NAME value" with a value free of line breaks.
void check_define(const std::string& define) {
  const std::size_t space = define.find(' ');
  const std::string name = define.substr(0, space);
  if (!is_identifier(name) || define.find_first_of("\r\n") != std::string::npos)
    throw Error("shader define \"" + define + "\" is not NAME or NAME VALUE");
}

void expand(const fs::path& path, int depth, ShaderSource& out, std::vector<fs::path>& stack,
            const std::vector<std::string>& defines) {
  const int number = static_cast<int>(out.files.size());
  out.files.push_back(path);
  stack.push_back(path);
  const std::vector<std::string> lines = split_lines(read_text_file(path));
  if (lines.size() >= std::size_t(kShaderLineStride))
    throw Error("shader file too long (" + std::to_string(lines.size()) + " lines)",
                {path.string()});
  std::size_t first = 0;
  if (depth == 0) {
    if (lines.empty() || !is_version_line(lines[0]))
      throw Error("a shader must start with its #version line", {path.string(), 1, 1});
    out.text += lines[0] + "\n";
    for (const std::string& d : defines) out.text += "#define " + d + "\n";
    first = 1;
  }
  // Line numbers follow the C preprocessor: `#line n` names the NEXT line n.
  const long base = long(number) * kShaderLineStride;
  out.text += "#line " + std::to_string(base + long(first) + 1) + "\n";
  for (std::size_t i = first; i < lines.size(); ++i) {
    const int line_no = static_cast<int>(i) + 1;
    std::string name;
    bool malformed = false;
    if (!parse_include(lines[i], name, malformed)) {
      if (is_version_line(lines[i]))
        throw Error("#version is only allowed on the first line of the main shader",
                    {path.string(), line_no, 1});
      out.text += lines[i] + "\n";
      continue;
    }
    if (malformed)
      throw Error("malformed #include (expected #include \"file\")", {path.string(), line_no, 1});
    const fs::path included = (path.parent_path() / name).lexically_normal();
    if (std::find(stack.begin(), stack.end(), included) != stack.end())
      throw Error("#include cycle through " + included.string(), {path.string(), line_no, 1});
    if (depth + 1 >= kMaxIncludeDepth)
      throw Error("#include nested deeper than " + std::to_string(kMaxIncludeDepth),
                  {path.string(), line_no, 1});
    std::error_code ec;
    if (!fs::is_regular_file(included, ec))
      throw Error("#include \"" + name + "\": no such file " + included.string(),
                  {path.string(), line_no, 1});
    if (std::find(out.files.begin(), out.files.end(), included) == out.files.end())
      expand(included, depth + 1, out, stack, defines);
    out.text += "#line " + std::to_string(base + line_no + 1) + "\n";
  }
  stack.pop_back();
}

}  // namespace

ShaderSource load_shader_source(const fs::path& path, const std::vector<std::string>& defines) {
  for (const std::string& d : defines) check_define(d);
  ShaderSource out;
  std::vector<fs::path> stack;
  expand(path.lexically_normal(), 0, out, stack, defines);
  return out;
}

namespace {
int to_int(const std::string& digits) {
  // Logs are untrusted text: absurdly long numbers saturate instead of throwing.
  return digits.size() > 9 ? 999999999 : std::stoi(digits);
}
}  // namespace

SourceLocation locate_shader_error(const std::string& log, const ShaderSource& source) {
  static const std::regex mesa(R"((\d+):(\d+)\((\d+)\):\s*error)");
  static const std::regex nvidia(R"((\d+)\((\d+)\)\s*:\s*error)");
  static const std::regex amd(R"(ERROR:\s*(\d+):(\d+):)");
  std::smatch m;
  int file = 0, line = 0, column = 0;
  if (std::regex_search(log, m, mesa)) {
    file = to_int(m[1]);
    line = to_int(m[2]);
    column = to_int(m[3]);
  } else if (std::regex_search(log, m, nvidia)) {
    file = to_int(m[1]);
    line = to_int(m[2]);
  } else if (std::regex_search(log, m, amd)) {
    file = to_int(m[1]);
    line = to_int(m[2]);
  }
  if (line >= kShaderLineStride) {  // our numbering: the line names the file
    file = line / kShaderLineStride;
    line %= kShaderLineStride;
  }
  if (file < 0 || file >= static_cast<int>(source.files.size())) file = 0;
  const std::string name = source.files.empty() ? std::string() : source.files[file].string();
  return SourceLocation(name, line, column);
}

}  // namespace periskin
