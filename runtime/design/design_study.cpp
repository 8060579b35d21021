#include "runtime/design/design_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "runtime/numerics/multi_objective.hpp"
#include "runtime/support/distributed.hpp"
#include "runtime/support/evaluation_journal.hpp"
#include "runtime/support/interrupt.hpp"
#include "runtime/support/parallel_map.hpp"
#include "runtime/support/shared_files.hpp"
#include "runtime/walker/eta_file.hpp"
#include "runtime/walker/named_gait.hpp"

namespace gait {

namespace {

// A batch's designs were not all evaluated: Ctrl-C (the journal keeps what was).
struct StudyInterrupted {};

// The designs of a study in batches: each batch's designs evaluated in parallel from the nearest
// design of the earlier batches, every one journaled.
class DesignBatches {
 public:
  DesignBatches(const DesignEvaluator& evaluator, const std::string& journal_path, const std::string& fingerprint,
                bool overwrite, unsigned threads, std::size_t total)
      : evaluator_(evaluator),
        file_(journal_path, fingerprint, evaluator.journal_columns(), overwrite, 1, "--overwrite"),
        journal_(file_, 0, evaluator.space().size(), "the journal is of another study (use a fresh --out folder)"),
        threads_(threads),
        progress_("tune_prosthesis: designs", total, ProgressReporter::Options{true, 0, 10, nullptr}) {}

  // Evaluates `values[i]` as design archive.size() + i; appends them to `archive` in index order.
  // Throws StudyInterrupted (after the batch's finished designs are journaled) on Ctrl-C.
  void run(const std::vector<std::vector<double>>& values, std::vector<DesignRecord>& archive) {
    const long first = static_cast<long>(archive.size());
    std::vector<std::pair<Eigen::VectorXd, long>> starts;
    for (const auto& v : values) starts.push_back(start_for(v, archive));
    std::vector<std::vector<std::string>> fields(values.size());
    std::vector<long> todo;
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (const auto f = journal_.replay(first + static_cast<long>(i), values[i])) fields[i] = *f, ++replayed, progress_.advance();
      else todo.push_back(static_cast<long>(i));
    }
    distributed_for(
        todo, threads_,
        [&](long i) -> std::optional<std::string> {
          const auto& [start, from] = starts[static_cast<std::size_t>(i)];
          const std::optional<DesignRecord> r = evaluator_.evaluate(values[static_cast<std::size_t>(i)], start, from);
          if (!r) return std::nullopt;
          return pack(evaluator_.journal_fields(*r));
        },
        [&](long i, std::string&& bytes) {
          fields[static_cast<std::size_t>(i)] = unpack(bytes);
          journal_.record(first + i, fields[static_cast<std::size_t>(i)]);
          ++evaluated;
          if (fields[static_cast<std::size_t>(i)][evaluator_.space().size() + 2] == "feasible") ++feasible_;
          progress_.advance(1, std::to_string(feasible_) + " feasible of this run's");
        },
        [] { return interrupted(); });
    journal_.flush();
    share_with_every_rank(fields);
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (fields[i].empty()) throw StudyInterrupted{};
      archive.push_back(evaluator_.from_journal_fields(first + static_cast<long>(i), fields[i]));
    }
  }

  long evaluated = 0, replayed = 0;

 private:
  // The fixed point of the nearest design of `archive` with a periodic gait, and its index; the
  // current gait's (-1) when there is none.
  std::pair<Eigen::VectorXd, long> start_for(const std::vector<double>& values, const std::vector<DesignRecord>& archive) const {
    long best = -1;
    double nearest = INFINITY;
    for (const DesignRecord& r : archive) {
      if (!r.has_gait()) continue;
      const double d = evaluator_.space().distance(values, r.values);
      if (d < nearest) nearest = d, best = r.index;
    }
    if (best < 0) return {evaluator_.gait_point(), -1};
    return {archive[static_cast<std::size_t>(best)].fixed_point, best};
  }

