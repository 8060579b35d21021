// The evaluation command apps/gait_eval: runs the built binary on small states files and checks
// its JSON against direct calls of the generated kernels, and its error exits.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/temp_dir.hpp"
#include "coupled.hpp"
#include "prosthesis.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kGaitEval = std::string(GAIT_BINARY_DIR) + "/apps/gait_eval";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// A fresh folder per test (tests/temp_dir.hpp), named after this suite.
struct TempDir : gait_test::TempDir {
  TempDir() : gait_test::TempDir("gait_eval_test") {}
};

struct ProcessResult {
  int status = -1;
  std::string out, err;
};

ProcessResult gait_eval(const std::vector<std::string>& args, const TempDir& tmp) {
  std::string cmd = "'" + kGaitEval + "'";
  for (const auto& a : args) cmd += " '" + a + "'";
  cmd += " > '" + (tmp / "stdout.txt").string() + "' 2> '" + (tmp / "stderr.txt").string() + "'";
  const int raw = std::system(cmd.c_str());
  ProcessResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read(tmp / "stdout.txt");
  r.err = read(tmp / "stderr.txt");
  return r;
}

class GaitEval : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(fs::exists(kGaitEval)) << kGaitEval << " not built"; }
  TempDir tmp;
};

namespace pr = gait_generated::prosthesis;

