// Summaries and report texts of finished studies (see study_summary.hpp).
#include "gerotor/study_summary.hpp"

#include <algorithm>

#include "gerotor/text.hpp"
#include "gerotor/units.hpp"

namespace gerotor {

const RuleCount* SweepSummary::most_common_rule() const {
  const auto most = std::max_element(invalid_by_rule.begin(), invalid_by_rule.end(),
                                     [](const RuleCount& a, const RuleCount& b) { return a.count < b.count; });
  return most == invalid_by_rule.end() ? nullptr : &*most;
}

SweepSummary summarize(const SweepResult& sweep, std::size_t metric) {
  SweepSummary summary;
  summary.metric = metric;
  (void)study_metrics().at(metric);
  summary.points = sweep.points.size();
  for (std::size_t i = 0; i < sweep.points.size(); ++i) {
    const SweepPoint& p = sweep.points[i];
    if (p.valid()) {
      ++summary.valid;
      const double v = p.metrics.at(metric);
      if (!summary.highest || v > sweep.points[*summary.highest].metrics[metric]) summary.highest = i;
      if (!summary.lowest || v < sweep.points[*summary.lowest].metrics[metric]) summary.lowest = i;
      continue;
    }
    const std::string rule = p.rule();
    auto it = std::find_if(summary.invalid_by_rule.begin(), summary.invalid_by_rule.end(),
                           [&](const RuleCount& r) { return r.rule == rule; });
    if (it == summary.invalid_by_rule.end()) {
      summary.invalid_by_rule.push_back({rule, 1});
    } else {
      ++it->count;
    }
  }
  summary.bounding_rules = bounding_rules(sweep);
  return summary;
}

SweepSummary summarize(const SweepResult& sweep, const std::string& metric) { return summarize(sweep, study_metric_index(metric)); }

std::vector<std::string> bounding_rules(const SweepResult& map) {
  std::vector<std::string> bounding;
  if (map.points.size() != map.total_points || map.axes.size() != 2) return bounding;
  const std::size_t nx = map.axes[1].values.size(), ny = map.axes[0].values.size();
  if (map.points.size() != nx * ny) return bounding;
  const auto valid = [&](std::size_t iy, std::size_t ix) { return map.points[iy * nx + ix].valid(); };
  for (std::size_t iy = 0; iy < ny; ++iy) {
    for (std::size_t ix = 0; ix < nx; ++ix) {
      const SweepPoint& p = map.points[iy * nx + ix];
      if (p.valid()) continue;
      const std::string rule = p.rule();
      if (std::find(bounding.begin(), bounding.end(), rule) != bounding.end()) continue;
      const bool next_to_valid = (ix > 0 && valid(iy, ix - 1)) || (ix + 1 < nx && valid(iy, ix + 1)) ||
                                 (iy > 0 && valid(iy - 1, ix)) || (iy + 1 < ny && valid(iy + 1, ix));
      if (next_to_valid) bounding.push_back(rule);
    }
  }
  return bounding;
}

std::string sweep_point_location(const SweepResult& sweep, const SweepPoint& point) {
  std::string text;
  for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
    text += strprintf("%s%s = %g %s", a ? ", " : "", sweep.axes[a].parameter.c_str(), point.axis_values[a], sweep.axes[a].unit.c_str());
  }
  return text;
}

namespace {

/// "highest 0.95 at jp = 10 um; lowest 0.9 at jp = 50 um" of the summarised metric.
std::string extremes_text(const SweepResult& sweep, const SweepSummary& summary) {
  const SweepPoint& best = sweep.points[*summary.highest];
  const SweepPoint& worst = sweep.points[*summary.lowest];
  return strprintf("highest %.6g at %s; lowest %.6g at %s\n", best.metrics[summary.metric], sweep_point_location(sweep, best).c_str(),
                   worst.metrics[summary.metric], sweep_point_location(sweep, worst).c_str());
}

std::string no_valid_point_text(const char* study, const RuleCount& most, std::size_t points) {
  // Still a result (which rule each point breaks), written with exit code 0.
  return strprintf("no valid point in the %s: every point breaks a rule (most often %s, %zu of %zu)\n", study, most.rule.c_str(),
                   most.count, points);
}

}  // namespace

std::string sweep_report_text(const SweepResult& s, const SweepSummary& summary, int threads) {
  const StudyMetric& metric = study_metrics()[summary.metric];
  std::string text = strprintf("sweep: %zu points, %zu valid, %zu invalid; %s geometry; %.3f s on %s\n", summary.points, summary.valid,
                               summary.invalid(), s.shared_geometry ? "one shared" : "per-point", s.seconds,
                               threads > 0 ? std::to_string(threads).append(" thread(s)").c_str() : "all cores");
  if (summary.highest) {
    text += strprintf("%s [%s]: ", metric.name, metric.unit) + extremes_text(s, summary);
  } else if (const RuleCount* most = summary.most_common_rule()) {
    text += no_valid_point_text("sweep", *most, summary.points);
  }
  std::size_t shown = 0;
  for (const auto& p : s.points) {
    if (p.valid() || shown >= 10) continue;
    text += "  invalid at " + sweep_point_location(s, p) + ": " + p.rule() + ": " + p.message + "\n";
    ++shown;
  }
  if (summary.invalid() > shown) text += strprintf("  ... and %zu more invalid points\n", summary.invalid() - shown);
  if (s.cancelled) text += "  (cancelled before the end)\n";
  return text;
}

