// Failure classes as outcomes: each documented failure triggers, and its message
// and exit status are checked. Bad input to the apps (a broken gait CSV, a non-physical or NaN
// parameter, a missing params folder) is exit 2 with a message naming the offending file/row/
// column or value and no output written; solver failures through the runtime API (CVODE too much
// work, a non-finite state, a fall, the four-bar at its locked configuration) are Outcomes with the
// time and the state in the message, never a crash and never a silent NaN.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/params_copy.hpp"
#include "runtime/interface/exit_status.hpp"
#include "runtime/mechanics/constrained_dynamics.hpp"
#include "runtime/support/csv_metadata.hpp"
#include "runtime/mechanics/force_elements.hpp"
#include "runtime/prosthesis/prosthesis_experiment.hpp"
#include "runtime/integration/simulator.hpp"

namespace fs = std::filesystem;
using namespace gait;
using gait_generated::find_model;

namespace {

struct AppRun {
  int status = -1;
  std::string err;
};

// A fresh folder per test (tests/temp_dir.hpp), named after this suite.
struct TempDir : gait_test::TempDir {
  TempDir() : gait_test::TempDir("gait_failure") {}
};

std::string quote(const std::string& s) { return "'" + s + "'"; }

// Runs an app of the build with arguments; stderr captured to a file in `dir`.
AppRun run_app_cmd(const std::string& app, const std::string& args, const TempDir& dir) {
  const std::string exe = std::string(GAIT_BINARY_DIR) + "/apps/" + app;
  const std::string err = dir / "stderr.txt";
  const std::string cmd = "cd " + quote(dir.str()) + " && " + quote(exe) + " " + args + " > /dev/null 2> " + quote(err);
  const int raw = std::system(cmd.c_str());
  AppRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> f;
  std::stringstream ss(s);
  for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
  return f;
}

std::string join(const std::vector<std::string>& f) {
  std::string s;
  for (std::size_t i = 0; i < f.size(); ++i) s += (i ? "," : "") + f[i];
  return s;
}

void write_lines(const std::string& path, const std::vector<std::string>& lines) {
  std::ofstream out(path);
  for (const auto& l : lines) out << l << "\n";
}

// Files in the output folder (the app may create the folder, but must write nothing into it).
std::size_t files_in(const std::string& dir) {
  if (!fs::exists(dir)) return 0;
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

int column_index(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  ADD_FAILURE() << "no column " << name;
  return 0;
}

void expect_bad_csv(const std::vector<std::string>& lines, const std::vector<std::string>& must_mention) {
  TempDir dir;
  write_lines(dir / "broken.csv", lines);
  const AppRun r = run_app_cmd("prosthesis_sim", "--data broken.csv --cycles 1 --out out", dir);
  EXPECT_EQ(r.status, exit_bad_input) << r.err;
  EXPECT_NE(r.err.find("broken.csv"), std::string::npos) << r.err;
  for (const auto& m : must_mention) EXPECT_NE(r.err.find(m), std::string::npos) << "expected '" << m << "' in: " << r.err;
  EXPECT_EQ(files_in(dir / "out"), 0u) << "bad input must not write output files";
}

}  // namespace

// ---- bad input to the apps: exit 2, message names the value ----

TEST(BadInput, CsvMissingColumn) {
  auto lines = read_lines(default_gait_csv_path());
  ASSERT_GT(lines.size(), 10u);
  const int k = column_index(split(lines[0]), "knee_angle");
  for (auto& l : lines) {
    auto f = split(l);
    f.erase(f.begin() + k);
    l = join(f);
  }
  expect_bad_csv(lines, {"line 1", "knee_angle", "missing"});
}

TEST(BadInput, CsvNaNValue) {
  auto lines = read_lines(default_gait_csv_path());
  const int c = column_index(split(lines[0]), "hip_y");
  auto f = split(lines[50]);  // file line 51
  f[c] = "nan";
  lines[50] = join(f);
  expect_bad_csv(lines, {"line 51", "hip_y", "nan"});
}

TEST(BadInput, CsvNonIncreasingTime) {
  auto lines = read_lines(default_gait_csv_path());
  auto f = split(lines[40]);  // file line 41 repeats the time of line 39
  f[0] = split(lines[38])[0];
  lines[40] = join(f);
  expect_bad_csv(lines, {"line 41", "'t'", "does not increase"});
}

TEST(BadInput, NegativeStiffness) {
  TempDir dir;
  const AppRun r = run_app_cmd("prosthesis_sim", "--k -5 --cycles 1 --out out", dir);
  EXPECT_EQ(r.status, exit_bad_input) << r.err;
  EXPECT_NE(r.err.find("knee stiffness"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("-5"), std::string::npos) << r.err;
  EXPECT_EQ(files_in(dir / "out"), 0u);
}

TEST(BadInput, NaNParameter) {
  TempDir dir;
  const AppRun r = run_app_cmd("prosthesis_sim", "--hip-y-scale nan --cycles 1 --out out", dir);
  EXPECT_EQ(r.status, exit_bad_input) << r.err;
  EXPECT_NE(r.err.find("--hip-y-scale"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nan"), std::string::npos) << r.err;
  EXPECT_EQ(files_in(dir / "out"), 0u);
}

TEST(BadInput, MissingParamsFolder) {
  TempDir dir;
  const AppRun r = run_app_cmd("prosthesis_sim", "--params no_such_params --cycles 1 --out out", dir);
  EXPECT_EQ(r.status, exit_bad_input) << r.err;
  EXPECT_NE(r.err.find("no_such_params"), std::string::npos) << r.err;
  EXPECT_EQ(files_in(dir / "out"), 0u);
}

TEST(BadInput, StateFileOfAnotherModel) {
  TempDir dir;
  write_lines(dir / "state.json", {R"({"names": ["x", "y"], "y": [0, 0.9]})"});
  const AppRun walk = run_app_cmd("walk", "--state-file state.json --strides 1 --out out", dir);
  EXPECT_EQ(walk.status, exit_bad_input) << walk.err;
  EXPECT_NE(walk.err.find("state.json"), std::string::npos) << walk.err;
  EXPECT_NE(walk.err.find("2 values"), std::string::npos) << walk.err;
  EXPECT_EQ(files_in(dir / "out"), 0u);
  const AppRun cont = run_app_cmd("gait_continuation", "--start-state state.json --k 20400 --out out", dir);
  EXPECT_EQ(cont.status, exit_bad_input) << cont.err;
  EXPECT_NE(cont.err.find("state.json"), std::string::npos) << cont.err;
  EXPECT_EQ(files_in(dir / "out"), 0u);
}

TEST(BadInput, GaitSearchOptions) {
  TempDir dir;
  const AppRun list = run_app_cmd("gait_continuation", "--start-state s.json --k 20400,abc --out out", dir);
  EXPECT_EQ(list.status, exit_bad_input) << list.err;
  EXPECT_NE(list.err.find("'abc'"), std::string::npos) << list.err;
  const AppRun nothing = run_app_cmd("find_gait", "--particles 0 --out out", dir);
  EXPECT_EQ(nothing.status, exit_bad_input) << nothing.err;
  EXPECT_NE(nothing.err.find("--particles"), std::string::npos) << nothing.err;
  const AppRun phase = run_app_cmd("find_gait", "--particles 2 --iterations 1 --cpg-phase 1.5 --out out", dir);
  EXPECT_EQ(phase.status, exit_bad_input) << phase.err;
  EXPECT_NE(phase.err.find("--cpg-phase"), std::string::npos) << phase.err;
  EXPECT_EQ(files_in(dir / "out"), 0u);
}

// fit_knee's journal: the same command again reuses every simulation; another configuration
// replaces the journal, says so, and still fits.
// ---- how a simulation ended, as the apps' exit status (README "Exit status") ----
// Each documented status from the binaries themselves, with settings in a parameter folder that
// lead there; the trajectory written up to the failure is marked partial in its sidecar
// trajectory.meta.json, with what happened.

namespace {
void expect_partial_trajectory(const std::string& path, const std::string& outcome) {
  const std::vector<std::string> lines = read_lines(path);
  ASSERT_GE(lines.size(), 2u) << path << ": no partial trajectory";
  EXPECT_EQ(lines[0].rfind("t,", 0), 0u) << "a plain CSV starts with its header: " << lines[0];
  const std::optional<nlohmann::json> meta = read_csv_metadata(path);
  ASSERT_TRUE(meta.has_value()) << "no " << csv_metadata_path(path);
  EXPECT_EQ((*meta)["partial"], true) << meta->dump();
  EXPECT_EQ((*meta)["ended_early"].get<std::string>().rfind(outcome, 0), 0u) << meta->dump();
}
}  // namespace

TEST(ExitStatus, CvodeGivingUpIs4WithAPartialTrajectory) {
  TempDir dir;
  const gait_test::TempDir params("params_max_steps");
  gait_test::copy_params(default_params_dir(), params, {{"solver.yaml", {{"max_steps", "20"}}}});
  const AppRun r = run_app_cmd("prosthesis_sim", "--params " + quote(params.str()) + " --cycles 1 --out out", dir);
  EXPECT_EQ(r.status, exit_solver_failure) << r.err;
  EXPECT_NE(r.err.find("mxstep steps taken"), std::string::npos) << r.err;
  expect_partial_trajectory(dir.file("out/trajectory.csv"), "solver_failure at t = ");
}

TEST(ExitStatus, NonFiniteStateIs6WithAPartialTrajectory) {
  // A contact stiffness of 1e306 N/m overflows the contact force's derivative at the first touch.
  TempDir dir;
  const gait_test::TempDir params("params_overflow");
  gait_test::copy_params(default_params_dir(), params, {{"contact.yaml", {{"contact_stiffness", "1.0e306"}}}});
  const AppRun r = run_app_cmd("prosthesis_sim", "--params " + quote(params.str()) + " --cycles 1 --out out", dir);
  EXPECT_EQ(r.status, exit_non_finite) << r.err;
  expect_partial_trajectory(dir.file("out/trajectory.csv"), "non_finite at t = ");
}

TEST(ExitStatus, FallIs3WithAPartialTrajectory) {
  // The walker's hip starts at about 0.85 m: with the fall threshold at 0.84 m the first dip of
  // the stance is a fall.
  TempDir dir;
  const gait_test::TempDir params("params_fall");
  gait_test::copy_params(default_params_dir(), params, {{"solver.yaml", {{"fall_hip_height", "0.84"}}}});
  const AppRun r = run_app_cmd("walk", "--params " + quote(params.str()) + " --strides 2 --quiet --out out", dir);
  EXPECT_EQ(r.status, exit_fall) << r.err;
  EXPECT_NE(r.err.find("fall"), std::string::npos) << r.err;
  expect_partial_trajectory(dir.file("out/trajectory.csv"), "fall");
}

TEST(ExitStatus, BadInputIs2AndWritesNothing) {
  TempDir dir;
  const AppRun r = run_app_cmd("walk", "--strides 0 --out out", dir);
  EXPECT_EQ(r.status, exit_bad_input) << r.err;
  EXPECT_EQ(files_in(dir / "out"), 0u);
}

// Every flag with a declared range (InputRange beside its parameter) refuses a value outside it
// with exit status 2 and the flag's name, before any work; in particular a value that was a
// "not given" sentinel (-1 for --cpg-phase and --c-over-k) is not taken as "use the default".
TEST(ExitStatus, AFlagOutsideItsDeclaredRangeIs2NamingTheFlag) {
  TempDir dir;
  const std::string state = std::string(GAIT_SOURCE_DIR) + "/docs/results/gait_search/fixed_point_state.json";
  struct Case {
    std::string app, args, flag;
  };
  const std::vector<Case> cases = {
      {"walk", "--cpg-phase -1 --strides 1", "--cpg-phase"},
      {"walk", "--cpg-phase 1 --strides 1", "--cpg-phase"},
      {"find_gait", "--cpg-phase -1", "--cpg-phase"},
      {"find_gait", "--settle -1", "--settle"},
      {"gait_continuation", "--start-state " + quote(state) + " --k 20400 --c-over-k -1", "--c-over-k"},
      {"gait_continuation", "--start-state " + quote(state) + " --k 20400 --strides 0", "--strides"},
      {"prosthesis_sim", "--cycles 0", "--cycles"},
      {"fit_knee", "--cycles 200000", "--cycles"},
  };
  for (const auto& [app, args, flag] : cases) {
    const AppRun r = run_app_cmd(app, args + " --out out", dir);
    EXPECT_EQ(r.status, exit_bad_input) << app << " " << args << ": " << r.err;
    EXPECT_NE(r.err.find("error: " + flag), std::string::npos) << app << " " << args << ": " << r.err;
    EXPECT_NE(r.err.find("outside the allowed range"), std::string::npos) << app << " " << args << ": " << r.err;
    EXPECT_EQ(files_in(dir / "out"), 0u) << app << " " << args;
  }
}

// Exit status 5 (singular four-bar) has no path from the apps' inputs: with the knee free, the
// linkage driven into its lock meets a turning point of a22, not a rank loss (KneeTorquedIntoLock
// above); only a prescribed knee reaches it (KneeForcedPastLockIsSingularConstraint), whose
// outcome maps to 5 through the same exit_code() every app uses.
TEST(ExitStatus, EveryOutcomeHasItsDocumentedStatus) {
  EXPECT_EQ(exit_code(Outcome::completed), 0);
  EXPECT_EQ(exit_code(Outcome::terminal_event), 0);
  EXPECT_EQ(exit_code(Outcome::fall), 3);
  EXPECT_EQ(exit_code(Outcome::solver_failure), 4);
  EXPECT_EQ(exit_code(Outcome::singular_constraint), 5);
  EXPECT_EQ(exit_code(Outcome::non_finite), 6);
  EXPECT_EQ(exit_code(Outcome::interrupted), 130);
}

TEST(Resume, FitKneeRerunReusesItsJournal) {
  TempDir dir;
  const auto fit_json = [&] {
    std::ifstream in(dir / "out/fit.json");
    nlohmann::json j;
    in >> j;
    return j;
  };
  const std::string args = "--cycles 3 --landscape 5 --out out";  // profiles and landscape journaled too
  AppRun first = run_app_cmd("fit_knee", args, dir);
  ASSERT_EQ(first.status, exit_ok) << first.err;
  const nlohmann::json a = fit_json();
  AppRun again = run_app_cmd("fit_knee", args, dir);
  ASSERT_EQ(again.status, exit_ok) << again.err;
  const nlohmann::json b = fit_json();
  // Only the runs at the fitted values are simulated again: the fitted cycle and the held-out one.
  EXPECT_EQ(b["simulations"].get<int>(), 2);
  EXPECT_EQ(b["reused_simulations"].get<int>(), a["simulations"].get<int>() - 2);
  EXPECT_EQ(b["k_N_per_m"].get<double>(), a["k_N_per_m"].get<double>());
  EXPECT_EQ(b["c_N_s_per_m"].get<double>(), a["c_N_s_per_m"].get<double>());
  AppRun other = run_app_cmd("fit_knee", "--cycles 3 --k-start 15000 --no-profiles --landscape 0 --out out", dir);
  ASSERT_EQ(other.status, exit_ok) << other.err;
  EXPECT_NE(other.err.find("starting afresh"), std::string::npos) << other.err;
  EXPECT_EQ(fit_json()["reused_simulations"].get<int>(), 0);
}

// ---- solver failures as outcomes (runtime API) ----

namespace {

SolverOptions default_solver() { return SolverOptions::from(load_params(default_params_dir(), "solver.yaml")); }

bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

void expect_time_and_state(const SimulationResult& r) {
  EXPECT_NE(r.message.find("t = "), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("state:"), std::string::npos) << r.message;
}

// A force element that returns NaN once t passes t_bad.
class NaNForce : public ForceElement {
 public:
  explicit NaNForce(double t_bad) : t_bad_(t_bad) {}
  void apply(const ForceContext& c, double* Q, double*) const override {
    if (c.t > t_bad_) Q[0] += std::nan("");
  }

 private:
  double t_bad_;
};

// A constant generalized force on one coordinate.
class ConstantTorque : public ForceElement {
 public:
  ConstantTorque(int coord, double value) : coord_(coord), value_(value) {}
  void apply(const ForceContext&, double* Q, double*) const override { Q[coord_] += value_; }

 private:
  int coord_;
  double value_;
};

}  // namespace

TEST(SolverOutcome, TooMuchWorkIsSolverFailureWithTimeAndState) {
  MultibodySystem sys({find_model("free_rod")});
  ConstrainedDynamics dyn(sys, {});
  DynamicsWorkspace work(dyn);
  std::vector<double> y0(dyn.state_size(), 0.0);
  y0[sys.coord("y")] = 10.0;
  SolverOptions o = default_solver();
  o.max_steps = 3;
  o.max_step = 1e-3;
  Simulator sim(dyn, o);
  const SimulationResult r = sim.run(0, y0, 1.0, 0.0);
  EXPECT_EQ(r.outcome, Outcome::solver_failure) << outcome_name(r.outcome) << ": " << r.message;
  EXPECT_FALSE(r.ok());
  expect_time_and_state(r);
  EXPECT_LT(r.t_end, 1.0);
  EXPECT_TRUE(all_finite(r.y_end));
  EXPECT_EQ(exit_code(r.outcome), exit_solver_failure);
}

// A root function that reaches zero and stays there (two contact events within round-off of each
// other, as a free foot tapping the ground gives, end the same way) fails CVODE's post-root check
// with "Root found at and very near t" (CV_ILL_INPUT). That is event bookkeeping, not a failure of
// the dynamics: Simulator::run restarts from the root's state, where the root function starts at
// zero and is inactive until it moves away, and the run completes. Built here by construction: a
// falling rod whose x is prescribed to slide to 0 at t = 0.5 s and rest there, with an event on x.
TEST(SolverOutcome, RootFunctionStuckAtZeroRestartsTheIntegrationInsteadOfFailing) {
  MultibodySystem sys({find_model("free_rod")});
  PrescribedMotion slide;
  slide.coords = {sys.coord("x")};
  slide.motion = [](double t, double* q, double* qd, double* qdd) {
    q[0] = t < 0.5 ? 0.5 - t : 0.0, qd[0] = t < 0.5 ? -1.0 : 0.0, qdd[0] = 0;
  };
  ConstrainedDynamics dyn(sys, {}, slide);
  DynamicsWorkspace work(dyn);
  Simulator sim(dyn, default_solver());
  sim.add_event({"x_reaches_0", EventSpec::Kind::coordinate_value, sys.coord("x"), 0.0, -1, false});
  std::vector<double> y0(dyn.state_size(), 0.0);  // free: y, th
  y0[0] = 10.0;
  const SimulationResult r = sim.run(0, y0, 1.0, 0.01);
  EXPECT_EQ(r.outcome, Outcome::completed) << r.message;
  EXPECT_DOUBLE_EQ(r.t_end, 1.0);
  EXPECT_EQ(r.stats.root_restarts, 1);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].name, "x_reaches_0");
  EXPECT_NEAR(r.events[0].t, 0.5, 1e-6);
  // Free fall continued across the restart, to the default tolerances (rtol 1e-7 of ~10 m, summed over the steps).
  EXPECT_NEAR(r.y_end[0], 10.0 - 9.81 / 2, 1e-5) << "free fall continued across the restart";
  EXPECT_GT(r.stats.steps, 10) << "the counters add up across restarts";
}

TEST(SolverOutcome, NaNForceIsReportedNotPropagated) {
  MultibodySystem sys({find_model("free_rod")});
  ConstrainedDynamics dyn(sys, {std::make_shared<NaNForce>(0.1)});
  DynamicsWorkspace work(dyn);
  std::vector<double> y0(dyn.state_size(), 0.0);
  y0[sys.coord("y")] = 10.0;
  Simulator sim(dyn, default_solver());
  const SimulationResult r = sim.run(0, y0, 1.0, 0.01);
  EXPECT_EQ(r.outcome, Outcome::non_finite) << outcome_name(r.outcome) << ": " << r.message;
  EXPECT_NE(r.message.find("non_finite"), std::string::npos) << r.message;
  EXPECT_FALSE(r.message.empty());
  expect_time_and_state(r);
  EXPECT_LT(r.t_end, 1.0);
  EXPECT_GE(r.t_end, 0.09);
  if (!all_finite(r.y_end)) {
    EXPECT_FALSE(r.ok()) << "NaN in y_end without an outcome saying so";
  }
  for (const auto& row : r.trajectory.rows) EXPECT_TRUE(all_finite(row)) << "NaN row recorded at t = " << row[0];
  EXPECT_NE(exit_code(r.outcome), exit_ok);
}

TEST(SolverOutcome, FallIsReported) {
  MultibodySystem sys({find_model("free_rod")});
  ConstrainedDynamics dyn(sys, {});
  DynamicsWorkspace work(dyn);
  std::vector<double> y0(dyn.state_size(), 0.0);
  y0[sys.coord("y")] = 1.0;
  // A stop condition that is a failure (the walker's fall, CoupledGaitModel::fall_event): the
  // rod's height y falling through 0.5 m.
  // A plain terminal event at the same root comes first in the list: the failure still wins.
  Simulator sim(dyn, default_solver());
  sim.add_event({"half_height", EventSpec::Kind::coordinate_value, sys.coord("y"), 0.5, -1, true});
  EventSpec fall{"fall", EventSpec::Kind::coordinate_value, sys.coord("y"), 0.5, -1, true};
  fall.failure = Outcome::fall;
  fall.failure_message = "fall (hip below 0.5 m)";
  sim.add_event(fall);
  const SimulationResult r = sim.run(0, y0, 2.0, 0.01);
  ASSERT_EQ(r.outcome, Outcome::fall) << outcome_name(r.outcome) << ": " << r.message;
  // Free fall from 1 m to 0.5 m: t = sqrt(2 * 0.5 / g).
  EXPECT_NEAR(r.t_end, std::sqrt(1.0 / 9.81), 1e-4);
  EXPECT_EQ(r.message.rfind("fall (hip below 0.5 m) at t = ", 0), 0u) << r.message;
  expect_time_and_state(r);
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events.back().name, "fall");
  EXPECT_NEAR(r.y_end[sys.coord("y")], 0.5, 1e-6);
  EXPECT_EQ(exit_code(r.outcome), exit_fall);
}

// The four-bar lock is where the knee a22 reaches its extreme on the closure curve (a22 - a2 =
// 0.1556 rad). Pushed there by a torque with a22 free, the linkage meets a turning point of a22,
// not a rank loss of the closure Jacobian (thA, thB, a22 together keep rank 2), and keeps moving:
// the run completes, the knee never passes the lock and the closure holds. Forcing a22 past the
// lock (prescribed) leaves no closed configuration: the closure Jacobian in (thA, thB) loses rank,
// which must be reported as singular_constraint, with the time and state.
namespace {

PrescribedMotion hold_hip(const MultibodySystem& sys, bool drive_knee) {
  PrescribedMotion m;
  m.coords = {sys.coord("x"), sys.coord("y"), sys.coord("a2")};
  if (drive_knee) m.coords.push_back(sys.coord("a22"));
  m.motion = [drive_knee](double t, double* q, double* qd, double* qdd) {
    q[0] = 0, q[1] = 1.0, q[2] = 0;
    for (int i = 0; i < 3; ++i) qd[i] = qdd[i] = 0;
    if (drive_knee) q[3] = 0.3 * t, qd[3] = 0.3, qdd[3] = 0;  // through the lock at t = 0.52 s
  };
  return m;
}

std::vector<double> closed_state(const ConstrainedDynamics& dyn) {
  DynamicsWorkspace work(dyn);
  const auto& sys = dyn.system();
  std::vector<double> y(dyn.state_size(), 0.0);
  for (int a = 0; a < dyn.n_free(); ++a) {
    if (dyn.free_coords()[a] == sys.coord("thA")) y[a] = 0.0117;
    if (dyn.free_coords()[a] == sys.coord("thB")) y[a] = -0.205;
  }
  EXPECT_TRUE(dyn.project(work, 0, y.data(), 1e-13, {sys.coord("thA"), sys.coord("thB")}));
  return y;
}

}  // namespace

TEST(SolverOutcome, KneeTorquedIntoLockTurnsBackWithoutPassingIt) {
  MultibodySystem sys({find_model("prosthesis")});
  ConstrainedDynamics dyn(sys, {std::make_shared<ConstantTorque>(sys.coord("a22"), 500.0)}, hold_hip(sys, false));
  DynamicsWorkspace work(dyn);
  Simulator sim(dyn, default_solver());
  const SimulationResult r = sim.run(0, closed_state(dyn), 1.0, 0.001);
  ASSERT_TRUE(r.ok()) << outcome_name(r.outcome) << ": " << r.message;
  EXPECT_TRUE(all_finite(r.y_end));
  double max_knee = -1e9;
  for (double v : r.trajectory.series("a22")) max_knee = std::max(max_knee, v);
  EXPECT_GT(max_knee, 0.15) << "the torque should drive the knee to the lock";
  EXPECT_LT(max_knee, 0.1556 + 1e-3) << "the knee passed the four-bar lock";
  const Kinematics& k = dyn.evaluate(work, r.t_end, r.y_end.data());
  EXPECT_LT(k.xi.norm(), 1e-8) << "closure lost";
}

TEST(SolverOutcome, KneeForcedPastLockIsSingularConstraint) {
  MultibodySystem sys({find_model("prosthesis")});
  ConstrainedDynamics dyn(sys, {}, hold_hip(sys, true));
  DynamicsWorkspace work(dyn);
  Simulator sim(dyn, default_solver());
  const SimulationResult r = sim.run(0, closed_state(dyn), 1.0, 0.001);
  ASSERT_EQ(r.outcome, Outcome::singular_constraint) << outcome_name(r.outcome) << " at t_end " << r.t_end << ": " << r.message;
  EXPECT_NE(r.message.find("singular"), std::string::npos) << r.message;
  EXPECT_EQ(exit_code(r.outcome), exit_singular);
  expect_time_and_state(r);
  // It ends at the lock (a22 = 0.3 t = 0.1556 at t = 0.519 s), not before and not long after.
  EXPECT_GT(r.t_end, 0.45) << r.message;
  EXPECT_LT(r.t_end, 0.6) << r.message;
  for (const auto& row : r.trajectory.rows) EXPECT_TRUE(all_finite(row)) << "NaN row recorded at t = " << row[0];
}

// The parameter folder holds the defaults; a flag overrides a file value, never the other way
// round, and a file value gets the range check a flag gets, with the file named.
namespace {
std::string motion_note(const TempDir& dir) {
  std::ifstream in(dir.file("out/trajectory.meta.json"));
  return nlohmann::json::parse(in).at("note").get<std::string>();
}
}  // namespace

TEST(ParameterFiles, ProsthesisSimTakesKAndCFromTheFolderAndFlagsOverrideThem) {
  TempDir dir;
  const gait_test::TempDir folder("params_k_c");
  gait_test::copy_params(default_params_dir(), folder,
                         {{"prosthesis.yaml", {{"hydraulic_stiffness", "14000"}, {"hydraulic_damping", "700"}}}});
  const std::string params = "--params " + quote(folder.str());
  AppRun r = run_app_cmd("prosthesis_sim", params + " --cycles 1 --out out", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(motion_note(dir).find("k = 14000 N/m, c = 700 N s/m"), std::string::npos) << motion_note(dir);
  r = run_app_cmd("prosthesis_sim", params + " --k 16000 --cycles 1 --out out", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(motion_note(dir).find("k = 16000 N/m, c = 700 N s/m"), std::string::npos) << motion_note(dir);
}

TEST(BadInput, AnOutOfRangeFileValueNamesTheFileAndTheParameter) {
  TempDir dir;
  const gait_test::TempDir folder("params_negative_c");
  gait_test::copy_params(default_params_dir(), folder, {{"prosthesis.yaml", {{"hydraulic_damping", "-3"}}}});
  const AppRun r = run_app_cmd("prosthesis_sim", "--params " + quote(folder.str()) + " --cycles 1 --out out", dir);
  EXPECT_EQ(r.status, exit_bad_input) << r.err;
  EXPECT_NE(r.err.find("prosthesis.yaml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("hydraulic_damping"), std::string::npos) << r.err;
  EXPECT_EQ(files_in(dir / "out"), 0u);
}

TEST(ParameterFiles, AFitRangeIsCheckedWhereItIsRead) {
  const gait_test::TempDir folder("params_fit_range");
  const std::string path = folder.file("p.yaml");
  std::ofstream(path) << "a: {value: 3, unit: m, fit_range: [1, 5]}\n"
                         "b: {value: 2, unit: m}\n";
  const ParameterSet ok = ParameterSet::load(path);
  ASSERT_TRUE(ok.fit_range("a").has_value());
  EXPECT_EQ(*ok.fit_range("a"), std::make_pair(1.0, 5.0));
  EXPECT_FALSE(ok.fit_range("b").has_value());
  for (const char* bad : {"a: {value: 7, unit: m, fit_range: [1, 5]}\n", "a: {value: 3, unit: m, fit_range: [5, 1]}\n",
                          "a: {value: 3, unit: m, fit_range: [1]}\n", "b: {value: 2, unit: m}\na: {value: 3, unit: m, range: [1, 5]}\n"}) {
    std::ofstream(path) << bad;
    try {
      ParameterSet::load(path);
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find("p.yaml:"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("'a'"), std::string::npos) << e.what();
    }
  }
}

TEST(ParameterFiles, TheEventsMethodChoosesTheHeelStrikes) {
  TempDir dir;
  AppRun r = run_app_cmd("prosthesis_sim", "--events-method kinematic --cycles 1 --out out", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(motion_note(dir).find("heel strikes of the 'kinematic' events"), std::string::npos) << motion_note(dir);
  r = run_app_cmd("prosthesis_sim", "--events-method grf_200N --cycles 1 --out out2", dir);
  EXPECT_EQ(r.status, exit_bad_input) << r.err;
  EXPECT_NE(r.err.find("grf_200N"), std::string::npos) << r.err;
}

TEST(ParameterFiles, TheBundledFilesHoldEveryKnownNameAndNoOther) {
  for (const char* file : {"contact.yaml", "prosthesis.yaml", "prosthesis_single_axis.yaml", "solver.yaml", "walk.yaml",
                           "healthy_joints.yaml", "gait_quality.yaml", "gait_search.yaml"}) {
    const std::vector<std::string>& known = known_parameter_names(file);
    ASSERT_FALSE(known.empty()) << file;
    std::vector<std::string> names = load_params(default_params_dir(), file).names();  // throws on an unknown one
    // A prosthesis file may give description parameters too (the four-bar's mount offsets, the
    // single-axis knee's alignment, each with its fit_range).
    names.erase(std::remove_if(names.begin(), names.end(),
                               [](const std::string& n) {
                                 return n == "cylinder_upper_offset" || n == "cylinder_lower_offset" ||
                                        n == "knee_alignment_offset";
                               }),
                names.end());
    std::vector<std::string> expected = known;
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(names, expected) << file << ": the bundled file and the known names differ";
  }
}

TEST(BadInput, AMisspeltParameterNameIsAnErrorWithTheFileAndLine) {
  // The typo l_ADx appended to prosthesis.yaml: refused by every app that reads the folder.
  TempDir dir;
  const gait_test::TempDir folder("params_typo");
  gait_test::copy_params(default_params_dir(), folder);
  const int lines = static_cast<int>(read_lines(folder.file("prosthesis.yaml")).size());
  {
    std::ofstream out(folder.file("prosthesis.yaml"), std::ios::app);
    out << "l_ADx: {value: 0.17, unit: m}\n";
  }
  const AppRun r = run_app_cmd("prosthesis_sim", "--params " + quote(folder.str()) + " --cycles 1 --out out", dir);
  EXPECT_EQ(r.status, exit_bad_input) << r.err;
  EXPECT_NE(r.err.find("prosthesis.yaml:" + std::to_string(lines + 1) + ": unknown parameter 'l_ADx'"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("hydraulic_stiffness"), std::string::npos) << "the message lists the known names: " << r.err;
  EXPECT_EQ(files_in(dir / "out"), 0u);
}