TEST_F(GaitEval, ListOfStatesMatchesTheKernels) {
  write(tmp / "states.json", R"([
    {"q": {"x": 0.1, "y": 0.9, "a2": 0.3, "a22": 0.1, "thA": 0.02, "thB": -0.2, "b2": 0.05},
     "qd": {"x": 1.2, "a2": -0.7, "a22": 2.0, "thA": 0.3, "thB": -1.1, "b2": 0.4}},
    {"q": {"a2": -0.2}, "params": {"l_t2": 0.41, "k_unused_check": 1}}
  ])");
  // The second state names an unknown parameter: first check that this is refused...
  ProcessResult r = gait_eval({"--model", "prosthesis", "--states", (tmp / "states.json").string()}, tmp);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown parameter 'k_unused_check'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("state 1"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  // ... then evaluate the valid list.
  write(tmp / "states.json", R"([
    {"q": {"x": 0.1, "y": 0.9, "a2": 0.3, "a22": 0.1, "thA": 0.02, "thB": -0.2, "b2": 0.05},
     "qd": {"x": 1.2, "a2": -0.7, "a22": 2.0, "thA": 0.3, "thB": -1.1, "b2": 0.4}},
    {"q": {"a2": -0.2}, "params": {"l_t2": 0.41}}
  ])");
  r = gait_eval({"--model", "prosthesis", "--states", (tmp / "states.json").string(), "--out",
                 (tmp / "result.json").string()},
                tmp);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.out.empty());  // written to --out, not stdout
  const json out = json::parse(read(tmp / "result.json"));
  EXPECT_EQ(out["model"], "prosthesis");
  EXPECT_EQ(out["coordinates"], json({"x", "y", "a2", "a22", "thA", "thB", "b2"}));
  ASSERT_EQ(out["parameters"].size(), static_cast<std::size_t>(pr::n_params));
  ASSERT_EQ(out["results"].size(), 2u);

  // State 0 against the kernels.
  const double q[pr::n_coords] = {0.1, 0.9, 0.3, 0.1, 0.02, -0.2, 0.05};
  const double qd[pr::n_coords] = {1.2, 0.0, -0.7, 2.0, 0.3, -1.1, 0.4};
  const double* p = pr::descriptor.param_defaults;
  double M[pr::n_coords * pr::n_coords], h[pr::n_coords], N[pr::n_coords], xi[pr::n_constraints],
      Phi[pr::n_constraints * pr::n_coords], cb[pr::n_constraints], r_[2 * pr::n_points], v[2 * pr::n_points],
      l[pr::n_forces], dl[pr::n_forces * pr::n_coords], th[pr::n_joints], T, V;
  pr::mass_matrix(q, p, M);
  pr::bias_forces(q, qd, p, h);
  pr::gravity_forces(q, p, N);
  pr::constraint_residual(q, p, xi);
  pr::constraint_jacobian(q, p, Phi);
  pr::constraint_bias(q, qd, p, cb);
  pr::point_positions(q, p, r_);
  pr::point_velocities(q, qd, p, v);
  pr::force_lengths(q, p, l);
  pr::force_gradients(q, p, dl);
  pr::joint_angles(q, p, th);
  pr::energies(q, qd, p, &T, &V);
  const json& s0 = out["results"][0];
  EXPECT_EQ(s0["qd"]["y"], 0.0);  // missing rate defaults to 0
  for (int i = 0; i < pr::n_coords; ++i) {
    for (int j = 0; j < pr::n_coords; ++j) EXPECT_DOUBLE_EQ(s0["M"][i][j].get<double>(), M[i * pr::n_coords + j]);
    EXPECT_DOUBLE_EQ(s0["h"][i].get<double>(), h[i]);
    EXPECT_DOUBLE_EQ(s0["N"][i].get<double>(), N[i]);
    EXPECT_DOUBLE_EQ(s0["Phi"][1][i].get<double>(), Phi[pr::n_coords + i]);
    EXPECT_DOUBLE_EQ(s0["force_elements"]["hydraulic_cylinder"]["gradient"][i].get<double>(), dl[i]);
  }
  EXPECT_DOUBLE_EQ(s0["xi"][0].get<double>(), xi[0]);
  EXPECT_DOUBLE_EQ(s0["dPhi_dt_qd"][1].get<double>(), cb[1]);
  EXPECT_DOUBLE_EQ(s0["points"]["B"]["position"][0].get<double>(), r_[2 * pr::point::B]);
  EXPECT_DOUBLE_EQ(s0["points"]["toe2"]["velocity"][1].get<double>(), v[2 * pr::point::toe2 + 1]);
  EXPECT_DOUBLE_EQ(s0["force_elements"]["hydraulic_cylinder"]["length"].get<double>(), l[0]);
  double rate = 0;
  for (int i = 0; i < pr::n_coords; ++i) rate += dl[i] * qd[i];
  EXPECT_NEAR(s0["force_elements"]["hydraulic_cylinder"]["rate"].get<double>(), rate, 1e-15);
  EXPECT_DOUBLE_EQ(s0["joints"]["knee2"]["angle"].get<double>(), th[pr::joint::knee2]);
  EXPECT_DOUBLE_EQ(s0["joints"]["knee2"]["angle"].get<double>(), 0.3 - 0.1);  // a2 - a22
  EXPECT_DOUBLE_EQ(s0["kinetic_energy"].get<double>(), T);
  EXPECT_DOUBLE_EQ(s0["potential_energy"].get<double>(), V);

  // State 1: a parameter override; everything else at defaults.
  const json& s1 = out["results"][1];
  EXPECT_EQ(s1["params"]["l_t2"], 0.41);
  EXPECT_EQ(s1["params"]["l_AD"].get<double>(), p[pr::param::l_AD]);
  EXPECT_EQ(s1["q"]["thA"], 0.0);
  EXPECT_NEAR(s1["points"]["A"]["position"][0].get<double>(), 0.41 * std::sin(-0.2), 1e-15);
  EXPECT_NEAR(s1["points"]["A"]["position"][1].get<double>(), -0.41 * std::cos(-0.2), 1e-15);
}

