// Descriptions compiled and loaded at run time (runtime/mechanics/model_loading.hpp): the same
// description as a built-in model gives the same bits; a new mechanism (tests/models/
// single_axis_with_strap.yaml: two new points, a new force element and its law) simulates and does
// what its physics says; the cache compiles once (also for two concurrent runs) and again after an
// edit; and the errors name what is wrong. Its kernels' finite-difference checks are those of
// every built-in model (test_generator_models.cpp, Generated/EveryModel.*/loaded_*).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/mechanics/force_elements.hpp"
#include "runtime/mechanics/multibody.hpp"
#include "runtime/mechanics/model_loading.hpp"
#include "runtime/prosthesis/prosthesis_experiment.hpp"
#include "tests/params_copy.hpp"
#include "tests/temp_dir.hpp"

using namespace gait;
using gait_generated::ModelDescriptor;
namespace fs = std::filesystem;

namespace {

const std::string kStrap = std::string(GAIT_SOURCE_DIR) + "/tests/models/single_axis_with_strap.yaml";
// The loaded models of this test process compile into the build tree's cache, which the other
// test processes share (the lock makes that safe).
const std::string kSharedCache = std::string(GAIT_BINARY_DIR) + "/model_cache";

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string quote(const std::string& s) { return "'" + s + "'"; }

struct AppRun {
  int status = -1;
  std::string err;
};

// prosthesis_sim of the build with `args`, its stderr kept in <dir>/<name>.err.
AppRun prosthesis_sim(const std::string& args, const gait_test::TempDir& dir, const std::string& name = "run",
                      const std::string& env = "") {
  const std::string err = dir.file(name + ".err");
  const std::string cmd = "cd " + quote(dir.str()) + " && " + env + " " + quote(std::string(GAIT_BINARY_DIR) + "/apps/prosthesis_sim") +
                          " " + args + " > /dev/null 2> " + quote(err);
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_text(err)};
}

// A parameter folder where the strap model's constants are the single-axis knee's and the strap's.
void write_strap_params(const gait_test::TempDir& folder, double stiffness) {
  gait_test::copy_params(default_params_dir(), folder);
  std::ofstream(folder.file("single_axis_with_strap.yaml"))
      << read_text(folder.file("prosthesis_single_axis.yaml"))
      << "strap_stiffness:   {value: " << stiffness << ", unit: N/m, note: \"the strap's spring\"}\n"
      << "strap_damping:     {value: 0.5, unit: N s/m, note: \"its damping\"}\n"
      << "strap_rest_length: {value: 0.400125, unit: m, note: \"its length with the knee straight (0.40 m down, 1 cm aside)\"}\n";
}

std::size_t cache_entries(const fs::path& cache) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(cache))
    if (e.is_directory() && fs::exists(e.path() / "model.so")) ++n;
  return n;
}

}  // namespace

// The built-in single-axis description, loaded from its file instead: the same kernels compiled
// with the same flags, so the driven prosthesis moves to the same bits.
TEST(ModelLoading, TheSameDescriptionLoadedGivesTheBuiltInModelsBits) {
  set_model_cache_dir(kSharedCache);
  const gait_test::TempDir folder("params_loaded_copy");
  gait_test::copy_params(default_params_dir(), folder);
  fs::create_directories(folder / "descriptions");
  fs::copy_file(std::string(GAIT_SOURCE_DIR) + "/models/prosthesis_single_axis.yaml", folder / "descriptions" / "my_single_axis.yaml");
  fs::copy_file(folder.file("prosthesis_single_axis.yaml"), folder.file("my_single_axis.yaml"));  // its constants: <params>/<stem>.yaml

  ProsthesisExperimentOptions built_in, loaded;
  built_in.model = "prosthesis_single_axis";
  built_in.params_dir = loaded.params_dir = folder.str();
  loaded.model = (folder / "descriptions" / "my_single_axis.yaml").string();
  const ProsthesisRun a = ProsthesisExperiment(built_in).simulate(20, 1.0, 3);
  const ProsthesisRun b = ProsthesisExperiment(loaded).simulate(20, 1.0, 3);
  ASSERT_TRUE(a.ok() && b.ok()) << a.sim.message << " / " << b.sim.message;
  ASSERT_EQ(a.knee_model.size(), b.knee_model.size());
  for (std::size_t i = 0; i < a.knee_model.size(); ++i) ASSERT_EQ(a.knee_model[i], b.knee_model[i]) << "sample " << i;
  EXPECT_EQ(a.sim.stats.steps, b.sim.stats.steps);
  EXPECT_NE(&prosthesis_model(loaded.model), &prosthesis_model("prosthesis_single_axis"));
}

