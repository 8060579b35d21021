// Resumable point-by-point results, and the pieces they run on: parallel_for (parallel_map.hpp),
// ProgressReporter and InterruptGuard (interrupt.hpp).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "tests/temp_dir.hpp"
#include "runtime/support/interrupt.hpp"
#include "runtime/support/parallel_map.hpp"
#include "runtime/support/csv_metadata.hpp"
#include "runtime/support/resumable_results.hpp"

namespace fs = std::filesystem;

namespace {

// A fresh folder per test (tests/temp_dir.hpp), named after this suite.
struct TempDir : gait_test::TempDir {
  TempDir() : gait_test::TempDir("gait_resumable") {}
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::vector<std::string> kColumns = {"stiffness_N_per_m", "period", "spread"};

// A deterministic "sweep point": some doubles that exercise full-precision formatting.
std::vector<std::string> point_value(long i) {
  return {gait::format_field(12000.0 + 100.0 * i), std::to_string(1 + i % 3),
          gait::format_field(std::sin(0.37 * i) / 3.0)};
}

// ---------------------------------------------------------------------------------------------
// parallel_for

TEST(ParallelFor, RunsEveryItemOnceWithAnyThreadCount) {
  for (unsigned threads : {1u, 2u, 4u, 0u}) {
    std::vector<int> hits(257, 0);
    std::vector<double> out(257, 0);
    EXPECT_TRUE(gait::parallel_for(hits.size(), threads, [&](std::size_t i) {
      ++hits[i];  // own slot only: no synchronisation needed
      out[i] = std::sqrt(static_cast<double>(i));
    }));
    for (std::size_t i = 0; i < hits.size(); ++i) {
      ASSERT_EQ(hits[i], 1) << "item " << i << " with " << threads << " threads";
      ASSERT_EQ(out[i], std::sqrt(static_cast<double>(i)));
    }
  }
  EXPECT_TRUE(gait::parallel_for(0, 2, [](std::size_t) { FAIL(); }));
  EXPECT_GE(gait::resolve_thread_count(0), 1u);
  EXPECT_EQ(gait::resolve_thread_count(3), 3u);
  std::vector<long> squares =
      gait::parallel_map<long>(10, 2, [](std::size_t i) { return long(i * i); });
  EXPECT_EQ(squares[9], 81);
}

TEST(ParallelFor, RethrowsTheLowestFailingIndex) {
  for (unsigned threads : {1u, 2u, 3u}) {
    std::atomic<int> started{0};
    try {
      gait::parallel_for(1000, threads, [&](std::size_t i) {
        ++started;
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        if (i == 13 || i == 7 || i == 60) throw std::runtime_error("item " + std::to_string(i));
      });
      ADD_FAILURE() << "no exception with " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "item 7") << threads << " threads";
    }
    // Hand-out stops at the failure: typically ~10 of the 1000 items run (the bound allows the
    // failing thread to be descheduled for ~50 ms on a loaded machine).
    EXPECT_LT(started.load(), 500) << threads << " threads";
  }
}

TEST(ParallelFor, StopPredicateEndsSchedulingButFinishesItemsInFlight) {
  std::atomic<int> finished{0};
  std::vector<int> hits(100, 0);
  bool all = gait::parallel_for(
      100, 2,
      [&](std::size_t i) {
        std::this_thread::sleep_for(std::chrono::microseconds(300));
        hits[i] = 1;
        ++finished;
      },
      [&] { return finished.load() >= 10; });
  EXPECT_FALSE(all);
  // Items in flight when the stop came finish: at most one per extra thread.
  EXPECT_GE(finished.load(), 10);
  EXPECT_LE(finished.load(), 11);
  // Items run are a prefix of the index order.
  int ran = 0;
  for (int h : hits) ran += h;
  for (int i = 0; i < ran; ++i) EXPECT_EQ(hits[i], 1);
}

// ---------------------------------------------------------------------------------------------
// ProgressReporter

TEST(ProgressReporter, FormatsLine) {
  EXPECT_EQ(gait::ProgressReporter::format_line("sweep", 25, 100, 30.0),
            "sweep: 25/100 (25%), elapsed 30s, ETA 1m30s");
  EXPECT_EQ(gait::ProgressReporter::format_line("pso", 0, 900, 1.0),
            "pso: 0/900 (0%), elapsed 1s, ETA ?");
  EXPECT_EQ(gait::ProgressReporter::format_line("x", 1, 2, 7200.0),
            "x: 1/2 (50%), elapsed 2h00m, ETA 2h00m");
}

TEST(ProgressReporter, DetailIsShownAfterTheCountAndKept) {
  EXPECT_EQ(gait::ProgressReporter::format_line("swarm: particle", 300, 930, 10.0, "iteration 9, best cost 0.74"),
            "swarm: particle: 300/930 (32%), iteration 9, best cost 0.74, elapsed 10s, ETA 21s");
  std::ostringstream out;
  gait::ProgressReporter::Options o;
  o.force = true, o.quiet_seconds = 0, o.interval_seconds = 0, o.out = &out;
  {
    gait::ProgressReporter p("fit: iteration", 25, o);
    p.advance(1, "cost 3.1");
    p.advance(1);  // the detail stays
  }
  const std::string text = out.str();
  EXPECT_NE(text.find("fit: iteration: 1/25 (4%), cost 3.1, elapsed"), std::string::npos) << text;
  EXPECT_NE(text.find("fit: iteration: 2/25 (8%), cost 3.1, elapsed"), std::string::npos) << text;
}

TEST(ProgressReporter, ForcedPrintsThrottledAndQuietOtherwise) {
  std::ostringstream forced_out;
  {
    gait::ProgressReporter::Options o;
    o.force = true;
    o.out = &forced_out;
    o.quiet_seconds = 0;
    o.interval_seconds = 3600;  // only the first report and the final line
    gait::ProgressReporter p("run", 4, o);
    gait::parallel_for(4, 2, [&](std::size_t) { p.advance(); });
    EXPECT_EQ(p.done(), 4u);
  }
  std::string text = forced_out.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2) << text;
  EXPECT_NE(text.find("run: 4/4 (100%)"), std::string::npos) << text;

