// The knee fit's 95 % profile intervals and its verdicts (knee_fit.hpp: the uncertainty).
#include <algorithm>
#include <cmath>
#include <memory>

#include "runtime/prosthesis/knee_fit_stages.hpp"
#include "runtime/support/parallel_map.hpp"

namespace gait::knee_fit_detail {

namespace {

// chi^2 with one degree of freedom at 95 %, halved: the rise of cost = sum r^2 / 2 (in units of
// the residual variance s^2) that bounds a 95 % profile interval.
constexpr double kProfileRise = 0.5 * 3.841458820694124;

// Where one side of one parameter's profile crossed the threshold.
struct ProfileSideEnd {
  double end = NAN;               // the interval's end (parameter units); NaN: open
  bool jump = false;              // the crossing is a jump of the cost (another branch of the response)
  double lowest_cost = INFINITY;  // the lowest profile cost met on the way, and where
  std::vector<double> lowest_u;
};

// The profile cost with parameter i at distance t from the fit on side d (+-1), the others
// refitted from `others` into `refitted`; simulations numbered from `index` on.
double profile_cost(KneeFit& fit, int i, double d, double t, const std::vector<double>& others,
                    std::vector<double>& refitted, long& index, ProfileSideEnd& side) {
  refitted = others;
  refitted[i] = fit.u[i] + d * t;
  double c = INFINITY;
  if (fit.p == 1) {  // nothing to refit
    if (const auto knee = fit.knee_at_u(index++, refitted)) c = 0.5 * sum_of_squares(*knee, fit.target);
  } else {
    std::vector<bool> fixed(fit.p, false);
    fixed[i] = true;
    const Refit r = fit.refit(refitted, fixed, index);
    refitted = r.u;
    if (r.usable) c = r.cost;
  }
  if (c < side.lowest_cost) side.lowest_cost = c, side.lowest_u = refitted;
  return c;
}

// One side (2 i: below, 2 i + 1: above parameter i) walks away from the fit in doubling steps
// from one standard error until the profile cost exceeds `threshold`, then bisects the crossing
// three times; its simulations are numbered from side_stride (1 + side) on.
ProfileSideEnd profile_side(KneeFit& fit, std::size_t side, double threshold, long side_stride) {
  const int i = static_cast<int>(side / 2);
  const double d = side % 2 ? 1.0 : -1.0;
  const FreeParameter& f = fit.free[i];
  long index = side_stride * static_cast<long>(side + 1);
  const double bound = d > 0 ? f.u_upper() : f.u_lower();
  const double room = std::fabs(bound - fit.u[i]);
  const double width = f.u_upper() - f.u_lower();
  ProfileSideEnd result;
  if (room < 1e-6 * width) return result;  // at this bound already
  std::vector<double> others = fit.u;      // the last inside point's refitted values
  double step = std::isfinite(fit.se_u[i]) && fit.se_u[i] > 0 ? fit.se_u[i] : 0.02 * width;
  step = std::max(step, 1e-4 * width);
  double t_in = 0, c_in = fit.cost, t_out = NAN, c_out = NAN;
  for (int k = 0; k < 12 && !fit.o.run.stopped(); ++k) {
    const double t = std::min(step, room);
    std::vector<double> refitted;
    const double c = profile_cost(fit, i, d, t, others, refitted, index, result);
    if (c > threshold) {
      t_out = t, c_out = c;
      break;
    }
    t_in = t, c_in = c, others = refitted;
    if (t >= room) return result;  // within the threshold up to the bound: open
    step *= 2;
  }
  if (std::isnan(t_out)) return result;
  for (int k = 0; k < 3 && !fit.o.run.stopped(); ++k) {  // bisection of the crossing
    const double t = 0.5 * (t_in + t_out);
    std::vector<double> refitted;
    const double c = profile_cost(fit, i, d, t, others, refitted, index, result);
    if (c > threshold) {
      t_out = t, c_out = c;
    } else {
      t_in = t, c_in = c, others = refitted;
    }
  }
  const double t_end = std::isfinite(c_out) ? t_in + (t_out - t_in) * (threshold - c_in) / (c_out - c_in)
                                            : 0.5 * (t_in + t_out);
  // After the bisection the bracket is 1/8 of the last step: a cost still ten rises above the
  // threshold at its outer end is a jump (the knee response changes branch), not curvature.
  result.jump = !(c_out < threshold + 10 * (threshold - fit.cost));
  result.end = f.value(fit.u[i] + d * t_end);
  return result;
}

}  // namespace

// The 95 % profile intervals: each side of each parameter walks away from the fit, the others
// refitted at each point, until the cost has risen by kProfileRise s^2 (then bisection) or the
// bound is reached (open side). The sides run in parallel, each serially on its own numbers.
// False: interrupted.
bool fit_profile_intervals(KneeFit& fit, KneeFitResult& result) {
  const int p = fit.p;
  const double threshold = fit.cost + kProfileRise * fit.s2;
  const long side_stride = 10000000;  // simulation numbers of one side: [side_stride (1 + side), ...)
  std::unique_ptr<ProgressReporter> line =
      fit.o.run.progress ? std::make_unique<ProgressReporter>("fit: profile intervals, side", 2 * p) : nullptr;
  const std::vector<ProfileSideEnd> ends = parallel_map<ProfileSideEnd>(2 * p, fit.o.run.threads, [&](std::size_t side) {
    ProfileSideEnd end = profile_side(fit, side, threshold, side_stride);
    if (line) line->advance();
    return end;
  });
  line.reset();
  if (fit.o.run.stopped()) return false;
  for (int i = 0; i < p; ++i) {
    result.parameters[i].interval_lower = ends[2 * i].end;
    result.parameters[i].interval_upper = ends[2 * i + 1].end;
    result.parameters[i].lower_end_is_jump = std::isfinite(ends[2 * i].end) && ends[2 * i].jump;
    result.parameters[i].upper_end_is_jump = std::isfinite(ends[2 * i + 1].end) && ends[2 * i + 1].jump;
  }
  // A profile that went clearly below the fit's cost (by more than the interval's rise) found
  // a better minimum: the fit is a local one, and its intervals describe that valley only.
  double lowest = fit.cost - kProfileRise * fit.s2;
  for (const ProfileSideEnd& e : ends)
    if (e.lowest_cost < lowest) {
      lowest = e.lowest_cost;
      result.lower_minimum.clear();
      for (int i = 0; i < p; ++i) result.lower_minimum.push_back(fit.free[i].value(e.lowest_u[i]));
      result.lower_minimum_rms_deg = fit.rms_deg(2 * e.lowest_cost);
    }
  return true;
}

namespace {

// Parameter i's verdict in words: identified, or why not.
std::string verdict(const KneeFitResult& result, std::size_t i, const FreeParameter& f, bool profiled) {
  const FittedParameter& r = result.parameters[i];
  if (!result.lower_minimum.empty())
    return "not identified: the fit is a local minimum (a profile reached a lower cost, RMS " +
           number(result.lower_minimum_rms_deg, "deg") + "), at " + number(result.lower_minimum[i], f.t.unit) + ")";
  if (r.at_bound) {
    const bool low = r.value - f.lower < f.upper - r.value;
    return "not identified: it ends at its " + std::string(low ? "lower" : "upper") + " bound " +
           number(low ? f.lower : f.upper, f.t.unit) + " (fit_range, " + f.t.where + ")";
  }
  if (!std::isfinite(r.std_error)) return "not identified: the data do not determine it (the cost is flat along it)";
  if (profiled && (!std::isfinite(r.interval_lower) || !std::isfinite(r.interval_upper))) {
    const bool both = !std::isfinite(r.interval_lower) && !std::isfinite(r.interval_upper);
    return std::string("not identified ") + (both ? "on either side" : !std::isfinite(r.interval_lower) ? "below" : "above") +
           ": the cost stays within its 95 % threshold up to the bound of its fit_range";
  }
  if (!profiled) return "identified by its standard error (profile intervals not computed)";
  std::string v = "identified: 95 % interval " + number(r.interval_lower, "") + "to " + number(r.interval_upper, f.t.unit);
  if (r.lower_end_is_jump || r.upper_end_is_jump)
    v += std::string(" (its ") + (r.lower_end_is_jump && r.upper_end_is_jump ? "two ends are" : r.lower_end_is_jump ? "lower end is" : "upper end is") +
         " a jump of the knee response to another branch, not the curvature of the cost: the fit sits at a cliff)";
  return v;
}

}  // namespace

void fit_verdicts(const KneeFit& fit, KneeFitResult& result) {
  const bool profiled = fit.o.profiles;
  for (int i = 0; i < fit.p; ++i) {
    FittedParameter& r = result.parameters[i];
    r.identified = std::isfinite(r.std_error) && (!profiled || (std::isfinite(r.interval_lower) && std::isfinite(r.interval_upper))) &&
                   result.lower_minimum.empty();
    r.verdict = verdict(result, i, fit.free[i], profiled);
  }
}

}  // namespace gait::knee_fit_detail