  static std::string pack(const std::vector<std::string>& fields) {
    BytePacker b;
    b.put(static_cast<std::int64_t>(fields.size()));
    for (const std::string& f : fields) b.put(f);
    return std::move(b.bytes());
  }
  static std::vector<std::string> unpack(const std::string& bytes) {
    ByteReader r(bytes);
    std::vector<std::string> fields(static_cast<std::size_t>(r.get_int()));
    for (std::string& f : fields) f = r.get_string();
    return fields;
  }
  // Rank 0's fields of the batch on every rank (an empty entry: not evaluated).
  static void share_with_every_rank(std::vector<std::vector<std::string>>& fields) {
    BytePacker all;
    for (const auto& f : fields) all.put(pack(f));
    broadcast_from_root(all.bytes());
    ByteReader r(all.bytes());
    for (auto& f : fields) f = unpack(r.get_string());
  }

  const DesignEvaluator& evaluator_;
  ResumableResults file_;
  EvaluationJournal journal_;
  unsigned threads_;
  ProgressReporter progress_;
  long feasible_ = 0;
};

std::vector<std::vector<double>> objectives_of(const std::vector<DesignRecord>& records, const std::vector<std::size_t>& which) {
  std::vector<std::vector<double>> f;
  for (std::size_t i : which) f.push_back(records[i].objectives);
  return f;
}


// NSGA-II over the design space's unit cube, each generation one batch.
int run_search(const DesignStudyOptions& o, const DesignEvaluator& evaluator, DesignBatches& batches,
               std::vector<DesignRecord>& archive) {
  const DesignSpace& space = evaluator.space();
  const DesignStudySettings& s = evaluator.settings();
  Nsga2Options n;
  n.population = s.population;
  n.generations = o.designs / s.population - 1;
  n.seed = o.seed;
  n.crossover_probability = s.crossover_probability;
  n.crossover_distribution = s.crossover_distribution;
  n.mutation_distribution = s.mutation_distribution;
  const auto batch = [&](const std::vector<std::vector<double>>& unit) {
    std::vector<std::vector<double>> values;
    for (const auto& u : unit) values.push_back(space.from_unit(u));
    const std::size_t first = archive.size();
    batches.run(values, archive);
    std::vector<std::vector<double>> f;
    for (std::size_t i = first; i < archive.size(); ++i) f.push_back(search_objectives(archive[i], s));
    return f;
  };
  const Nsga2Result r = minimize_nsga2(batch, design_objectives().size(), std::vector<double>(space.size(), 0.0),
                                       std::vector<double>(space.size(), 1.0), n, {}, [] { return interrupted(); });
  return r.generations_done;
}

// The n x n grid of the two free parameters over the unit cube, row by row (first parameter fastest).
std::vector<std::vector<double>> grid_row(const DesignSpace& space, int n, int row) {
  std::vector<std::vector<double>> values;
  for (int i = 0; i < n; ++i)
    values.push_back(space.from_unit({static_cast<double>(i) / (n - 1), static_cast<double>(row) / (n - 1)}));
  return values;
}

void check_options(const DesignStudyOptions& o, const DesignSpace& space, const DesignStudySettings& s) {
  if (o.designs < s.population || o.designs % s.population != 0)
    throw ParameterError("--designs " + std::to_string(o.designs) + " must be a positive multiple of the population (" +
                         std::to_string(s.population) + ", design_study.yaml)");
  if (s.population % 4 != 0) throw ParameterError("design_study.yaml: the population must be a multiple of 4");
  if (o.grid != 0 && (o.grid < 2 || space.size() != 2))
    throw ParameterError("--grid " + std::to_string(o.grid) + ": the brute-force grid needs at least 2 points per parameter "
                         "and exactly two free parameters (" + std::to_string(space.size()) + " given)");
}

}  // namespace

