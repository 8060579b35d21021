// CVODE with the analytic Jacobian (ConstrainedDynamics::jacobian) against its difference-quotient
// Jacobian, in one run: ten driven prosthesis cycles exactly as ProsthesisExperiment::simulate
// runs them (same forces, drive, solver options from params/solver.yaml, contact events, 400
// output rows per cycle), once per Jacobian; plus the cost of one Jacobian evaluation each way.
// Prints a table with wall times, CVODE steps, RHS and Jacobian evaluations and the ratio.
// Run: build/bench/bench_jacobian
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <memory>

#include "runtime/prosthesis/prosthesis_experiment.hpp"

using namespace gait;

namespace {

constexpr int kCycles = 10;

const ProsthesisExperiment& experiment() {
  static const ProsthesisExperiment e{ProsthesisExperimentOptions{}};
  return e;
}

// The driven prosthesis of ProsthesisExperiment::simulate at the paper's k, c.
struct DrivenProsthesis {
  ForceList forces;
  PrescribedMotion drive;
  SolverOptions solver = SolverOptions::from(load_params(default_params_dir(), "solver.yaml"));
  std::unique_ptr<ConstrainedDynamics> dyn;
  std::vector<double> y0;
  DrivenProsthesis() {
    const ProsthesisExperiment& e = experiment();
    const MultibodySystem& sys = e.system();
    forces = ground_contacts(sys, {"heel2", "toe2"}, ContactParameters::from(load_params(default_params_dir(), "contact.yaml")));
    for (auto& f : prosthesis_passive_elements(sys, load_params(default_params_dir(), "prosthesis.yaml"), 20400, 1020))
      forces.push_back(f);
    drive.coords = {sys.coord("x"), sys.coord("y"), sys.coord("a2")};
    const HipDrive* hip = &e.drive();
    drive.motion = [hip](double t, double* q, double* qd, double* qdd) { hip->evaluate(t, q, qd, qdd); };
    dyn = std::make_unique<ConstrainedDynamics>(sys, forces, drive, solver.stabilisation);
    y0 = e.initial_state(*dyn);
  }
  SimulationResult run(bool analytic) const {
    SolverOptions o = solver;
    o.analytic_jacobian = analytic;
    Simulator sim(*dyn, o);
    sim.add_contact_events({"heel2"}, {"toe2"});
    const double T = experiment().period();
    return sim.run(0, y0, kCycles * T, T / 400);
  }
};

const DrivenProsthesis& prosthesis() {
  static const DrivenProsthesis p;
  return p;
}

struct Measured {
  double best_ms = 1e300, best_cpu_ms = 1e300;  // wall, and process CPU time (steadier on a loaded machine)
  IntegratorStats stats;
  bool ok = false;
};
Measured measured[2];  // [0] difference quotients, [1] analytic

void BM_TenCycles(benchmark::State& state) {
  const bool analytic = state.range(0) != 0;
  SimulationResult r;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    r = prosthesis().run(analytic);
    const double cpu_ms = 1e3 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    measured[analytic].best_ms = std::min(measured[analytic].best_ms, ms);
    measured[analytic].best_cpu_ms = std::min(measured[analytic].best_cpu_ms, cpu_ms);
  }
  measured[analytic].stats = r.stats;
  measured[analytic].ok = r.ok();
  if (!r.ok()) state.SkipWithError(r.message.c_str());
  state.SetLabel(analytic ? "analytic Jacobian" : "difference-quotient Jacobian");
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(kCycles * experiment().period() * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["cvode_steps"] = static_cast<double>(r.stats.steps);
  state.counters["rhs_evals"] = static_cast<double>(r.stats.rhs_evals);
  state.counters["dq_rhs_evals"] = static_cast<double>(r.stats.jac_rhs_evals);
  state.counters["jac_evals"] = static_cast<double>(r.stats.jac_evals);
  state.counters["newton_iters"] = static_cast<double>(r.stats.newton_iters);
}
BENCHMARK(BM_TenCycles)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

// One Jacobian at the initial state: analytic, and by forward differences of the RHS as CVODE's
// difference quotient does it (state_size() extra RHS calls).
void BM_OneJacobian(benchmark::State& state) {
  const DrivenProsthesis& p = prosthesis();
  const int size = p.dyn->state_size();
  std::vector<double> y = p.y0, f0(size), f1(size), J(size * size);
  DynamicsWorkspace work(*p.dyn);
  p.dyn->derivatives(work, 0.1, y.data(), f0.data());
  for (auto _ : state) {
    if (state.range(0)) {
      benchmark::DoNotOptimize(p.dyn->jacobian(work, 0.1, y.data(), J.data()));
    } else {
      for (int j = 0; j < size; ++j) {
        const double yj = y[j], h = 1e-8 * std::max(1.0, std::abs(yj));
        y[j] = yj + h;
        p.dyn->derivatives(work, 0.1, y.data(), f1.data());
        y[j] = yj;
        for (int i = 0; i < size; ++i) J[j * size + i] = (f1[i] - f0[i]) / h;
      }
    }
    benchmark::ClobberMemory();
  }
  state.SetLabel(state.range(0) ? "analytic" : "forward differences");
}
BENCHMARK(BM_OneJacobian)->Arg(0)->Arg(1);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (measured[0].best_ms < 1e300 && measured[1].best_ms < 1e300) {
    std::printf("\nTen driven prosthesis cycles (%.3f s simulated), best of the iterations:\n", kCycles * experiment().period());
    std::printf("%-22s %10s %9s %8s %8s %10s %8s %8s\n", "Jacobian", "wall [ms]", "CPU [ms]", "steps", "RHS", "DQ RHS", "Jacs",
                "Newton");
    const char* names[2] = {"difference quotient", "analytic"};
    for (int a = 0; a < 2; ++a)
      std::printf("%-22s %10.1f %9.1f %8ld %8ld %10ld %8ld %8ld%s\n", names[a], measured[a].best_ms,
                  measured[a].best_cpu_ms, measured[a].stats.steps,
                  measured[a].stats.rhs_evals, measured[a].stats.jac_rhs_evals, measured[a].stats.jac_evals,
                  measured[a].stats.newton_iters, measured[a].ok ? "" : "  (failed)");
    std::printf("speed-up (DQ / analytic): %.2fx wall, %.2fx CPU\n", measured[0].best_ms / measured[1].best_ms,
                measured[0].best_cpu_ms / measured[1].best_cpu_ms);
  }
  return 0;
}
