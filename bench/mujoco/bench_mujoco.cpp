// MuJoCo against the generated coupled-model kernels: agreement check and speed, in one run.
//
//   build/bench/mujoco/bench_mujoco --check            agreement check only (exit 1 on failure)
//   build/bench/mujoco/bench_mujoco [--mjcf FILE] [--benchmark_min_time=0.5] [other benchmark flags]
//
// The model is models/coupled.mjcf.xml, written by apps/write_mjcf.cpp from the generated parameter
// defaults (rerun write_mjcf after changing models/*.yaml, or the check fails). Coordinates: the
// project's absolute angles z = (x, y, a1, a2, a11, b1, a22, thA, thB, b2) map to MuJoCo's
// relative hinge angles by a constant linear map qpos = T z + c, qvel = T zd (c = 0 for this
// MJCF, see write_mjcf.cpp); T is built from the joint names below and confirmed by comparing
// every MuJoCo site with the generated point of the same name.
//
// Since qpos = T z + c with T constant, the two Lagrangians agree when M(z) = T' M_mj T and
// h(z, zd) + N(z) = T' qfrc_bias (MuJoCo's bias = Coriolis/centrifugal + gravity, mj_rne with
// flg_acc = 0). The check (always run first; `--check` stops after it) evaluates both on 1000
// random states (angles uniform in [-pi, pi], x, y in [-1, 1] m, rates in [-2, 2]; default
// parameters) and requires the worst relative error max|diff| / max|reference| of M, h, N and
// h + N to be below 1e-10, the site positions to match point_positions to 1e-12 m, and the four-bar
// to be closed at MuJoCo's qpos0 both by the generated residual and by MuJoCo's connect rows.
// `bench_mujoco --check` is the ctest test MuJoCo.AgreesWithTheGeneratedKernels (skipped without MuJoCo).
//
// MuJoCo is timed on the MJCF with its <site> and <geom> lines stripped (they are visual only;
// mj_kinematics would otherwise also place 24 sites and 11 geoms); --with-visuals times the file
// as written.
//
// Benchmarks (ns per call, cycling through the same 1000 states; MuJoCo's qpos/qvel are the mapped
// states, precomputed: the map is not timed, only the copy of qpos/qvel into mjData):
//   mujoco/M              mj_kinematics + mj_comPos + mj_crb + mj_fullM (dense 10 x 10)
//   mujoco/bias           mj_kinematics + mj_comPos + mj_comVel + mj_rne(flg_acc = 0)
//   mujoco/M+bias         mj_kinematics + mj_comPos + mj_crb + mj_fullM + mj_comVel + mj_rne
//   generated/M           gait_generated::coupled::mass_matrix
//   generated/h+N         bias_forces + gravity_forces
//   generated/M+h+N       mass_matrix + bias_forces + gravity_forces
//   generated/equations_of_motion   the fused M, h, N kernel (what MuJoCo's pipeline computes)
//   generated/dynamics_terms   the RHS kernel (M, h, N and also xi, Phi, dPhi/dt qd, points,
//                              point Jacobians, forces, joints): more work than MuJoCo's pipeline
// A table of the ratios (MuJoCo time / generated time) is printed after the benchmarks.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <random>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "coupled.hpp"

