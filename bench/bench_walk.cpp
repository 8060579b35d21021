// One stride of the coupled walking model (target: under 20 ms per stride),
// one evaluation of each Poincare map and the particle swarm over the paper's map
// (target: the 30 x 30 swarm under 20 s), on 1 and 2 threads in the same run.
//
//   bench_walk --benchmark_filter='Stride|Map'        # seconds
//   bench_walk --benchmark_filter=Swarm/10            # 10 particles x 3 iterations, 1 and 2 threads
//   bench_walk --benchmark_filter=Swarm/30            # the full 30 x 30 swarm (minutes)
//
// The initial state is the human-like gait's start (params/human_gait_start.json, Eq. 18 + CPG phase;
// the paper's optimal particle g when the file is missing), completed by the ground constraints.
// Each iteration integrates one stride time with the walking events (contact strikes/lifts of the
// four heel/toe points, fall) and no trajectory output, exactly as a Poincare-map evaluation
// would. The stride time is the first stride of a set-up run (the CPG period if that run does
// not complete a stride). Counters: CVODE steps, RHS evaluations (CVODE's own, not counting the
// difference-quotient Jacobian's), Jacobian evaluations, Newton set-ups and iterations,
// root-function evaluations (the contact and fall events), error-test and Newton failures, and the
// simulated time, per stride.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <iterator>
#include <fstream>
#include <sstream>

#include "runtime/walker/eta_file.hpp"
#include "runtime/walker/coupled_gait.hpp"
#include "runtime/walker/eq18_completion.hpp"
#include "runtime/walker/walk_driver.hpp"
#include "runtime/walker/gait_continuation.hpp"
#include "runtime/walker/gait_stability.hpp"
#include "runtime/walker/poincare_map.hpp"
#include "runtime/numerics/pso.hpp"

using namespace gait;

namespace {

struct Setup {
  Eq18Vector eta = kPaperOptimalEta;
  double phase = -1;
  std::string source = "paper g";
};

Setup best_known() {
  Setup s;
  const std::string path = default_params_dir() + "/human_gait_start.json";
  if (!std::ifstream(path)) return s;
  s.eta = read_eta_file(path, &s.phase);
  s.source = "params/human_gait_start.json";
  return s;
}

// The first stride from the best start: the completed start state and the stride's duration, from
// a set-up walk (one CPG period when that walk completes no stride).
struct FirstStride {
  Completion start;
  double duration = 0;
  bool completed = false;
};
FirstStride first_stride(const CoupledGaitModel& model, const Setup& setup) {
  FirstStride f;
  WalkSettings ws = model.walk_settings();
  if (setup.phase >= 0) ws.cpg_phase = setup.phase;
  double period = 0;
  const std::vector<double> cpg0 = model.drive()->limit_cycle_state(ws.cpg_phase, &period);
  f.start = complete_eq18(model, setup.eta, 1e-12, cpg0);
  if (!f.start.ok) return f;
  const WalkResult first = simulate_walk(model, f.start.y, 1, ws);
  f.completed = !first.gait.strides.empty();
  f.duration = f.completed ? first.gait.strides[0].duration : period;
  return f;
}

// The stride integrated once per benchmark iteration: the integrator's counts summed over the
// runs, their number, whether every run ended well, and the wall time per run.
struct StrideRuns {
  IntegratorStats total;
  long runs = 0;
  bool ok = true;
  double seconds_per_run = 0;
  double per_stride(long count) const { return static_cast<double>(count) / runs; }
};
StrideRuns run_strides(benchmark::State& state, const Simulator& sim, const FirstStride& stride) {
  StrideRuns out;
  IntegratorStats& t = out.total;
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    const SimulationResult r = sim.run(0, stride.start.y, stride.duration, 0.0);
    benchmark::DoNotOptimize(r.y_end.data());
    out.ok = out.ok && r.ok();
    const IntegratorStats& s = r.stats;
    t.steps += s.steps, t.rhs_evals += s.rhs_evals, t.jac_evals += s.jac_evals, t.root_evals += s.root_evals;
    t.newton_iters += s.newton_iters, t.linear_setups += s.linear_setups, t.error_test_fails += s.error_test_fails;
    t.newton_conv_fails += s.newton_conv_fails;
    ++out.runs;
  }
  out.seconds_per_run = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / out.runs;
  return out;
}

