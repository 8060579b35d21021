#include "runtime/presentation/plot.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "runtime/support/atomic_file.hpp"
#include "runtime/support/distributed.hpp"

namespace gait {

namespace fs = std::filesystem;

namespace {

// The gnuplot executable on PATH, or "" when there is none.
std::string find_gnuplot() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) dir = ".";
    const std::string candidate = dir + "/gnuplot";
    if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return candidate;
  }
  return "";
}

// A private directory for the data and script files of one plot, removed on destruction.
class TempDir {
 public:
  TempDir() {
    std::string pattern =
        (fs::temp_directory_path() / ("gait_plot." + std::to_string(::getpid()) + ".XXXXXX"))
            .string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("cannot create a temporary directory like '" + pattern + "'");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (fs::path(path_) / name).string(); }

 private:
  std::string path_;
};

// A gnuplot single-quoted string: no escapes except '' for a quote; newlines become spaces.
std::string quoted(std::string s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "''";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out + "'";
}

// A POSIX shell single-quoted word.
std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string number(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

void validate(const Figure& figure) {
  if (figure.series.empty())
    throw std::invalid_argument("figure '" + figure.title + "' has no series");
  if (figure.width < 50 || figure.height < 50 || figure.width > 20000 || figure.height > 20000)
    throw std::invalid_argument("figure '" + figure.title + "': size " +
                                std::to_string(figure.width) + "x" +
                                std::to_string(figure.height) + " px is not plausible");
  for (const auto& s : figure.series) {
    const std::string name = "figure '" + figure.title + "', series '" + s.label + "'";
    if (s.x.size() != s.y.size())
      throw std::invalid_argument(name + ": " + std::to_string(s.x.size()) + " x values but " +
                                  std::to_string(s.y.size()) + " y values");
    const std::string& kind = s.style.kind;
    if (kind != "lines" && kind != "points" && kind != "dots" && kind != "linespoints" && kind != "rings" && kind != "stars" &&
        kind != "squares")
      throw std::invalid_argument(name + ": unknown style '" + kind +
                                  "' (lines, points, dots, linespoints, rings, stars, squares)");
    bool any = false;
    for (std::size_t i = 0; i < s.x.size() && !any; ++i)
      any = std::isfinite(s.x[i]) && std::isfinite(s.y[i]);
    if (!any) throw std::invalid_argument(name + ": no finite point to draw");
    if (figure.logy)
      for (double y : s.y)
        if (std::isfinite(y) && y <= 0)
          throw std::invalid_argument(name + ": value " + std::to_string(y) + " <= 0 on a logarithmic y axis");
  }
  for (const auto* range : {&figure.xrange, &figure.yrange}) {
    if (*range && !((*range)->first < (*range)->second))
      throw std::invalid_argument("figure '" + figure.title + "': empty axis range");
  }
}

// Data file of one series: "x y" lines, a blank line (gnuplot's line break) for each run of
// non-finite points.
std::string series_data(const Series& s) {
  std::ostringstream os;
  bool last_blank = true;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
      os << number(s.x[i]) << ' ' << number(s.y[i]) << '\n';
      last_blank = false;
    } else if (!last_blank) {
      os << '\n';
      last_blank = true;
    }
  }
  return os.str();
}

std::string kind_clause(const std::string& style) {
  if (style == "lines") return "with lines lw 2";
  if (style == "linespoints") return "with linespoints lw 2 pt 7 ps 0.6";
  if (style == "points") return "with points pt 7 ps 0.6";
  if (style == "rings") return "with points pt 6 ps 2.6 lw 2";   // a marked point: a large open circle
  if (style == "stars") return "with points pt 3 ps 2.6 lw 2";
  if (style == "squares") return "with points pt 4 ps 1.5 lw 1.5";
  return "with dots";
}

std::string style_clause(const SeriesStyle& style) {
  return kind_clause(style.kind) + (style.colour.empty() ? std::string() : " lc rgb " + quoted(style.colour));
}

