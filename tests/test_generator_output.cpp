// The generator's output as files:
//   (a) the copies checked in under generated/ are what the generator emits now (stale check);
//   (b) the output is deterministic: two runs (two processes, or twice in one process, or with
//       other models before it) give byte-identical files, folded kernels included;
//   (c) a malformed description ends with DescriptionError "<file>:<line>: <problem>", and the
//       gaitgen binary then exits non-zero, names file and line on stderr and writes nothing
//       (earlier outputs untouched, no temporary files left), even when good models precede it.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/temp_dir.hpp"
#include "derivation.hpp"
#include "description.hpp"
#include "emit_cpp.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kSource = GAIT_SOURCE_DIR;
const std::string kGaitgen = std::string(GAIT_BINARY_DIR) + "/generator/gaitgen";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

// A fresh folder per test (tests/temp_dir.hpp), named after this suite.
struct TempDir : gait_test::TempDir {
  TempDir() : gait_test::TempDir("gaitgen_test") {}
};

// name -> content of every regular file in a folder.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) files[e.path().filename().string()] = read(e.path());
  return files;
}

struct ProcessResult {
  int status = -1;
  std::string out, err;
};

std::string quote(const std::string& s) { return "'" + s + "'"; }

ProcessResult run_gaitgen(const std::vector<std::string>& args, const TempDir& scratch) {
  std::string cmd = quote(kGaitgen);
  for (const auto& a : args) cmd += " " + quote(a);
  const fs::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  cmd += " > " + quote(out.string()) + " 2> " + quote(err.string());
  const int raw = std::system(cmd.c_str());
  ProcessResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read(out);
  r.err = read(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

// The model list the build (and `regen`) passes to gaitgen: GAIT_MODELS in generator/CMakeLists.txt.
std::vector<std::string> build_models() {
  const std::string cmake = read(kSource + "/generator/CMakeLists.txt");
  std::smatch m;
  std::vector<std::string> models;
  if (std::regex_search(cmake, m, std::regex(R"(set\(GAIT_MODELS\s+([^)]*?)\s+CACHE)"))) {
    std::istringstream words(m[1].str());
    for (std::string w; words >> w;) models.push_back(w);
  }
  return models;
}

std::vector<std::string> model_files() {
  std::vector<std::string> files;
  for (const auto& m : build_models()) files.push_back(kSource + "/models/" + m + ".yaml");
  return files;
}

// The library route: what gaitgen's main does, in this process.
void generate_in_process(const std::vector<std::string>& files, const fs::path& out,
                         const gaitgen::EmitOptions& options = {}) {
  std::vector<gaitgen::Derived> models;
  for (const auto& f : files) models.push_back(gaitgen::derive(gaitgen::load_description(f)));
  fs::create_directories(out);
  std::vector<std::string> names;
  for (const auto& m : models) names.push_back(gaitgen::emit_model(m, out.string(), options).model);
  gaitgen::emit_shared(names, out.string());
}

void expect_same_files(const std::map<std::string, std::string>& a, const std::map<std::string, std::string>& b,
                       const std::string& what) {
  for (const auto& [name, text] : a) {
    auto it = b.find(name);
    if (it == b.end()) ADD_FAILURE() << what << ": " << name << " only in the first run";
    else EXPECT_TRUE(it->second == text) << what << ": " << name << " differs between runs";
  }
  for (const auto& [name, text] : b)
    if (!a.count(name)) ADD_FAILURE() << what << ": " << name << " only in the second run";
}

// ------------------------------------------------------------------------------------------------
// (a) stale check
TEST(GeneratedSources, CheckedInCopiesAreUpToDate) {
  const std::vector<std::string> files = model_files();
  ASSERT_GE(files.size(), 4u) << "could not read GAIT_MODELS from generator/CMakeLists.txt";
  TempDir tmp;
  const fs::path out = tmp / "generated";
  std::vector<std::string> args = {"-q", "--out", out.string()};
  args.insert(args.end(), files.begin(), files.end());
  const ProcessResult r = run_gaitgen(args, tmp);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto fresh = snapshot(out);
  const auto checked_in = snapshot(kSource + "/generated");
  const std::string fix = "; run `cmake --build build --target regen` and commit generated/";
  for (const auto& [name, text] : fresh) {
    auto it = checked_in.find(name);
    if (it == checked_in.end())
      ADD_FAILURE() << "generated/" << name << " is missing" << fix;
    else if (it->second != text)
      ADD_FAILURE() << "generated/" << name << " is stale (the generator now emits different code)" << fix;
  }
  for (const auto& [name, text] : checked_in)
    if (!fresh.count(name)) ADD_FAILURE() << "generated/" << name << " is no longer generated (remove it)" << fix;
}

// The build compiles the kernels it generated itself; they must be the checked-in ones too.
TEST(GeneratedSources, BuildCopyMatchesCheckedInCopy) {
  const auto build = snapshot(GAIT_GENERATED_DIR);
  const auto checked_in = snapshot(kSource + "/generated");
  for (const auto& [name, text] : build) {
    auto it = checked_in.find(name);
    EXPECT_TRUE(it != checked_in.end() && it->second == text)
        << name << ": build/generated and generated/ differ; run `cmake --build build --target regen`";
  }
}

// bench_mujoco's independent check (ctest MuJoCo.AgreesWithTheGeneratedKernels) reads the
// committed MJCF, so it must be what write_mjcf writes from today's descriptions.
TEST(GeneratedSources, CommittedMjcfIsWhatWriteMjcfWrites) {
  TempDir scratch;
  const fs::path fresh = scratch / "coupled.mjcf.xml";
  const std::string cmd = quote(std::string(GAIT_BINARY_DIR) + "/apps/write_mjcf") + " --out " + quote(fresh.string()) +
                          " > /dev/null 2> " + quote((scratch / "stderr.txt").string());
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read(scratch / "stderr.txt");
  EXPECT_TRUE(read(fresh) == read(kSource + "/models/coupled.mjcf.xml"))
      << "models/coupled.mjcf.xml is stale: run build/apps/write_mjcf --out models/coupled.mjcf.xml (then bench_mujoco --check)";
}

TEST(GeneratedSources, EveryFileCarriesTheGeneratedBanner) {
  for (const auto& [name, text] : snapshot(kSource + "/generated")) {
    EXPECT_EQ(text.rfind("// ====", 0), 0u) << name;
    EXPECT_NE(text.find("GENERATED FILE - DO NOT EDIT"), std::string::npos) << name;
    EXPECT_NE(text.find("cmake --build build --target regen"), std::string::npos) << name;
  }
  for (const auto& m : build_models()) {
    const std::string text = read(kSource + "/generated/" + m + ".cpp");
    EXPECT_NE(text.find("from models/" + m + ".yaml"), std::string::npos) << m;
    EXPECT_NE(text.find("Operations: "), std::string::npos) << m;
  }
}

// ------------------------------------------------------------------------------------------------
// (b) determinism
TEST(GeneratorDeterminism, TwoProcessesGiveByteIdenticalFiles) {
  const std::vector<std::string> files = model_files();
  TempDir tmp;
  std::map<std::string, std::string> runs[2];
  for (int k = 0; k < 2; ++k) {
    const fs::path out = tmp / ("run" + std::to_string(k));
    std::vector<std::string> args = {"-q", "--out", out.string()};
    args.insert(args.end(), files.begin(), files.end());
    const ProcessResult r = run_gaitgen(args, tmp);
    ASSERT_EQ(r.status, 0) << r.err;
    runs[k] = snapshot(out);
  }
  ASSERT_FALSE(runs[0].empty());
  expect_same_files(runs[0], runs[1], "two gaitgen processes");
}

TEST(GeneratorDeterminism, FoldedKernelsAreDeterministicToo) {
  TempDir tmp;
  std::map<std::string, std::string> runs[2];
  for (int k = 0; k < 2; ++k) {
    const fs::path out = tmp / ("run" + std::to_string(k));
    const ProcessResult r = run_gaitgen({"-q", "--fold-parameters", "--name-suffix", "_folded", "--out", out.string(),
                               kSource + "/models/prosthesis.yaml", kSource + "/models/coupled.yaml"},
                              tmp);
    ASSERT_EQ(r.status, 0) << r.err;
    runs[k] = snapshot(out);
  }
  expect_same_files(runs[0], runs[1], "two folded gaitgen runs");
}

// In one process the symbol serial numbers and addresses differ between runs; the output must not.
TEST(GeneratorDeterminism, InProcessRunsMatchEachOtherAndTheBinary) {
  const std::vector<std::string> files = model_files();
  TempDir tmp;
  generate_in_process(files, tmp / "a");
  generate_in_process(files, tmp / "b");
  const auto a = snapshot(tmp / "a"), b = snapshot(tmp / "b");
  expect_same_files(a, b, "two in-process runs");
  std::vector<std::string> args = {"-q", "--out", (tmp / "bin").string()};
  args.insert(args.end(), files.begin(), files.end());
  ASSERT_EQ(run_gaitgen(args, tmp).status, 0);
  expect_same_files(a, snapshot(tmp / "bin"), "in-process vs gaitgen binary");
}

// A model's files do not depend on which other models are generated in the same run.
TEST(GeneratorDeterminism, ModelOutputIndependentOfTheOtherModelsInTheRun) {
  TempDir tmp;
  generate_in_process({kSource + "/models/coupled.yaml"}, tmp / "alone");
  generate_in_process({kSource + "/models/healthy.yaml", kSource + "/models/double_pendulum.yaml",
                       kSource + "/models/coupled.yaml"},
                      tmp / "with_others");
  for (const char* f : {"coupled.hpp", "coupled.cpp"})
    EXPECT_TRUE(read(tmp / "alone" / f) == read(tmp / "with_others" / f)) << f;
}

TEST(GeneratorDeterminism, UnchangedFilesAreNotRewritten) {
  TempDir tmp;
  const fs::path out = tmp / "out";
  generate_in_process({kSource + "/models/double_pendulum.yaml"}, out);
  const auto before = fs::last_write_time(out / "double_pendulum.cpp");
  fs::last_write_time(out / "double_pendulum.cpp", before - std::chrono::hours(1));
  const auto backdated = fs::last_write_time(out / "double_pendulum.cpp");
  generate_in_process({kSource + "/models/double_pendulum.yaml"}, out);
  EXPECT_EQ(fs::last_write_time(out / "double_pendulum.cpp"), backdated);
}

// ------------------------------------------------------------------------------------------------
// (c) bad input. A good description, numbered; each case replaces one line of it.
const char* const kGood = R"(model: pendulum2
coordinates:
  - {name: th1, unit: rad}
  - {name: th2, unit: rad}
parameters:
  g:  {value: 9.81, unit: m/s^2, kind: acceleration}
  l1: {value: 1.0, unit: m, kind: length}
  l2: {value: 0.8, unit: m, kind: length}
  m1: {value: 1.5, unit: kg, kind: mass}
  m2: {value: 0.7, unit: kg, kind: mass}
  I1: {value: 0.125, unit: kg m^2, kind: inertia}
  I2: {value: 0.037, unit: kg m^2, kind: inertia}
points:
  pivot: {at: [0, 0]}
  elbow: {from: pivot, length: l1, angle: th1}
  tip:   {from: elbow, length: l2, angle: th2}
  c1:    {from: pivot, length: l1/2, angle: th1}
  c2:    {from: elbow, length: l2/2, angle: th2}
bodies:
  rod1: {mass: m1, com: c1, angle: th1, inertia: I1}
  rod2: {mass: m2, com: c2, angle: th2, inertia: I2}
constraints:
  pin: {coincide: [tip, tip]}
force_elements:
  spring: {between: [pivot, tip]}
joints:
  relative: {angle: th1 - th2}
)";

std::string replace_line(const std::string& text, int line, const std::string& replacement) {
  std::istringstream in(text);
  std::string l, out;
  int k = 0;
  bool found = false;
  while (std::getline(in, l)) {
    ++k;
    if (k == line) found = true;
    out += (k == line ? replacement : l) + "\n";
  }
  if (!found) throw std::logic_error("no line " + std::to_string(line));
  return out;
}

// The lines after kGood's joint that assemble its pin and open a passive_elements section.
const std::string kAssembled =
    "  relative: {angle: th1 - th2}\nassembly:\n  unknowns: {th1: \"0.1\", th2: \"0.2\"}\npassive_elements:\n";

struct BadCase {
  std::string name;
  int replace;              // line of kGood to replace
  std::string replacement;  // may span several lines
  int line;                 // line the message must name
  std::string problem;      // text the message must contain
};

std::vector<BadCase> bad_cases() {
  return {
      {"syntax_extra_brace", 15, "  elbow: {from: pivot, length: l1, angle: th1}}", 15, "syntax error"},
      {"syntax_bad_indentation", 16, "   tip:   {from: elbow, length: l2, angle: th2}", 16, "syntax error"},
      {"syntax_tab_indentation", 16, "\ttip:   {from: elbow, length: l2, angle: th2}", 16, "syntax error"},
      {"syntax_mismatched_bracket", 14, "  pivot: {at: [0, 0}}", 14, "syntax error"},
      {"unknown_point_in_chain", 16, "  tip:   {from: elbo, length: l2, angle: th2}", 16, "unknown point 'elbo'"},
      {"unknown_point_as_com", 21, "  rod2: {mass: m2, com: c3, angle: th2, inertia: I2}", 21, "unknown point 'c3'"},
      {"unknown_point_in_constraint", 23, "  pin: {coincide: [tip, toe]}", 23, "unknown point 'toe'"},
      {"unknown_point_in_force", 25, "  spring: {between: [pivot, knee]}", 25, "unknown point 'knee'"},
      {"duplicate_point", 17, "  tip:   {from: pivot, length: l1/2, angle: th1}", 17, "duplicate name 'tip'"},
      {"duplicate_parameter", 10, "  m1: {value: 0.7, unit: kg, kind: mass}", 10, "duplicate name 'm1'"},
      {"duplicate_body", 21, "  rod1: {mass: m2, com: c2, angle: th2, inertia: I2}", 21, "duplicate name 'rod1'"},
      {"duplicate_coordinate", 4, "  - {name: th1, unit: rad}", 4, "duplicate coordinate 'th1'"},
      {"parameter_named_like_coordinate", 8, "  th2: {value: 0.8, unit: m, kind: length}", 8, "clashes"},
      {"chain_loops", 14, "  pivot: {from: tip, length: l1, angle: th1}", 14, "never reaches a root"},
      {"chain_loops_on_itself", 18, "  c2:    {from: c2, length: l2/2, angle: th2}", 18, "never reaches a root"},
      {"negative_mass_parameter", 9, "  m1: {value: -1.5, unit: kg, kind: mass}", 9, "negative"},
      {"negative_mass_literal", 20, "  rod1: {mass: -1.5, com: c1, angle: th1, inertia: I1}", 20, "mass '-1.5'"},
      {"zero_mass_literal", 20, "  rod1: {mass: 0, com: c1, angle: th1, inertia: I1}", 20, "must be positive"},
      {"negative_length_parameter", 8, "  l2: {value: -0.8, unit: m, kind: length}", 8, "negative"},
      {"negative_length_literal", 15, "  elbow: {from: pivot, length: -1.0, angle: th1}", 15, "length '-1.0'"},
      {"negative_length_untyped_parameter", 8, "  l2: {value: -0.8, unit: m}", 16, "is negative"},
      {"zero_inertia", 11, "  I1: {value: 0, unit: kg m^2, kind: inertia}", 11, "must be positive"},
      {"negative_inertia", 12, "  I2: {value: -0.037, unit: kg m^2, kind: inertia}", 12, "must be positive"},
      {"negative_inertia_expression", 21, "  rod2: {mass: m2, com: c2, angle: th2, inertia: -I2}", 21, "inertia '-I2'"},
      {"body_without_mass", 20, "  rod1: {com: c1, angle: th1, inertia: I1}", 20, "missing field 'mass'"},
      {"block_body_without_mass", 20, "  rod1:\n    com: c1\n    angle: th1\n    inertia: I1", 20,
       "missing field 'mass'"},
      {"body_without_com", 21, "  rod2: {mass: m2, angle: th2, inertia: I2}", 21, "missing field 'com'"},
      {"rigid_body_without_inertia", 21, "  rod2: {mass: m2, com: c2, angle: th2}", 21, "needs both 'angle' and 'inertia'"},
      {"point_without_length", 15, "  elbow: {from: pivot, angle: th1}", 15, "missing field 'length'"},
      {"block_point_without_length", 15, "  elbow:\n    from: pivot\n    angle: th1", 15, "missing field 'length'"},
      {"point_without_angle", 16, "  tip:   {from: elbow, length: l2}", 16, "angle"},
      {"parameter_without_value", 7, "  l1: {unit: m, kind: length}", 7, "missing field 'value'"},
      {"parameter_not_a_number", 6, "  g:  {value: nine, unit: m/s^2, kind: acceleration}", 6, "is not a number"},
      {"coordinate_without_unit", 3, "  - {name: th1}", 3, "missing field 'unit'"},
      {"constraint_with_one_point", 23, "  pin: {coincide: [tip]}", 23, "list of two names"},
      {"unknown_symbol_in_length", 17, "  c1:    {from: pivot, length: l3/2, angle: th1}", 17, "cannot read expression 'l3/2'"},
      {"unknown_symbol_in_angle", 16, "  tip:   {from: elbow, length: l2, angle: th3}", 16, "cannot read expression 'th3'"},
      {"unknown_symbol_in_mass", 21, "  rod2: {mass: m_2, com: c2, angle: th2, inertia: I2}", 21, "cannot read expression 'm_2'"},
      {"unknown_symbol_in_joint", 27, "  relative: {angle: th1 - phi}", 27, "cannot read expression 'th1 - phi'"},
      {"unknown_field_in_body", 21, "  rod2: {mass: m2, com: c2, angle: th2, inertia: I2, colour: red}", 21,
       "unknown field 'colour'"},
      {"unknown_field_in_point", 14, "  pivot: {at: [0, 0], fixed: true}", 14, "unknown field 'fixed'"},
      {"unknown_field_at_top_level", 22, "gravity: 9.81\nconstraints:", 22, "unknown field 'gravity'"},
      {"reserved_name", 18, "  M:     {from: elbow, length: l2/2, angle: th2}", 18, "'M' is a reserved name"},
      // The mechanism sections (after the joints, line 27; the pin's two rows need two assembly unknowns).
      {"unknown_passive_law", 27, kAssembled + "  damper: {law: magic, joint: relative}", 31, "unknown law 'magic'"},
      {"passive_element_on_unknown_joint", 27, kAssembled + "  damper: {law: joint_spring, joint: hinge, damping: c}", 31,
       "'hinge' is not a joint"},
      {"passive_element_unknown_constant", 27, kAssembled + "  damper: {law: joint_spring, joint: relative, colour: red}",
       31, "has no constant 'colour'"},
      {"passive_element_missing_constant", 27,
       kAssembled + "  damper: {law: linear_spring_damper, element: spring, stiffness: k}", 31, "needs 'damping'"},
      {"passive_elements_without_assembly", 27, "  relative: {angle: th1 - th2}\npassive_elements:\n  damper: {law: joint_spring, joint: relative}",
       23, "needs 'assembly"},
      {"assembly_count_mismatch", 27, "  relative: {angle: th1 - th2}\nassembly:\n  unknowns: {th1: \"0.1\"}", 29,
       "1 unknowns for 2 closure equations"},
      {"assembly_unknown_not_a_coordinate", 27, "  relative: {angle: th1 - th2}\nassembly:\n  unknowns: {th1: \"0.1\", th9: \"0\"}",
       29, "'th9' is not a coordinate"},
      {"assembly_guess_uses_an_unknown", 27,
       "  relative: {angle: th1 - th2}\nassembly:\n  unknowns: {th1: \"th2 + 0.1\", th2: \"0.2\"}", 29, "uses the unknown 'th2'"},
      {"drawing_unknown_point", 27, "  relative: {angle: th1 - th2}\ndrawing:\n  segments: [[pivot, toe]]", 29,
       "unknown point 'toe'"},
  };
}

// The good description really is good (otherwise the cases below prove nothing).
TEST(BadInput, TheBaseDescriptionIsValid) {
  const gaitgen::Description d = gaitgen::parse_description(kGood, "good.yaml");
  EXPECT_EQ(d.model, "pendulum2");
  EXPECT_NO_THROW(gaitgen::derive(d));
}

class BadDescription : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadDescription, ParseThrowsWithFileLineAndProblem) {
  const BadCase& c = GetParam();
  const std::string file = "bad_" + c.name + ".yaml";
  const std::string text = replace_line(kGood, c.replace, c.replacement);
  try {
    (void)gaitgen::parse_description(text, file);
    FAIL() << "accepted:\n" << text;
  } catch (const gaitgen::DescriptionError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(file + ":" + std::to_string(c.line) + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(c.problem), std::string::npos) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, BadDescription, ::testing::ValuesIn(bad_cases()),
                         [](const ::testing::TestParamInfo<BadCase>& case_info) { return case_info.param.name; });

TEST(BadInput, MissingFileIsADescriptionError) {
  EXPECT_THROW(gaitgen::load_description("/nonexistent/model.yaml"), gaitgen::DescriptionError);
}

TEST(BadInput, ComposedPartsMustAgree) {
  TempDir tmp;
  write(tmp / "a.yaml", kGood);
  write(tmp / "b.yaml", replace_line(kGood, 7, "  l1: {value: 2.0, unit: m, kind: length}"));
  write(tmp / "c.yaml", "model: both\ncompose: [a.yaml, b.yaml]\n");
  try {
    (void)gaitgen::load_description((tmp / "c.yaml").string());
    FAIL() << "accepted conflicting parts";
  } catch (const gaitgen::DescriptionError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("b.yaml:7: "), std::string::npos) << msg;
    EXPECT_NE(msg.find("defined differently"), std::string::npos) << msg;
  }
  write(tmp / "d.yaml", "model: both\ncompose: [a.yaml, missing.yaml]\n");
  try {
    (void)gaitgen::load_description((tmp / "d.yaml").string());
    FAIL() << "accepted a missing part";
  } catch (const gaitgen::DescriptionError& e) {
    EXPECT_NE(std::string(e.what()).find("d.yaml:2: "), std::string::npos) << e.what();
  }
}

