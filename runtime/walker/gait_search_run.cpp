#include "runtime/walker/gait_search_run.hpp"

#include <cmath>
#include <cstdio>

namespace gait {

const std::vector<std::string>& gait_search_journal_extra() {
  static const std::vector<std::string> extra = {"strides", "periodicity", "thigh_rms_deg", "knee_rms_deg",
                                                 "ankle_rms_deg", "force_rms_bw", "force_peak_healthy_bw",
                                                 "force_peak_prosthetic_bw", "contact_phases_healthy",
                                                 "contact_phases_prosthetic", "healthy_knee_min_deg",
                                                 "prosthetic_knee_peak_deg", "speed_m_s"};
  return extra;
}

CmaesResult run_gait_search(const GaitSearchProblem& problem, const CmaesOptions& cmaes, ResumableResults& journal) {
  return minimize_cmaes(
      [&](const std::vector<double>& x, std::vector<double>& extra) {
        const GaitEvaluation e = problem.evaluate(x);
        const GaitQuality& q = e.quality;
        extra = {double(e.strides), e.periodicity, q.thigh_rms, q.knee_rms, q.ankle_rms, q.force_rms,
                 q.force_peak_healthy, q.force_peak_prosthetic, double(q.contact_phases_healthy),
                 double(q.contact_phases_prosthetic), q.healthy_knee_min, q.prosthetic_knee_peak, q.speed};
        if (!q.ok)
          for (std::size_t i = 2; i < extra.size(); ++i) extra[i] = NAN;
        return e.cost;
      },
      problem.lower(), problem.upper(), problem.start(), cmaes, journal, static_cast<int>(gait_search_journal_extra().size()),
      [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
}

}  // namespace gait
