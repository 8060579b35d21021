// A copy of a parameter folder with some values changed, for tests that run the runtime or an
// app on other settings through the same files users edit (ProsthesisExperiment and the apps read
// their solver, contact and model settings from a folder).
#pragma once
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>

#include "tests/temp_dir.hpp"

namespace gait_test {

// Copies every file of `from` into `dir`, then sets `<file>: <name>` to each value given:
// {"solver.yaml", {{"relative_tolerance", "1e-10"}}}. The line of the name keeps its unit and note;
// a name the file does not have is an error, so a renamed parameter cannot make a test vacuous.
inline void copy_params(const std::string& from, const TempDir& dir,
                        const std::map<std::string, std::map<std::string, std::string>>& changes = {}) {
  for (const auto& f : std::filesystem::directory_iterator(from))
    if (f.is_regular_file()) std::filesystem::copy_file(f.path(), dir / f.path().filename().string());
  for (const auto& [file, values] : changes) {
    std::ifstream in(dir.file(file));
    if (!in) throw std::runtime_error("copy_params: no " + file + " in " + from);
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    for (const auto& [name, value] : values) {
      const std::regex line("(^|\n)" + name + ":\\s*\\{\\s*value:\\s*([^,}]+)");
      std::smatch m;
      if (!std::regex_search(yaml, m, line)) throw std::runtime_error("copy_params: no '" + name + "' in " + file);
      yaml.replace(static_cast<std::size_t>(m.position(2)), static_cast<std::size_t>(m.length(2)), value);
    }
    std::ofstream(dir.file(file)) << yaml;
  }
}

}  // namespace gait_test
