// Runtime benchmarks: one right-hand-side evaluation (prosthesis driven by the measured hip
// motion; the coupled model with contacts and passive elements), ten driven prosthesis cycles
// with CVODE statistics, and one full k/c fit. Run: build/bench/bench_runtime
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "runtime/walker/eta_file.hpp"
#include "runtime/walker/coupled_gait.hpp"
#include "runtime/walker/eq18_completion.hpp"
#include "runtime/walker/walk_driver.hpp"
#include "runtime/prosthesis/knee_fit.hpp"
#include "runtime/prosthesis/prosthesis_experiment.hpp"

using namespace gait;

namespace {

const ProsthesisExperiment& experiment() {
  static const ProsthesisExperiment e{ProsthesisExperimentOptions{}};
  return e;
}

// The same experiment with SUNDIALS' own serial vector and dense matrix, those of the library the
// build links (solver.yaml: own_vector_arithmetic 0 in a temporary copy of the parameter folder).
const ProsthesisExperiment& experiment_with_sundials_vectors() {
  static const ProsthesisExperiment e = [] {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("gait_bench_params_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    for (const auto& f : fs::directory_iterator(default_params_dir()))
      if (f.is_regular_file()) fs::copy_file(f.path(), dir / f.path().filename(), fs::copy_options::overwrite_existing);
    std::stringstream text;
    text << std::ifstream(dir / "solver.yaml").rdbuf();
    std::string yaml = text.str();
    const std::string on = "own_vector_arithmetic: {value: 1,";
    const std::size_t at = yaml.find(on);
    if (at == std::string::npos) throw std::runtime_error("params/solver.yaml has no '" + on + "'");
    yaml.replace(at, on.size(), "own_vector_arithmetic: {value: 0,");
    std::ofstream(dir / "solver.yaml") << yaml;
    ProsthesisExperimentOptions o;
    o.params_dir = dir.string();
    ProsthesisExperiment experiment(o);
    fs::remove_all(dir);
    return experiment;
  }();
  return e;
}

void BM_ProsthesisRhs(benchmark::State& state) {
  const ProsthesisExperiment& e = experiment();
  const MultibodySystem& sys = e.system();
  ForceList forces = ground_contacts(sys, {"heel2", "toe2"}, ContactParameters::from(load_params(default_params_dir(), "contact.yaml")));
  for (auto& f : prosthesis_passive_elements(sys, load_params(default_params_dir(), "prosthesis.yaml"), 20400, 1020))
    forces.push_back(f);
  PrescribedMotion drive;
  drive.coords = {sys.coord("x"), sys.coord("y"), sys.coord("a2")};
  drive.motion = [&](double t, double* q, double* qd, double* qdd) { e.drive().evaluate(t, q, qd, qdd); };
  ConstrainedDynamics dyn(sys, forces, drive);
  std::vector<double> y = e.initial_state(dyn), ydot(y.size());
  DynamicsWorkspace work(dyn);
  double t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(dyn.derivatives(work, t, y.data(), ydot.data()));
    t += 1e-4;
  }
}
BENCHMARK(BM_ProsthesisRhs);

void BM_CoupledRhs(benchmark::State& state) {
  MultibodySystem sys({gait_generated::find_model("healthy"), gait_generated::find_model("prosthesis")},
                      coupled_coordinate_order());
  ForceList forces = ground_contacts(sys, {"heel1", "toe1", "heel2", "toe2"},
                                     ContactParameters::from(load_params(default_params_dir(), "contact.yaml")));
  for (auto& f : prosthesis_passive_elements(sys, load_params(default_params_dir(), "prosthesis.yaml"), 20400, 1020))
    forces.push_back(f);
  ConstrainedDynamics dyn(sys, forces);
  std::vector<double> y(dyn.state_size(), 0.0), ydot(y.size());
  y[sys.coord("y")] = 0.85;
  y[sys.coord("thA")] = 0.0117;
  y[sys.coord("thB")] = -0.205;
  DynamicsWorkspace work(dyn);
  dyn.project(work, 0, y.data(), 1e-12);
  for (auto _ : state) benchmark::DoNotOptimize(dyn.derivatives(work, 0, y.data(), ydot.data()));
}
BENCHMARK(BM_CoupledRhs);

// The walker's right-hand side (CoupledGaitModel: both subsystems assembled, four contacts, the
// prosthesis' passive elements, the healthy joint limits and the CPG drive with its 32 states) at
// the human-like gait's start (params/human_gait_start.json completed by Eq. 18), and, in the same
// run, the generated kernels at the same state: healthy and prosthesis dynamics_terms (arg 0,
// everything for every point: the yardstick of the RHS) and rhs_terms (arg 1, the same
// with the four contact points only, which the RHS calls). RHS / kernels is the runtime's overhead.
struct WalkerState {
  CoupledGaitModel model;
  std::vector<double> y;
  WalkerState() {
    double phase = model.walk_settings().cpg_phase;
    const Eq18Vector eta = read_eta_file(default_params_dir() + "/human_gait_start.json", &phase);
    const std::vector<double> cpg = model.drive()->limit_cycle_state(phase);
    const Completion c = complete_eq18(model, eta, 1e-12, cpg);
    if (!c.ok) throw std::runtime_error("walker start: " + c.message);
    y = c.y;
  }
};

const WalkerState& walker() {
  static const WalkerState w;
  return w;
}

void BM_WalkerRhs(benchmark::State& state) {
  const WalkerState& w = walker();
  std::vector<double> ydot(w.y.size());
  DynamicsWorkspace work(w.model.dynamics());
  for (auto _ : state) benchmark::DoNotOptimize(w.model.dynamics().derivatives(work, 0, w.y.data(), ydot.data()));
}
BENCHMARK(BM_WalkerRhs);

void BM_WalkerKernels(benchmark::State& state) {
  const WalkerState& w = walker();
  const bool rhs_terms = state.range(0) == 1;
  const MultibodySystem& sys = w.model.system();
  const int n = sys.n_coords();
  std::vector<double> q(n), qd(n);
  w.model.dynamics().full_state(0, w.y.data(), q.data(), qd.data());
  Kinematics k = sys.make_workspace();  // its per-subsystem scratch holds each kernel's outputs
  std::vector<std::vector<double>> local_q, local_qd;
  for (const Subsystem& sub : sys.subsystems()) {
    local_q.emplace_back(), local_qd.emplace_back();
    for (int z : sub.z_index) local_q.back().push_back(q[z]), local_qd.back().push_back(qd[z]);
  }
  for (auto _ : state)
    for (std::size_t s = 0; s < sys.subsystems().size(); ++s) {
      const Subsystem& sub = sys.subsystems()[s];
      Kinematics::Scratch& o = k.scratch[s];
      (rhs_terms ? sub.model->rhs_terms : sub.model->dynamics_terms)(
          local_q[s].data(), local_qd[s].data(), sub.params.data(), o.M.data(), o.h.data(), o.N.data(), o.xi.data(),
          o.Phi.data(), o.cbias.data(), o.r.data(), o.v.data(), o.J.data(), o.l.data(), o.dl.data(), o.theta.data(),
          o.G.data());
      benchmark::DoNotOptimize(o.M.data());
    }
}
BENCHMARK(BM_WalkerKernels)->Arg(0)->Arg(1);

// What one evaluation of the walker's root functions (contact and fall events) costs: the point
// positions of both subsystems at the state (Simulator's root callback).
void BM_WalkerPointPositions(benchmark::State& state) {
  const WalkerState& w = walker();
  DynamicsWorkspace work(w.model.dynamics());
  for (auto _ : state) benchmark::DoNotOptimize(w.model.dynamics().point_positions(work, 0, w.y.data()).data());
}
BENCHMARK(BM_WalkerPointPositions);

// Arg 1: the project's vector arithmetic (the default), 0: SUNDIALS' own; same run.
void BM_TenProsthesisCycles(benchmark::State& state) {
  const ProsthesisExperiment& e = state.range(0) ? experiment() : experiment_with_sundials_vectors();
  ProsthesisRun run;
  for (auto _ : state) run = e.simulate(20400, 1020, 10, 100);
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(10 * e.period() * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["cvode_steps"] = static_cast<double>(run.sim.stats.steps);
  state.counters["rhs_evals"] = static_cast<double>(run.sim.stats.rhs_evals);
  state.counters["jac_evals"] = static_cast<double>(run.sim.stats.jac_evals);
  state.counters["steps_per_sim_s"] = run.sim.stats.steps / (10 * e.period());
}
BENCHMARK(BM_TenProsthesisCycles)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

// The fit itself (grid and Levenberg-Marquardt, no profile intervals or landscape). Arg 0: k, c
// free; 1: k, c and the cylinder's lower mount. Arg 1: 0 forward differences, 1 CVODES forward
// sensitivities; same run.
void BM_KneeFit(benchmark::State& state) {
  KneeFitOptions o;
  o.run.progress = false;
  o.profiles = false;
  if (state.range(0)) o.free = {"k", "c", "cylinder_lower_offset"};
  o.sensitivities = state.range(1) != 0;
  KneeFitResult r;
  for (auto _ : state) r = fit_knee(experiment(), o);
  state.counters["simulations"] = r.simulations;
  state.counters["iterations"] = r.iterations;
  state.counters["rms_deg"] = r.rms_deg;
  state.counters["k"] = r.k;
}
BENCHMARK(BM_KneeFit)->Args({0, 0})->Args({0, 1})->Args({1, 0})->Args({1, 1})->Unit(benchmark::kSecond)->Iterations(1);

// The k, c fit with its uncertainty: profile intervals on both sides of both parameters.
void BM_KneeFitWithProfiles(benchmark::State& state) {
  KneeFitOptions o;
  o.run.progress = false;
  KneeFitResult r;
  for (auto _ : state) r = fit_knee(experiment(), o);
  state.counters["simulations"] = r.simulations;
}
BENCHMARK(BM_KneeFitWithProfiles)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