// A new mechanism: the strap's two new points are where the description puts them (its length,
// the force element's kernel, against the hand geometry of MODEL.md's u(a) = (sin a, -cos a)),
// its law acts on the knee as virtual work says (at rest, the knee torque is F dl/dtheta with
// F = -k (l - l0)), and in the driven prosthesis it changes the knee's motion.
TEST(ModelLoading, ANewMechanismLoadsAndActsAsItsPhysicsSays) {
  set_model_cache_dir(kSharedCache);
  const ModelDescriptor& d = prosthesis_model(kStrap);
  EXPECT_EQ(std::string(d.name), "single_axis_with_strap");
  ASSERT_EQ(d.n_forces, 1);
  ASSERT_EQ(d.n_passive_elements, 4);
  ASSERT_EQ(std::string(d.passive_element_names[2]), "extension_strap");
  // With the socket straight down (a2 = 0): the upper anchor H + 0.05 (1, 0), the lower one the
  // knee (0, -0.40) + 0.04 (cos a22, sin a22).
  const auto hand_length = [](double a22) { return std::hypot(0.04 * std::cos(a22) - 0.05, -0.40 + 0.04 * std::sin(a22)); };

  MultibodySystem sys({&d});
  const gait_test::TempDir folder("params_strap_static");
  const double k = 3000, l0 = 0.400125, h = 1e-6;
  write_strap_params(folder, k);
  const ForceList elements = passive_elements(sys, d, prosthesis_constants(folder.str(), kStrap));
  const int n = sys.n_coords();
  for (double theta : {0.3, 0.9}) {  // knee flexion a2 - a22
    std::vector<double> q(n, 0.0), qd(n, 0.0), Q(n, 0.0), out(2);
    q[sys.coord("y")] = 1.0, q[sys.coord("a22")] = -theta;
    Kinematics kin = sys.make_workspace();
    sys.evaluate(q.data(), qd.data(), kin);
    elements[2]->apply(ForceContext{0, q.data(), qd.data(), &kin}, Q.data(), out.data());
    const double l = hand_length(-theta), arm = (hand_length(-theta - h) - hand_length(-theta + h)) / (2 * h);  // dl/dtheta
    EXPECT_NEAR(out[0], l, 1e-13) << "the strap's length at theta = " << theta;
    const double torque = -Q[sys.coord("a22")];  // dq/dtheta = -e_a22
    EXPECT_NEAR(torque / (-k * (l - l0) * arm), 1.0, 1e-6) << "torque " << torque << " N m at theta = " << theta;
  }

  const auto knee_curve = [](const std::string& model, const std::string& params) {
    ProsthesisExperimentOptions o;
    o.model = model;
    o.params_dir = params;
    const ProsthesisRun run = ProsthesisExperiment(o).simulate(20, 1.0, 4);
    EXPECT_TRUE(run.ok()) << model << ": " << run.sim.message;
    return run.knee_model;
  };
  const std::vector<double> without = knee_curve("prosthesis_single_axis", default_params_dir());
  const std::vector<double> with_strap = knee_curve(kStrap, folder.str());
  ASSERT_EQ(with_strap.size(), without.size());
  double largest_change = 0;
  for (std::size_t i = 0; i < without.size(); ++i) largest_change = std::max(largest_change, std::abs(with_strap[i] - without[i]));
  EXPECT_GT(largest_change, 1e-3) << "the strap changes the knee by at most " << largest_change << " rad";
}