std::string map_report_text(const SweepResult& s, const SweepSummary& summary) {
  const bool whole = s.points.size() == s.total_points;
  std::string text = strprintf("map: %zu of %zu points%s, %zu valid (%.1f %%), %zu invalid%s\n", summary.points, s.total_points,
                               whole ? "" : strprintf(" (shard %zu/%zu)", s.shard.index, s.shard.count).c_str(), summary.valid,
                               summary.points == 0 ? 0.0 : 100.0 * static_cast<double>(summary.valid) / static_cast<double>(summary.points),
                               summary.invalid(), s.seconds > 0 ? strprintf("; %.3f s", s.seconds).c_str() : "");
  std::vector<RuleCount> rules = summary.invalid_by_rule;
  if (!rules.empty()) {
    text += "invalid points by the first rule they break (* = the rule also bounds the valid region):\n";
    std::sort(rules.begin(), rules.end(), [](const RuleCount& a, const RuleCount& b) { return a.count > b.count; });
    for (const auto& [rule, count] : rules) {
      const bool bounds = std::find(summary.bounding_rules.begin(), summary.bounding_rules.end(), rule) != summary.bounding_rules.end();
      text += strprintf("  %-26s %zu%s\n", rule.c_str(), count, bounds ? "  *" : "");
    }
  }
  if (summary.valid == 0 && !rules.empty()) text += no_valid_point_text("map", rules.front(), summary.points);
  if (summary.highest) {
    const StudyMetric& m = study_metrics()[summary.metric];
    text += strprintf("%s [%s] inside the valid region: ", m.name, m.unit) + extremes_text(s, summary);
  }
  if (s.cancelled) text += "(cancelled before the end)\n";
  return text;
}

std::string merged_sweep_report_text(const SweepResult& sweep, std::size_t shard_files) {
  return strprintf("merged %zu shards: %zu points%s\n", shard_files, sweep.points.size(),
                   sweep.cancelled ? " (partial: some shards were cancelled)" : "");
}

std::string no_valid_sample_reason(const ToleranceSummary& summary) {
  const std::size_t evaluated = summary.samples - summary.not_evaluated;
  if (evaluated == 0) return summary.samples == 0 ? "the run holds no sample" : "cancelled before any sample was evaluated";
  auto rules = summary.invalid_by_rule;
  std::stable_sort(rules.begin(), rules.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::string why = strprintf("all %zu evaluated samples break a rule, most often %s (%zu of %zu)", evaluated,
                              rules.front().first.c_str(), rules.front().second, evaluated);
  for (std::size_t i = 1; i < rules.size() && i < 4; ++i) why += strprintf(", then %s (%zu)", rules[i].first.c_str(), rules[i].second);
  if (summary.not_evaluated > 0) why += strprintf("; %zu not evaluated (cancelled)", summary.not_evaluated);
  return why;
}

std::string tolerance_outcome_text(const ToleranceRun& run, const ToleranceSummary& summary) {
  std::string text;
  if (summary.valid_samples > 0) {
    text = tolerance_report(run, summary);
  } else {
    // A shard with no valid sample is still a part of the study: its samples are written for the merge.
    text = strprintf("no valid sample in this shard: %s; 'gerotor merge' counts them with the other shards'\n",
                     no_valid_sample_reason(summary).c_str());
  }
  if (!run.shard.whole()) {
    text = strprintf("(shard %zu/%zu: samples %zu to %zu of %zu, counted from 0; merge the shards' --run files with 'gerotor merge')\n",
                     run.shard.index, run.shard.count, run.shard.begin(run.total_samples), run.shard.end(run.total_samples) - 1,
                     run.total_samples) +
           text;
  }
  return text;
}

std::string infeasible_population_reason(const OptimizationRun& run) {
  std::vector<std::pair<std::string, std::size_t>> reasons;
  const auto count = [&](Feasibility feasibility) {
    return static_cast<std::size_t>(std::count_if(run.population.begin(), run.population.end(),
                                                  [&](const Candidate& member) { return member.feasibility == feasibility; }));
  };
  const std::size_t too_large = count(Feasibility::too_large);
  if (too_large > 0) reasons.emplace_back(strprintf("outer diameter above %g mm", run.settings.max_outer_diameter_m / units::mm), too_large);
  const std::size_t invalid = count(Feasibility::invalid);
  if (invalid > 0) reasons.emplace_back("a validity rule broken (see 'gerotor map' over the same bounds)", invalid);
  std::string why;
  for (const auto& [what, n] : reasons) why += strprintf("%s%zu with %s", why.empty() ? "" : "; ", n, what.c_str());
  return why;
}

}  // namespace gerotor
