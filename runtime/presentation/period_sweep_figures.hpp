// What a period sweep of the driven prosthesis (runtime/prosthesis/period_sweep.hpp, paper section
// 3.2, FIGURES 5-6) writes about its points: the bifurcation figure, the period map of a grid, the
// knee time series of chosen points, summary.json and the period table on stdout.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "runtime/prosthesis/period_sweep.hpp"

namespace gait {

// A detected period as the figures and the table name it: "period 2", "no period <= max" (0) or
// "failed / unbounded" (< 0).
std::string period_label(int period);

// A chosen point of a time series: "k=14000:hip_y_scale=1.06" gives these overrides of the base
// settings and the label "k14000_hip_y_scale1.06" of its file names.
struct TimeseriesPoint {
  std::string text, label;
  std::vector<std::pair<SweepParameter, double>> overrides;
};
// Throws ParameterError (naming --timeseries) for a malformed text.
TimeseriesPoint parse_timeseries_point(const std::string& text);

// bifurcation.png: section knee angle (and foot angle) samples against parameter 1, one series per
// detected period; a last panel with the period. For a grid, one knee panel per (chosen) row.
void write_bifurcation_figure(const PeriodSweep& sweep, const std::vector<SweepPoint>& points, const std::string& path);

// period_map.png for a grid: period per cell (-1 failed, NaN missing), axes sorted increasing.
// Nothing for a grid with fewer than two values on an axis.
void write_period_map(const PeriodSweep& sweep, const std::vector<SweepPoint>& points, const std::string& path);

// summary.json without its "timeseries": settings, counts, the parameter extent of each period,
// the period ranges and the failed points.
nlohmann::json sweep_summary_json(const PeriodSweep& sweep, const std::vector<SweepPoint>& points);

// timeseries_<label>.csv/png in `out`: the knee angle over the last `last_cycles` cycles of the
// point, the section samples marked, and the section knee angle over all cycles (transient
// included). Returns the point's entry of summary.json's "timeseries".
nlohmann::json write_timeseries(const PeriodSweep& sweep, const TimeseriesPoint& point, int last_cycles, const std::string& out);

// The time series of `points` on `threads` threads (not resumable: each is one simulation), in the
// order of `points`; false if interrupted (then `entries` is incomplete).
bool write_timeseries_all(const PeriodSweep& sweep, const std::vector<TimeseriesPoint>& points, int last_cycles,
                          const std::string& out, unsigned threads, std::vector<nlohmann::json>& entries);

// The table on stdout: the period ranges of `points`, then one line per time series entry.
void print_period_table(const PeriodSweepSettings& settings, const std::vector<SweepPoint>& points,
                        const std::vector<nlohmann::json>& timeseries);

}  // namespace gait