namespace {

namespace gc = gait_generated::coupled;
constexpr int n = gc::n_coords;
constexpr int kStates = 1000;
constexpr double kTol = 1e-10, kSiteTol = 1e-12;

// MuJoCo joint (named after the child body's coordinate) -> qpos = z[coord] - z[parent] (parent
// -1: none). The parent is the absolute angle of the body the joint's body hangs from.
struct JointMap {
  const char* name;
  int coord, parent;
};
const JointMap kJoints[] = {
    {"x", gc::coord::x, -1},           {"y", gc::coord::y, -1},
    {"a1", gc::coord::a1, -1},         {"a11", gc::coord::a11, gc::coord::a1},
    {"b1", gc::coord::b1, gc::coord::a11}, {"a2", gc::coord::a2, -1},
    {"thA", gc::coord::thA, gc::coord::a2}, {"a22", gc::coord::a22, gc::coord::thA},
    {"b2", gc::coord::b2, gc::coord::a22}, {"thB", gc::coord::thB, gc::coord::a2},
};

struct Context {
  mjModel* m = nullptr;  // the MJCF as written (sites for the geometry check), used by the check
  mjData* d = nullptr;
  mjModel* mb = nullptr;  // the same without sites and geoms, used by the benchmarks
  mjData* db = nullptr;
  std::vector<double> T, c;        // nv x n, nv
  std::vector<double> z, zd, p;    // kStates x n, kStates x n, n_params
  std::vector<double> qpos, qvel;  // kStates x nv, mapped
  std::vector<double> M, h, N, Mfull, xi, Phi, cb, r, v, J, l, dl, theta, G;
} ctx;

bool build_map(std::string& err) {
  const mjModel* m = ctx.m;
  if (m->nq != n || m->nv != n || m->njnt != n) {
    err = "expected 10 single-dof joints, got nq=" + std::to_string(m->nq) + " nv=" + std::to_string(m->nv);
    return false;
  }
  ctx.T.assign(n * n, 0.0);
  ctx.c.assign(n, 0.0);
  for (const auto& j : kJoints) {
    const int id = mj_name2id(m, mjOBJ_JOINT, j.name);
    if (id < 0) {
      err = std::string("MJCF has no joint ") + j.name;
      return false;
    }
    const int row = m->jnt_dofadr[id];
    if (m->jnt_qposadr[id] != row) {
      err = "qpos and dof addresses differ";
      return false;
    }
    ctx.T[row * n + j.coord] = 1.0;
    if (j.parent >= 0) ctx.T[row * n + j.parent] = -1.0;
  }
  return true;
}

void map_state(const double* z, const double* zd, double* qpos, double* qvel) {
  for (int i = 0; i < n; ++i) {
    double a = ctx.c[i], b = 0.0;
    for (int k = 0; k < n; ++k) a += ctx.T[i * n + k] * z[k], b += ctx.T[i * n + k] * zd[k];
    qpos[i] = a, qvel[i] = b;
  }
}

void make_states() {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), pos(-1.0, 1.0), rate(-2.0, 2.0);
  for (int s = 0; s < kStates; ++s)
    for (int i = 0; i < n; ++i) {
      ctx.z.push_back(i == gc::coord::x || i == gc::coord::y ? pos(rng) : angle(rng));
      ctx.zd.push_back(rate(rng));
    }
  ctx.p.assign(gc::descriptor.param_defaults, gc::descriptor.param_defaults + gc::n_params);
  ctx.qpos.resize(kStates * n), ctx.qvel.resize(kStates * n);
  for (int s = 0; s < kStates; ++s) map_state(&ctx.z[s * n], &ctx.zd[s * n], &ctx.qpos[s * n], &ctx.qvel[s * n]);
  ctx.M.resize(n * n), ctx.Mfull.resize(n * n), ctx.h.resize(n), ctx.N.resize(n);
  ctx.Phi.resize(gc::n_constraints * n), ctx.cb.resize(gc::n_constraints), ctx.r.resize(2 * gc::n_points);
  ctx.v.resize(2 * gc::n_points), ctx.l.resize(gc::n_forces), ctx.dl.resize(gc::n_forces * n);
  ctx.xi.resize(gc::n_constraints), ctx.J.resize(2 * gc::n_points * n);
  ctx.theta.resize(gc::n_joints), ctx.G.resize(gc::n_joints * n);
}

// MuJoCo M and bias at state s (qvel scaled by vscale: 0 gives gravity only), mapped to z: T' X T, T' x.
void mujoco_terms(int s, double vscale, double* Mz, double* bz) {
  mjModel* m = ctx.m;
  mjData* d = ctx.d;
  std::memcpy(d->qpos, &ctx.qpos[s * n], n * sizeof(double));
  for (int i = 0; i < n; ++i) d->qvel[i] = vscale * ctx.qvel[s * n + i];
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_crb(m, d);
  mj_fullM(m, ctx.Mfull.data(), d->qM);
  mj_comVel(m, d);
  mj_rne(m, d, 0, d->qfrc_bias);
  const double* T = ctx.T.data();
  for (int a = 0; a < n; ++a) {
    double b = 0.0;
    for (int i = 0; i < n; ++i) b += T[i * n + a] * d->qfrc_bias[i];
    bz[a] = b;
    for (int c = 0; c < n; ++c) {
      double x = 0.0;
      for (int i = 0; i < n; ++i)
        for (int k = 0; k < n; ++k) x += T[i * n + a] * ctx.Mfull[i * n + k] * T[k * n + c];
      Mz[a * n + c] = x;
    }
  }
}

