// The dependency directions of the architecture notes, enforced: every #include in
// engine/ and app/ is checked against the table below, so that breaking a rule fails
// the tests instead of waiting for review. The same test keeps comments free of
// issue numbers (a comment says why, not which ticket asked for it).
//
// [SECTION] The table      which layer may include which layers and libraries
// [SECTION] The checker    one include of one file
// [SECTION] Tests          the checker refuses what it must, the tree follows the table
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "core/resources.h"

namespace periskin {
namespace {

namespace fs = std::filesystem;

// ---- [SECTION] The table -----------------------------------------------------------------------
// An arrow is "may include": app -> sim -> {control, perception, pps, physics, skin, robot,
// net, plot} -> core; render -> sim (the SceneView only), core; net -> core. A layer's
// list is also what it links (engine/<layer>/CMakeLists.txt).
const std::map<std::string, std::set<std::string>>& layer_table() {
  static const std::map<std::string, std::set<std::string>> t = {
      {"core", {"core"}},
      {"plot", {"plot", "core"}},
      {"robot", {"robot", "core"}},
      {"skin", {"skin", "robot", "core"}},
      {"pps", {"pps", "core"}},  // no skin, robot, Bullet, GL or ImGui: it is tested alone
      {"physics", {"physics", "skin", "robot", "core"}},
      {"perception", {"perception", "core"}},
      {"control", {"control", "robot", "core"}},
      {"net", {"net", "core"}},
      {"sim",
       {"sim", "control", "perception", "pps", "physics", "skin", "robot", "net", "plot", "core"}},
      {"render", {"render", "sim", "core"}},  // sim: scene_view.h only (kRenderReadsFromSim)
      {"app",
       {"app", "sim", "render", "control", "perception", "pps", "physics", "skin", "robot", "net",
        "plot", "core"}},
  };
  return t;
}

// What render may read of sim: the plain snapshot it draws.
const std::set<std::string> kRenderReadsFromSim = {"sim/scene_view.h"};

struct LibraryRule {
  const char* name;
  std::vector<std::string> prefixes;  // include paths that belong to the library
  std::set<std::string> layers;       // the layers that may include it
};

const std::vector<LibraryRule>& library_rules() {
  static const std::vector<LibraryRule> r = {
      {"Dear ImGui", {"imgui", "backends/imgui"}, {"app"}},
      {"OpenGL, EGL and GLFW", {"GL/", "EGL/", "GLFW/", "KHR/", "glad/"}, {"render", "app"}},
      {"Bullet",
       {"btBullet", "bullet/", "LinearMath/", "BulletCollision/", "BulletDynamics/",
        "BulletSoftBody/"},
       {"physics"}},
      {"OpenCV", {"opencv2/", "opencv/"}, {"perception"}},
      {"sockets", {"sys/socket.h", "netinet/", "arpa/inet.h", "netdb.h", "sys/un.h"}, {"net"}},
      {"toml++", {"toml++/"}, {"sim"}},  // behind sim/toml_reader.h only
      {"stb", {"stb_"}, {"core", "plot"}},
      {"GoogleTest", {"gtest/", "gmock/", "benchmark/"}, {}},  // tests only
  };
  return r;
}

// Exceptions, each with its reason.
struct Exception {
  std::string layer, include, why;
};
const std::vector<Exception>& exceptions() {
  static const std::vector<Exception> e = {
      // Recording the window to a video file (lessons, projector mode) uses OpenCV's
      // VideoWriter; the app owns the frames it records. Vision stays in perception.
      {"app", "opencv2/videoio.hpp", "video recording of the window"},
  };
  return e;
}

// ---- [SECTION] The checker ---------------------------------------------------------------------
// The layer a file belongs to: "pps" for engine/pps/..., "app" for app/...; empty otherwise.
std::string layer_of(const fs::path& relative) {
  auto it = relative.begin();
  if (it == relative.end()) return {};
  const std::string top = it->string();
  if (top == "app") return "app";
  if (top != "engine" || ++it == relative.end()) return {};
  const std::string layer = it->string();
  return layer_table().count(layer) ? layer : std::string();
}

// Why `include` (as written, without <> or "") breaks the rules for a file of `layer`;
// nothing when it keeps them.
std::optional<std::string> violation(const std::string& layer, const std::string& include) {
  for (const Exception& e : exceptions())
    if (e.layer == layer && e.include == include) return std::nullopt;
  for (const LibraryRule& rule : library_rules())
    for (const std::string& prefix : rule.prefixes)
      if (include.rfind(prefix, 0) == 0 && !rule.layers.count(layer))
        return std::string(rule.name) + " may not be included from " + layer;
  const auto slash = include.find('/');
  if (slash == std::string::npos) return std::nullopt;
  const std::string target = include.substr(0, slash);
  const bool project = layer_table().count(target) || target == "app";
  if (!project) return std::nullopt;
  const auto& allowed = layer_table().at(layer);
  if (!allowed.count(target)) return layer + " may not include " + target + " (" + include + ")";
  if (layer == "render" && target == "sim" && !kRenderReadsFromSim.count(include))
    return "render reads only the SceneView of sim, not " + include;
  return std::nullopt;
}

struct Include {
  fs::path file;
  int line = 0;
  std::string path;
};

std::vector<Include> includes_of(const fs::path& file, const fs::path& relative) {
  static const std::regex re(R"(^\s*#\s*include\s*[<"]([^>"]+)[>"])");
  std::vector<Include> out;
  std::ifstream in(file);
  std::string text;
  for (int n = 1; std::getline(in, text); ++n) {
    std::smatch m;
    if (std::regex_search(text, m, re)) out.push_back({relative, n, m[1].str()});
  }
  return out;
}

bool is_source(const fs::path& p) {
  const std::string e = p.extension().string();
  return e == ".h" || e == ".hpp" || e == ".cpp" || e == ".cc";
}

std::vector<fs::path> files_under(const std::vector<std::string>& dirs,
                                  bool (*keep)(const fs::path&)) {
  std::vector<fs::path> out;
  for (const std::string& d : dirs) {
    const fs::path root = source_dir() / d;
    if (!fs::is_directory(root)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root))
      if (entry.is_regular_file() && keep(entry.path())) out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// ---- [SECTION] Tests ---------------------------------------------------------------------------
TEST(IncludeRules, TheCheckerRefusesWhatTheArchitectureForbids) {
  EXPECT_TRUE(violation("sim", "imgui.h"));
  EXPECT_TRUE(violation("render", "backends/imgui_impl_opengl3.h"));
  EXPECT_TRUE(violation("sim", "GL/glcorearb.h"));
  EXPECT_TRUE(violation("pps", "GLFW/glfw3.h"));
  EXPECT_TRUE(violation("sim", "btBulletCollisionCommon.h"));
  EXPECT_TRUE(violation("skin", "BulletDynamics/Dynamics/btRigidBody.h"));
  EXPECT_TRUE(violation("sim", "opencv2/core.hpp"));
  EXPECT_TRUE(violation("app", "opencv2/imgproc.hpp"));  // only videoio is the app's
  EXPECT_TRUE(violation("sim", "sys/socket.h"));
  EXPECT_TRUE(violation("pps", "skin/skin_model.h"));
  EXPECT_TRUE(violation("pps", "robot/robot_model.h"));
  EXPECT_TRUE(violation("robot", "skin/skin_model.h"));
  EXPECT_TRUE(violation("core", "pps/params.h"));
  EXPECT_TRUE(violation("sim", "app/ui/panels.h"));  // the engine knows no GUI
  EXPECT_TRUE(violation("sim", "render/renderer.h"));
  EXPECT_TRUE(violation("render", "sim/world.h"));
  EXPECT_TRUE(violation("control", "gtest/gtest.h"));
}

TEST(IncludeRules, TheCheckerAcceptsWhatTheArchitectureAllows) {
  EXPECT_FALSE(violation("app", "imgui.h"));
  EXPECT_FALSE(violation("render", "GL/glcorearb.h"));
  EXPECT_FALSE(violation("physics", "btBulletCollisionCommon.h"));
  EXPECT_FALSE(violation("perception", "opencv2/calib3d.hpp"));
  EXPECT_FALSE(violation("app", "opencv2/videoio.hpp"));
  EXPECT_FALSE(violation("net", "sys/socket.h"));
  EXPECT_FALSE(violation("pps", "core/error.h"));
  EXPECT_FALSE(violation("render", "sim/scene_view.h"));
  EXPECT_FALSE(violation("sim", "toml++/toml.h"));
  EXPECT_FALSE(violation("pps", "Eigen/Core"));
  EXPECT_FALSE(violation("core", "vector"));
}

TEST(IncludeRules, EveryIncludeOfEngineAndAppFollowsTheTable) {
  const std::vector<fs::path> files = files_under({"engine", "app"}, is_source);
  ASSERT_GT(files.size(), 50u) << "the source tree was not found at " << source_dir();
  std::vector<std::string> broken;
  std::size_t checked = 0;
  for (const fs::path& file : files) {
    const fs::path relative = fs::relative(file, source_dir());
    const std::string layer = layer_of(relative);
    if (layer.empty()) continue;  // engine/CMakeLists.txt and the like
    for (const Include& inc : includes_of(file, relative)) {
      ++checked;
      if (auto why = violation(layer, inc.path))
        broken.push_back(inc.file.string() + ":" + std::to_string(inc.line) + ": " + *why);
    }
  }
  EXPECT_GT(checked, 200u);
  for (const std::string& b : broken) ADD_FAILURE() << b;
}

bool is_commented_text(const fs::path& p) {
  const std::string e = p.extension().string();
  return is_source(p) || e == ".txt" || e == ".toml" || e == ".glsl" || e == ".vert" ||
         e == ".frag" || p.filename() == "CMakeLists.txt" ||
         p.parent_path().filename() == "scripts";
}

TEST(SourceComments, NameNoIssueNumbers) {
  // "issue 5", "issue #12", "issues 4 and 5": a ticket's number says nothing to a reader.
  static const std::regex re(R"(\bissues?\s*#?\s*[0-9]+)", std::regex::icase);
  std::vector<std::string> found;
  for (const fs::path& file :
       files_under({"engine", "app", "tests", "scripts", "shaders", "scenes"}, is_commented_text)) {
    if (file.filename() == "include_rules_test.cpp") continue;  // the pattern above
    std::ifstream in(file);
    std::string text;
    for (int n = 1; std::getline(in, text); ++n)
      if (std::regex_search(text, re))
        found.push_back(fs::relative(file, source_dir()).string() + ":" + std::to_string(n) + ": " +
                        text);
  }
  for (const std::string& f : found) ADD_FAILURE() << f;
}

}  // namespace
}  // namespace periskin