  // A short run (under quiet_seconds) and an unforced custom stream print nothing.
  std::ostringstream quiet_out, unforced_out;
  {
    gait::ProgressReporter::Options o;
    o.force = true;
    o.out = &quiet_out;
    gait::ProgressReporter p("run", 3, o);
    p.advance(3);
  }
  {
    gait::ProgressReporter::Options o;
    o.out = &unforced_out;
    o.quiet_seconds = 0;
    gait::ProgressReporter p("run", 3, o);
    EXPECT_FALSE(p.enabled());
    p.advance(3);
  }
  EXPECT_EQ(quiet_out.str(), "");
  EXPECT_EQ(unforced_out.str(), "");
}

// ---------------------------------------------------------------------------------------------
// InterruptGuard

TEST(InterruptGuard, SignalSetsFlagOnceAndHandlerIsRestored) {
  struct sigaction before;
  ASSERT_EQ(::sigaction(SIGINT, nullptr, &before), 0);
  gait::request_interrupt();
  {
    gait::InterruptGuard guard;  // the outermost guard starts un-interrupted
    EXPECT_FALSE(gait::interrupted());
    {
      gait::InterruptGuard nested;
      std::raise(SIGTERM);
    }
    // The nested guard did not uninstall anything; the flag survives it.
    EXPECT_TRUE(gait::interrupted());
    EXPECT_EQ(gait::interrupted_exit_code(), 128 + SIGTERM);
    // One-shot: after delivery SIGTERM is back to its default action (a second one would kill).
    struct sigaction now;
    ASSERT_EQ(::sigaction(SIGTERM, nullptr, &now), 0);
    EXPECT_EQ(now.sa_handler, SIG_DFL);
    // SIGINT was not delivered, so its handler is still ours.
    ASSERT_EQ(::sigaction(SIGINT, nullptr, &now), 0);
    EXPECT_NE(now.sa_handler, before.sa_handler);
  }
  struct sigaction after;
  ASSERT_EQ(::sigaction(SIGINT, nullptr, &after), 0);
  EXPECT_EQ(after.sa_handler, before.sa_handler);
  EXPECT_TRUE(gait::interrupted());
  gait::clear_interrupt();
  EXPECT_FALSE(gait::interrupted());
  EXPECT_STREQ(gait::outcome_name(gait::Outcome::interrupted), "interrupted");
}

// ---------------------------------------------------------------------------------------------
// ResumableResults