// A legend entry split into rows that fit the figure's width: gnuplot drops the whole key when
// one entry is wider than the plot ("difficulty fitting plot titles into key"), and it cannot
// wrap one. The rows break after ", " or "; "; about 9 px per character at the 11 pt font.
std::vector<std::string> key_rows(const std::string& label, int width_px) {
  const std::size_t budget = static_cast<std::size_t>(std::max(40, (width_px - 160) / 9));
  std::vector<std::string> rows;
  std::string rest = label;
  while (rest.size() > budget) {
    std::size_t cut = std::string::npos;
    for (std::size_t i = 0; i + 1 < rest.size() && i < budget; ++i)
      if ((rest[i] == ',' || rest[i] == ';') && rest[i + 1] == ' ') cut = i + 1;
    if (cut == std::string::npos) break;  // nothing to break at: one long row
    rows.push_back(rest.substr(0, cut));
    rest = "  " + rest.substr(cut + 1);
  }
  rows.push_back(rest);
  return rows;
}

// The commands drawing one figure (one panel of a multiplot); data files are written to `dir`
// as "<prefix><i>.dat". An entry too long for the width continues on rows of its own, each an
// empty series whose sample line is not drawn.
std::string figure_commands(const Figure& figure, const TempDir& dir, const std::string& prefix) {
  std::ostringstream gp;
  gp << "set title " << quoted(figure.title) << "\n"
     << "set xlabel " << quoted(figure.xlabel) << "\n"
     << "set ylabel " << quoted(figure.ylabel) << "\n"
     << "set grid\n"
     << "set key " << figure.key << "\n";
  if (figure.xrange)
    gp << "set xrange [" << number(figure.xrange->first) << ":" << number(figure.xrange->second)
       << "]\n";
  else
    gp << "set autoscale x\n";
  if (figure.yrange)
    gp << "set yrange [" << number(figure.yrange->first) << ":" << number(figure.yrange->second)
       << "]\n";
  else
    gp << "set autoscale y\n";
  gp << (figure.equal_aspect ? "set size ratio -1\n" : "set size noratio\n");
  gp << (figure.logy ? "set logscale y\n" : "unset logscale y\n");
  gp << "plot ";
  for (std::size_t i = 0; i < figure.series.size(); ++i) {
    const Series& s = figure.series[i];
    const std::string data = dir.file(prefix + std::to_string(i) + ".dat");
    write_file_atomic(data, series_data(s));
    const std::vector<std::string> rows = key_rows(s.label, figure.width);
    gp << (i ? ", \\\n     " : "") << quoted(data) << " using 1:2 " << style_clause(s.style)
       << " " << (s.label.empty() ? std::string("notitle") : "title " + quoted(rows[0]));
    for (std::size_t r = 1; r < rows.size(); ++r) gp << ", \\\n     NaN with lines lt -2 title " << quoted(rows[r]);
  }
  gp << "\n";
  return gp.str();
}

std::string terminal_commands(int width, int height, const std::string& output) {
  return "set terminal pngcairo noenhanced size " + std::to_string(width) + "," +
         std::to_string(height) + " font 'Sans,11'\nset output " + quoted(output) + "\n";
}

// Runs gnuplot on `body` (everything after the terminal/output lines) and moves the result onto
// png_path. The temporary PNG sits next to the target so that the rename is atomic.
void render(const TempDir& dir, int width, int height, const std::string& body,
            const std::string& png_path) {
  if (!is_output_process()) return;  // under MPI rank 0 draws (runtime/support/distributed.hpp)
  const std::string gnuplot = find_gnuplot();
  if (gnuplot.empty()) throw std::runtime_error("gnuplot not found: install gnuplot-nox");
  const fs::path target(png_path);
  if (target.has_parent_path()) ensure_directory(target.parent_path().string());
  const std::string tmp_png = png_path + ".tmp." + std::to_string(::getpid());

  const std::string script = dir.file("plot.gp");
  const std::string log = dir.file("gnuplot.log");
  write_file_atomic(script, terminal_commands(width, height, tmp_png) + body + "unset output\n");
  const std::string command =
      shell_quoted(gnuplot) + " " + shell_quoted(script) + " > " + shell_quoted(log) + " 2>&1";
  const int status = std::system(command.c_str());
  const bool ok = status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  std::error_code ec;
  if (!ok || !fs::exists(tmp_png) || fs::file_size(tmp_png, ec) == 0) {
    std::ifstream in(log);
    std::stringstream messages;
    messages << in.rdbuf();
    fs::remove(tmp_png, ec);
    throw std::runtime_error("gnuplot failed to draw '" + png_path + "' (status " +
                             std::to_string(status) + "): " + messages.str());
  }
  fs::rename(tmp_png, target, ec);
  if (ec) {
    fs::remove(tmp_png, ec);
    throw std::runtime_error("cannot rename '" + tmp_png + "' to '" + png_path + "'");
  }
}

