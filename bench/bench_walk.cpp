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
// difference-quotient Jacobian's), Jacobian evaluations, root-function evaluations (the contact and
// fall events) and the simulated time, per stride.
#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "apps/eta_file.hpp"
#include "runtime/walker/coupled_gait.hpp"
#include "runtime/walker/eq18_completion.hpp"
#include "runtime/walker/walk_driver.hpp"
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

void BM_CoupledStride(benchmark::State& state) {
  CoupledGaitModel model;
  const Setup setup = best_known();
  WalkSettings ws = model.walk_settings();
  if (setup.phase >= 0) ws.cpg_phase = setup.phase;
  double period = 0;
  const std::vector<double> cpg0 = model.drive()->limit_cycle_state(ws.cpg_phase, &period);
  const Completion c = complete_eq18(model, setup.eta, 1e-12, cpg0);
  if (!c.ok) {
    state.SkipWithError(c.message.c_str());
    return;
  }
  // The stride time from a set-up run (with trajectory, for the stride length check).
  const WalkResult first = simulate_walk(model, c.y, 1, ws);
  const bool stride = !first.gait.strides.empty();
  const double T = stride ? first.gait.strides[0].duration : period;

  // Args (linear solver, Jacobian, vectors), compared in one run: range(0) 0 = CVODE's own dense
  // LU (SUNLinSol_Dense), 1 = Eigen's LU (the default); range(1) 0 = CVODE's difference-quotient
  // Jacobian, 1 = the analytic one (the default); range(2) 1 = the project's vector arithmetic
  // (the default), 0 = SUNDIALS' own serial vector and dense matrix (of the library the build links).
  SolverOptions options = model.solver_options();
  options.eigen_linear_solver = state.range(0) != 0;
  options.analytic_jacobian = state.range(1) != 0;
  options.own_vector_arithmetic = state.range(2) != 0;
  Simulator sim(model.dynamics(), options);
  add_gait_events(sim);
  IntegratorStats total;
  long runs = 0;
  bool ok = true;
  for (auto _ : state) {
    const SimulationResult r = sim.run(0, c.y, T, 0.0);
    benchmark::DoNotOptimize(r.y_end.data());
    ok = ok && r.ok();
    total.steps += r.stats.steps;
    total.rhs_evals += r.stats.rhs_evals;
    total.jac_evals += r.stats.jac_evals;
    total.root_evals += r.stats.root_evals;
    total.newton_iters += r.stats.newton_iters;
    total.linear_setups += r.stats.linear_setups;
    ++runs;
  }
  state.counters["cvode_steps_per_stride"] = static_cast<double>(total.steps) / runs;
  state.counters["rhs_evals_per_stride"] = static_cast<double>(total.rhs_evals) / runs;
  state.counters["jac_evals_per_stride"] = static_cast<double>(total.jac_evals) / runs;
  state.counters["root_evals_per_stride"] = static_cast<double>(total.root_evals) / runs;
  state.counters["newton_iters_per_stride"] = static_cast<double>(total.newton_iters) / runs;
  state.counters["linear_setups_per_stride"] = static_cast<double>(total.linear_setups) / runs;
  state.counters["stride_time_s"] = T;
  state.counters["stride_completed"] = stride ? 1 : 0;
  state.counters["run_ok"] = ok ? 1 : 0;
  state.SetLabel(std::string(options.eigen_linear_solver ? "Eigen LU, " : "SUNLinSol_Dense, ") +
                 (options.analytic_jacobian ? "analytic Jacobian, " : "difference-quotient Jacobian, ") +
                 (options.own_vector_arithmetic ? "" : "SUNDIALS' vectors, ") + setup.source +
                 (stride ? ", first stride" : ", no stride completed: one CPG period"));
}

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

BENCHMARK(BM_CoupledStride)->Args({0, 1, 1})->Args({1, 1, 1})->Args({1, 0, 1})->Args({1, 1, 0})->Unit(benchmark::kMillisecond)->MinTime(2.0);

BENCHMARK_MAIN();
