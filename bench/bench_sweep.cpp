// Benchmark of a k sweep of the driven prosthesis: the target is a
// 200-point sweep with 60 cycles per point in under 60 s on the 2-core machine. The full case takes
// about three minutes for both thread counts (`--points=200`), so by default this runs a smaller
// sweep (8 points x 60 cycles, k from 20400 to 8000 N/m, c = 0.05 k) on 1 and 2 threads in the
// same run, prints the speed-up and an explicitly labelled extrapolation to 200 points.
//
//   bench_sweep [--points=N] [--cycles=M] [--max-threads=T] [benchmark flags]
//
// Every iteration runs the whole sweep into a fresh results file (nothing is resumed).
#include <benchmark/benchmark.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "runtime/prosthesis/period_sweep.hpp"

namespace {

int g_points = 8, g_cycles = 60;
std::map<int, double> g_seconds;      // threads -> best wall time of one sweep
std::map<int, double> g_cpu_seconds;  // threads -> process CPU time of that sweep (all threads)

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

const gait::PeriodSweep& sweep() {
  static const gait::PeriodSweep s = [] {
    gait::PeriodSweepSettings st;
    st.axis = {gait::SweepParameter::k, 20400, 8000, g_points};
    st.cycles = g_cycles;
    st.transient = g_cycles / 2;
    return gait::PeriodSweep({}, st);
  }();
  return s;
}

void BM_KSweep(benchmark::State& state) {
  const unsigned threads = static_cast<unsigned>(state.range(0));
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("gait_bench_sweep_" + std::to_string(::getpid()) + ".csv");
  gait::SweepRunOptions o;
  o.run.threads = threads;
  o.overwrite = true;
  o.run.stop = [] { return false; };
  double best = 1e300, best_cpu = 0;
  for (auto _ : state) {
    std::filesystem::remove(file);
    const double cpu0 = process_cpu_seconds();
    const gait::SweepRunResult r = sweep().run(file.string(), o);
    const double cpu = process_cpu_seconds() - cpu0;
    if (r.outcome.computed != static_cast<std::size_t>(g_points)) state.SkipWithError("sweep did not complete");
    if (r.seconds < best) best = r.seconds, best_cpu = cpu;
    state.SetIterationTime(r.seconds);
  }
  std::filesystem::remove(file);
  g_seconds[static_cast<int>(threads)] = best;
  g_cpu_seconds[static_cast<int>(threads)] = best_cpu;
  state.counters["cpu_utilisation"] = best_cpu / best;  // < threads: the cores were shared
  state.counters["points"] = g_points;
  state.counters["cycles"] = g_cycles;
  state.counters["points_per_s"] = g_points / best;
  state.counters["s_per_point_cycle"] = best / (static_cast<double>(g_points) * g_cycles);
}

}  // namespace

int main(int argc, char** argv) {
  int max_threads = 2;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--points=", 9) == 0) g_points = std::atoi(argv[i] + 9);
    else if (std::strncmp(argv[i], "--cycles=", 9) == 0) g_cycles = std::atoi(argv[i] + 9);
    else if (std::strncmp(argv[i], "--max-threads=", 14) == 0) max_threads = std::atoi(argv[i] + 14);
    else rest.push_back(argv[i]);
  }
  if (g_points < 1 || g_cycles < 2 || max_threads < 1) {
    std::fprintf(stderr, "bench_sweep: --points >= 1, --cycles >= 2, --max-threads >= 1\n");
    return 2;
  }
  for (int t = 1; t <= max_threads; t *= 2)
    benchmark::RegisterBenchmark("BM_KSweep", BM_KSweep)->Arg(t)->ArgName("threads")->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  if (benchmark::ReportUnrecognizedArguments(n, rest.data())) return 1;
  sweep();  // build the experiment outside the timed region
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();

  std::printf("\nk sweep, %d points x %d cycles (k 20400 -> 8000 N/m, c = 0.05 k):\n", g_points, g_cycles);
  long cpus = sysconf(_SC_NPROCESSORS_ONLN);
  double load = 0;
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = 0;
    std::fclose(f);
  }
  std::printf("  (%ld cores online, 1-minute load average %.2f at the end: a load above the core count means the\n"
              "   cores were shared with other processes and wall-clock speed-ups are understated)\n", cpus, load);
  for (const auto& [t, s] : g_seconds)
    std::printf("  %d thread%s: %.2f s wall, %.2f s CPU (utilisation %.2f of %d), %.3f points/s, %.1f ms per point-cycle\n", t,
                t > 1 ? "s" : " ", s, g_cpu_seconds[t], g_cpu_seconds[t] / s, t, g_points / s,
                1000 * s / (static_cast<double>(g_points) * g_cycles));
  if (g_seconds.count(1))
    for (const auto& [t, s] : g_seconds)
      if (t > 1) std::printf("  speed-up 1 -> %d threads: %.2f\n", t, g_seconds[1] / s);
  const int best_t = g_seconds.empty() ? 0 : g_seconds.rbegin()->first;
  if (best_t > 0 && g_points == 200 && g_cycles == 60) {
    std::printf("  MEASURED: the target case (200 points x 60 cycles) took %.1f s on %d thread%s (target < 60 s)\n",
                g_seconds[best_t], best_t, best_t > 1 ? "s" : "");
  } else if (best_t > 0) {
    const double s = g_seconds[best_t] / (static_cast<double>(g_points) * g_cycles) * 200 * 60;
    std::printf("  EXTRAPOLATION (not measured): 200 points x 60 cycles on %d thread%s ~ %.0f s "
                "(linear in points x cycles; the target is < 60 s)\n",
                best_t, best_t > 1 ? "s" : "", s);
    const double cpu_per_point_cycle = g_cpu_seconds[best_t] / (static_cast<double>(g_points) * g_cycles);
    std::printf("  EXTRAPOLATION (not measured): with %d otherwise idle cores, CPU time / cores = %.0f s\n", best_t,
                cpu_per_point_cycle * 200 * 60 / best_t);
  }
  return 0;
}
