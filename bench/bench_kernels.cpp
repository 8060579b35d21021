// Google Benchmark of the generated kernels and of the generator itself.
//
//   build/bench/bench_kernels [--benchmark_min_time=0.2]
//
// <kernel>/<model>: one call of the kernel per iteration (so the time is ns per call) for every
// model in gait_generated::all_models, cycling through 1024 pre-generated random states (angles
// uniform in [-pi, pi], positions in [-1, 1] m, rates in [-2, 2]) at the default parameters.
// "positions+velocities" is point_positions followed by point_velocities.
// <kernel>_folded/<model>: the same with every parameter folded to a constant (gait_generated_folded).
// generator/<model>: load + derive + emit of one description into a temporary folder (ms).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

#include "coupled.hpp"
#include "coupled_folded.hpp"
#include "derivation.hpp"
#include "description.hpp"
#include "emit_cpp.hpp"
#include "model_descriptor.hpp"
#include "trig_batch.hpp"
#include "prosthesis.hpp"
#include "prosthesis_folded.hpp"

namespace {

using gait_generated::ModelDescriptor;
constexpr int kStates = 1024;

struct States {
  std::vector<double> q, qd, p;  // kStates x n, kStates x n, n_params
  int n = 0;
  const double* qi(int i) const { return q.data() + i * n; }
  const double* qdi(int i) const { return qd.data() + i * n; }
};

States make_states(const ModelDescriptor& m) {
  States s;
  s.n = m.n_coords;
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), pos(-1.0, 1.0), rate(-2.0, 2.0);
  for (int k = 0; k < kStates; ++k)
    for (int i = 0; i < m.n_coords; ++i) {
      const std::string name = m.coord_names[i];
      s.q.push_back(name == "x" || name == "y" ? pos(rng) : angle(rng));
      s.qd.push_back(rate(rng));
    }
  s.p.assign(m.param_defaults, m.param_defaults + m.n_params);
  return s;
}

struct Buffers {
  std::vector<double> M, h, N, xi, Phi, cb, r, v, J, l, dl, theta, G;
  explicit Buffers(const ModelDescriptor& m) {
    auto size = [](int k) { return static_cast<std::size_t>(std::max(k, 1)); };
    const int n = m.n_coords;
    M.resize(size(n * n)), h.resize(size(n)), N.resize(size(n)), Phi.resize(size(m.n_constraints * n));
    cb.resize(size(m.n_constraints)), r.resize(size(2 * m.n_points)), v.resize(size(2 * m.n_points));
    l.resize(size(m.n_forces)), dl.resize(size(m.n_forces * n));
    xi.resize(size(m.n_constraints)), J.resize(size(2 * m.n_points * n));
    theta.resize(size(m.n_joints)), G.resize(size(m.n_joints * n));
  }
};

enum class Kernel {
  mass_matrix,
  bias_forces,
  gravity_forces,
  equations_of_motion,
  constraint_jacobian,
  constraint_bias,
  points,
  dynamics
};

const char* kernel_name(Kernel k) {
  switch (k) {
    case Kernel::mass_matrix: return "mass_matrix";
    case Kernel::bias_forces: return "bias_forces";
    case Kernel::gravity_forces: return "gravity_forces";
    case Kernel::equations_of_motion: return "equations_of_motion";
    case Kernel::constraint_jacobian: return "constraint_jacobian";
    case Kernel::constraint_bias: return "constraint_bias";
    case Kernel::points: return "positions+velocities";
    case Kernel::dynamics: return "dynamics_terms";
  }
  return "?";
}

