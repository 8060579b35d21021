#include "runtime/presentation/continuation_figure.hpp"

#include "runtime/presentation/plot.hpp"

namespace gait {

void write_continuation_figure(const std::vector<ContinuationPoint>& points, const CoupledGaitModel::KneeConstant& knee_k,
                               const std::string& png_path) {
  Series modulus{"largest |eigenvalue| of dF/ds", {}, {}, "linespoints"}, unit{"stability limit", {}, {}, "lines"};
  Series stride{"stride time [s]", {}, {}, "linespoints"}, speed{"walking speed [m/s]", {}, {}, "linespoints"};
  for (const ContinuationPoint& p : points) {
    if (!p.gait.converged) continue;
    modulus.x.push_back(p.k), modulus.y.push_back(p.gait.largest_modulus);
    unit.x.push_back(p.k), unit.y.push_back(1.0);
    stride.x.push_back(p.k), stride.y.push_back(p.gait.stride_time);
    speed.x.push_back(p.k), speed.y.push_back(p.gait.walk_speed);
  }
  Figure a, b;
  a.title = "Periodic gait of the coupled model against the knee stiffness (converged fixed points)";
  a.xlabel = knee_k.name + " [" + knee_k.unit + "]";
  a.ylabel = "largest eigenvalue modulus";
  a.series = {modulus, unit};
  a.height = 400;
  b.xlabel = knee_k.name + " [" + knee_k.unit + "]";
  b.ylabel = "s, m/s";
  b.series = {stride, speed};
  b.key = "right center";  // between the stride times (about 1.2 s) and the speeds (about 1.05 m/s)
  b.height = 400;
  write_png({a, b}, png_path);
}

}  // namespace gait