TEST_F(GaitEval, SingleStateToStdoutWithTheCoupledModel) {
  write(tmp / "one.json", R"({"q": {"a1": 0.4, "a11": 0.1, "b1": 0.0, "a2": -0.3, "a22": -0.35, "thB": -0.2},
                             "qd": {"a1": 1.0}})");
  const ProcessResult r = gait_eval({"--model", "coupled", "--states", (tmp / "one.json").string()}, tmp);
  ASSERT_EQ(r.status, 0) << r.err;
  const json out = json::parse(r.out);
  EXPECT_EQ(out["coordinates"], json({"x", "y", "a1", "a2", "a11", "b1", "a22", "thA", "thB", "b2"}));
  ASSERT_EQ(out["results"].size(), 1u);
  const json& s = out["results"][0];
  ASSERT_EQ(s["M"].size(), 10u);
  ASSERT_EQ(s["M"][0].size(), 10u);
  EXPECT_EQ(s["xi"].size(), 2u);
  EXPECT_EQ(s["Phi"].size(), 2u);
  EXPECT_NEAR(s["joints"]["knee1"]["angle"].get<double>(), 0.4 - 0.1, 1e-15);
  EXPECT_NEAR(s["joints"]["knee2"]["angle"].get<double>(), -0.3 + 0.35, 1e-15);
  EXPECT_NEAR(s["joints"]["hip1"]["rate"].get<double>(), 1.0, 1e-15);
  // Only a1 moves (rate 1), so T = M(a1, a1) / 2.
  EXPECT_NEAR(s["kinetic_energy"].get<double>(), 0.5 * s["M"][2][2].get<double>(), 1e-12);
}

TEST_F(GaitEval, UnknownCoordinateIsAnErrorNamingIt) {
  write(tmp / "bad.json", R"({"q": {"x": 0.0, "knee": 0.3}})");
  write(tmp / "result.json", "earlier result\n");
  const ProcessResult r = gait_eval({"--model", "prosthesis", "--states", (tmp / "bad.json").string(), "--out",
                                     (tmp / "result.json").string()},
                                    tmp);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown coordinate 'knee'"), std::string::npos) << r.err;
  EXPECT_EQ(read(tmp / "result.json"), "earlier result\n");  // untouched
  for (const auto& e : fs::directory_iterator(tmp.path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  // A rate of an unknown coordinate too.
  write(tmp / "bad2.json", R"([{"qd": {"a5": 1}}])");
  const ProcessResult r2 = gait_eval({"--model", "healthy", "--states", (tmp / "bad2.json").string()}, tmp);
  EXPECT_EQ(r2.status, 2);
  EXPECT_NE(r2.err.find("'a5'"), std::string::npos) << r2.err;
}

TEST_F(GaitEval, MalformedJsonIsAnError) {
  write(tmp / "broken.json", "{\"q\": {\"x\": 0.1,, }\n");
  const ProcessResult r = gait_eval({"--model", "prosthesis", "--states", (tmp / "broken.json").string()}, tmp);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("broken.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("malformed JSON"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST_F(GaitEval, OtherInputErrors) {
  write(tmp / "ok.json", R"({"q": {"x": 0.1}})");
  ProcessResult r = gait_eval({"--model", "no_such_model", "--states", (tmp / "ok.json").string()}, tmp);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown model 'no_such_model'"), std::string::npos) << r.err;
  r = gait_eval({"--model", "prosthesis", "--states", (tmp / "missing.json").string()}, tmp);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing.json"), std::string::npos) << r.err;
  write(tmp / "notnum.json", R"({"q": {"x": "zero"}})");
  r = gait_eval({"--model", "prosthesis", "--states", (tmp / "notnum.json").string()}, tmp);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("q.x must be a number"), std::string::npos) << r.err;
  write(tmp / "field.json", R"({"q": {"x": 0}, "qdd": {}})");
  r = gait_eval({"--model", "prosthesis", "--states", (tmp / "field.json").string()}, tmp);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown field 'qdd'"), std::string::npos) << r.err;
  r = gait_eval({"--states", (tmp / "ok.json").string()}, tmp);  // --model missing
  EXPECT_EQ(r.status, 2);
}

}  // namespace