void run_kernel(benchmark::State& state, const ModelDescriptor* m, Kernel kernel) {
  const States s = make_states(*m);
  Buffers b(*m);
  const double* p = s.p.data();
  int i = 0;
  for (auto _ : state) {
    const double *q = s.qi(i), *qd = s.qdi(i);
    switch (kernel) {
      case Kernel::mass_matrix:
        m->mass_matrix(q, p, b.M.data());
        benchmark::DoNotOptimize(b.M.data());
        break;
      case Kernel::bias_forces:
        m->bias_forces(q, qd, p, b.h.data());
        benchmark::DoNotOptimize(b.h.data());
        break;
      case Kernel::gravity_forces:
        m->gravity_forces(q, p, b.N.data());
        benchmark::DoNotOptimize(b.N.data());
        break;
      case Kernel::equations_of_motion:
        m->equations_of_motion(q, qd, p, b.M.data(), b.h.data(), b.N.data());
        benchmark::DoNotOptimize(b.M.data());
        break;
      case Kernel::constraint_jacobian:
        m->constraint_jacobian(q, p, b.Phi.data());
        benchmark::DoNotOptimize(b.Phi.data());
        break;
      case Kernel::constraint_bias:
        m->constraint_bias(q, qd, p, b.cb.data());
        benchmark::DoNotOptimize(b.cb.data());
        break;
      case Kernel::points:
        m->point_positions(q, p, b.r.data());
        m->point_velocities(q, qd, p, b.v.data());
        benchmark::DoNotOptimize(b.r.data());
        benchmark::DoNotOptimize(b.v.data());
        break;
      case Kernel::dynamics:
        m->dynamics_terms(q, qd, p, b.M.data(), b.h.data(), b.N.data(), b.xi.data(), b.Phi.data(), b.cb.data(),
                          b.r.data(), b.v.data(), b.J.data(), b.l.data(), b.dl.data(), b.theta.data(), b.G.data());
        benchmark::DoNotOptimize(b.M.data());
        break;
    }
    benchmark::ClobberMemory();
    i = (i + 1) & (kStates - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

void run_generator(benchmark::State& state, const std::string& model) {
  const std::string path = std::string(GAIT_SOURCE_DIR) + "/models/" + model + ".yaml";
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("bench_gaitgen_" + std::to_string(::getpid()));
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove_all(dir);  // a fresh folder: every file really written
    std::filesystem::create_directories(dir);
    state.ResumeTiming();
    const gaitgen::Derived d = gaitgen::derive(gaitgen::load_description(path));
    const gaitgen::ModelReport report = gaitgen::emit_model(d, dir.string(), {});
    benchmark::DoNotOptimize(report.kernels.data());
  }
  std::filesystem::remove_all(dir);
}

int register_all() {
  const Kernel kernels[] = {Kernel::mass_matrix,         Kernel::bias_forces,     Kernel::gravity_forces,
                            Kernel::equations_of_motion, Kernel::constraint_jacobian, Kernel::constraint_bias,
                            Kernel::points,              Kernel::dynamics};
  for (Kernel k : kernels)
    for (int i = 0; i < gait_generated::n_models; ++i) {
      const ModelDescriptor* m = gait_generated::all_models[i];
      if ((k == Kernel::constraint_jacobian || k == Kernel::constraint_bias) && m->n_constraints == 0) continue;
      benchmark::RegisterBenchmark((std::string(kernel_name(k)) + "/" + m->name).c_str(), run_kernel, m, k);
    }
  // Folded against parametrised, side by side.
  const std::pair<const ModelDescriptor*, const ModelDescriptor*> pairs[] = {
      {&gait_generated::prosthesis::descriptor, &gait_generated::prosthesis_folded::descriptor},
      {&gait_generated::coupled::descriptor, &gait_generated::coupled_folded::descriptor}};
  for (Kernel k : {Kernel::mass_matrix, Kernel::dynamics})
    for (const auto& [param, folded] : pairs) {
      benchmark::RegisterBenchmark((std::string(kernel_name(k)) + "_parametrised/" + param->name).c_str(), run_kernel,
                                   param, k);
      benchmark::RegisterBenchmark((std::string(kernel_name(k)) + "_folded/" + param->name).c_str(), run_kernel,
                                   folded, k);
    }
  for (int i = 0; i < gait_generated::n_models; ++i) {
    const std::string name = gait_generated::all_models[i]->name;
    benchmark::RegisterBenchmark(("generator/" + name).c_str(), run_generator, name)
        ->Unit(benchmark::kMillisecond);
  }
  return 0;
}

// The kernels' trigonometry: the sines and cosines of the coupled model's 10 angles by the batched
// routine the generator emits (trig_batch.hpp) and by libm's sincos, one call per angle.
constexpr int kAngles = 10;
std::vector<double> random_angles() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-3.5, 3.5);
  std::vector<double> a(static_cast<std::size_t>(kStates) * kAngles);
  for (double& x : a) x = u(rng);
  return a;
}
void BM_TrigBatch(benchmark::State& state) {
  const std::vector<double> a = random_angles();
  double s[kAngles], c[kAngles];
  int i = 0;
  for (auto _ : state) {
    gait_generated::sincos_batch<kAngles>(&a[static_cast<std::size_t>(i) * kAngles], s, c);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(c);
    i = (i + 1) & (kStates - 1);
  }
  state.SetItemsProcessed(state.iterations() * kAngles);
}
BENCHMARK(BM_TrigBatch);
void BM_TrigLibm(benchmark::State& state) {
  const std::vector<double> a = random_angles();
  double s[kAngles], c[kAngles];
  int i = 0;
  for (auto _ : state) {
    for (int j = 0; j < kAngles; ++j) ::sincos(a[static_cast<std::size_t>(i) * kAngles + j], &s[j], &c[j]);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(c);
    i = (i + 1) & (kStates - 1);
  }
  state.SetItemsProcessed(state.iterations() * kAngles);
}
BENCHMARK(BM_TrigLibm);

const int registered = register_all();

}  // namespace

BENCHMARK_MAIN();