std::string study_fingerprint(const DesignStudyOptions& o, const DesignSpace& space, const DesignStudySettings& s,
                              const std::string& what) {
  std::string text = what + " v2; " + o.fingerprint + "; model " + o.base.prosthesis_model + "; free";
  for (const DesignParameter& p : space.parameters())
    text += " " + p.name + " [" + format_field(p.lower) + ", " + format_field(p.upper) + "] from " + format_field(p.current);
  text += "; seed " + std::to_string(o.seed) + "; designs " + std::to_string(o.designs) + "; population " +
          std::to_string(s.population) + "; settle " + std::to_string(s.settle_iterates) + "/" +
          std::to_string(s.walk_in_iterates) + "; strides " + std::to_string(s.walk_strides) + "; limits " +
          format_field(s.residual_max) + " " + format_field(s.largest_modulus_max) + " " + format_field(s.speed_tolerance) +
          "; refinement " + std::to_string(s.refine_iterations) + (s.chord_refinement ? " chord" : " newton") + "; nsga2 " +
          format_field(s.crossover_probability) + " " + format_field(s.crossover_distribution) + " " +
          format_field(s.mutation_distribution) + "; infeasible " + format_field(s.infeasible_objective);
  return what + " " + fingerprint_hash(text);
}

long recommended_design(const std::vector<DesignRecord>& designs, const std::vector<std::size_t>& pareto, bool* dominates_current) {
  if (pareto.empty()) return -1;
  std::vector<std::size_t> better;
  if (designs.at(0).feasible())
    for (std::size_t i : pareto)
      if (dominates(designs[i].objectives, designs[0].objectives)) better.push_back(i);
  if (dominates_current) *dominates_current = !better.empty();
  const std::vector<std::size_t>& from = better.empty() ? pareto : better;
  return static_cast<long>(from[compromise_point(objectives_of(designs, from))]);
}

std::vector<std::size_t> feasible_pareto_set(const std::vector<DesignRecord>& records) {
  std::vector<std::size_t> feasible;
  for (std::size_t i = 0; i < records.size(); ++i)
    if (records[i].feasible()) feasible.push_back(i);
  std::vector<std::size_t> front;
  for (std::size_t k : non_dominated(objectives_of(records, feasible))) front.push_back(feasible[k]);
  std::sort(front.begin(), front.end());
  return front;
}

namespace {

// Each grid design's resolution delta_j (DesignComparison), and the median over neighbour pairs.
std::vector<double> grid_resolution(const std::vector<std::vector<double>>& normalised_grid, const std::vector<char>& feasible,
                                    int n, double& median) {
  std::vector<double> delta(normalised_grid.size(), NAN), changes;
  const auto change = [&](std::size_t a, std::size_t b) {
    double d = 0;
    for (std::size_t j = 0; j < normalised_grid[a].size(); ++j) d = std::max(d, std::abs(normalised_grid[a][j] - normalised_grid[b][j]));
    return d;
  };
  for (int row = 0; row < n; ++row)
    for (int i = 0; i < n; ++i) {
      const auto at = static_cast<std::size_t>(row * n + i);
      if (!feasible[at]) continue;
      for (const auto& [dr, di] : {std::pair{0, 1}, {0, -1}, {1, 0}, {-1, 0}}) {
        if (row + dr < 0 || row + dr >= n || i + di < 0 || i + di >= n) continue;
        const auto other = static_cast<std::size_t>((row + dr) * n + i + di);
        if (!feasible[other]) continue;
        const double d = change(at, other);
        delta[at] = std::isnan(delta[at]) ? d : std::max(delta[at], d);
        if (other > at) changes.push_back(d);
      }
    }
  std::sort(changes.begin(), changes.end());
  median = changes.empty() ? NAN : changes[changes.size() / 2];
  for (double& d : delta)
    if (std::isnan(d)) d = median;  // an isolated feasible design (or an infeasible one)
  return delta;
}

// e = min over `by` of max_i (b_i - p_i): the shift by which the set `by` weakly dominates p.
double coverage_gap(const std::vector<std::vector<double>>& by, const std::vector<double>& p) {
  double gap = INFINITY;
  for (const auto& b : by) {
    double shift = -INFINITY;
    for (std::size_t i = 0; i < p.size(); ++i) shift = std::max(shift, b[i] - p[i]);
    gap = std::min(gap, shift);
  }
  return gap;
}

// The largest delta_j of the feasible corners of the grid cell holding unit point u (none: NaN).
double cell_resolution(const std::vector<double>& u, const std::vector<double>& delta, const std::vector<char>& feasible, int n) {
  const auto index = [&](double t) { return std::clamp(static_cast<int>(std::floor(t * (n - 1))), 0, n - 2); };
  const int i = index(u[0]), row = index(u[1]);
  double d = NAN;
  for (int corner : {row * n + i, row * n + i + 1, (row + 1) * n + i, (row + 1) * n + i + 1})
    if (feasible[static_cast<std::size_t>(corner)]) d = std::isnan(d) ? delta[static_cast<std::size_t>(corner)] : std::max(d, delta[static_cast<std::size_t>(corner)]);
  return d;
}

}  // namespace