// The counts per stride as the benchmark's counters.
void report_counts(benchmark::State& state, const StrideRuns& r) {
  state.counters["steps"] = r.per_stride(r.total.steps);
  state.counters["rhs"] = r.per_stride(r.total.rhs_evals);
  state.counters["jacobians"] = r.per_stride(r.total.jac_evals);
  state.counters["setups"] = r.per_stride(r.total.linear_setups);
  state.counters["newton_iterations"] = r.per_stride(r.total.newton_iters);
  state.counters["roots"] = r.per_stride(r.total.root_evals);
  state.counters["error_fails"] = r.per_stride(r.total.error_test_fails);
  state.counters["newton_fails"] = r.per_stride(r.total.newton_conv_fails);
  state.counters["run_ok"] = r.ok ? 1 : 0;
}

void BM_CoupledStride(benchmark::State& state) {
  CoupledGaitModel model;
  const Setup setup = best_known();
  const FirstStride stride = first_stride(model, setup);
  if (!stride.start.ok) {
    state.SkipWithError(stride.start.message.c_str());
    return;
  }
  // Args (linear solver, Jacobian, vectors), compared in one run: range(0) 0 = CVODE's own dense
  // LU (SUNLinSol_Dense), 1 = Eigen's LU (the default); range(1) 0 = CVODE's difference-quotient
  // Jacobian, 1 = the analytic one (the default); range(2) 1 = the project's vector arithmetic
  // (the default), 0 = SUNDIALS' own serial vector and dense matrix (of the library the build links).
  SolverOptions options = model.solver_options();
  options.eigen_linear_solver = state.range(0) != 0;
  options.analytic_jacobian = state.range(1) != 0;
  options.own_vector_arithmetic = state.range(2) != 0;
  Simulator sim(model.dynamics(), options);
  add_gait_events(sim, model);
  report_counts(state, run_strides(state, sim, stride));
  state.counters["stride_time_s"] = stride.duration;
  state.counters["stride_completed"] = stride.completed ? 1 : 0;
  state.SetLabel(std::string(options.eigen_linear_solver ? "Eigen LU, " : "SUNLinSol_Dense, ") +
                 (options.analytic_jacobian ? "analytic Jacobian, " : "difference-quotient Jacobian, ") +
                 (options.own_vector_arithmetic ? "" : "SUNDIALS' vectors, ") + setup.source +
                 (stride.completed ? ", first stride" : ", no stride completed: one CPG period"));
}