TEST(ResumableResults, FileIsIdenticalWithOneAndTwoThreads) {
  TempDir dir;
  std::string contents[2];
  for (unsigned threads : {1u, 2u}) {
    std::string path = dir.file("sweep" + std::to_string(threads) + ".csv");
    std::atomic<int> evaluations{0};
    gait::ResumableResults results(path, "k-sweep v1 " + gait::fingerprint_hash("cfg"), kColumns);
    gait::SweepOutcome out = gait::run_resumable(results, 50, threads, [&](long i) {
      ++evaluations;
      // Uneven costs so that two threads finish points out of order.
      std::this_thread::sleep_for(std::chrono::microseconds(100 * ((i * 7) % 5)));
      return std::optional<std::vector<std::string>>(point_value(i));
    });
    EXPECT_EQ(out.status, gait::Outcome::completed);
    EXPECT_EQ(out.computed, 50u);
    EXPECT_EQ(out.skipped, 0u);
    EXPECT_EQ(evaluations.load(), 50);
    contents[threads - 1] = slurp(path);
  }
  EXPECT_EQ(contents[0], contents[1]);
  // A plain CSV: the column line, 50 sorted lines; the fingerprint beside it in sweep1.meta.json.
  std::istringstream in(contents[0]);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "index,stiffness_N_per_m,period,spread");
  const std::optional<nlohmann::json> meta = gait::read_csv_metadata(dir.file("sweep1.csv"));
  ASSERT_TRUE(meta.has_value()) << "no sweep1.meta.json";
  EXPECT_EQ((*meta)["fingerprint"], "k-sweep v1 " + gait::fingerprint_hash("cfg"));
  EXPECT_EQ((*meta)["file"], "sweep1.csv");
  for (long i = 0; i < 50; ++i) {
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line.substr(0, line.find(',')), std::to_string(i));
  }
  EXPECT_FALSE(std::getline(in, line));
}

TEST(ResumableResults, InterruptedRunResumesToTheSameFileWithoutRecomputing) {
  TempDir dir;
  const std::string fp = "k-sweep " + gait::fingerprint_hash("k=12000..16900 step 100");

  // Reference: uninterrupted.
  std::string reference_path = dir.file("reference.csv");
  {
    gait::ResumableResults r(reference_path, fp, kColumns);
    gait::run_resumable(r, 50, 1, [](long i) { return std::optional(point_value(i)); });
  }
  const std::string reference = slurp(reference_path);

  for (unsigned threads : {1u, 2u}) {
    std::string path = dir.file("run" + std::to_string(threads) + ".csv");
    std::vector<std::atomic<int>> evaluated(50);
    std::atomic<int> count{0};
    auto evaluate = [&](long i) {
      ++evaluated[i];
      // A real Ctrl-C after the 20th point: the guard's handler sets the flag.
      if (++count == 20) std::raise(SIGINT);
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      return std::optional(point_value(i));
    };
    std::size_t first_run = 0;
    {
      gait::InterruptGuard guard;
      gait::ResumableResults r(path, fp, kColumns);
      gait::SweepOutcome out = gait::run_resumable(r, 50, threads, evaluate);
      EXPECT_TRUE(gait::interrupted());
      EXPECT_EQ(out.status, gait::Outcome::interrupted);
      first_run = out.computed;
      // The point that saw the signal and any in flight were finished and kept.
      EXPECT_GE(first_run, 20u);
      EXPECT_LE(first_run, 20u + threads);
    }
    // What is on disk after the interruption is a complete, valid results file.
    {
      gait::ResumableResults reread(path, fp, kColumns);
      EXPECT_EQ(reread.size(), first_run);
      EXPECT_EQ(reread.resumed(), first_run);
      EXPECT_EQ(reread.fields(3), point_value(3));
    }
    {
      gait::InterruptGuard guard;  // starts un-interrupted again
      gait::ResumableResults r(path, fp, kColumns);
      gait::SweepOutcome out = gait::run_resumable(r, 50, threads, evaluate);
      EXPECT_EQ(out.status, gait::Outcome::completed);
      EXPECT_EQ(out.skipped, first_run);
      EXPECT_EQ(out.computed, 50u - first_run);
    }
    for (int i = 0; i < 50; ++i) EXPECT_EQ(evaluated[i].load(), 1) << "point " << i;
    EXPECT_EQ(slurp(path), reference) << threads << " threads";
  }
  for (const auto& f : dir.names()) EXPECT_EQ(f.find(".tmp"), std::string::npos) << f;
  gait::clear_interrupt();
}

