// The knee fit's cost landscape (KneeFitOptions::landscape_points).
#include <algorithm>
#include <cmath>
#include <memory>

#include "runtime/prosthesis/knee_fit_stages.hpp"
#include "runtime/support/parallel_map.hpp"

namespace gait::knee_fit_detail {

namespace {

// The landscape's np values of parameter i [fitted coordinates]: over the path, the fit +- 3
// standard errors and a margin, within the range.
std::vector<double> landscape_axis(const KneeFit& fit, const KneeFitResult& result, int i, int np) {
  const FreeParameter& f = fit.free[i];
  const double at = fit.u[i];
  double lo = at, hi = at;
  for (const auto& v : result.path) lo = std::min(lo, f.u(v[i])), hi = std::max(hi, f.u(v[i]));
  const double spread = std::isfinite(fit.se_u[i]) ? 3 * fit.se_u[i] : 0.1 * (f.u_upper() - f.u_lower());
  lo = std::min(lo, at - spread), hi = std::max(hi, at + spread);
  const double margin = 0.1 * (hi - lo);
  lo = std::max(f.u_lower(), lo - margin), hi = std::min(f.u_upper(), hi + margin);
  std::vector<double> grid;
  for (int k = 0; k < np; ++k) grid.push_back(lo + (hi - lo) * k / (np - 1));
  return grid;
}

}  // namespace

// The cost landscape over the two most correlated free parameters, the others at the fit (in
// parallel, simulations numbered from 10^7 (2 p + 1) on). False: interrupted.
bool fit_cost_landscape(KneeFit& fit, KneeFitResult& result) {
  const int p = fit.p;
  int a = 0, b = 1;
  double strongest = -1;
  for (int i = 0; i < p; ++i)
    for (int j = i + 1; j < p; ++j)
      if (std::isfinite(result.correlation[i][j]) && std::fabs(result.correlation[i][j]) > strongest)
        strongest = std::fabs(result.correlation[i][j]), a = i, b = j;
  const int np = fit.o.landscape_points;
  const std::vector<double> ua = landscape_axis(fit, result, a, np), ub = landscape_axis(fit, result, b, np);
  const long base = 10000000L * (2 * p + 1);
  std::unique_ptr<ProgressReporter> line =
      fit.o.run.progress ? std::make_unique<ProgressReporter>("fit: landscape", np * np) : nullptr;
  const std::vector<double> rms = parallel_map<double>(np * np, fit.o.run.threads, [&](std::size_t cell) {
    std::vector<double> x = fit.u;
    x[a] = ua[cell % np], x[b] = ub[cell / np];
    const auto knee = fit.knee_at_u(base + static_cast<long>(cell), x);
    if (line) line->advance();
    return knee ? fit.rms_deg(sum_of_squares(*knee, fit.target)) : static_cast<double>(NAN);
  });
  line.reset();
  if (fit.o.run.stopped()) return false;
  result.landscape.x = a, result.landscape.y = b;
  for (int k = 0; k < np; ++k) {
    result.landscape.xs.push_back(fit.free[a].value(ua[k]));
    result.landscape.ys.push_back(fit.free[b].value(ub[k]));
  }
  result.landscape.rms_deg.assign(np, std::vector<double>(np));
  for (int j = 0; j < np; ++j)
    for (int i = 0; i < np; ++i) result.landscape.rms_deg[j][i] = rms[j * np + i];
  return true;
}

}  // namespace gait::knee_fit_detail
