// Monte Carlo tolerance analysis: the design's tolerances (design file, "tolerances") are drawn for
// each sample from its own random stream (seed, sample index), so a run is the same with any number
// of threads or shards; the distributions, percentiles, worst samples and corner cases of the
// metrics follow. Shards (--shard i/N) evaluate disjoint sample ranges and merge into exactly the
// unsharded result.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gerotor/design.hpp"
#include "gerotor/result.hpp"
#include "gerotor/study.hpp"

namespace gerotor {

/// Samples in a whole study (what a merge holds in memory, ~1.5 kB each) and in one shard (what one
/// process evaluates and writes: its --run file stays well under the 1 GiB a merge reads).
inline constexpr std::size_t max_tolerance_samples = 2000000;
inline constexpr std::size_t max_tolerance_samples_per_shard = 500000;
/// Corner study (every tolerance at −t or +t) up to this many tolerances (2¹⁰ = 1024 corners).
inline constexpr std::size_t max_corner_tolerances = 10;

namespace rule {
/// A number of samples out of range (--samples, or too many in one shard).
inline constexpr const char* tolerance_samples = "tolerance_samples";
/// A tolerance run JSON file (a shard to merge) that cannot be read.
inline constexpr const char* tolerance_file = "tolerance_file";
}  // namespace rule

struct ToleranceOptions {
  std::size_t samples = 1000;
  std::uint64_t seed = 1;
  Shard shard;
  bool exploration_resolution = false;  ///< evaluate at exploration_resolution() instead of the design's
  bool corners = true;                  ///< also evaluate the 2ⁿ corners (shard 0 only)
  StudyOptions study;
};

struct ToleranceSample {
  std::size_t index = 0;            ///< sample number in the whole study (corner: the bit mask, bit k set = +t_k)
  std::vector<double> deviation_si; ///< per tolerance, from nominal
  Evaluation evaluation;
};

/// The raw samples of one run (or one shard of it).
struct ToleranceRun {
  std::string design_json;          ///< the design studied, canonical text (tolerances included)
  std::size_t total_samples = 0;
  std::uint64_t seed = 1;
  Shard shard;
  bool exploration_resolution = false;
  Evaluation nominal;
  std::vector<ToleranceSample> samples;  ///< this shard's, in index order
  std::vector<ToleranceSample> corners;  ///< shard 0 only
  bool cancelled = false;
  double seconds = 0;
};

/// Deviation of every tolerance for sample `index` (normal: σ = t/3; uniform on [−t, t]).
std::vector<double> tolerance_deviations(const std::vector<Tolerance>& tolerances, std::uint64_t seed, std::size_t index);

/// Fails when the design has no tolerances, breaks a rule, or the options are out of range (more
/// shards than samples among them: every shard holds at least one sample).
Result<ToleranceRun> run_tolerance_study(const Design& design, const ToleranceOptions& options);

std::string tolerance_run_to_json(const ToleranceRun& run);
Result<ToleranceRun> tolerance_run_from_json(const std::string& text);
/// Joins the shards of one study into the whole; fails unless they are all the shards of one study.
Result<ToleranceRun> merge_tolerance_runs(std::vector<ToleranceRun> shards);

struct MetricDistribution {
  std::string name, unit;
  bool higher_is_better = true;
  double nominal = 0, mean = 0, standard_deviation = 0, minimum = 0, maximum = 0;
  /// At 1, 5, 50, 95 and 99 % (linear interpolation between order statistics, "type 7").
  std::vector<double> percentiles;
  std::size_t worst_sample = 0;   ///< index of the worst sample (lowest when higher is better)
  double worst_value = 0;
  bool corners_evaluated = false; ///< the whole corner study ran and a corner was valid
  std::size_t worst_corner = 0;   ///< bit mask of the worst valid corner
  double worst_corner_value = 0;
  /// Pearson correlation of each tolerance's deviation with the metric (which tolerance drives the spread).
  std::vector<double> correlation;
  std::vector<double> values;     ///< the valid samples' values, in index order (for histograms)
};

struct ToleranceSummary {
  std::vector<std::string> parameters;  ///< toleranced, in design order
  std::size_t samples = 0, valid_samples = 0;
  std::size_t not_evaluated = 0;  ///< left unevaluated by a cancel (not counted as invalid)
  std::vector<std::pair<std::string, std::size_t>> invalid_by_rule;
  std::size_t corners = 0, valid_corners = 0;
  /// Corners left by a cancel: then the corner study is incomplete and no worst corner is given.
  std::size_t not_evaluated_corners = 0;
  std::vector<MetricDistribution> metrics;  ///< every study metric, in study_metrics() order
};

inline constexpr double tolerance_percentile_levels[] = {0.01, 0.05, 0.50, 0.95, 0.99};

/// The q-quantile (0 ≤ q ≤ 1) of values by linear interpolation between order statistics.
double percentile(std::vector<double> values, double q);

Result<ToleranceSummary> summarise_tolerance_run(const ToleranceRun& run);
std::string tolerance_report(const ToleranceRun& run, const ToleranceSummary& summary);
std::string tolerance_summary_json(const ToleranceRun& run, const ToleranceSummary& summary);
std::string tolerance_samples_csv(const ToleranceRun& run, const ToleranceSummary& summary);
/// Histograms of displacement, real flow, η_vol, η_mec (paper), η_hm and η_total.
std::string tolerance_histograms_svg(const ToleranceSummary& summary, const std::string& title);

}  // namespace gerotor