// A results file written with the fingerprint in a first "# fingerprint: ..." line (before the
// outputs became plain CSV) is resumed; the next write gives the plain file and its sidecar.
TEST(ResumableResults, ResumesAFileWithTheFingerprintInAFirstCommentLine) {
  TempDir dir;
  const std::string path = dir.file("old.csv"), fp = "k-sweep v1 " + gait::fingerprint_hash("cfg");
  {
    std::ofstream out(path);
    out << "# fingerprint: " << fp << "\nindex,stiffness_N_per_m,period,spread\n";
    for (long i = 0; i < 3; ++i) {
      const auto v = point_value(i);
      out << i << "," << v[0] << "," << v[1] << "," << v[2] << "\n";
    }
  }
  gait::ResumableResults results(path, fp, kColumns);
  EXPECT_EQ(results.resumed(), 3u);
  EXPECT_EQ(results.fields(2), point_value(2));
  results.record(3, point_value(3));
  results.flush();
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "index,stiffness_N_per_m,period,spread");
  ASSERT_TRUE(gait::read_csv_metadata(path).has_value());
  EXPECT_EQ((*gait::read_csv_metadata(path))["fingerprint"], fp);
  // And the plain file resumes as well.
  gait::ResumableResults again(path, fp, kColumns);
  EXPECT_EQ(again.resumed(), 4u);
}

TEST(ResumableResults, APlainCsvWithoutItsSidecarIsNotAResultsFile) {
  TempDir dir;
  const std::string path = dir.file("plain.csv");
  std::ofstream(path) << "index,stiffness_N_per_m,period,spread\n0,1,2,3\n";
  try {
    gait::ResumableResults results(path, "anything", kColumns);
    FAIL() << "a CSV without fingerprint was accepted";
  } catch (const gait::ResultsFileError& e) {
    EXPECT_NE(std::string(e.what()).find("plain.meta.json"), std::string::npos) << e.what();
  }
}

TEST(ResumableResults, StopCallbackAndAbandonedPoints) {
  TempDir dir;
  std::string path = dir.file("r.csv");
  gait::ResumableResults r(path, "fp", {"value"}, false, 4);  // write every 4 points
  std::atomic<int> n{0};
  gait::SweepOutcome out = gait::run_resumable(
      r, 30, 1,
      [&](long i) -> std::optional<std::vector<std::string>> {
        ++n;
        if (i == 5) return std::nullopt;  // abandoned mid-way: not recorded
        return std::vector<std::string>{std::to_string(i)};
      },
      [&] { return n.load() >= 9; });
  EXPECT_EQ(out.status, gait::Outcome::interrupted);
  EXPECT_EQ(out.computed, 8u);
  EXPECT_EQ(out.discarded, 1u);
  EXPECT_FALSE(r.done(5));
  EXPECT_TRUE(r.done(8));
  // flush_every = 4, but run_resumable flushes at the end: all 8 points are on disk.
  gait::ResumableResults again(path, "fp", {"value"});
  EXPECT_EQ(again.size(), 8u);
  EXPECT_EQ(again.indices().front(), 0);
  EXPECT_EQ(again.indices().back(), 8);
}

TEST(ResumableResults, FingerprintOrColumnMismatchIsAnErrorNamingTheFile) {
  TempDir dir;
  std::string path = dir.file("sweep.csv");
  {
    gait::ResumableResults r(path, "config A", kColumns);
    r.record(0, point_value(0));
  }
  try {
    gait::ResumableResults r(path, "config B", kColumns);
    FAIL() << "no error on a fingerprint mismatch";
  } catch (const gait::ResultsFileError& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find("config A"), std::string::npos) << msg;
  }
  EXPECT_THROW(gait::ResumableResults(path, "config A", {"other"}), gait::ResultsFileError);
  // The refused file is untouched.
  EXPECT_EQ(gait::ResumableResults(path, "config A", kColumns).size(), 1u);
  // Overwrite replaces it.
  {
    gait::ResumableResults r(path, "config B", kColumns, /*overwrite=*/true);
    EXPECT_EQ(r.size(), 0u);
  }
  EXPECT_EQ(gait::ResumableResults(path, "config B", kColumns).size(), 0u);

  // A file that is not a results file at all.
  std::string junk = dir.file("junk.csv");
  { std::ofstream(junk) << "a,b\n1,2\n"; }
  EXPECT_THROW(gait::ResumableResults(junk, "x", {"b"}), gait::ResultsFileError);
}

