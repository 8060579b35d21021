#include "runtime/presentation/animation_page.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "runtime/support/atomic_file.hpp"
#include "runtime/presentation/stick_figure.hpp"

namespace gait {

namespace {

constexpr double kDeg = 180.0 / M_PI;

// The limbs in the colours of walk's snapshots.png (gnuplot's first three: purple, green, blue).
const std::map<std::string, std::string> kLimbColours = {
    {"healthy", "#9400d3"}, {"prosthesis", "#009e73"}, {"trunk", "#56b4e9"}};

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// Rounded to what the page can show (0.1 mm, 0.1 N, 0.01 deg): nlohmann writes the shortest
// decimal that reads back, so the rounding is what keeps the file small.
double rounded(double v, double step) { return std::round(v / step) * step; }

std::string html_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// JSON as a script literal: "</" would end the <script> element inside a string.
std::string script_literal(const nlohmann::json& j) {
  std::string s = j.dump();
  for (std::size_t i = 0; (i = s.find("</", i)) != std::string::npos; i += 3) s.replace(i, 2, "<\\/");
  return s;
}

void check_page(const AnimationPage& page, const std::string& path) {
  auto fail = [&](const std::string& what) { throw std::invalid_argument(path + ": animation page: " + what); };
  const std::size_t frames = page.t.size(), np = page.points.size();
  if (frames == 0) fail("no frames");
  if (page.xy.size() != frames) fail("positions for " + std::to_string(page.xy.size()) + " frames, times for " + std::to_string(frames));
  for (std::size_t f = 0; f < frames; ++f) {
    if (!std::isfinite(page.t[f]) || (f && !(page.t[f] > page.t[f - 1])))
      fail("frame times must be finite and increasing (frame " + std::to_string(f) + ")");
    if (page.xy[f].size() != 2 * np) fail("frame " + std::to_string(f) + " has " + std::to_string(page.xy[f].size()) +
                                          " coordinates for " + std::to_string(np) + " points");
    if (!all_finite(page.xy[f])) fail("non-finite position in frame " + std::to_string(f));
  }
  for (const AnimationSegment& s : page.segments) {
    if (s.from < 0 || s.to < 0 || s.from >= static_cast<int>(np) || s.to >= static_cast<int>(np)) fail("segment point out of range");
    if (s.group < 0 || s.group >= static_cast<int>(page.groups.size())) fail("segment group out of range");
  }
  for (const AnimationForce& f : page.forces) {
    if (f.point < 0 || f.point >= static_cast<int>(np)) fail("force point out of range");
    if (f.x.size() != frames || f.y.size() != frames) fail("force at '" + page.points[f.point] + "' is not one per frame");
    if (!all_finite(f.x) || !all_finite(f.y)) fail("non-finite force at '" + page.points[f.point] + "'");
  }
  for (const AnimationCurve& c : page.curves) {
    if (c.value.size() != frames) fail("curve '" + c.name + "' is not one value per frame");
    if (!all_finite(c.value)) fail("non-finite value in curve '" + c.name + "'");
  }
}

nlohmann::json page_data(const AnimationPage& page) {
  nlohmann::json d;
  nlohmann::json groups = nlohmann::json::array(), segments = nlohmann::json::array();
  for (const AnimationGroup& g : page.groups) groups.push_back({{"name", g.name}, {"colour", g.colour}});
  for (const AnimationSegment& s : page.segments) segments.push_back({s.from, s.to, s.group});
  d["points"] = page.points;
  d["groups"] = groups;
  d["segments"] = segments;
  nlohmann::json t = nlohmann::json::array(), xy = nlohmann::json::array();
  for (std::size_t f = 0; f < page.t.size(); ++f) {
    t.push_back(rounded(page.t[f], 1e-4));
    nlohmann::json frame = nlohmann::json::array();
    for (double v : page.xy[f]) frame.push_back(rounded(v, 1e-4));
    xy.push_back(frame);
  }
  d["t"] = t;
  d["xy"] = xy;
  nlohmann::json forces = nlohmann::json::array();
  for (const AnimationForce& f : page.forces) {
    nlohmann::json fx = nlohmann::json::array(), fy = nlohmann::json::array();
    for (std::size_t i = 0; i < f.x.size(); ++i) fx.push_back(rounded(f.x[i], 0.1)), fy.push_back(rounded(f.y[i], 0.1));
    forces.push_back({{"point", f.point}, {"x", fx}, {"y", fy}});
  }
  d["forces"] = forces;
  nlohmann::json curves = nlohmann::json::array();
  for (const AnimationCurve& c : page.curves) {
    nlohmann::json v = nlohmann::json::array();
    for (double x : c.value) v.push_back(rounded(x, 0.01));
    curves.push_back({{"name", c.name}, {"v", v}});
  }
  d["curves"] = curves;
  d["curveLabel"] = page.curve_label;
  return d;
}

// The page's style and the script that draws it (inline: the file needs no network).
const char* const kStyle = R"(
body { font-family: sans-serif; margin: 12px 20px; color: #222; }
h1 { font-size: 18px; margin: 0 0 2px 0; }
p.note { font-size: 12px; color: #555; margin: 0 0 6px 0; }
canvas { display: block; border: 1px solid #ccc; background: #fff; }
#controls { margin: 6px 0; display: flex; align-items: center; gap: 10px; font-size: 14px; }
#controls input[type=range] { flex: 1; }
#time { font-family: monospace; min-width: 11em; }
#legend { font-size: 12px; margin: 2px 0 6px 0; }
#legend span.key { display: inline-block; width: 18px; height: 3px; vertical-align: middle; margin: 0 4px 0 12px; }
)";

// Records every error in the DOM (for headless checks): defined before the data and the drawing,
// so that a syntax error in either is caught too.
const char* const kErrorScript = R"(
var pageErrors = 0;
function reportError(message) {
  pageErrors += 1;
  document.body.setAttribute('data-errors', String(pageErrors));
  var box = document.getElementById('errors');
  box.textContent += message + '\n';
}
window.onerror = function (message, source, line, column) {
  reportError(String(message) + ' (line ' + line + ', column ' + column + ')');
};
)";

const char* const kDrawScript = R"(
(function () {
  var D = DATA, nFrames = D.t.length, t0 = D.t[0], t1 = D.t[nFrames - 1];
  var curveColours = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2', '#17becf'];
  var forceColour = '#d7191c';
  var scene = document.getElementById('scene'), plot = document.getElementById('curves');
  var slider = document.getElementById('slider'), playButton = document.getElementById('play');
  var speedSelect = document.getElementById('speed'), timeLabel = document.getElementById('time');
  var time = t0, playing = true, lastClock = null;

  // The view: equal aspect, the height fixed by the motion's extent, the camera following a 1 s
  // moving average of the figure's mean x (the figure moves over the ground, not the ground).
  var ymin = 0, ymax = 0;
  var meanX = new Array(nFrames);
  for (var f = 0; f < nFrames; ++f) {
    var sum = 0, xy = D.xy[f];
    for (var i = 0; i < xy.length; i += 2) {
      sum += xy[i];
      ymin = Math.min(ymin, xy[i + 1]);
      ymax = Math.max(ymax, xy[i + 1]);
    }
    meanX[f] = sum / (xy.length / 2);
  }
  ymin -= 0.12; ymax += 0.12;
  var cameraX = new Array(nFrames), lo = 0, hi = 0, windowSum = 0;
  for (var f = 0; f < nFrames; ++f) {
    while (hi < nFrames && D.t[hi] <= D.t[f] + 0.5) windowSum += meanX[hi++];
    while (D.t[lo] < D.t[f] - 0.5) windowSum -= meanX[lo++];
    cameraX[f] = windowSum / (hi - lo);
  }
  var maxForce = 0;
  D.forces.forEach(function (F) {
    for (var f = 0; f < nFrames; ++f) maxForce = Math.max(maxForce, Math.hypot(F.x[f], F.y[f]));
  });
  // The largest force is drawn 0.4 m long; the key shows a round force at the same scale.
  var metresPerNewton = maxForce > 0 ? 0.4 / maxForce : 0;
  var keyForce = maxForce > 0 ? Math.pow(10, Math.floor(Math.log10(maxForce))) : 0;
  if (keyForce * 5 <= maxForce) keyForce *= 5; else if (keyForce * 2 <= maxForce) keyForce *= 2;

  // The frame before time t and the fraction of the way to the next.
  function frameAt(t) {
    var a = 0, b = nFrames - 1;
    if (t <= t0) return [0, 0];
    if (t >= t1) return [nFrames - 1, 0];
    while (b - a > 1) {
      var m = (a + b) >> 1;
      if (D.t[m] <= t) a = m; else b = m;
    }
    return [a, (t - D.t[a]) / (D.t[b] - D.t[a])];
  }
  function lerp(series, at) {
    var i = at[0], s = at[1];
    return s > 0 ? series[i] + s * (series[i + 1] - series[i]) : series[i];
  }
  function positionAt(at, k) {
    var i = at[0], s = at[1], a = D.xy[i][k];
    return s > 0 ? a + s * (D.xy[i + 1][k] - a) : a;
  }

  function fitCanvas(canvas, cssHeight) {
    var width = Math.max(400, Math.min(1100, window.innerWidth - 44)), ratio = window.devicePixelRatio || 1;
    canvas.style.width = width + 'px';
    canvas.style.height = cssHeight + 'px';
    canvas.width = Math.round(width * ratio);
    canvas.height = Math.round(cssHeight * ratio);
    var g = canvas.getContext('2d');
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    return { g: g, w: width, h: cssHeight };
  }

  function arrow(g, x, y, dx, dy) {
    var length = Math.hypot(dx, dy);
    if (length < 1) return;
    var head = Math.min(9, 0.4 * length), ux = dx / length, uy = dy / length;
    g.beginPath();
    g.moveTo(x, y);
    g.lineTo(x + dx, y + dy);
    g.stroke();
    g.beginPath();
    g.moveTo(x + dx, y + dy);
    g.lineTo(x + dx - head * (ux - 0.45 * uy), y + dy - head * (uy + 0.45 * ux));
    g.lineTo(x + dx - head * (ux + 0.45 * uy), y + dy - head * (uy - 0.45 * ux));
    g.closePath();
    g.fill();
  }

  function drawScene(at) {
    var c = fitCanvas(scene, 380), g = c.g;
    var scale = (c.h - 30) / (ymax - ymin), cx = lerp(cameraX, at);
    function X(x) { return c.w / 2 + (x - cx) * scale; }
    function Y(y) { return 10 + (ymax - y) * scale; }
    g.clearRect(0, 0, c.w, c.h);
    // The ground, y = 0, with a tick every 0.5 m so the progression shows.
    g.strokeStyle = '#444'; g.lineWidth = 1.5;
    g.beginPath(); g.moveTo(0, Y(0)); g.lineTo(c.w, Y(0)); g.stroke();
    g.fillStyle = '#444'; g.font = '11px sans-serif'; g.textAlign = 'center'; g.lineWidth = 1;
    var halfWidth = c.w / 2 / scale;
    for (var m = Math.ceil((cx - halfWidth) / 0.5) * 0.5; m <= cx + halfWidth; m += 0.5) {
      g.beginPath(); g.moveTo(X(m), Y(0)); g.lineTo(X(m), Y(0) + 6); g.stroke();
      if (X(m) > 24 && X(m) < c.w - 24) g.fillText(m.toFixed(1) + ' m', X(m), Y(0) + 18);
    }
    // The segments, by group, and the points.
    g.lineCap = 'round'; g.lineWidth = 3;
    D.segments.forEach(function (s) {
      g.strokeStyle = D.groups[s[2]].colour;
      g.beginPath();
      g.moveTo(X(positionAt(at, 2 * s[0])), Y(positionAt(at, 2 * s[0] + 1)));
      g.lineTo(X(positionAt(at, 2 * s[1])), Y(positionAt(at, 2 * s[1] + 1)));
      g.stroke();
    });
    g.fillStyle = '#222';
    for (var p = 0; p < D.points.length; ++p) {
      g.beginPath();
      g.arc(X(positionAt(at, 2 * p)), Y(positionAt(at, 2 * p + 1)), 2.5, 0, 2 * Math.PI);
      g.fill();
    }
    // The ground reaction forces, from the contact points.
    g.strokeStyle = forceColour; g.fillStyle = forceColour; g.lineWidth = 2;
    D.forces.forEach(function (F) {
      var x = X(positionAt(at, 2 * F.point)), y = Y(positionAt(at, 2 * F.point + 1));
      arrow(g, x, y, lerp(F.x, at) * metresPerNewton * scale, -lerp(F.y, at) * metresPerNewton * scale);
    });
    if (keyForce > 0) {
      var x0 = c.w - 20 - keyForce * metresPerNewton * scale, y0 = 24;
      arrow(g, x0, y0, keyForce * metresPerNewton * scale, 0);
      g.fillStyle = forceColour; g.textAlign = 'right';
      g.fillText('ground reaction force, ' + keyForce + ' N', x0 - 6, y0 + 4);
    }
  }

  function niceStep(range, count) {
    var raw = range / count, p = Math.pow(10, Math.floor(Math.log10(raw))), r = raw / p;
    return (r < 1.5 ? 1 : r < 3.5 ? 2 : r < 7.5 ? 5 : 10) * p;
  }

  function drawCurves(at) {
    var c = fitCanvas(plot, 210), g = c.g;
    g.clearRect(0, 0, c.w, c.h);
    if (!D.curves.length) return;
    var vmin = Infinity, vmax = -Infinity;
    D.curves.forEach(function (C) { C.v.forEach(function (v) { vmin = Math.min(vmin, v); vmax = Math.max(vmax, v); }); });
    if (vmax - vmin < 1e-9) { vmin -= 1; vmax += 1; }
    var left = 52, right = 150, top = 10, bottom = 34, w = c.w - left - right, h = c.h - top - bottom;
    function X(t) { return left + (t - t0) / Math.max(t1 - t0, 1e-9) * w; }
    function Y(v) { return top + (vmax - v) / (vmax - vmin) * h; }
    g.strokeStyle = '#ddd'; g.fillStyle = '#444'; g.font = '11px sans-serif'; g.lineWidth = 1;
    var step = niceStep(vmax - vmin, 5);
    g.textAlign = 'right';
    for (var v = Math.ceil(vmin / step) * step; v <= vmax; v += step) {
      g.beginPath(); g.moveTo(left, Y(v)); g.lineTo(left + w, Y(v)); g.stroke();
      g.fillText(String(Math.round(v * 100) / 100), left - 4, Y(v) + 4);
    }
    var tstep = niceStep(t1 - t0, 8);
    g.textAlign = 'center';
    for (var t = Math.ceil(t0 / tstep) * tstep; t <= t1 + 1e-9; t += tstep) {
      g.beginPath(); g.moveTo(X(t), top); g.lineTo(X(t), top + h); g.stroke();
      g.fillText(String(Math.round(t * 1000) / 1000), X(t), top + h + 14);
    }
    g.fillText('time [s]', left + w / 2, top + h + 28);
    g.save(); g.translate(12, top + h / 2); g.rotate(-Math.PI / 2); g.fillText(D.curveLabel, 0, 0); g.restore();
    g.strokeStyle = '#888'; g.strokeRect(left, top, w, h);
    g.lineWidth = 1.5; g.textAlign = 'left';
    D.curves.forEach(function (C, k) {
      var colour = curveColours[k % curveColours.length];
      g.strokeStyle = colour;
      g.beginPath();
      for (var f = 0; f < nFrames; ++f) {
        if (f) g.lineTo(X(D.t[f]), Y(C.v[f])); else g.moveTo(X(D.t[f]), Y(C.v[f]));
      }
      g.stroke();
      g.fillStyle = colour;
      g.fillText(C.name + ': ' + lerp(C.v, at).toFixed(1), left + w + 12, top + 12 + 15 * k);
    });
    // The cursor at the current time.
    g.strokeStyle = '#000'; g.lineWidth = 1.5;
    g.beginPath(); g.moveTo(X(time), top); g.lineTo(X(time), top + h); g.stroke();
  }

  function draw() {
    try {
      var at = frameAt(time);
      drawScene(at);
      drawCurves(at);
      slider.value = String(time);
      timeLabel.textContent = 't = ' + time.toFixed(3) + ' s';
      playButton.textContent = playing ? 'Pause' : 'Play';
      document.body.setAttribute('data-time', time.toFixed(4));
      document.body.setAttribute('data-ready', '1');
    } catch (e) {
      reportError('draw: ' + (e && e.stack ? e.stack : String(e)));
    }
  }

  function tick(clock) {
    if (!playing) { lastClock = null; return; }
    if (lastClock !== null) {
      time += (clock - lastClock) / 1000 * Number(speedSelect.value);
      if (time > t1) time = t0 + (time - t1) % Math.max(t1 - t0, 1e-9);
    }
    lastClock = clock;
    draw();
    window.requestAnimationFrame(tick);
  }
  function setPlaying(on) {
    if (on === playing) return;
    playing = on;
    draw();
    if (playing) window.requestAnimationFrame(tick);
  }
  // #t=SECONDS shows that instant, paused.
  function applyFragment() {
    var m = /(?:^#|&)t=([-+0-9.eE]+)/.exec(window.location.hash);
    if (!m || !isFinite(parseFloat(m[1]))) return false;
    time = Math.min(t1, Math.max(t0, parseFloat(m[1])));
    playing = false;
    draw();
    return true;
  }

  slider.min = String(t0); slider.max = String(t1); slider.step = 'any';
  slider.addEventListener('input', function () { time = Number(slider.value); playing = false; draw(); });
  playButton.addEventListener('click', function () { setPlaying(!playing); });
  document.addEventListener('keydown', function (e) {
    if (e.code === 'Space' && e.target.tagName !== 'SELECT') { e.preventDefault(); setPlaying(!playing); }
  });
  window.addEventListener('hashchange', applyFragment);
  window.addEventListener('resize', draw);
  var legend = document.getElementById('legend');
  function keyEntry(name, colour) {
    var key = document.createElement('span');
    key.className = 'key';
    key.style.background = colour;
    legend.appendChild(key);
    legend.appendChild(document.createTextNode(name));
  }
  D.groups.forEach(function (group) { keyEntry(group.name, group.colour); });
  if (D.forces.length) keyEntry('ground reaction force', forceColour);
  if (!applyFragment()) {
    draw();
    window.requestAnimationFrame(tick);
  }
})();
)";

}  // namespace

AnimationPage trajectory_animation(const MultibodySystem& system, const Trajectory& tr, const std::string& title,
                                   const std::string& note) {
  const StickFigure figure(system);
  AnimationPage page;
  page.title = title;
  page.note = note;
  page.points = figure.points();
  for (const StickLimb& limb : figure.limbs()) {
    const auto colour = kLimbColours.find(limb.name);
    page.groups.push_back({limb.name, colour == kLimbColours.end() ? "#555555" : colour->second});
    for (const auto& [a, b] : limb.segments) page.segments.push_back({a, b, static_cast<int>(page.groups.size()) - 1});
  }
  const std::vector<ContactColumns> contacts = contact_columns(figure, tr);
  for (const ContactColumns& c : contacts) page.forces.push_back({figure.point(c.point), {}, {}});
  std::vector<int> joints;
  for (const std::string& j : system.joint_names()) {
    joints.push_back(tr.column(j));
    page.curves.push_back({j, {}});
  }

  // The first row at or after each frame time t_first + i / rate (the rows are the simulator's
  // output times and events; the rows between two frames are left out).
  if (tr.rows.empty()) return page;
  Kinematics k = system.make_workspace();
  const double t_first = tr.rows.front()[0];
  double next = t_first;  // s, the next frame's time
  for (const auto& row : tr.rows) {
    if (row[0] < next - 1e-9) continue;
    system.point_positions(&row[1], k);
    std::vector<double> xy = figure.positions(k);
    std::vector<double> fx, fy, angles;
    for (const ContactColumns& c : contacts) fx.push_back(row[c.friction]), fy.push_back(row[c.normal]);
    for (int j : joints) angles.push_back(row[j] * kDeg);
    // A run that ended in a non-finite state (an overflowing force, say) shows up to its last finite row.
    if (!all_finite(xy) || !all_finite(fx) || !all_finite(fy) || !all_finite(angles)) break;
    page.t.push_back(row[0]);
    page.xy.push_back(std::move(xy));
    for (std::size_t c = 0; c < contacts.size(); ++c) page.forces[c].x.push_back(fx[c]), page.forces[c].y.push_back(fy[c]);
    for (std::size_t j = 0; j < joints.size(); ++j) page.curves[j].value.push_back(angles[j]);
    next = t_first + (std::floor((row[0] - t_first) * kAnimationFrameRate + 1e-6) + 1) / kAnimationFrameRate;
  }
  return page;
}

namespace {

// The x of a frame's points' centroid.
double centroid_x(const std::vector<double>& xy) {
  double sum = 0;
  for (std::size_t i = 0; i < xy.size(); i += 2) sum += xy[i];
  return sum / static_cast<double>(xy.size() / 2);
}

// Appends `page`'s figure, named `name`, to `merged` for frames [0, frames), moved into a frame
// travelling at the page's mean speed and placed at x = offset.
void append_side(AnimationPage& merged, const std::string& name, const AnimationPage& page, std::size_t frames, double offset) {
  const int first_point = static_cast<int>(merged.points.size()), first_group = static_cast<int>(merged.groups.size());
  for (const std::string& p : page.points) merged.points.push_back(name + " " + p);
  for (const AnimationGroup& g : page.groups) merged.groups.push_back({name + ": " + g.name, g.colour});
  for (const AnimationSegment& s : page.segments) merged.segments.push_back({s.from + first_point, s.to + first_point, s.group + first_group});
  const double x0 = centroid_x(page.xy.front()), x1 = centroid_x(page.xy[frames - 1]);
  const double speed = frames > 1 ? (x1 - x0) / (page.t[frames - 1] - page.t.front()) : 0;
  for (std::size_t f = 0; f < frames; ++f) {
    const double shift = offset - x0 - speed * (page.t[f] - page.t.front());
    for (std::size_t i = 0; i < page.xy[f].size(); ++i) merged.xy[f].push_back(page.xy[f][i] + (i % 2 == 0 ? shift : 0.0));
  }
  for (const AnimationForce& force : page.forces)
    merged.forces.push_back({force.point + first_point, {force.x.begin(), force.x.begin() + static_cast<long>(frames)},
                             {force.y.begin(), force.y.begin() + static_cast<long>(frames)}});
  for (const AnimationCurve& c : page.curves)
    merged.curves.push_back({name + ": " + c.name, {c.value.begin(), c.value.begin() + static_cast<long>(frames)}});
}

}  // namespace

AnimationPage side_by_side(const std::vector<std::pair<std::string, AnimationPage>>& pages, double spacing,
                           const std::string& title, const std::string& note) {
  if (pages.empty()) throw std::invalid_argument("side_by_side: no pages");
  std::size_t frames = pages.front().second.t.size();
  for (const auto& p : pages) frames = std::min(frames, p.second.t.size());
  if (frames == 0) throw std::invalid_argument("side_by_side: a page has no frames");
  AnimationPage merged;
  merged.title = title;
  merged.note = note;
  merged.curve_label = pages.front().second.curve_label;
  merged.t.assign(pages.front().second.t.begin(), pages.front().second.t.begin() + static_cast<long>(frames));
  merged.xy.resize(frames);
  for (std::size_t i = 0; i < pages.size(); ++i)
    append_side(merged, pages[i].first, pages[i].second, frames, spacing * static_cast<double>(i));
  return merged;
}

void write_animation_page(const AnimationPage& page, const std::string& path) {
  check_page(page, path);
  AtomicFile file(path);
  std::ostream& os = file.stream();
  os << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escaped(page.title)
     << "</title>\n<style>" << kStyle << "</style>\n</head>\n"
     << "<body data-ready=\"0\" data-errors=\"0\">\n"
     << "<h1>" << html_escaped(page.title) << "</h1>\n<p class=\"note\">" << html_escaped(page.note) << "</p>\n"
     << "<canvas id=\"scene\"></canvas>\n"
     << "<div id=\"controls\"><button id=\"play\" type=\"button\">Pause</button>"
        "<input id=\"slider\" type=\"range\" aria-label=\"time\"><span id=\"time\"></span>"
        "<label>speed <select id=\"speed\"><option value=\"0.1\">0.1x</option><option value=\"0.25\">0.25x</option>"
        "<option value=\"0.5\">0.5x</option><option value=\"1\" selected>1x (real time)</option></select></label></div>\n"
     << "<div id=\"legend\"></div>\n<canvas id=\"curves\"></canvas>\n<pre id=\"errors\" hidden></pre>\n"
     << "<script>" << kErrorScript << "</script>\n"
     << "<script>\nvar DATA = " << script_literal(page_data(page)) << ";\n</script>\n"
     << "<script>" << kDrawScript << "</script>\n</body>\n</html>\n";
  file.commit();
}

}  // namespace gait
