#include "runtime/presentation/import_figures.hpp"

#include <cmath>
#include <cstdio>

#include "runtime/presentation/plot.hpp"

namespace gait {

namespace {
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
}

void write_import_figure(const StrideImport& im, const std::string& png) {
  const double shift = im.prosthetic.contralateral_heel_strike;
  Figure hip;
  char title[256];
  std::snprintf(title, sizeof title,
                "%s: hip height from the deeper leg (sound heel strike at %.1f %%, chains %.1f mm apart there); "
                "stride %.3f m, %.3f s",
                im.subject.code.c_str(), shift, im.double_support_mismatch * 1000, im.stride_length, im.stride_time);
  hip.title = title;
  hip.xlabel = "prosthetic gait cycle [% from prosthetic heel strike]";
  hip.ylabel = "height below / above ground [m]";
  Series p{"prosthetic chain depth", im.grid_phase, im.depth_prosthetic, "lines"};
  Series s{"sound chain depth", im.grid_phase, im.depth_sound, "lines"};
  Series raw{"hip height (deeper chain)", im.grid_phase, im.hip_height_raw, "lines"};
  Series smooth{"hip height, smoothed (record)", {}, {}, "points"};
  for (int i = 0; i < static_cast<int>(im.prosthetic.hip_y.size()); ++i)
    smooth.x.push_back(i), smooth.y.push_back(im.prosthetic.hip_y[i]);
  double lo = 1e9, hi = -1e9;
  for (double v : im.hip_height_raw) lo = std::min(lo, v), hi = std::max(hi, v);
  Series strike{"sound heel strike (estimated)", {shift, shift}, {lo - 0.03, hi + 0.01}, "lines"};
  hip.series = {p, s, raw, smooth, strike};
  hip.yrange = std::make_pair(lo - 0.03, hi + 0.01);
  hip.key = "bottom right";
  hip.height = 450;

  Figure angles;
  angles.title = im.subject.code + ": sagittal angles, both sides in the prosthetic cycle (knee " + im.subject.knee + ")";
  angles.xlabel = hip.xlabel;
  angles.ylabel = "angle [deg]";
  const auto curve = [&](const std::string& label, const std::vector<double>& v, double offset) {
    Series c{label, {}, {}, "lines"};
    for (int i = 0; i <= 100; ++i) {
      c.x.push_back(i);
      c.y.push_back(v[static_cast<std::size_t>(std::fmod(i - offset + 200.0, 100.0))] * kRadToDeg);
    }
    return c;
  };
  // The sound side's sample i is at i + shift % of the prosthetic cycle (rounded to the 1 % grid).
  const double sound_offset = std::round(shift);
  angles.series = {curve("prosthetic thigh", im.prosthetic.thigh, 0), curve("prosthetic knee", im.prosthetic.knee, 0),
                   curve("prosthetic ankle", im.prosthetic.ankle, 0), curve("sound thigh", im.sound.thigh, sound_offset),
                   curve("sound knee", im.sound.knee, sound_offset), curve("sound ankle", im.sound.ankle, sound_offset)};
  angles.key = "top left";
  angles.height = 450;
  write_png(std::vector<Figure>{hip, angles}, png);
}

}  // namespace gait