// A sweep rerun with another --cycles: one line that names the setting and the option that
// replaces the file, not the two long fingerprints.
TEST(ResumableResults, AFingerprintMismatchNamesTheSettingThatDiffersAndTheReplacingOption) {
  TempDir dir;
  const std::string path = dir.file("sweep.csv");
  const std::string head = "period_sweep v2; sweep k from 20400 to 8000 [N/m] in 63 points; base k 20400 N/m; ";
  const std::string tail = ", transient 30, 100 rows per cycle, section phase 0; scales 0.017453292519943295 rad";
  { gait::ResumableResults r(path, head + "cycles 60" + tail, kColumns); }
  try {
    gait::ResumableResults r(path, head + "cycles 40" + tail, kColumns, false, 1, "--overwrite");
    FAIL() << "no error on a fingerprint mismatch";
  } catch (const gait::ResultsFileError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'cycles 60' on file, 'cycles 40' in this run"), std::string::npos) << msg;
    EXPECT_NE(msg.find("rerun with --overwrite"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_LT(msg.size(), 300u) << msg;
  }
  EXPECT_EQ(gait::fingerprint_difference("a=1 b=2 c=3", "a=1 b=5 c=3"), "'b=2' on file, 'b=5' in this run");
}

TEST(ResumableResults, RecordValidatesAndFormatsDoubles) {
  TempDir dir;
  gait::ResumableResults r(dir.file("r.csv"), "fp", {"a", "b"});
  r.record(3, std::vector<double>{0.1, std::nan("")});
  EXPECT_EQ(r.fields(3), (std::vector<std::string>{"0.10000000000000001", "nan"}));
  EXPECT_THROW(r.record(3, std::vector<double>{1, 2}), std::logic_error);
  EXPECT_THROW(r.record(4, std::vector<double>{1}), std::invalid_argument);
  EXPECT_THROW(r.record(-1, std::vector<double>{1, 2}), std::invalid_argument);
  EXPECT_THROW(r.record(5, std::vector<std::string>{"1,2", "3"}), std::invalid_argument);
  EXPECT_THROW(r.fields(9), std::out_of_range);
  EXPECT_EQ(std::stod(gait::format_field(M_PI)), M_PI);
  EXPECT_EQ(gait::fingerprint_hash(""), "cbf29ce484222325");  // FNV-1a 64 offset basis
  EXPECT_NE(gait::fingerprint_hash("k=14000"), gait::fingerprint_hash("k=15200"));
}

TEST(ResumableResults, ExceptionKeepsFinishedPoints) {
  TempDir dir;
  std::string path = dir.file("r.csv");
  {
    gait::ResumableResults r(path, "fp", {"v"}, false, 100);
    EXPECT_THROW(gait::run_resumable(r, 20, 2,
                                     [](long i) -> std::optional<std::vector<std::string>> {
                                       if (i == 10) throw std::runtime_error("simulation failed");
                                       return std::vector<std::string>{"1"};
                                     }),
                 std::runtime_error);
  }
  gait::ResumableResults again(path, "fp", {"v"});
  // Points 0..9 were handed out before 10 failed, so they all finished and were written.
  for (long i = 0; i < 10; ++i) EXPECT_TRUE(again.done(i)) << i;
  EXPECT_FALSE(again.done(10));
}

}  // namespace

namespace {

// The fingerprint of input files follows their contents: a changed parameter file (or a new one
// in a parameter folder) gives another fingerprint, so a resume from results of the old inputs
// is refused; the same contents give the same fingerprint.
TEST(InputsFingerprint, FollowsTheContentsOfFilesAndFolders) {
  TempDir dir;
  const std::string folder = dir.file("params"), start = dir.file("start.json");
  fs::create_directories(folder);
  std::ofstream(folder + "/solver.yaml") << "relative_tolerance: {value: 1.0e-7, unit: \"1\"}\n";
  std::ofstream(start) << "{\"y\": [1, 2]}\n";
  const std::string first = gait::inputs_fingerprint({start, folder});
  EXPECT_EQ(first, gait::inputs_fingerprint({start, folder}));
  std::ofstream(folder + "/solver.yaml") << "relative_tolerance: {value: 1.0e-8, unit: \"1\"}\n";
  const std::string edited = gait::inputs_fingerprint({start, folder});
  EXPECT_NE(edited, first);
  std::ofstream(folder + "/contact.yaml") << "x: {value: 1, unit: m}\n";
  const std::string added = gait::inputs_fingerprint({start, folder});
  EXPECT_NE(added, edited);
  std::ofstream(start) << "{\"y\": [1, 3]}\n";
  EXPECT_NE(gait::inputs_fingerprint({start, folder}), added);
  fs::remove(start);
  EXPECT_NE(gait::inputs_fingerprint({start, folder}), added) << "a missing file is an input too";
}

}  // namespace