double rel_err(const double* ref, const double* x, int len, double* abs_out = nullptr) {
  double diff = 0.0, scale = 0.0;
  for (int i = 0; i < len; ++i) diff = std::max(diff, std::fabs(ref[i] - x[i])), scale = std::max(scale, std::fabs(ref[i]));
  if (abs_out) *abs_out = diff;
  return diff / std::max(scale, 1e-300);
}

// Sites named after generated points: MuJoCo (x, z) against the project's (x, y).
double site_error(int s, int& n_sites) {
  mj_kinematics(ctx.m, ctx.d);  // qpos already set by the caller
  gc::point_positions(&ctx.z[s * n], ctx.p.data(), ctx.r.data());
  double worst = 0.0;
  n_sites = 0;
  for (int k = 0; k < gc::n_points; ++k) {
    const int id = mj_name2id(ctx.m, mjOBJ_SITE, gc::descriptor.point_names[k]);
    if (id < 0) continue;
    ++n_sites;
    const double* xs = ctx.d->site_xpos + 3 * id;
    worst = std::max({worst, std::fabs(xs[0] - ctx.r[2 * k]), std::fabs(xs[2] - ctx.r[2 * k + 1]), std::fabs(xs[1])});
  }
  return worst;
}

bool check() {
  double wM = 0, wh = 0, wN = 0, whN = 0, wsite = 0, aM = 0, ahN = 0;
  int sM = 0, shN = 0, n_sites = 0;
  std::vector<double> Mz(n * n), bz(n), gz(n), hz(n), hN(n);
  for (int s = 0; s < kStates; ++s) {
    const double* z = &ctx.z[s * n];
    const double* zd = &ctx.zd[s * n];
    gc::mass_matrix(z, ctx.p.data(), ctx.M.data());
    gc::bias_forces(z, zd, ctx.p.data(), ctx.h.data());
    gc::gravity_forces(z, ctx.p.data(), ctx.N.data());
    mujoco_terms(s, 0.0, Mz.data(), gz.data());  // gravity only
    mujoco_terms(s, 1.0, Mz.data(), bz.data());
    for (int i = 0; i < n; ++i) hz[i] = bz[i] - gz[i], hN[i] = ctx.h[i] + ctx.N[i];
    double a;
    const double eM = rel_err(ctx.M.data(), Mz.data(), n * n, &a);
    if (eM > wM) wM = eM, aM = a, sM = s;
    wh = std::max(wh, rel_err(ctx.h.data(), hz.data(), n));
    wN = std::max(wN, rel_err(ctx.N.data(), gz.data(), n));
    const double ehN = rel_err(hN.data(), bz.data(), n, &a);
    if (ehN > whN) whN = ehN, ahN = a, shN = s;
    wsite = std::max(wsite, site_error(s, n_sites));
  }
  // The reference pose qpos0 is an assembled four-bar (write_mjcf): the generated closure there.
  std::vector<double> z0(n, 0.0), xi(gc::n_constraints);
  {
    // invert qpos0 = T z0 + c: the map is unit lower-triangular along each chain, solve by iteration
    std::vector<double> q0(ctx.m->qpos0, ctx.m->qpos0 + n);
    for (int it = 0; it < n; ++it)
      for (int i = 0; i < n; ++i) {
        int coord = -1;
        double rhs = q0[i] - ctx.c[i];
        for (int k = 0; k < n; ++k) {
          if (ctx.T[i * n + k] == 1.0) coord = k;
          else rhs -= ctx.T[i * n + k] * z0[k];
        }
        z0[coord] = rhs;
      }
    gc::constraint_residual(z0.data(), ctx.p.data(), xi.data());
  }
  const double closure = std::hypot(xi[0], xi[1]);
  // MuJoCo's own view of the connect at qpos0: its residual rows must vanish there too.
  mj_resetData(ctx.m, ctx.d);  // qpos = qpos0, qvel = 0
  mj_forward(ctx.m, ctx.d);
  double eq_res = 0.0;
  int eq_rows = 0;
  for (int i = 0; i < ctx.d->nefc; ++i)
    if (ctx.d->efc_type[i] == mjCNSTR_EQUALITY) eq_res = std::max(eq_res, std::fabs(ctx.d->efc_pos[i])), ++eq_rows;
  const bool ok = eq_rows == 3 && eq_res < 1e-12 && wM < kTol && wh < kTol && wN < kTol && whN < kTol && wsite < kSiteTol && n_sites == gc::n_points &&
                  closure < 1e-12;
  std::printf("MuJoCo %s, %s: agreement with the generated coupled kernels on %d random states\n",
              mj_versionString(), GAIT_MJCF_FILE, kStates);
  std::printf("  M     worst relative error %.3e (abs %.3e, state %d)   M = T' M_mj T\n", wM, aM, sM);
  std::printf("  h     worst relative error %.3e                          h = T' (bias(qd) - bias(0))\n", wh);
  std::printf("  N     worst relative error %.3e                          N = T' bias(qd = 0)\n", wN);
  std::printf("  h+N   worst relative error %.3e (abs %.3e, state %d)   h + N = T' qfrc_bias\n", whN, ahN, shN);
  std::printf("  sites %d of %d points, worst position error %.3e m\n", n_sites, gc::n_points, wsite);
  std::printf("  four-bar closure at qpos0 |xi| = %.3e m\n", closure);
  std::printf("  MuJoCo connect residual at qpos0 %.3e m (%d rows)\n", eq_res, eq_rows);
  std::printf("  tolerance %.0e relative (sites %.0e m): %s\n", kTol, kSiteTol, ok ? "PASS" : "FAIL");
  if (!ok)
    std::printf("  (a stale models/coupled.mjcf.xml fails this: rerun build/apps/write_mjcf after changing models/)\n");
  return ok;
}

