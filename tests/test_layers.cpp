// The runtime's layers (runtime/CMakeLists.txt, README "Architecture"): a file of one layer
// includes the headers of its own layer and of the layers below it, never of a layer above or
// beside it. The CMake targets link the same way; this test reads every file's includes, so a
// header-only dependency upwards (which would still link) is caught too. Above the runtime, the
// apps and the Python module include runtime headers only, never an app's or each other's.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <string>

namespace {

// Each layer and every layer it may include (itself included).
const std::map<std::string, std::set<std::string>>& allowed() {
  static const std::map<std::string, std::set<std::string>> layers = [] {
    const std::map<std::string, std::set<std::string>> below = {
        {"support", {}},
        {"mechanics", {"support"}},
        {"integration", {"mechanics"}},
        {"signals", {"support"}},
        {"control", {"mechanics"}},
        {"numerics", {"support"}},
        {"prosthesis", {"integration", "signals", "numerics"}},
        {"walker", {"integration", "signals", "control", "numerics"}},
        {"design", {"walker"}},
        {"presentation", {"design", "prosthesis"}},
        {"interface", {"presentation"}},
    };
    std::map<std::string, std::set<std::string>> closure;
    for (const auto& [layer, deps] : below) {  // transitive closure of the direct dependencies
      std::set<std::string> all = {layer}, open(deps.begin(), deps.end());
      while (!open.empty()) {
        const std::string l = *open.begin();
        open.erase(open.begin());
        if (all.insert(l).second)
          for (const auto& d : below.at(l)) open.insert(d);
      }
      closure[layer] = all;
    }
    return closure;
  }();
  return layers;
}

// Calls visit(file, line number, line) for every line of every .cpp and .hpp file below `root`;
// returns the number of files.
int for_each_source_line(const std::filesystem::path& root,
                         const std::function<void(const std::filesystem::path&, int, const std::string&)>& visit) {
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    const std::string ext = entry.path().extension().string();
    if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
    ++files;
    std::ifstream in(entry.path());
    std::string line;
    int number = 0;
    while (std::getline(in, line)) visit(entry.path(), ++number, line);
  }
  return files;
}

}  // namespace

TEST(Layers, EveryRuntimeFileIncludesOnlyItsLayerAndTheLayersBelow) {
  const std::filesystem::path runtime = std::filesystem::path(GAIT_SOURCE_DIR) / "runtime";
  const std::regex include(R"(#include\s+"runtime/([a-z_]+)/[a-z0-9_]+\.hpp")");
  const int files = for_each_source_line(runtime, [&](const std::filesystem::path& file, int number, const std::string& line) {
    const std::string layer = file.parent_path().filename().string();
    if (number == 1) {
      EXPECT_TRUE(allowed().count(layer)) << file << " is in no layer (runtime/CMakeLists.txt)";
    }
    std::smatch m;
    if (allowed().count(layer) && std::regex_search(line, m, include)) {
      EXPECT_TRUE(allowed().at(layer).count(m[1])) << file.string() << ":" << number << ": the " << layer
                                                   << " layer includes the " << m[1] << " layer";
    }
  });
  EXPECT_GT(files, 60);
}

// apps/ and python/: every quoted include is a runtime header (runtime/<layer>/<name>.hpp of a
// layer above) or a generated kernel header (generated/); angle-bracket includes are the system's
// and third-party libraries'. So no app includes another app's file, and the Python module
// includes none of the apps'.
TEST(Layers, AppsAndThePythonModuleIncludeRuntimeHeadersOnly) {
  const std::filesystem::path source = GAIT_SOURCE_DIR;
  const std::regex quoted(R"re(#include\s+"([^"]+)")re");
  const std::regex runtime_header(R"(runtime/([a-z_]+)/[a-z0-9_]+\.hpp)");
  int files = 0;
  for (const std::string folder : {"apps", "python"}) {
    files += for_each_source_line(source / folder, [&](const std::filesystem::path& file, int number, const std::string& line) {
      std::smatch m, layer;
      if (!std::regex_search(line, m, quoted)) return;
      const std::string header = m[1];
      const bool runtime = std::regex_match(header, layer, runtime_header) && allowed().count(layer[1]);
      const bool generated = std::filesystem::is_regular_file(source / "generated" / header);
      EXPECT_TRUE(runtime || generated) << file.string() << ":" << number << ": includes \"" << header
                                        << "\", neither a runtime header nor a generated one";
    });
  }
  EXPECT_GT(files, 10);
}