// The speed levers of the stride, each against the settings before them (uniform absolute
// tolerance 1e-9, the CPG's rows in the Newton matrix) and params/solver.yaml's, in one run:
//   bench_walk --benchmark_filter=StrideLevers --benchmark_repetitions=3 --benchmark_enable_random_interleaving=true
// Each reports the integrator's counts per stride, the stride's time over that of its own RHS
// calls (the RHS timed in the same benchmark), and its accuracy: one stride map from the
// committed fixed point (docs/results/gait_search) against the same settings with every
// tolerance 1000x tighter, |S (s - s_tight)| in the map's cost norm.
struct StrideLever {
  const char* name;
  void (*apply)(SolverOptions&);
};
void uniform_tolerances(SolverOptions& o) { o.set_uniform_tolerances(o.relative_tolerance, 1e-9); }
const StrideLever kStrideLevers[] = {
    {"before: abstol 1e-9 on every component, the CPG in the Newton matrix",
     [](SolverOptions& o) { uniform_tolerances(o), o.internal_states_in_newton_matrix = true; }},
    {"the CPG off the Newton matrix (abstol 1e-9)", [](SolverOptions& o) { uniform_tolerances(o); }},
    {"abstol by component (params/solver.yaml), the CPG in the Newton matrix",
     [](SolverOptions& o) { o.internal_states_in_newton_matrix = true; }},
    {"params/solver.yaml", [](SolverOptions&) {}},
    {"params/solver.yaml, BDF order <= 2", [](SolverOptions& o) { o.max_order = 2; }},
    {"params/solver.yaml, BDF order <= 4", [](SolverOptions& o) { o.max_order = 4; }},
    {"params/solver.yaml, stability limit detection", [](SolverOptions& o) { o.stability_limit_detection = true; }},
    {"params/solver.yaml, Newton matrix set-up every 10 steps at most", [](SolverOptions& o) { o.linear_setup_max_age = 10; }},
    {"params/solver.yaml, Jacobian every 20 steps at most", [](SolverOptions& o) { o.jacobian_max_age = 20; }},
    {"params/solver.yaml, Newton coefficient 0.1", [](SolverOptions& o) { o.newton_convergence_coefficient = 0.1; }},
};

// |S (F(s) - F_tight(s))| of one stride from the committed fixed point with `options`.
double stride_map_error(const SolverOptions& options) {
  auto next = [](const SolverOptions& o) {
    PoincareOptions po;
    po.model.solver_options = std::make_shared<const SolverOptions>(o);
    const StrideStateMap F(po);
    const std::string state_file = std::string(GAIT_SOURCE_DIR) + "/docs/results/gait_search/fixed_point_state.json";
    const StateMapResult r = F(F.coordinates(read_state_file(state_file, F.model())));
    return std::make_pair(r, F.scales());
  };
  SolverOptions tight = options;
  tight.relative_tolerance /= 1000, tight.absolute_tolerance /= 1000;
  tight.rate_absolute_tolerance /= 1000, tight.internal_absolute_tolerance /= 1000;
  const auto [a, scales] = next(options);
  const StateMapResult b = next(tight).first;
  return a.ok() && b.ok() ? (a.s_next - b.s_next).cwiseProduct(scales).norm() : -1;
}

void BM_StrideLevers(benchmark::State& state) {
  const StrideLever& lever = kStrideLevers[state.range(0)];
  CoupledGaitModel model;
  const FirstStride stride = first_stride(model, best_known());
  if (!stride.start.ok || !stride.completed) {
    state.SkipWithError(stride.start.ok ? "the set-up walk completed no stride" : stride.start.message.c_str());
    return;
  }
  SolverOptions options = model.solver_options();
  lever.apply(options);
  // The RHS at the start, timed here so that the ratio compares two times of one run.
  DynamicsWorkspace work(model.dynamics());
  const std::vector<double>& y = stride.start.y;
  std::vector<double> ydot(y.size());
  const int rhs_calls = 20000;
  const auto rhs_start = std::chrono::steady_clock::now();
  for (int i = 0; i < rhs_calls; ++i) benchmark::DoNotOptimize(model.dynamics().derivatives(work, 0, y.data(), ydot.data()));
  const double rhs_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - rhs_start).count() / rhs_calls;

  Simulator sim(model.dynamics(), options);
  add_gait_events(sim, model);
  const StrideRuns r = run_strides(state, sim, stride);
  report_counts(state, r);
  state.counters["stride_over_rhs_time"] = r.seconds_per_run / (rhs_seconds * r.per_stride(r.total.rhs_evals));
  state.counters["map_error"] = stride_map_error(options);
  state.SetLabel(lever.name);
}
BENCHMARK(BM_StrideLevers)->DenseRange(0, static_cast<int>(std::size(kStrideLevers)) - 1)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The stability Jacobian of the committed human-like gait at find_gait's fixed-point tolerances:
// Arg 0 by differences (Eq. 20's perturbations, 47 strides on 2 threads, as find_gait), 1 the
// monodromy of one stride with 46 forward sensitivities (StrideStateMap::monodromy). Wall time.
void BM_StabilityJacobian(benchmark::State& state) {
  const StrideStateMap F(fixed_point_map_options(PoincareOptions{}));
  const std::string state_file = std::string(GAIT_SOURCE_DIR) + "/docs/results/gait_search/fixed_point_state.json";
  const Eigen::VectorXd s = F.coordinates(read_state_file(state_file, F.model()));
  const SectionMap map = section_map(F);
  GaitStabilityOptions o;
  o.run.progress = false;
  o.run.threads = 2;
  o.refine_iterations = 0;
  o.monodromy = state.range(0) == 1;
  double largest = 0;
  for (auto _ : state) {
    const GaitStability g = refine_and_judge(map, s, o);
    largest = g.eigen.largest_modulus;
  }
  state.counters["largest_modulus"] = largest;
  state.SetLabel(o.monodromy ? "monodromy: one stride with sensitivities" : "differences: 47 strides, 2 threads");
}
BENCHMARK(BM_StabilityJacobian)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();