// Edges of the cells around grid values v (strictly increasing): half-way between neighbours,
// mirrored at the ends. A single value gets a cell of +-5 % of its size (+-0.5 if it is 0).
std::vector<double> cell_edges(const std::vector<double>& v) {
  std::vector<double> edges(v.size() + 1);
  if (v.size() == 1) {
    const double h = v[0] != 0 ? 0.05 * std::abs(v[0]) : 0.5;
    return {v[0] - h, v[0] + h};
  }
  for (std::size_t i = 1; i < v.size(); ++i) edges[i] = 0.5 * (v[i - 1] + v[i]);
  edges.front() = v.front() - (edges[1] - v.front());
  edges.back() = v.back() + (v.back() - edges[v.size() - 1]);
  return edges;
}

// The same on a logarithmic axis: edges half-way in log v (values > 0).
std::vector<double> log_cell_edges(const std::vector<double>& v, const std::string& what, const std::string& title) {
  std::vector<double> logs;
  for (double x : v) {
    if (!(x > 0)) throw std::invalid_argument("heat map '" + title + "': " + what + " value <= 0 on a logarithmic axis");
    logs.push_back(std::log(x));
  }
  std::vector<double> edges = cell_edges(logs);
  for (double& e : edges) e = std::exp(e);
  return edges;
}

void check_axis(const std::vector<double>& v, const std::string& what, const std::string& title) {
  if (v.empty()) throw std::invalid_argument("heat map '" + title + "': no " + what + " values");
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]) || (i > 0 && !(v[i] > v[i - 1])))
      throw std::invalid_argument("heat map '" + title + "': " + what +
                                  " values must be finite and strictly increasing");
  }
}

}  // namespace

std::string legend_text(const std::string& description) {
  std::string out;
  std::size_t i = 0;
  while (i < description.size()) {
    const std::size_t open = description.find('\'', i);
    const std::size_t close = open == std::string::npos ? open : description.find('\'', open + 1);
    if (close == std::string::npos) {
      out += description.substr(i);
      break;
    }
    const std::string quoted = description.substr(open + 1, close - open - 1);
    out += description.substr(i, open - i) + "'" + quoted.substr(quoted.find_last_of('/') + 1) + "'";
    i = close + 1;
  }
  return out;
}

bool gnuplot_available() { return !find_gnuplot().empty(); }

void write_png(const Figure& figure, const std::string& png_path) {
  validate(figure);
  TempDir dir;
  render(dir, figure.width, figure.height, figure_commands(figure, dir, "series"), png_path);
}

void write_png(const std::vector<Figure>& panels, const std::string& png_path) { write_png(panels, 1, png_path); }

void write_png(const std::vector<Figure>& panels, int columns, const std::string& png_path) {
  if (panels.empty()) throw std::invalid_argument("multi-panel figure '" + png_path + "' is empty");
  if (columns < 1) throw std::invalid_argument("multi-panel figure '" + png_path + "' needs at least one column");
  const std::size_t cols = std::min(panels.size(), static_cast<std::size_t>(columns));
  const std::size_t rows = (panels.size() + cols - 1) / cols;
  int width = 0, height = 0, stacked = 0;  // one column: the panels' own heights, stacked
  for (const auto& p : panels) {
    validate(p);
    width = std::max(width, p.width);
    height = std::max(height, p.height);
    stacked += p.height;
  }
  if (cols == 1) height = stacked;
  TempDir dir;
  std::string body = "set multiplot layout " + std::to_string(rows) + "," + std::to_string(cols) + "\n";
  for (std::size_t i = 0; i < panels.size(); ++i)
    body += figure_commands(panels[i], dir, "panel" + std::to_string(i) + "_series");
  body += "unset multiplot\n";
  render(dir, width * static_cast<int>(cols), cols == 1 ? height : height * static_cast<int>(rows), body, png_path);
}