// A first run compiles the description into the cache; a second compiles nothing and loads the
// same object; an edit of the description compiles a new one. Two runs started together on a new
// description compile it once and both succeed.
TEST(ModelLoading, TheCacheCompilesOnceAndAgainAfterAnEdit) {
  const gait_test::TempDir dir("model_cache_runs");
  write_strap_params(dir, 3000);
  fs::create_directories(dir / "models");
  fs::copy_file(kStrap, dir / "models" / "knee.yaml");
  fs::copy_file(dir / "single_axis_with_strap.yaml", dir / "knee.yaml");  // its constants: <params>/<stem>.yaml
  const std::string cache = dir.file("cache");
  const std::string args = "--model models/knee.yaml --params . --cache " + quote(cache) + " --cycles 1 --out out";

  AppRun first = prosthesis_sim(args, dir, "first");
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_NE(first.err.find("compiling models/knee.yaml"), std::string::npos) << first.err;
  ASSERT_EQ(cache_entries(cache), 1u);
  fs::path object;
  for (const auto& e : fs::directory_iterator(cache))
    if (fs::exists(e.path() / "model.so")) object = e.path() / "model.so";
  const auto built_at = fs::last_write_time(object);

  AppRun second = prosthesis_sim(args, dir, "second");
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_EQ(second.err.find("compiling"), std::string::npos) << second.err;
  EXPECT_EQ(fs::last_write_time(object), built_at);
  EXPECT_EQ(cache_entries(cache), 1u);

  {  // an edit: the strap's anchor 1 cm further out
    std::string text = read_text(dir / "models" / "knee.yaml");
    const std::string from = "strap_upper_distance: {value: 0.05";
    ASSERT_NE(text.find(from), std::string::npos);
    text.replace(text.find(from), from.size(), "strap_upper_distance: {value: 0.06");
    std::ofstream(dir / "models" / "knee.yaml") << text;
  }
  AppRun edited = prosthesis_sim(args, dir, "edited");
  ASSERT_EQ(edited.status, 0) << edited.err;
  EXPECT_NE(edited.err.find("compiling"), std::string::npos) << edited.err;
  EXPECT_EQ(cache_entries(cache), 2u);

  // Two at once on a fresh cache: one compiles, the other waits for it and loads its object.
  const std::string fresh = dir.file("fresh_cache");
  const std::string both = "--model models/knee.yaml --params . --cache " + quote(fresh) + " --cycles 1";
  const std::string exe = quote(std::string(GAIT_BINARY_DIR) + "/apps/prosthesis_sim");
  const std::string cmd = "cd " + quote(dir.str()) + " && " + exe + " " + both + " --out a > /dev/null 2> a.err & a=$!; " +
                          "cd " + quote(dir.str()) + " && " + exe + " " + both + " --out b > /dev/null 2> b.err & b=$!; " +
                          "wait $a && wait $b";
  ASSERT_EQ(std::system(("bash -c " + quote(cmd)).c_str()), 0) << read_text(dir / "a.err") << read_text(dir / "b.err");
  const std::string errs = read_text(dir / "a.err") + read_text(dir / "b.err");
  std::size_t compiles = 0;
  for (std::size_t at = errs.find("compiling"); at != std::string::npos; at = errs.find("compiling", at + 1)) ++compiles;
  EXPECT_EQ(compiles, 1u) << errs;
  EXPECT_EQ(cache_entries(fresh), 1u);
  EXPECT_TRUE(fs::exists(dir / "a" / "trajectory.csv") && fs::exists(dir / "b" / "trajectory.csv"));
  for (const auto& e : fs::directory_iterator(fresh))
    EXPECT_EQ(e.path().filename().string().rfind("tmp.", 0), std::string::npos) << "a scratch folder was left: " << e.path();
}

// The errors a user meets, each in one message that says what to do, with exit status 2.
TEST(ModelLoading, ErrorsNameTheFileTheCompilerOrWhatIsMissing) {
  const gait_test::TempDir dir("model_loading_errors");
  const std::string cache = " --cache " + quote(dir.file("cache"));
  {  // a description that does not parse: its file and line
    std::ofstream(dir / "broken.yaml") << "model: broken\nsubsystem: prosthesis\ncoordinates:\n  - {name: x, unit: m\n";
    const AppRun r = prosthesis_sim("--model broken.yaml --cycles 1 --out out" + cache, dir, "broken");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(std::regex_search(r.err, std::regex(R"(broken\.yaml:[0-9]+: )"))) << "file:line expected in: " << r.err;
  }
  {  // a mechanism without the names the experiment binds (no toe2): each missing one named
    std::string text = read_text(kStrap);
    const std::string toe = "  toe2:";
    ASSERT_NE(text.find(toe), std::string::npos);
    text.replace(text.find(toe), toe.size(), "  tip2:");
    for (std::size_t at; (at = text.find("toe2")) != std::string::npos;) text.replace(at, 4, "tip2");
    std::ofstream(dir / "no_toe.yaml") << text;
    const AppRun r = prosthesis_sim("--model no_toe.yaml --cycles 1 --out out" + cache, dir, "no_toe");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("lacks point toe2"), std::string::npos) << r.err;
  }
  fs::copy_file(kStrap, dir / "strap.yaml");
  {  // a compiler that fails: its first error and where the sources are kept
    std::ofstream(dir / "failing_cxx") << "#!/bin/sh\necho 'knee.cpp:1:1: error: this compiler refuses' >&2\nexit 1\n";
    fs::permissions(dir / "failing_cxx", fs::perms::owner_all);
    const AppRun r = prosthesis_sim("--model strap.yaml --cycles 1 --out out" + cache, dir, "failing",
                                    "GAIT_MODEL_CXX=" + quote(dir.file("failing_cxx")));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("error: this compiler refuses"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(".failed"), std::string::npos) << r.err;
  }
  {  // no compiler at all
    const AppRun r = prosthesis_sim("--model strap.yaml --cycles 1 --out out" + cache, dir, "none",
                                    "GAIT_MODEL_CXX=" + quote(dir.file("no_such_compiler")));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("no C++ compiler"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("apt-get install g++"), std::string::npos) << r.err;
  }
  {  // no such file
    const AppRun r = prosthesis_sim("--model missing.yaml --cycles 1 --out out" + cache, dir, "missing");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("missing.yaml: no such description file"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "out")) << "a refused model must not write output";
}
