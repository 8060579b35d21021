// Figures as PNG files, drawn by gnuplot (Debian package gnuplot-nox, terminal pngcairo). The
// project's figures (measured versus simulated knee angle, period maps, stick figures) are
// simple line and point plots, so a thin writer around gnuplot is enough and keeps the C++
// build free of a plotting library.
//
// Each call writes the data and the gnuplot script into a private temporary directory (removed
// afterwards), lets gnuplot draw into "<png>.tmp.<pid>" next to the target and renames that onto
// the target only when gnuplot succeeded, so a failed plot never leaves a half-written PNG.
// Text is drawn literally (gnuplot's "noenhanced" mode), so names like hip_y keep underscores.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gait {

// How a series is drawn: "lines", "points", "dots", "linespoints", or a marker drawn large:
// "rings" (open circles), "stars", "squares" (open); and its colour ("#rrggbb" or a gnuplot
// colour name; empty: gnuplot's next colour).
struct SeriesStyle {
  // Implicit: a style is written as its kind ("points"), or as {kind, colour}.
  SeriesStyle(const char* drawn_as = "lines") : kind(drawn_as) {}
  SeriesStyle(std::string drawn_as, std::string drawn_in = {}) : kind(std::move(drawn_as)), colour(std::move(drawn_in)) {}
  std::string kind;
  std::string colour;
};

// One curve. x and y have the same length (at least one point). A NaN in x or y ends the
// current line so that the next point starts a new one: a stick figure is a Series of
// segments separated by NaN points.
struct Series {
  std::string label;              // legend entry; empty = not in the legend
  std::vector<double> x, y;
  SeriesStyle style;
};

struct Figure {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;     // at least one
  int width = 1000, height = 600; // px; for a multi-panel PNG, height is the panel's share
  std::optional<std::pair<double, double>> xrange, yrange;  // automatic when empty
  bool equal_aspect = false;      // one x unit as long as one y unit (stick figures)
  bool logy = false;              // logarithmic y axis (convergence histories; values must be > 0)
  std::string key = "top right";  // legend position (gnuplot `set key` words), clear of the data
};

// A legend's text for a description that quotes file paths ('data/x/TF19.csv' cycle ...): each
// quoted path reduced to its file name, so that a figure carries no folder of the machine.
std::string legend_text(const std::string& description);

// True when a gnuplot executable is on PATH.
bool gnuplot_available();

// Writes `figure` to `png_path` (parent directories are created). Throws std::invalid_argument
// for a malformed figure and std::runtime_error if gnuplot is missing ("gnuplot not found:
// install gnuplot-nox") or fails (the message holds gnuplot's output).
void write_png(const Figure& figure, const std::string& png_path);

// Several panels stacked vertically in one PNG (gnuplot "multiplot layout N,1"). The PNG is as
// wide as the widest panel and as high as the panels' heights together.
void write_png(const std::vector<Figure>& panels, const std::string& png_path);
// Panels in a grid of `columns` columns, filled row by row; each cell as large as the largest panel.
void write_png(const std::vector<Figure>& panels, int columns, const std::string& png_path);

// A colour map of values[j][i] at (x[i], y[j]), e.g. the number of distinct stroboscopic points
// (period) over a grid of two parameters. x and y strictly increasing (spacing may vary); each
// value fills the cell around its grid point up to half-way to the neighbours. NaN cells (no
// result) stay blank. Sizes: values.size() == y.size(), values[j].size() == x.size(). `overlay`:
// curves drawn over the map (a path through it), alternately white and black. logx, logy:
// logarithmic axes (values > 0; cells end half-way in log).
void write_heatmap_png(const std::string& title, const std::string& xlabel,
                       const std::string& ylabel, const std::vector<double>& x,
                       const std::vector<double>& y,
                       const std::vector<std::vector<double>>& values,
                       const std::string& colorbar_label, const std::string& png_path,
                       int width = 900, int height = 700, const std::vector<Series>& overlay = {},
                       bool logx = false, bool logy = false);

}  // namespace gait