void write_heatmap_png(const std::string& title, const std::string& xlabel,
                       const std::string& ylabel, const std::vector<double>& x,
                       const std::vector<double>& y,
                       const std::vector<std::vector<double>>& values,
                       const std::string& colorbar_label, const std::string& png_path, int width,
                       int height, const std::vector<Series>& overlay, bool logx, bool logy) {
  check_axis(x, "x", title);
  check_axis(y, "y", title);
  if (values.size() != y.size())
    throw std::invalid_argument("heat map '" + title + "': " + std::to_string(values.size()) +
                                " rows of values for " + std::to_string(y.size()) + " y values");
  if (width < 50 || height < 50 || width > 20000 || height > 20000)
    throw std::invalid_argument("heat map '" + title + "': implausible size");
  const std::vector<double> xe = logx ? log_cell_edges(x, "x", title) : cell_edges(x),
                            ye = logy ? log_cell_edges(y, "y", title) : cell_edges(y);
  std::ostringstream cells;
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t j = 0; j < y.size(); ++j) {
    if (values[j].size() != x.size())
      throw std::invalid_argument("heat map '" + title + "': row " + std::to_string(j) + " has " +
                                  std::to_string(values[j].size()) + " values for " +
                                  std::to_string(x.size()) + " x values");
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double v = values[j][i];
      if (!std::isfinite(v)) continue;  // no result: leave the cell blank
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      // x y xlow xhigh ylow yhigh value, for "with boxxyerror ... fc palette"
      cells << number(x[i]) << ' ' << number(y[j]) << ' ' << number(xe[i]) << ' '
            << number(xe[i + 1]) << ' ' << number(ye[j]) << ' ' << number(ye[j + 1]) << ' '
            << number(v) << '\n';
    }
  }
  if (!(lo <= hi)) throw std::invalid_argument("heat map '" + title + "': no finite value");
  if (lo == hi) {  // a constant map still needs a colour range
    lo -= 0.5;
    hi += 0.5;
  }

  TempDir dir;
  const std::string data = dir.file("cells.dat");
  write_file_atomic(data, cells.str());
  std::ostringstream gp;
  gp << "set title " << quoted(title) << "\n"
     << "set xlabel " << quoted(xlabel) << "\n"
     << "set ylabel " << quoted(ylabel) << "\n"
     << "set cblabel " << quoted(colorbar_label) << "\n"
     << "set xrange [" << number(xe.front()) << ":" << number(xe.back()) << "]\n"
     << "set yrange [" << number(ye.front()) << ":" << number(ye.back()) << "]\n"
     << "set cbrange [" << number(lo) << ":" << number(hi) << "]\n"
     << (logx ? "set logscale x\n" : "") << (logy ? "set logscale y\n" : "")
     // viridis-like: ordered in lightness, readable in grey and by colour-blind readers
     << "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')\n"
     << "set key top right opaque\n"
     << "plot " << quoted(data)
     << " using 1:2:3:4:5:6:7 with boxxyerror fs solid 1.0 noborder fc palette notitle";
  // Overlaid curves in contrasting greys: white lines with black points read on every colour.
  for (std::size_t i = 0; i < overlay.size(); ++i) {
    const std::string path = dir.file("overlay" + std::to_string(i) + ".dat");
    write_file_atomic(path, series_data(overlay[i]));
    gp << ", \\\n     " << quoted(path) << " using 1:2 " << style_clause(overlay[i].style)
       << (i % 2 ? " lc rgb 'black'" : " lc rgb 'white'") << " "
       << (overlay[i].label.empty() ? std::string("notitle") : "title " + quoted(overlay[i].label));
  }
  gp << "\n";
  render(dir, width, height, gp.str(), png_path);
}

}  // namespace gait