// The binary: an output folder holding earlier results; a good model followed by a bad one.
TEST(BadInput, GaitgenExitsNonZeroAndWritesNothing) {
  TempDir tmp;
  const fs::path out = tmp / "out";
  write(tmp / "good.yaml", kGood);
  const ProcessResult first = run_gaitgen({"-q", "--out", out.string(), (tmp / "good.yaml").string()}, tmp);
  ASSERT_EQ(first.status, 0) << first.err;
  const auto earlier = snapshot(out);
  ASSERT_EQ(earlier.size(), 5u);  // pendulum2.hpp/.cpp, model_descriptor.hpp, trig_batch.hpp, model_registry.cpp
  // A changed good model: had anything been emitted, pendulum2.* would differ from `earlier`.
  write(tmp / "good.yaml", replace_line(kGood, 7, "  l1: {value: 1.25, unit: m, kind: length}"));
  for (const BadCase& c : bad_cases()) {
    SCOPED_TRACE(c.name);
    const fs::path bad = tmp / ("bad_" + c.name + ".yaml");
    write(bad, replace_line(kGood, c.replace, c.replacement));
    const ProcessResult r = run_gaitgen({"--out", out.string(), (tmp / "good.yaml").string(), bad.string()}, tmp);
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.err.find(bad.filename().string() + ":" + std::to_string(c.line) + ":"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.problem), std::string::npos) << r.err;
    const auto now = snapshot(out);
    EXPECT_EQ(now.size(), earlier.size());
    for (const auto& [name, text] : earlier) {
      auto it = now.find(name);
      EXPECT_TRUE(it != now.end() && it->second == text) << name << " changed";
    }
    for (const auto& e : fs::directory_iterator(out))
      EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left behind: " << e.path();
    fs::remove(bad);
  }
  // And the good model alone still works, replacing the earlier files.
  const ProcessResult last = run_gaitgen({"-q", "--out", out.string(), (tmp / "good.yaml").string()}, tmp);
  EXPECT_EQ(last.status, 0) << last.err;
  EXPECT_NE(snapshot(out)["pendulum2.cpp"], earlier.at("pendulum2.cpp"));
}

TEST(BadInput, GaitgenRejectsAMissingFileWithoutWriting) {
  TempDir tmp;
  const ProcessResult r = run_gaitgen({"--out", (tmp / "out").string(), (tmp / "nope.yaml").string()}, tmp);
  EXPECT_NE(r.status, 0);
  EXPECT_FALSE(fs::exists(tmp / "out"));
}

}  // namespace