// One continuation step (gait_continuation, the unit of a design study): the human-like gait at
// k = 19000 N/m from the committed fixed point at 20400 (settle, refine, judge, a 20-stride walk),
// on 2 threads. Arg 1 refines by the chord method (the monodromy at the start, kept), 0 with a new
// monodromy at every iteration. Wall time.
void BM_ContinuationStep(benchmark::State& state) {
  PoincareOptions design;
  design.model.hydraulic_stiffness = 19000;
  const StrideStateMap F0(PoincareOptions{});
  const std::string state_file = std::string(GAIT_SOURCE_DIR) + "/docs/results/gait_search/fixed_point_state.json";
  const Eigen::VectorXd start = F0.coordinates(read_state_file(state_file, F0.model()));
  DesignGaitOptions o;
  o.threads = 2;
  o.progress = false;
  o.chord_jacobian = state.range(0) == 1;
  DesignGait g;
  for (auto _ : state) g = gait_at_design(design, start, o);
  state.counters["converged"] = g.converged;
  state.counters["largest_modulus"] = g.largest_modulus;
  state.counters["iterations"] = g.stability.fixed.iterations;
  state.SetLabel(o.chord_jacobian ? "chord: one monodromy for the refinement" : "a new monodromy every iteration");
}
BENCHMARK(BM_ContinuationStep)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3)->UseRealTime();