// ---------------------------------------------------------------------------------- benchmarks
void BM_mujoco_M(benchmark::State& st) {
  int s = 0;
  for (auto _ : st) {
    std::memcpy(ctx.db->qpos, &ctx.qpos[s * n], n * sizeof(double));
    mj_kinematics(ctx.mb, ctx.db);
    mj_comPos(ctx.mb, ctx.db);
    mj_crb(ctx.mb, ctx.db);
    mj_fullM(ctx.mb, ctx.Mfull.data(), ctx.db->qM);
    benchmark::DoNotOptimize(ctx.Mfull.data());
    benchmark::ClobberMemory();
    if (++s == kStates) s = 0;
  }
}
void BM_mujoco_bias(benchmark::State& st) {
  int s = 0;
  for (auto _ : st) {
    std::memcpy(ctx.db->qpos, &ctx.qpos[s * n], n * sizeof(double));
    std::memcpy(ctx.db->qvel, &ctx.qvel[s * n], n * sizeof(double));
    mj_kinematics(ctx.mb, ctx.db);
    mj_comPos(ctx.mb, ctx.db);
    mj_comVel(ctx.mb, ctx.db);
    mj_rne(ctx.mb, ctx.db, 0, ctx.db->qfrc_bias);
    benchmark::DoNotOptimize(ctx.db->qfrc_bias);
    benchmark::ClobberMemory();
    if (++s == kStates) s = 0;
  }
}
void BM_mujoco_M_bias(benchmark::State& st) {
  int s = 0;
  for (auto _ : st) {
    std::memcpy(ctx.db->qpos, &ctx.qpos[s * n], n * sizeof(double));
    std::memcpy(ctx.db->qvel, &ctx.qvel[s * n], n * sizeof(double));
    mj_kinematics(ctx.mb, ctx.db);
    mj_comPos(ctx.mb, ctx.db);
    mj_crb(ctx.mb, ctx.db);
    mj_fullM(ctx.mb, ctx.Mfull.data(), ctx.db->qM);
    mj_comVel(ctx.mb, ctx.db);
    mj_rne(ctx.mb, ctx.db, 0, ctx.db->qfrc_bias);
    benchmark::DoNotOptimize(ctx.Mfull.data());
    benchmark::DoNotOptimize(ctx.db->qfrc_bias);
    benchmark::ClobberMemory();
    if (++s == kStates) s = 0;
  }
}
void BM_gen_M(benchmark::State& st) {
  int s = 0;
  for (auto _ : st) {
    gc::mass_matrix(&ctx.z[s * n], ctx.p.data(), ctx.M.data());
    benchmark::DoNotOptimize(ctx.M.data());
    benchmark::ClobberMemory();
    if (++s == kStates) s = 0;
  }
}
void BM_gen_hN(benchmark::State& st) {
  int s = 0;
  for (auto _ : st) {
    gc::bias_forces(&ctx.z[s * n], &ctx.zd[s * n], ctx.p.data(), ctx.h.data());
    gc::gravity_forces(&ctx.z[s * n], ctx.p.data(), ctx.N.data());
    benchmark::DoNotOptimize(ctx.h.data());
    benchmark::DoNotOptimize(ctx.N.data());
    benchmark::ClobberMemory();
    if (++s == kStates) s = 0;
  }
}
void BM_gen_MhN(benchmark::State& st) {
  int s = 0;
  for (auto _ : st) {
    gc::mass_matrix(&ctx.z[s * n], ctx.p.data(), ctx.M.data());
    gc::bias_forces(&ctx.z[s * n], &ctx.zd[s * n], ctx.p.data(), ctx.h.data());
    gc::gravity_forces(&ctx.z[s * n], ctx.p.data(), ctx.N.data());
    benchmark::DoNotOptimize(ctx.M.data());
    benchmark::DoNotOptimize(ctx.h.data());
    benchmark::ClobberMemory();
    if (++s == kStates) s = 0;
  }
}
void BM_gen_eom(benchmark::State& st) {
  int s = 0;
  for (auto _ : st) {
    gc::equations_of_motion(&ctx.z[s * n], &ctx.zd[s * n], ctx.p.data(), ctx.M.data(), ctx.h.data(), ctx.N.data());
    benchmark::DoNotOptimize(ctx.M.data());
    benchmark::DoNotOptimize(ctx.h.data());
    benchmark::ClobberMemory();
    if (++s == kStates) s = 0;
  }
}
void BM_gen_dynamics(benchmark::State& st) {
  int s = 0;
  for (auto _ : st) {
    gc::dynamics_terms(&ctx.z[s * n], &ctx.zd[s * n], ctx.p.data(), ctx.M.data(), ctx.h.data(), ctx.N.data(),
                       ctx.xi.data(), ctx.Phi.data(), ctx.cb.data(), ctx.r.data(), ctx.v.data(), ctx.J.data(),
                       ctx.l.data(), ctx.dl.data(), ctx.theta.data(), ctx.G.data());
    benchmark::DoNotOptimize(ctx.M.data());
    benchmark::ClobberMemory();
    if (++s == kStates) s = 0;
  }
}

