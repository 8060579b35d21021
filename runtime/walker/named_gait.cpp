#include "runtime/walker/named_gait.hpp"

#include <algorithm>
#include <filesystem>

#include "runtime/support/parameters.hpp"
#include "runtime/support/shared_files.hpp"

namespace gait {

namespace {
std::string gaits_dir() { return shared_file("params/gaits"); }
}  // namespace

std::vector<std::string> named_gaits() {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(gaits_dir(), ec))
    if (e.path().extension() == ".yaml") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

NamedGait load_named_gait(const std::string& name) {
  const std::vector<std::string> known = named_gaits();
  if (std::find(known.begin(), known.end(), name) == known.end()) {
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw ParameterError("--gait '" + name + "' is not a named gait of " + gaits_dir() + " (known: " + list + ")");
  }
  const ParameterSet p = ParameterSet::load(gaits_dir() + "/" + name + ".yaml");
  // Relative to the shared folder (the repository's layout); reports name them so again
  // (display_path).
  const auto path = [&](const std::string& key) {
    const std::string v = p.text(key);
    if (v.empty() || v[0] == '/') return v;
    return shared_file(v);
  };
  NamedGait g;
  g.name = name, g.source = p.source();
  g.model = p.text("model");
  g.params_dir = path("params");
  g.cpg_file = p.text("cpg");
  g.state_file = path("state");
  if (p.has_text("reference")) g.reference = path("reference");
  return g;
}

}  // namespace gait
