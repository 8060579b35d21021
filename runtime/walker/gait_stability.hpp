// A periodic gait of the coupled model and its stability (paper section 3.3, Eqs. 16-20), on the
// full-state stride map F (runtime/walker/poincare_map.hpp, StrideStateMap):
//
//   settle:   s_{j+1} = F(s_j) from a point of G (an attracting orbit pulls the iterates in);
//   refine:   F(s) = s by Ceres (fixed_point.hpp), residual S (F(s) - s), forward differences
//             with the paper's perturbations (1e-5 on positions and CPG states, 1e-4 on rates);
//   judge:    the Jacobian of F at the fixed point and its eigenvalues (the orbit's Floquet
//             multipliers): stable iff all moduli < 1. The Jacobian is the monodromy matrix of
//             one stride with forward sensitivities (StrideStateMap::monodromy) when the map has
//             one, else (or on request) finite differences of F.
//
// Shared by apps/find_gait (one gait) and apps/gait_continuation (a gait followed in a parameter).
#pragma once
#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "runtime/numerics/fixed_point.hpp"
#include "runtime/walker/poincare_map.hpp"

namespace gait {

// The map options with the fixed-point integrator tolerances of <params_dir>/solver.yaml
// (fixed_point_relative_tolerance, fixed_point_absolute_tolerance): at the default tolerances
// the map's own noise stops the refinement above 1e-8 and blurs the Jacobian.
PoincareOptions fixed_point_map_options(PoincareOptions options);
// The map options with the swarm's looser tolerances (swarm_relative_tolerance,
// swarm_absolute_tolerance of solver.yaml): the swarm ranks particles, it does not resolve a
// fixed point (bench_walk --benchmark_filter=Swarm compares its best particle with the default's).
PoincareOptions swarm_map_options(PoincareOptions options);

// What settle and refine_and_judge need of a section map: the map (thread-safe), the cost weights
// S of Eq. 17 and the finite-difference perturbations of Eq. 20. section_map(F) gives the walker's;
// tests give a map whose fixed point and multipliers are known.
struct SectionMap {
  std::function<StateMapResult(const Eigen::VectorXd&)> map;
  Eigen::VectorXd scales;
  Eigen::VectorXd perturbations;
  // The map's Jacobian from one evaluation (the monodromy matrix); empty: by differences only.
  std::function<MapJacobian(const Eigen::VectorXd&)> jacobian;
};
SectionMap section_map(const StrideStateMap& F, unsigned threads = 0);  // threads: of its monodromy

struct SettleResult {
  Eigen::VectorXd s;             // the last point of G reached (empty if none)
  std::vector<double> costs;     // |S (F(s_j) - s_j)| per iterate
  std::vector<double> stride_times, stride_lengths;  // s, m, per iterate
  std::string message;           // why it stopped early (empty: all iterates done)
};
// The settle's iterates of F: find_gait --settle, gait_continuation --settle.
constexpr InputRange kSettleIteratesRange{0, 1e4};
// From the point of G with section coordinates `start`, `iterates` + 1 evaluations of F.
// `label` prefixes the progress lines on stderr (empty: quiet).
SettleResult settle(const SectionMap& F, const Eigen::VectorXd& start, int iterates, const std::string& label = "");
SettleResult settle(const StrideStateMap& F, const Eigen::VectorXd& start, int iterates, const std::string& label = "");
// The same from F's result on the way to G (e.g. F.from_eq18); its failure is the message.
SettleResult settle(const StrideStateMap& F, const StateMapResult& start, int iterates, const std::string& label = "");

struct GaitStabilityOptions {
  RunOptions run{0, true};        // map evaluations in parallel (0: all cores); progress lines on stderr (and failed map evaluations)
  int refine_iterations = 30;     // Levenberg-Marquardt iterations
  double residual_tolerance = 1e-8;  // on |S (F(s) - s)|
  bool central = false;           // central differences for the stability Jacobian
  bool monodromy = true;          // the stability Jacobian from SectionMap::jacobian when there is one
  // The chord method: the refinement's Jacobian is SectionMap::jacobian at the start, evaluated
  // once and kept for every iteration, instead of one per iteration. From a start near the fixed
  // point (a neighbouring design's) it converges at a linear rate set by how much the Jacobian
  // changes in between, for one monodromy instead of two to four. The residual and the stability
  // Jacobian (at the fixed point) are the same as without it. A chord refinement that does not
  // converge goes on from its best point with a new Jacobian at every iteration (another
  // refine_iterations at most). Needs `monodromy`.
  bool chord_jacobian = false;
};
struct GaitStability {
  FixedPointResult fixed;         // the refinement
  Eigen::VectorXd fixed_point;    // fixed.x, or the start if the map failed there
  MapJacobian jacobian;           // of F at fixed_point
  EigenAnalysis eigen;            // of jacobian.J (empty if the Jacobian failed)
  double jacobian_seconds = 0;
  bool converged() const { return fixed.converged; }
};
GaitStability refine_and_judge(const SectionMap& F, const Eigen::VectorXd& start, const GaitStabilityOptions& options);
GaitStability refine_and_judge(const StrideStateMap& F, const Eigen::VectorXd& start, const GaitStabilityOptions& options);

}  // namespace gait
