// Parameter sweeps over one or two axes (any design or operating parameter), evaluated in parallel.
// When only clearances, operating values or leakage settings vary, the geometry (rotors, ports,
// chamber rates, leak-path curvatures) is built once and each point costs microseconds.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "gerotor/design.hpp"
#include "gerotor/parameters.hpp"
#include "gerotor/result.hpp"
#include "gerotor/study.hpp"

namespace gerotor {

inline constexpr std::size_t max_sweep_points = 1000000;
inline constexpr int max_sweep_threads = 256;


struct SweepAxis {
  std::string parameter;
  std::string unit;           ///< as given (or the default)
  double unit_factor = 1;     ///< SI per unit
  std::vector<double> values; ///< in the axis unit
};

/// Parses "jp=10:100:10um" (start:stop:step, unit suffix optional) or "jp=10,20,50um" (a list).
Result<SweepAxis> parse_sweep_axis(const std::string& text);

using SweepMetric = StudyMetric;
/// Metrics every sweep point reports, in order (the study metrics table).
inline const std::vector<SweepMetric>& sweep_metrics() { return study_metrics(); }

namespace rule {
/// A sweep axis that cannot be parsed or used, or a plot the axes cannot give.
inline constexpr const char* sweep_axis = "sweep_axis";
/// A metric that is not in the study metrics table.
inline constexpr const char* sweep_metric = "sweep_metric";
/// A sweep or map JSON file (a shard to merge) that cannot be read.
inline constexpr const char* sweep_file = "sweep_file";
}  // namespace rule

/// One grid point: its axis values and its evaluation (state, rules, message, metrics; see Evaluation).
struct SweepPoint : Evaluation {
  std::vector<double> axis_values;  ///< in the axis units
};

struct SweepOptions {
  int threads = 0;  ///< 0: all cores
  /// Called from the calling thread about ten times a second with (done, total).
  std::function<void(std::size_t, std::size_t)> progress;
  const std::atomic<bool>* cancel = nullptr;  ///< set by another thread to stop early
  Shard shard;  ///< evaluate only this shard's points (see merge_sweeps)
  bool exploration_resolution = false;  ///< each point at exploration_resolution() of its own geometry
};

struct SweepResult {
  std::vector<SweepAxis> axes;
  std::vector<SweepPoint> points;  ///< row-major: the last axis varies fastest; only the shard's when sharded
  std::size_t first_point = 0;     ///< index of points[0] in the whole grid
  std::size_t total_points = 0;    ///< points in the whole grid
  Shard shard;
  std::string study = "sweep";     ///< "sweep" or "map" (a feasible-region map), for merging and drawing
  std::string metric;              ///< the metric the command plots (kept in shard files for the merge)
  std::string design_json;         ///< the base design (canonical text), so shards can be checked before merging
  bool shared_geometry = false;    ///< true when one geometry served every point
  bool cancelled = false;
  double seconds = 0;
};

/// Fails when the axes or the shard are wrong (more shards than points among them: every shard holds
/// a point) or when the base design cannot give a shared geometry (its rules are returned); invalid
/// points are reported as invalid, never dropped.
Result<SweepResult> run_sweep(const Design& base, const std::vector<SweepAxis>& axes, const SweepOptions& options);

/// Joins the shards of one sweep (any order) into the whole sweep; fails unless they are shards of the
/// same grid that cover it exactly once.
Result<SweepResult> merge_sweeps(std::vector<SweepResult> shards);
/// Reads a sweep back from sweep_to_json's text (for merging shards).
Result<SweepResult> sweep_from_json(const std::string& text);

std::string sweep_to_csv(const SweepResult& sweep);
std::string sweep_to_json(const SweepResult& sweep);
/// Feasible-region map of the named metric over two axes: invalid cells coloured by the rule they break.
Result<std::string> sweep_to_feasibility_svg(const SweepResult& sweep, const std::string& metric, const std::string& title);
/// Heat map (two axes) or line plot (one axis) of the named metric.
Result<std::string> sweep_to_svg(const SweepResult& sweep, const std::string& metric, const std::string& title);

}  // namespace gerotor