// One evaluation of the paper's map P over Eq. (18)'s 10 numbers (CPG reset), from the best start.
void BM_PoincareMap(benchmark::State& state) {
  const Setup setup = best_known();
  const PoincareMap P;
  double stride = 0;
  for (auto _ : state) {
    const MapResult r = P(setup.eta);
    benchmark::DoNotOptimize(r.eta_next.data());
    stride = r.ok() ? r.stride_time : -1;
  }
  state.counters["stride_time_s"] = stride;
}
BENCHMARK(BM_PoincareMap)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// One evaluation of the full-state stride map F at the first heel strike reached from the best
// start; Arg 0: params/solver.yaml tolerances, 1: the fixed-point tolerances find_gait uses.
void BM_StrideStateMap(benchmark::State& state) {
  const Setup setup = best_known();
  PoincareOptions o;
  const StrideStateMap F(state.range(0) ? fixed_point_map_options(o) : o);
  const StateMapResult start = F.from_eq18(setup.eta);
  if (!start.ok()) {
    state.SkipWithError(start.message.c_str());
    return;
  }
  double stride = 0;
  for (auto _ : state) {
    const StateMapResult r = F(start.s_next);
    benchmark::DoNotOptimize(r.s_next.data());
    stride = r.ok() ? r.stride_time : -1;
  }
  state.counters["stride_time_s"] = stride;
  state.SetLabel(state.range(0) ? "fixed-point tolerances" : "default tolerances");
}
BENCHMARK(BM_StrideStateMap)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The particle swarm of find_gait (Eq. 19, the paper's box, seed 1): Args particles, iterations,
// threads. Wall time is what counts (UseRealTime).
// Args particles, iterations, threads, and the tolerances: 0 those of params/solver.yaml,
// 1 the swarm's looser ones (swarm_map_options, as find_gait); the label prints the best particle
// so that the two can be compared.
void BM_Swarm(benchmark::State& state) {
  const PoincareOptions map_options = state.range(3) ? swarm_map_options(PoincareOptions{}) : PoincareOptions{};
  const PoincareMap P(map_options);
  Eigen::VectorXd lo, hi;
  paper_search_box(lo, hi);
  PsoOptions o;
  o.particles = static_cast<int>(state.range(0));
  o.iterations = static_cast<int>(state.range(1));
  o.run.threads = static_cast<unsigned>(state.range(2));
  PsoResult r;
  for (auto _ : state) r = minimize_pso([&](const Eigen::VectorXd& x) { return P.cost(to_eta(x)); }, lo, hi, o);
  state.counters["best_cost"] = r.best_cost;
  state.counters["map_evaluations"] = static_cast<double>(r.evaluations);
  std::ostringstream best;
  best.precision(5);
  best << (state.range(3) ? "swarm tolerances" : "default tolerances") << ", best eta:";
  for (int i = 0; i < r.best_x.size(); ++i) best << " " << r.best_x[i];
  state.SetLabel(best.str());
}
BENCHMARK(BM_Swarm)
    ->Args({10, 3, 1, 0})
    ->Args({10, 3, 2, 0})
    ->Args({10, 3, 2, 1})
    ->Args({30, 30, 2, 0})
    ->Args({30, 30, 2, 1})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

// Built-in kernels against the same description compiled and loaded at run time
// (models/prosthesis.yaml as --model PATH.yaml, runtime/mechanics/model_loading.hpp): the walker's
// RHS (range(0) 0) and one stride (range(0) 1), each with the built-in four-bar (range(1) 0) and the
// loaded one (range(1) 1), in one run. The loaded object is compiled at the first use (cached).
void BM_LoadedModel(benchmark::State& state) {
  CoupledGaitOptions options;
  if (state.range(1) == 1) options.prosthesis_model = std::string(GAIT_SOURCE_DIR) + "/models/prosthesis.yaml";
  CoupledGaitModel model(options);
  const FirstStride stride = first_stride(model, best_known());
  if (!stride.start.ok) {
    state.SkipWithError(stride.start.message.c_str());
    return;
  }
  if (state.range(0) == 0) {
    std::vector<double> ydot(stride.start.y.size());
    DynamicsWorkspace work(model.dynamics());
    for (auto _ : state) benchmark::DoNotOptimize(model.dynamics().derivatives(work, 0, stride.start.y.data(), ydot.data()));
  } else {
    Simulator sim(model.dynamics(), model.solver_options());
    add_gait_events(sim, model);
    report_counts(state, run_strides(state, sim, stride));
  }
  state.SetLabel(std::string(state.range(0) == 0 ? "RHS, " : "stride, ") + (state.range(1) == 1 ? "loaded" : "built in"));
}
BENCHMARK(BM_LoadedModel)->Args({0, 0})->Args({0, 1})->Args({1, 0})->Args({1, 1})->Unit(benchmark::kMicrosecond)->MinTime(2.0);

BENCHMARK(BM_CoupledStride)->Args({0, 1, 1})->Args({1, 1, 1})->Args({1, 0, 1})->Args({1, 1, 0})->Unit(benchmark::kMillisecond)->MinTime(2.0);

BENCHMARK_MAIN();
