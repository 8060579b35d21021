// The animation page (animation.html) of walk and prosthesis_sim: written by both apps, small and
// self-contained (no network), and drawn without a JavaScript error by a headless Chromium at two
// instants chosen by the URL fragment #t=SECONDS (two different screenshots: the figure moved).
// The writer itself refuses inconsistent frames, naming the file, and escapes its text.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "runtime/presentation/animation_page.hpp"
#include "tests/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

std::string quote(const std::string& s) { return "'" + s + "'"; }

// Runs a command in `dir` (stdout and stderr into `log` there); its exit status.
int run_in(const gait_test::TempDir& dir, const std::string& command, const std::string& log) {
  const std::string cmd = "cd " + quote(dir.str()) + " && " + command + " > " + quote(log) + " 2>&1";
  const int raw = std::system(cmd.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

int run_app(const std::string& app, const std::string& args, const gait_test::TempDir& dir) {
  return run_in(dir, quote(std::string(GAIT_BINARY_DIR) + "/apps/" + app) + " " + args, "app.log");
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool chromium_available() { return std::system("command -v chromium > /dev/null 2>&1") == 0; }

// Headless Chromium on `page` at time `t` (root needs --no-sandbox); a profile of its own in `dir`
// so parallel tests do not share one. `mode` is "--screenshot=<png>" or "--dump-dom".
int chromium(const gait_test::TempDir& dir, const std::string& page, double t, const std::string& mode,
             const std::string& log) {
  std::ostringstream url;
  url << "file://" << page << "#t=" << t;
  const std::string cmd = "chromium --headless=new --no-sandbox --disable-gpu --user-data-dir=" +
                          quote(dir.file("chromium_profile")) + " --window-size=1200,800 --virtual-time-budget=3000 " +
                          mode + " " + quote(url.str());
  return run_in(dir, cmd, log);
}

// The value of attribute `name` on <body> in a dumped DOM ("" if absent).
std::string body_attribute(const std::string& dom, const std::string& name) {
  std::smatch body;
  if (!std::regex_search(dom, body, std::regex("<body[^>]*>"))) return "";
  const std::string tag = body.str();
  std::smatch value;
  if (!std::regex_search(tag, value, std::regex(name + "=\"([^\"]*)\""))) return "";
  return value[1];
}

// The page `app` wrote into dir/out: there, small, with the page's parts and nothing from the network.
void expect_self_contained_page(const std::string& path) {
  ASSERT_TRUE(fs::exists(path)) << path;
  const std::string html = read_text(path);
  EXPECT_LT(html.size(), 2u << 20) << path << ": larger than 2 MB";
  EXPECT_FALSE(std::regex_search(html, std::regex("(src|href)\\s*=\\s*[\"']?\\s*(https?:)?//", std::regex::icase)))
      << path << " loads something from the network";
  EXPECT_EQ(html.find("http://"), std::string::npos) << path;
  EXPECT_EQ(html.find("https://"), std::string::npos) << path;
  for (const char* part : {"<canvas id=\"scene\"", "<canvas id=\"curves\"", "id=\"slider\"", "id=\"play\"", "id=\"errors\"",
                           "data-errors=\"0\"", "window.onerror", "var DATA = "})
    EXPECT_NE(html.find(part), std::string::npos) << path << " lacks " << part;
}

// Two instants in a headless browser: no error, drawn, at the time asked, and different pictures.
void expect_page_draws(const gait_test::TempDir& dir, const std::string& page) {
  if (!chromium_available()) GTEST_SKIP() << "chromium is not installed (scripts/install_deps.sh installs it): page not drawn";
  std::string shots[2];
  const double times[2] = {0.3, 0.9};
  for (int i = 0; i < 2; ++i) {
    std::ostringstream name;
    name << "shot_" << times[i] << ".png";
    const std::string png = dir.file(name.str()), dom = dir.file(name.str() + ".dom.html");
    EXPECT_EQ(chromium(dir, page, times[i], "--screenshot=" + quote(png), "chromium.log"), 0) << read_text(dir.file("chromium.log"));
    ASSERT_TRUE(fs::exists(png)) << png << "; chromium said: " << read_text(dir.file("chromium.log"));
    EXPECT_GT(fs::file_size(png), 10000u) << png << " looks empty";
    shots[i] = read_text(png);
    EXPECT_EQ(chromium(dir, page, times[i], "--dump-dom", dom), 0) << read_text(dom);
    const std::string html = read_text(dom);
    EXPECT_EQ(body_attribute(html, "data-ready"), "1") << page << "#t=" << times[i] << ": the first frame was not drawn";
    EXPECT_EQ(body_attribute(html, "data-errors"), "0") << page << "#t=" << times[i] << ": JavaScript errors:\n" << html;
    const std::string shown = body_attribute(html, "data-time");
    ASSERT_FALSE(shown.empty()) << "no data-time on <body>";
    EXPECT_NEAR(std::stod(shown), times[i], 1e-9) << "the fragment sets the time";
  }
  EXPECT_NE(shots[0], shots[1]) << "the screenshots at t = 0.3 s and 0.9 s are the same";
}

}  // namespace

TEST(AnimationPage, WalkWritesASelfContainedPageThatDraws) {
  const gait_test::TempDir dir("gait_animation_walk");
  ASSERT_EQ(run_app("walk", "--strides 2 --quiet --out out", dir), 0) << read_text(dir.file("app.log"));
  const std::string page = dir.file("out/animation.html");
  expect_self_contained_page(page);
  // The coupled model's figure: both legs and the trunk, a force arrow at each of the four contacts.
  const std::string html = read_text(page);
  for (const char* name : {"\"healthy\"", "\"prosthesis\"", "\"trunk\"", "\"knee1\"", "\"C_via_B\"", "\"knee2\""})
    EXPECT_NE(html.find(name), std::string::npos) << name;
  expect_page_draws(dir, page);
}

TEST(AnimationPage, ProsthesisSimWritesASelfContainedPageThatDraws) {
  const gait_test::TempDir dir("gait_animation_prosthesis");
  ASSERT_EQ(run_app("prosthesis_sim", "--cycles 2 --out out", dir), 0) << read_text(dir.file("app.log"));
  const std::string page = dir.file("out/animation.html");
  expect_self_contained_page(page);
  const std::string html = read_text(page);
  EXPECT_NE(html.find("\"prosthesis\""), std::string::npos);
  EXPECT_EQ(html.find("\"healthy\""), std::string::npos) << "the prosthesis alone has no healthy leg";
  expect_page_draws(dir, page);
}

TEST(AnimationPage, ABrokenPageReportsItsErrorsAndIsNotReady) {
  // The check the app pages pass must be able to fail: a page whose data script throws.
  const gait_test::TempDir dir("gait_animation_broken");
  gait::AnimationPage page;
  page.points = {"A", "B"};
  page.groups = {{"link", "#000000"}};
  page.segments = {{0, 1, 0}};
  page.t = {0.0, 1.0};
  page.xy = {{0, 0, 1, 0}, {0, 0.5, 1, 0.5}};
  const std::string path = dir.file("animation.html");
  gait::write_animation_page(page, path);
  std::string html = read_text(path);
  const std::size_t data = html.find("var DATA = ");
  ASSERT_NE(data, std::string::npos);
  html.insert(data + 11, "missing_variable + ");
  std::ofstream(path) << html;
  if (!chromium_available()) GTEST_SKIP() << "chromium is not installed (scripts/install_deps.sh installs it)";
  const std::string dom = dir.file("dom.html");
  EXPECT_EQ(chromium(dir, path, 0.5, "--dump-dom", dom), 0);
  const std::string out = read_text(dom);
  EXPECT_EQ(body_attribute(out, "data-ready"), "0");
  EXPECT_NE(body_attribute(out, "data-errors"), "0");
  EXPECT_NE(out.find("missing_variable is not defined"), std::string::npos) << "the message is in #errors:\n" << out;
}

TEST(AnimationPage, WriterRefusesInconsistentFramesNamingTheFile) {
  const gait_test::TempDir dir("gait_animation_writer");
  gait::AnimationPage page;
  page.points = {"A", "B"};
  page.groups = {{"link", "#000000"}};
  page.segments = {{0, 1, 0}};
  page.t = {0.0, 0.01};
  page.xy = {{0, 0, 1, 0}, {0, 0, 1}};  // the second frame lacks a coordinate
  const std::string path = dir.file("animation.html");
  try {
    gait::write_animation_page(page, path);
    FAIL() << "an inconsistent frame was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("frame 1"), std::string::npos) << e.what();
  }
  page.xy[1].push_back(0);
  page.t[1] = 0.0;  // not increasing
  EXPECT_THROW(gait::write_animation_page(page, path), std::invalid_argument);
  EXPECT_TRUE(dir.names().empty()) << "nothing written on refusal";
}

TEST(AnimationPage, TextIsEscapedAndTheScriptCannotBeClosedByData) {
  const gait_test::TempDir dir("gait_animation_escape");
  gait::AnimationPage page;
  page.title = "a <b> & c";
  page.points = {"</script><script>alert(1)</script>", "B"};
  page.groups = {{"</script>", "#000000"}};
  page.segments = {{0, 1, 0}};
  page.t = {0.0, 0.01};
  page.xy = {{0, 0, 1, 0}, {0, 0.1, 1, 0.1}};
  page.curves = {{"angle", {1.0, 2.0}}};
  const std::string path = dir.file("animation.html");
  gait::write_animation_page(page, path);
  const std::string html = read_text(path);
  EXPECT_NE(html.find("<h1>a &lt;b&gt; &amp; c</h1>"), std::string::npos);
  EXPECT_EQ(html.find("alert(1)</script>"), std::string::npos) << "data closed the script element";
  EXPECT_EQ(dir.names().size(), 1u) << "only the page, no temporary file";
}