DesignComparison compare_with_grid(const std::vector<DesignRecord>& study, const std::vector<std::vector<double>>& study_unit,
                                   const std::vector<std::size_t>& study_pareto, const std::vector<DesignRecord>& grid,
                                   const std::vector<std::size_t>& grid_pareto, int n) {
  DesignComparison c;
  std::vector<std::size_t> grid_feasible;
  std::vector<char> feasible(grid.size(), 0);
  for (std::size_t j = 0; j < grid.size(); ++j)
    if (grid[j].feasible()) grid_feasible.push_back(j), feasible[j] = 1;
  if (grid_pareto.empty() || study_pareto.empty()) return c;
  const ObjectiveBox box = objective_box(objectives_of(grid, grid_feasible));
  c.objective_lower = box.lower, c.objective_upper = box.upper;
  std::vector<std::vector<double>> G(grid.size()), S(study.size());
  for (std::size_t j : grid_feasible) G[j] = normalised({grid[j].objectives}, box)[0];
  for (std::size_t j : study_pareto) S[j] = normalised({study[j].objectives}, box)[0];
  const std::vector<double> delta = grid_resolution(G, feasible, n, c.median_resolution);
  std::vector<std::vector<double>> grid_front, study_front;
  for (std::size_t j : grid_pareto) grid_front.push_back(G[j]);
  for (std::size_t j : study_pareto) study_front.push_back(S[j]);
  c.epsilon_study_over_grid = c.epsilon_grid_over_study = c.worst_excess = -INFINITY;
  for (std::size_t j : grid_pareto) {
    const double e = coverage_gap(study_front, G[j]);
    c.epsilon_study_over_grid = std::max(c.epsilon_study_over_grid, e);
    c.worst_excess = std::max(c.worst_excess, e - delta[j]);
    if (e > std::max(0.0, delta[j])) ++c.grid_points_beyond;
  }
  for (std::size_t j : study_pareto) {
    const double e = coverage_gap(grid_front, S[j]);
    double d = cell_resolution(study_unit[j], delta, feasible, n);
    if (std::isnan(d)) d = c.median_resolution;  // a cell with no feasible corner
    c.epsilon_grid_over_study = std::max(c.epsilon_grid_over_study, e);
    c.worst_excess = std::max(c.worst_excess, e - d);
    if (e > std::max(0.0, d)) ++c.study_points_beyond;
  }
  c.agree = c.grid_points_beyond == 0 && c.study_points_beyond == 0;
  return c;
}