// Console output as usual, and the per-call times kept for the ratio table.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  RatioReporter() : ConsoleReporter(isatty(STDOUT_FILENO) ? OO_ColorTabular : OO_Tabular) {}
  std::map<std::string, double> ns;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name != "mean") continue;
      std::string name = r.run_name.function_name;
      ns[name] = r.GetAdjustedCPUTime();  // ns (Unit(kNanosecond)); with repetitions the mean wins
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

// The MJCF without its <site> and <geom> lines (visual only: no contacts, no geom inertia), so
// mj_kinematics does no work the generated kernels skip. nullptr and a message on failure.
mjModel* load_bare(const std::string& file, char* err, int err_sz) {
  std::ifstream in(file);
  std::ostringstream out;
  for (std::string line; std::getline(in, line);)
    if (line.find("<site") == std::string::npos && line.find("<geom") == std::string::npos) out << line << '\n';
  std::string name = (std::filesystem::temp_directory_path() / "bench_mujoco_XXXXXX.xml").string();
  char* tmp = name.data();
  const int fd = mkstemps(tmp, 4);
  if (fd < 0) {
    std::snprintf(err, err_sz, "cannot create a temporary file");
    return nullptr;
  }
  const std::string xml = out.str();
  const bool written = write(fd, xml.data(), xml.size()) == static_cast<ssize_t>(xml.size());
  close(fd);
  mjModel* m = written ? mj_loadXML(tmp, nullptr, err, err_sz) : nullptr;
  unlink(tmp);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  std::string mjcf = GAIT_MJCF_FILE;
  bool check_only = false, with_visuals = false;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--check") check_only = true;
    else if (a == "--with-visuals") with_visuals = true;
    else if (a == "--mjcf" && i + 1 < argc) mjcf = argv[++i];
    else if (a.rfind("--mjcf=", 0) == 0) mjcf = a.substr(7);
    else if (a == "-h" || a == "--help") {
      std::printf("usage: %s [--check] [--mjcf FILE] [benchmark flags]\n"
                  "  --check   agreement check only (M, h, N, h+N to 1e-10 relative; exit 1 on failure)\n"
                  "  --mjcf    MJCF file (default %s, written by apps/write_mjcf)\n"
                  "  --with-visuals  time MuJoCo with the file's sites and geoms (default: stripped)\n",
                  argv[0], GAIT_MJCF_FILE);
      return 0;
    } else rest.push_back(argv[i]);
  }
  char err[1000] = "";
  ctx.m = mj_loadXML(mjcf.c_str(), nullptr, err, sizeof err);
  if (!ctx.m) {
    std::fprintf(stderr, "bench_mujoco: cannot load %s: %s\n", mjcf.c_str(), err);
    return 2;
  }
  ctx.d = mj_makeData(ctx.m);
  std::string map_err;
  if (!build_map(map_err)) {
    std::fprintf(stderr, "bench_mujoco: %s\n", map_err.c_str());
    return 2;
  }
  make_states();
  const bool ok = check();
  int code = ok ? 0 : 1;
  if (!check_only) {
    ctx.mb = with_visuals ? mj_copyModel(nullptr, ctx.m) : load_bare(mjcf, err, sizeof err);
    if (!ctx.mb) {
      std::fprintf(stderr, "bench_mujoco: cannot load %s without sites/geoms: %s\n", mjcf.c_str(), err);
      return 2;
    }
    ctx.db = mj_makeData(ctx.mb);
    for (const auto& j : kJoints)  // the precomputed qpos/qvel use the check model's joint order
      if (ctx.mb->nq != n || mj_name2id(ctx.mb, mjOBJ_JOINT, j.name) < 0 ||
          ctx.mb->jnt_qposadr[mj_name2id(ctx.mb, mjOBJ_JOINT, j.name)] !=
              ctx.m->jnt_qposadr[mj_name2id(ctx.m, mjOBJ_JOINT, j.name)]) {
        std::fprintf(stderr, "bench_mujoco: the stripped model's joints differ from the MJCF's\n");
        return 2;
      }
    std::printf("MuJoCo benchmarks on the model %s (nsite = %d, ngeom = %d)\n",
                with_visuals ? "as written" : "without sites and geoms", ctx.mb->nsite, ctx.mb->ngeom);
    int bargc = static_cast<int>(rest.size());
    benchmark::Initialize(&bargc, rest.data());
    if (benchmark::ReportUnrecognizedArguments(bargc, rest.data())) return 2;
    benchmark::RegisterBenchmark("mujoco/M", BM_mujoco_M)->Unit(benchmark::kNanosecond);
    benchmark::RegisterBenchmark("mujoco/bias", BM_mujoco_bias)->Unit(benchmark::kNanosecond);
    benchmark::RegisterBenchmark("mujoco/M+bias", BM_mujoco_M_bias)->Unit(benchmark::kNanosecond);
    benchmark::RegisterBenchmark("generated/M", BM_gen_M)->Unit(benchmark::kNanosecond);
    benchmark::RegisterBenchmark("generated/h+N", BM_gen_hN)->Unit(benchmark::kNanosecond);
    benchmark::RegisterBenchmark("generated/M+h+N", BM_gen_MhN)->Unit(benchmark::kNanosecond);
    benchmark::RegisterBenchmark("generated/equations_of_motion", BM_gen_eom)->Unit(benchmark::kNanosecond);
    benchmark::RegisterBenchmark("generated/dynamics_terms", BM_gen_dynamics)->Unit(benchmark::kNanosecond);
    RatioReporter rep;
    benchmark::RunSpecifiedBenchmarks(&rep);
    auto t = [&](const char* k) { return rep.ns.count(k) ? rep.ns[k] : NAN; };
    std::printf("\nper call (CPU ns), same run        MuJoCo   generated   MuJoCo / generated\n");
    auto row = [&](const char* what, const char* mj, const char* gen) {
      std::printf("  %-32s %8.1f  %10.1f   %8.1fx\n", what, t(mj), t(gen), t(mj) / t(gen));
    };
    row("M", "mujoco/M", "generated/M");
    row("bias (h + N)", "mujoco/bias", "generated/h+N");
    row("M + bias (separate kernels)", "mujoco/M+bias", "generated/M+h+N");
    row("M + bias (equations_of_motion)", "mujoco/M+bias", "generated/equations_of_motion");
    row("M + bias (dynamics_terms)", "mujoco/M+bias", "generated/dynamics_terms");
    benchmark::Shutdown();
    mj_deleteData(ctx.db);
    mj_deleteModel(ctx.mb);
  }
  mj_deleteData(ctx.d);
  mj_deleteModel(ctx.m);
  return code;
}
