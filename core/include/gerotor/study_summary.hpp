// What the faces report about a finished study, computed once in core: the counts, the metric's
// extremes and where they are, the invalid points by rule, the rules that bound a map's valid
// region, and the report text the CLI prints (docs/exploration.md).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "gerotor/optimize.hpp"
#include "gerotor/sweep.hpp"
#include "gerotor/tolerance.hpp"

namespace gerotor {

/// How many points of a study break one rule first.
struct RuleCount {
  std::string rule;
  std::size_t count = 0;
};

/// Summary of a sweep or a map (whole or one shard).
struct SweepSummary {
  std::size_t metric = 0;        ///< index into study_metrics() of the summarised metric
  std::size_t points = 0;        ///< points held (a shard's only when sharded)
  std::size_t valid = 0;
  /// Indices into SweepResult::points of the first highest and first lowest valid value; none without a valid point.
  std::optional<std::size_t> highest, lowest;
  /// Every point that is not valid (an unevaluated one under rule::not_evaluated), by its first rule, in
  /// the order the rules first occur.
  std::vector<RuleCount> invalid_by_rule;
  /// The rules of invalid cells next to a valid one (4-neighbours), in row-major order of first
  /// occurrence; empty unless the result is a whole map over two axes (see bounding_rules).
  std::vector<std::string> bounding_rules;

  [[nodiscard]] std::size_t invalid() const { return points - valid; }
  /// The rule most points break (the first of equals in invalid_by_rule order); nullptr when none.
  [[nodiscard]] const RuleCount* most_common_rule() const;
};

/// Summarises the sweep for the metric at this index of study_metrics() (throws std::out_of_range beyond it).
SweepSummary summarize(const SweepResult& sweep, std::size_t metric);
/// Summarises the sweep for the named metric (throws std::logic_error for a name not in the table).
SweepSummary summarize(const SweepResult& sweep, const std::string& metric);

/// Which rules bound the valid region of a whole two-axis map: the first rule of every invalid cell
/// that has a valid 4-neighbour, each once, in row-major order of the cells. Empty for one axis or a shard.
std::vector<std::string> bounding_rules(const SweepResult& map);

/// "jp = 10 um, jc = 5 um": where a point lies on the study's axes.
std::string sweep_point_location(const SweepResult& sweep, const SweepPoint& point);

/// The report of `gerotor sweep` (threads: the --threads value, 0 for all cores).
std::string sweep_report_text(const SweepResult& sweep, const SweepSummary& summary, int threads);
/// The report of `gerotor map` (and of a merged map): counts, rules (bounding ones starred), extremes.
std::string map_report_text(const SweepResult& map, const SweepSummary& summary);
/// The one-line report of a merged sweep.
std::string merged_sweep_report_text(const SweepResult& sweep, std::size_t shard_files);

/// Why a tolerance run has no valid sample: "all 5 evaluated samples break a rule, most often
/// clearance_range (5 of 5)", with the samples a cancel left.
std::string no_valid_sample_reason(const ToleranceSummary& summary);
/// The report of `gerotor tolerance` (and of a merged run): the statistics, or, for a shard without a
/// valid sample, why; a shard's range of samples first.
std::string tolerance_outcome_text(const ToleranceRun& run, const ToleranceSummary& summary);

/// Why an optimisation's final population holds no feasible design: "3 with outer diameter above
/// 42 mm; 57 with a validity rule broken (…)".
std::string infeasible_population_reason(const OptimizationRun& run);

}  // namespace gerotor
