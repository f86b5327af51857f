// A linked GLSL program built from a vertex and a fragment file (with
// #include expansion), whose compile errors name the file and line.
#pragma once

#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

namespace periskin {

class ShaderProgram {
 public:
  // Needs a current GL context. Throws Error located at the file and line of
  // the first compiler error (the full info log is in the message), or at the
  // vertex file for link errors. `defines` go into both stages (load_shader_source).
  ShaderProgram(const std::filesystem::path& vertex_file,
                const std::filesystem::path& fragment_file,
                const std::vector<std::string>& defines = {});
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const;
  unsigned id() const { return program_; }
  // Location of a uniform, cached; -1 when it is absent or optimised away
  // (setting -1 is a no-op in GL, so callers need not check).
  int uniform(const std::string& name) const;

 private:
  unsigned program_ = 0;
  mutable std::unordered_map<std::string, int> locations_;
};

}  // namespace periskin
