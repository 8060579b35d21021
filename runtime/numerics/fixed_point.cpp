#include "runtime/numerics/fixed_point.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "runtime/support/distributed.hpp"
#include "runtime/support/interrupt.hpp"
#include "runtime/support/parallel_map.hpp"
#include "runtime/support/parameters.hpp"

namespace gait {
namespace {

// One call of P with the output checked: wrong size or non-finite entries count as failure.
bool call_map(const PointMap& P, const Eigen::VectorXd& x, Eigen::VectorXd& px, std::string* why) {
  if (!P(x, px)) {
    if (why) *why = "the map failed";
    return false;
  }
  if (px.size() != x.size()) {
    if (why)
      *why = "the map returned " + std::to_string(px.size()) + " components for " +
             std::to_string(x.size());
    return false;
  }
  if (!px.allFinite()) {
    if (why) *why = "the map returned non-finite values";
    return false;
  }
  return true;
}

void check_steps(const Eigen::VectorXd& x, const Eigen::VectorXd& steps, const char* who) {
  if (x.size() == 0) throw std::invalid_argument(std::string(who) + ": empty state");
  if (steps.size() != x.size())
    throw std::invalid_argument(std::string(who) + ": " + std::to_string(steps.size()) +
                                " steps for " + std::to_string(x.size()) + " components");
  for (Eigen::Index j = 0; j < steps.size(); ++j)
    if (!(steps[j] > 0) || !std::isfinite(steps[j]))
      throw std::invalid_argument(std::string(who) + ": step " + std::to_string(j) +
                                  " must be positive and finite");
}

// The map with evaluation counters shared by the cost function and the final check.
struct CountedMap {
  const PointMap& P;
  std::atomic<long> calls{0}, failures{0};
  bool operator()(const Eigen::VectorXd& x, Eigen::VectorXd& px) {
    ++calls;
    bool ok = call_map(P, x, px, nullptr);
    if (!ok) ++failures;
    return ok;
  }
};

// out[k], ok[k], why[k] = P(point(k)) for the slots k in `slots`, over threads or MPI ranks
// (runtime/support/distributed.hpp); every rank ends with rank 0's values.
void evaluate_map_points(const PointMap& P, const std::vector<long>& slots, unsigned threads,
                         std::vector<Eigen::VectorXd>& out, std::vector<char>& ok, std::vector<std::string>& why,
                         const std::function<Eigen::VectorXd(long slot)>& point) {
  // One evaluation as bytes: (success, value, reason), for its result and for the broadcast.
  auto put = [](BytePacker& b, bool good, const Eigen::VectorXd& value, const std::string& reason) {
    b.put(static_cast<std::int64_t>(good));
    b.put(value.data(), static_cast<std::size_t>(value.size()));
    b.put(reason);
  };
  auto get = [&](ByteReader& r, long k) {
    ok[k] = static_cast<char>(r.get_int());
    const std::vector<double> v = r.get_doubles();
    out[k] = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
    why[k] = r.get_string();
  };
  distributed_for(
      slots, threads,
      [&](long k) -> std::optional<std::string> {
        Eigen::VectorXd value;
        std::string reason;
        const bool good = call_map(P, point(k), value, &reason);
        BytePacker b;
        put(b, good, value, reason);
        return std::move(b.bytes());
      },
      [&](long k, std::string&& bytes) {
        ByteReader r(bytes);
        get(r, k);
      });
  if (process_count() == 1) return;
  BytePacker all;
  for (long k : slots) put(all, ok[k], out[k], why[k]);
  broadcast_from_root(all.bytes());
  ByteReader r(all.bytes());
  for (long k : slots) get(r, k);
}

// `mirror`: a forward-difference evaluation x + h_j e_j that fails is retried at x - h_j e_j (a
// backward difference for that column, same order; listed in backward_components). `previous`
// (refinement only): if that fails too, column j is taken from *previous when it has the right
// size (the last good Jacobian, a Broyden-like reuse; listed in reused_components). The
// refinement's Jacobian is only a search direction, and one perturbed stride that fails (CVODE
// giving up near a contact or stop transition) must not end the search.
MapJacobian jacobian_impl(const PointMap& P, const Eigen::VectorXd& x, const Eigen::VectorXd& steps,
                          DifferenceScheme scheme, unsigned threads, bool mirror = false,
                          const Eigen::MatrixXd* previous = nullptr) {
  const Eigen::Index n = x.size();
  const bool central = scheme == DifferenceScheme::central;
  // Evaluation k: 0 = x; 1..n = x + h_j e_j; n+1..2n = x - h_j e_j (central only).
  const std::size_t count = 1 + static_cast<std::size_t>(n) * (central ? 2 : 1);
  std::vector<Eigen::VectorXd> out(count);
  std::vector<char> ok(count, 0);
  std::vector<std::string> why(count);
  std::vector<long> all(count);
  for (std::size_t k = 0; k < count; ++k) all[k] = static_cast<long>(k);
  evaluate_map_points(P, all, threads, out, ok, why, [&](long k) {
    Eigen::VectorXd xk = x;
    if (k >= 1 && k <= n)
      xk[k - 1] += steps[k - 1];
    else if (k > n)
      xk[k - 1 - n] -= steps[k - 1 - n];
    return xk;
  });
  std::vector<double> h(steps.data(), steps.data() + n);
  std::vector<char> reused(static_cast<std::size_t>(n), 0);
  if (mirror && !central && ok[0]) {
    std::vector<long> retry;
    for (std::size_t k = 1; k < count; ++k)
      if (!ok[k]) retry.push_back(static_cast<long>(k));
    evaluate_map_points(P, retry, threads, out, ok, why, [&](long k) {
      Eigen::VectorXd xk = x;
      xk[k - 1] -= steps[k - 1];
      return xk;
    });
    for (long k : retry) {
      if (ok[k]) h[k - 1] = -steps[k - 1];
      else if (previous && previous->rows() == n && previous->cols() == n) ok[k] = reused[k - 1] = 1;
    }
  }

  MapJacobian r;
  r.evaluations = static_cast<long>(count);
  if (ok[0]) r.px = out[0];
  for (std::size_t k = 0; k < count; ++k) {
    if (ok[k]) continue;
    r.failed_component = k == 0 ? -1 : static_cast<int>((k - 1) % n);
    r.message = (k == 0 ? std::string("at x: ")
                        : (k <= static_cast<std::size_t>(n) ? "at x + h e_" : "at x - h e_") +
                              std::to_string(r.failed_component) + ": ") +
                why[k];
    return r;
  }
  r.J.resize(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    if (reused[j]) r.reused_components.push_back(static_cast<int>(j));
    else if (h[j] < 0) r.backward_components.push_back(static_cast<int>(j));
  }
  for (Eigen::Index j = 0; j < n; ++j)
    r.J.col(j) = reused[j] ? Eigen::VectorXd(previous->col(j))
                 : central ? Eigen::VectorXd((out[1 + j] - out[1 + n + j]) / (2 * steps[j]))
                           : Eigen::VectorXd((out[1 + j] - out[0]) / h[j]);
  r.ok = true;
  return r;
}

// r(x) = (P(x) - x) ./ s with the Jacobian (J_P - I) ./ s, J_P by finite differences with the
// caller's per-component steps. Built by hand rather than with DynamicNumericDiffCostFunction
// because that one uses relative steps (h = eps_rel |x_j|) where the paper prescribes absolute
// ones, and because the identity part of the Jacobian is known exactly.
class FixedPointCost : public ceres::CostFunction {
 public:
  FixedPointCost(CountedMap& map, const Eigen::VectorXd& scales, const Eigen::VectorXd& steps,
                 DifferenceScheme scheme, unsigned threads,
                 const std::function<MapJacobian(const Eigen::VectorXd&)>& jacobian)
      : map_(map), scales_(scales), steps_(steps), scheme_(scheme), threads_(threads), jacobian_(jacobian) {
    set_num_residuals(static_cast<int>(scales.size()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(scales.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Index n = scales_.size();
    Eigen::Map<const Eigen::VectorXd> x(parameters[0], n);
    try {
      Eigen::VectorXd px;
      if (jacobians && jacobians[0]) {
        PointMap counted = [this](const Eigen::VectorXd& y, Eigen::VectorXd& py) {
          return map_(y, py);
        };
        MapJacobian mj = jacobian_ ? jacobian_(x)
                                   : jacobian_impl(counted, x, steps_, scheme_, threads_, /*mirror=*/true, &last_jacobian_);
        if (!mj.ok) return false;  // Ceres rejects the point; never NaN into the solver
        last_jacobian_ = mj.J;
        px = mj.px;
        if (jacobian_ && !map_(x, px)) return false;  // the residual from P itself, at its own accuracy
        // Ceres wants row-major d r_i / d x_j.
        Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> jac(
            jacobians[0], n, n);
        jac = mj.J - Eigen::MatrixXd::Identity(n, n);
        jac.array().colwise() /= scales_.array();
      } else if (!map_(x, px)) {
        return false;
      }
      Eigen::Map<Eigen::VectorXd>(residuals, n) = (px - x).cwiseQuotient(scales_);
      return true;
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex_);
      if (!error_) error_ = std::current_exception();
      return false;
    }
  }

  std::exception_ptr error() const {
    std::lock_guard<std::mutex> lock(error_mutex_);
    return error_;
  }

 private:
  CountedMap& map_;
  Eigen::VectorXd scales_, steps_;
  DifferenceScheme scheme_;
  unsigned threads_;
  const std::function<MapJacobian(const Eigen::VectorXd&)>& jacobian_;
  mutable Eigen::MatrixXd last_jacobian_;  // of the last accepted Jacobian evaluation (reuse on failure)
  mutable std::mutex error_mutex_;
  mutable std::exception_ptr error_;
};

// Ends the solve early on an exception from P or an interrupt request.
// Aborts on an error or a signal; ends the solve successfully as soon as the residual is at the
// goal (Ceres' own tolerances are relative and would go on polishing numerical noise).
class AbortCallback : public ceres::IterationCallback {
 public:
  AbortCallback(const FixedPointCost& cost, double residual_tolerance, const std::function<void(int, double)>& report,
                const RunOptions& run)
      : cost_(cost), tolerance_(residual_tolerance), report_(report), run_(run) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& it) override {
    if (report_ && it.iteration > 0) report_(it.iteration, std::sqrt(2 * it.cost));
    if (cost_.error() || run_.stopped()) return ceres::SOLVER_ABORT;
    // Ceres' cost is |r|^2 / 2 at the current (last accepted) point.
    if (std::sqrt(2 * it.cost) <= tolerance_) return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const FixedPointCost& cost_;
  double tolerance_;
  const std::function<void(int, double)>& report_;
  const RunOptions& run_;
};

// The refinement's residual scales and difference steps (the defaults where the options leave
// them empty), with x0 and the options checked.
struct RefinementScaling {
  Eigen::VectorXd scales, steps;
};
RefinementScaling checked_scaling(const Eigen::VectorXd& x0, const FixedPointOptions& o) {
  const Eigen::Index n = x0.size();
  if (n == 0) throw std::invalid_argument("refine_fixed_point: empty initial point");
  if (!x0.allFinite()) throw std::invalid_argument("refine_fixed_point: non-finite initial point");
  Eigen::VectorXd scales = o.scales.size() == 0 ? Eigen::VectorXd::Ones(n) : o.scales;
  if (scales.size() != n)
    throw std::invalid_argument("refine_fixed_point: " + std::to_string(scales.size()) +
                                " scales for " + std::to_string(n) + " components");
  for (Eigen::Index i = 0; i < n; ++i)
    check_range("fixed-point scale " + std::to_string(i), scales[i],
                std::numeric_limits<double>::min(), 1e300);
  Eigen::VectorXd steps = o.steps;
  if (steps.size() == 0) steps = 6e-6 * x0.cwiseAbs().cwiseMax(1.0);
  check_steps(x0, steps, "refine_fixed_point");
  check_range("fixed-point max_iterations", o.max_iterations, 0, 1e6);
  check_range("fixed-point residual_tolerance", o.residual_tolerance, 0, 1e300);
  check_range("fixed-point max_consecutive_failures", o.max_consecutive_failures, 1, 1e6);
  return {scales, steps};
}

// The residual of P at x into `result`, from a fresh evaluation; false (and infinite norms) where
// P fails.
bool measure_residual(CountedMap& map, const Eigen::VectorXd& x, const Eigen::VectorXd& scales,
                      FixedPointResult& result) {
  Eigen::VectorXd px;
  if (!map(x, px)) {
    result.residual.resize(0);
    result.residual_norm = result.scaled_residual_norm = std::numeric_limits<double>::infinity();
    return false;
  }
  result.residual = px - x;
  result.residual_norm = result.residual.norm();
  result.scaled_residual_norm = result.residual.cwiseQuotient(scales).norm();
  return true;
}

// Converged at the goal; otherwise interrupted when the stop predicate asked, else completed.
void judge(const FixedPointOptions& o, FixedPointResult& result) {
  result.converged = result.scaled_residual_norm <= o.residual_tolerance;
  result.outcome = !result.converged && o.run.stopped() ? Outcome::interrupted : Outcome::completed;
}

// The map's evaluation counts and the wall time since `start`.
void record_effort(const CountedMap& map, std::chrono::steady_clock::time_point start, FixedPointResult& result) {
  result.map_evaluations = map.calls;
  result.failed_evaluations = map.failures;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Levenberg-Marquardt (dense QR) on r(x) from x, which ends at Ceres' best accepted point.
// Rethrows an exception from P.
ceres::Solver::Summary least_squares_solve(CountedMap& map, const RefinementScaling& scaling,
                                           const FixedPointOptions& o, std::vector<double>& x) {
  auto* cost = new FixedPointCost(map, scaling.scales, scaling.steps, o.scheme, o.run.threads, o.jacobian);
  ceres::Problem problem;  // takes ownership of cost
  problem.AddResidualBlock(cost, nullptr, x.data());
  AbortCallback abort(*cost, o.residual_tolerance, o.on_iteration, o.run);

  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.max_iterations;
  so.function_tolerance = o.function_tolerance;
  so.gradient_tolerance = o.gradient_tolerance;
  so.parameter_tolerance = o.parameter_tolerance;
  so.max_num_consecutive_invalid_steps = o.max_consecutive_failures;
  so.num_threads = 1;  // parallelism is in the Jacobian's map evaluations
  so.minimizer_progress_to_stdout = o.verbose;
  so.logging_type = o.verbose ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
  so.callbacks.push_back(&abort);
  std::string invalid;
  if (!so.IsValid(&invalid)) throw ParameterError("fixed-point Ceres options: " + invalid);

  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  if (std::exception_ptr e = cost->error()) std::rethrow_exception(e);
  return summary;
}

}  // namespace

MapJacobian map_jacobian(const PointMap& P, const Eigen::VectorXd& x, const Eigen::VectorXd& steps,
                         DifferenceScheme scheme, unsigned threads, bool backward_on_failure) {
  check_steps(x, steps, "map_jacobian");
  return jacobian_impl(P, x, steps, scheme, threads, backward_on_failure);
}

EigenAnalysis analyse_eigenvalues(const Eigen::MatrixXd& J) {
  if (J.rows() == 0 || J.rows() != J.cols())
    throw std::invalid_argument("analyse_eigenvalues: the matrix is " + std::to_string(J.rows()) +
                                " x " + std::to_string(J.cols()) + ", not square");
  if (!J.allFinite()) throw std::invalid_argument("analyse_eigenvalues: non-finite entries");
  Eigen::EigenSolver<Eigen::MatrixXd> solver(J, /*computeEigenvectors=*/false);
  if (solver.info() != Eigen::Success)
    throw std::runtime_error("analyse_eigenvalues: the eigenvalue iteration did not converge");
  std::vector<std::complex<double>> ev(solver.eigenvalues().data(),
                                       solver.eigenvalues().data() + J.rows());
  std::sort(ev.begin(), ev.end(), [](const std::complex<double>& a, const std::complex<double>& b) {
    if (std::abs(a) != std::abs(b)) return std::abs(a) > std::abs(b);
    if (a.real() != b.real()) return a.real() > b.real();
    return a.imag() > b.imag();
  });
  EigenAnalysis r;
  r.eigenvalues = Eigen::Map<Eigen::VectorXcd>(ev.data(), static_cast<Eigen::Index>(ev.size()));
  r.largest_modulus = std::abs(ev.front());
  r.stable = r.largest_modulus < 1;
  return r;
}


FixedPointResult refine_fixed_point(const PointMap& P, const Eigen::VectorXd& x0,
                                    const FixedPointOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const RefinementScaling scaling = checked_scaling(x0, o);
  CountedMap map{P};
  FixedPointResult result;
  result.x = x0;
  if (!measure_residual(map, x0, scaling.scales, result)) {
    result.outcome = Outcome::invalid_start;
    result.message = "the map failed at the initial point";
    record_effort(map, start, result);
    return result;
  }
  if (result.scaled_residual_norm <= o.residual_tolerance || o.max_iterations == 0 || o.run.stopped()) {
    judge(o, result);
    result.message = "no iteration needed or allowed";
    record_effort(map, start, result);
    return result;
  }

  const Eigen::Index n = x0.size();
  std::vector<double> x(x0.data(), x0.data() + n);
  const ceres::Solver::Summary summary = least_squares_solve(map, scaling, o, x);
  result.iterations = std::max(0, static_cast<int>(summary.iterations.size()) - 1);
  result.message = summary.message;
  Eigen::VectorXd xs = Eigen::Map<Eigen::VectorXd>(x.data(), n);
  // Ceres returns the best accepted point; re-measure it so the reported residual is P's own.
  if (measure_residual(map, xs, scaling.scales, result)) {
    result.x = xs;
  } else {
    // Cannot happen for a deterministic P (accepted points were evaluated); keep x0's numbers.
    measure_residual(map, x0, scaling.scales, result);
    result.message += " (the map failed at the final point; reporting the initial one)";
  }
  judge(o, result);
  record_effort(map, start, result);
  return result;
}

}  // namespace gait