DesignStudyOptions named_gait_study(const std::string& gait_name, const std::string& subject, const std::string& model) {
  const NamedGait g = load_named_gait(gait_name);
  DesignStudyOptions o;
  o.base.prosthesis_model = model.empty() ? g.model : model;
  o.base.params_dir = g.params_dir;
  o.base.cpg_file = g.cpg_file;
  const std::string subject_file = !subject.empty() ? subject : g.reference.empty() ? "" : g.reference + ".subject.yaml";
  o.base.body = subject_body_option(subject_file, o.base.prosthesis_model, g.params_dir);
  if (!g.reference.empty()) o.reference.pair = g.reference;
  o.gait_state = read_state_file(g.state_file, CoupledGaitModel(o.base));
  std::vector<std::string> inputs = {g.source, g.params_dir, g.state_file};
  if (!subject_file.empty()) inputs.push_back(subject_file);
  if (!g.reference.empty())
    for (const char* side : {"", "_sound"})
      for (const char* file : {".csv", "_events.csv", ".subject.yaml"}) inputs.push_back(g.reference + side + file);
  o.fingerprint = "gait " + gait_name + "; model " + o.base.prosthesis_model + "; inputs " + inputs_fingerprint(inputs);
  return o;
}

DesignStudyResult run_design_study(const DesignStudyOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  DesignSpace space(o.base, o.free);
  for (const auto& [name, range] : o.ranges) space.set_range(name, range.first, range.second);
  // The study's settings are the study's, not the subject's: the project's file, not the gait's folder.
  const std::string settings_file = o.settings_file.empty() ? default_params_dir() + "/design_study.yaml" : o.settings_file;
  const DesignStudySettings settings = DesignStudySettings::from(ParameterSet::load(settings_file));
  check_options(o, space, settings);
  DesignStudyResult result;
  result.evaluator = std::make_shared<const DesignEvaluator>(space, settings, o.gait_state, o.reference);
  const DesignEvaluator& evaluator = *result.evaluator;
  result.parameters = space.parameters();
  result.subject_speed = evaluator.subject_speed();
  result.section_names = evaluator.section_names();
  const std::size_t total = 1 + static_cast<std::size_t>(o.designs) + static_cast<std::size_t>(o.grid * o.grid);
  try {
    DesignBatches study(evaluator, o.out + "/design_journal.csv", study_fingerprint(o, space, settings, "tune_prosthesis"),
                        o.overwrite, o.threads, total);
    study.run({space.current()}, result.designs);  // design 0: the current setting, from its own gait
    result.generations = run_search(o, evaluator, study, result.designs);
    result.evaluated = study.evaluated, result.replayed = study.replayed;
    result.search_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.interrupted = interrupted();
    if (o.grid > 0 && !result.interrupted) {
      DesignBatches grid(evaluator, o.out + "/grid_journal.csv", study_fingerprint(o, space, settings, "tune_prosthesis grid"),
                         o.overwrite, o.threads, total);
      std::vector<DesignRecord> archive = {result.designs[0]};  // the grid continues from the current setting
      for (int row = 0; row < o.grid; ++row) grid.run(grid_row(space, o.grid, row), archive);
      result.grid.assign(archive.begin() + 1, archive.end());
      for (DesignRecord& r : result.grid) --r.index;
      result.evaluated += grid.evaluated, result.replayed += grid.replayed;
    }
  } catch (const StudyInterrupted&) {
    result.interrupted = true;
  }
  result.pareto = feasible_pareto_set(result.designs);
  result.recommended = recommended_design(result.designs, result.pareto, &result.recommended_dominates_current);
  if (!result.grid.empty()) {
    result.grid_pareto = feasible_pareto_set(result.grid);
    std::vector<std::vector<double>> unit;
    for (const DesignRecord& r : result.designs) unit.push_back(space.to_unit(r.values));
    result.comparison = compare_with_grid(result.designs, unit, result.pareto, result.grid, result.grid_pareto, o.grid);
  }
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace gait
