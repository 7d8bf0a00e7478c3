// Sweeps: axis parsing, parameter setters with units, parallel evaluation, outputs.
#include "gerotor/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <system_error>
#include <thread>

#include <nlohmann/json.hpp>

#include "gerotor/design_io.hpp"
#include "gerotor/svg_plot.hpp"
#include "gerotor/text.hpp"
#include "strict_json.hpp"

namespace gerotor {
Result<SweepAxis> parse_sweep_axis(const std::string& text) {
  auto parsed = parse_parameter_text(text, rule::sweep_axis, "NAME=START:STOP:STEP[UNIT] or NAME=V1,V2,...[UNIT]", sweepable);
  if (!parsed) return parsed.diagnostics();
  SweepAxis axis;
  axis.parameter = parsed->parameter->name;
  axis.unit = parsed->unit;
  axis.unit_factor = parsed->unit_factor;
  const std::string body = parsed->body;
  auto number = [&](const std::string& s, double& out) {
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return !s.empty() && end == s.c_str() + s.size() && std::isfinite(out);
  };
  if (body.find(':') != std::string::npos) {
    const auto c1 = body.find(':'), c2 = body.find(':', c1 + 1);
    double start = 0, stop = 0, step = 0;
    if (c2 == std::string::npos || !number(body.substr(0, c1), start) || !number(body.substr(c1 + 1, c2 - c1 - 1), stop) ||
        !number(body.substr(c2 + 1), step) || !(step > 0) || stop < start) {
      return Result<SweepAxis>::failure(rule::sweep_axis, "range '" + text + "' must be START:STOP:STEP with STEP > 0 and STOP >= START");
    }
    const double count = std::floor((stop - start) / step + 1e-9) + 1;
    if (count > 100000) return Result<SweepAxis>::failure(rule::sweep_axis, "range '" + text + "' has more than 100000 values");
    for (int i = 0; i < static_cast<int>(count); ++i) axis.values.push_back(start + i * step);
  } else {
    std::size_t from = 0;
    while (from <= body.size()) {
      const auto comma = body.find(',', from);
      double v = 0;
      if (!number(body.substr(from, comma - from), v)) {
        return Result<SweepAxis>::failure(rule::sweep_axis, "value list '" + text + "' must be numbers separated by commas");
      }
      axis.values.push_back(v);
      if (comma == std::string::npos) break;
      from = comma + 1;
    }
    std::sort(axis.values.begin(), axis.values.end());
    axis.values.erase(std::unique(axis.values.begin(), axis.values.end()), axis.values.end());
  }
  if (axis.parameter == "Z") {
    for (double v : axis.values) {
      if (v != std::round(v)) return Result<SweepAxis>::failure(rule::sweep_axis, strprintf("tooth count Z = %g is not a whole number", v));
    }
  }
  return axis;
}

Result<SweepResult> run_sweep(const Design& base, const std::vector<SweepAxis>& axes, const SweepOptions& options) {
  const auto start_time = std::chrono::steady_clock::now();
  SweepResult sweep;
  sweep.axes = axes;
  sweep.shard = options.shard;
  std::size_t total = 1;
  for (const auto& axis : axes) {
    if (axis.values.empty()) return Result<SweepResult>::failure(rule::sweep_axis, "axis '" + axis.parameter + "' has no values");
    total *= axis.values.size();
    if (total > max_sweep_points) {
      return Result<SweepResult>::failure(rule::sweep_axis, strprintf("the sweep would have more than %zu points", max_sweep_points));
    }
  }
  if (options.shard.count == 0 || options.shard.index >= options.shard.count) {
    return Result<SweepResult>::failure(rule::shard, strprintf("shard %zu/%zu does not exist (0 <= I < N)", options.shard.index, options.shard.count));
  }
  if (options.shard.count > total) {
    // Some shards would hold no point (and could not be merged): refuse every one of them alike.
    return Result<SweepResult>::failure(rule::shard, strprintf("--shard %zu/%zu: %zu shards of a grid of %zu points would leave shards with no "
                                                           "point; use at most %zu shards",
                                                           options.shard.index, options.shard.count, options.shard.count, total, total));
  }
  std::vector<std::string> names;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    names.push_back(axes[a].parameter);
    for (std::size_t b = a + 1; b < axes.size(); ++b) {
      const bool same = axes[a].parameter == axes[b].parameter;
      const bool conflict = (axes[a].parameter == "dp" && axes[b].parameter == "outlet_pressure") ||
                            (axes[a].parameter == "outlet_pressure" && axes[b].parameter == "dp");
      if (same || conflict) {
        return Result<SweepResult>::failure(rule::sweep_axis, "axes '" + axes[a].parameter + "' and '" + axes[b].parameter +
                                                              "' set the same quantity");
      }
    }
  }
  sweep.design_json = design_to_json(base);
  sweep.total_points = total;
  sweep.first_point = options.shard.begin(total);
  const std::size_t count = options.shard.end(total) - sweep.first_point;
  sweep.points.resize(count);
  std::vector<double> values_si(count * axes.size());
  for (std::size_t n = 0; n < count; ++n) {
    SweepPoint& point = sweep.points[n];
    point.axis_values.resize(axes.size());
    std::size_t rest = sweep.first_point + n;
    for (std::size_t a = axes.size(); a-- > 0;) {
      const std::size_t i = rest % axes[a].values.size();
      rest /= axes[a].values.size();
      point.axis_values[a] = axes[a].values[i];
      values_si[n * axes.size() + a] = axes[a].values[i] * axes[a].unit_factor;
    }
  }
  StudyOptions study;
  study.threads = options.threads;
  study.progress = options.progress;
  study.cancel = options.cancel;
  study.exploration_resolution = options.exploration_resolution;
  auto evaluated = evaluate_variants(base, names, values_si, study, &sweep.shared_geometry);
  if (!evaluated) return evaluated.diagnostics();
  std::vector<Evaluation> evaluations = std::move(evaluated).value();
  for (std::size_t n = 0; n < count; ++n) {
    Evaluation& e = evaluations[n];
    SweepPoint& point = sweep.points[n];
    static_cast<Evaluation&>(point) = std::move(e);
    if (point.state == EvaluationState::cancelled) sweep.cancelled = true;
  }
  sweep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return sweep;
}

std::string sweep_to_csv(const SweepResult& sweep) {
  std::string csv;
  for (const auto& axis : sweep.axes) csv += axis.parameter + (axis.unit.empty() ? "" : "_" + axis.unit) + ",";
  csv += "valid";
  for (const auto& m : sweep_metrics()) csv += "," + study_metric_column(m);
  csv += ",rule\n";
  for (const auto& p : sweep.points) {
    for (double v : p.axis_values) csv += strprintf("%.10g,", v);
    csv += p.valid() ? "1" : "0";
    for (std::size_t i = 0; i < sweep_metrics().size(); ++i) csv += p.valid() ? strprintf(",%.10g", p.metrics[i]) : ",";
    csv += "," + p.rule() + "\n";
  }
  return csv;
}

std::string sweep_to_json(const SweepResult& sweep) {
  nlohmann::ordered_json root;
  root["format"] = "gerotor-studio-sweep";
  root["version"] = 1;
  root["study"] = sweep.study;
  if (!sweep.metric.empty()) root["metric"] = sweep.metric;
  root["shared_geometry"] = sweep.shared_geometry;
  root["cancelled"] = sweep.cancelled;
  root["total_points"] = sweep.total_points;
  root["first_point"] = sweep.first_point;
  root["shard"] = {{"index", sweep.shard.index}, {"count", sweep.shard.count}};
  root["design"] = nlohmann::ordered_json::parse(sweep.design_json.empty() ? "{}" : sweep.design_json);
  nlohmann::ordered_json axes = nlohmann::ordered_json::array();
  for (const auto& a : sweep.axes) {
    axes.push_back({{"parameter", a.parameter}, {"unit", a.unit}, {"unit_factor", a.unit_factor}, {"values", a.values}});
  }
  root["axes"] = axes;
  nlohmann::ordered_json metrics = nlohmann::ordered_json::array();
  for (const auto& m : sweep_metrics()) metrics.push_back({{"name", m.name}, {"unit", m.unit}, {"description", m.description}});
  root["metrics"] = metrics;
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (const auto& p : sweep.points) {
    nlohmann::ordered_json point;
    point["axis_values"] = p.axis_values;
    point["valid"] = p.valid();
    if (p.valid()) {
      point["metrics"] = p.metrics;
    } else {
      // A point a cancel left: rule and rules say not_evaluated.
      point["rule"] = p.rule();
      point["rules"] = p.unevaluated() ? std::vector<std::string>{rule::not_evaluated} : p.rules;
      point["message"] = p.message;
    }
    points.push_back(point);
  }
  root["points"] = points;
  return root.dump(1) + "\n";
}

Result<std::string> sweep_to_feasibility_svg(const SweepResult& sweep, const std::string& metric, const std::string& title) {
  const int column = find_study_metric(metric);
  if (column < 0) return Result<std::string>::failure(rule::sweep_metric, "unknown metric '" + metric + "' (known: " + study_metric_names() + ")");
  if (sweep.axes.size() != 2) return Result<std::string>::failure(rule::sweep_axis, "a feasible-region map needs two axes");
  if (sweep.points.size() != sweep.axes[0].values.size() * sweep.axes[1].values.size()) {
    return Result<std::string>::failure(rule::sweep_axis, "a map of one shard cannot be drawn: merge the shards first");
  }
  std::vector<double> values;
  std::vector<std::string> rules;
  for (const auto& p : sweep.points) {
    values.push_back(p.valid() ? p.metrics[static_cast<std::size_t>(column)] : std::numeric_limits<double>::quiet_NaN());
    rules.push_back(p.rule());
  }
  PlotLabels labels;
  labels.title = title;
  labels.value_label = study_metric_label(study_metrics()[static_cast<std::size_t>(column)]);
  labels.x_label = sweep.axes[1].parameter + (sweep.axes[1].unit.empty() ? "" : " [" + sweep.axes[1].unit + "]");
  labels.y_label = sweep.axes[0].parameter + (sweep.axes[0].unit.empty() ? "" : " [" + sweep.axes[0].unit + "]");
  return feasibility_map_svg(sweep.axes[1].values, sweep.axes[0].values, values, rules, labels);
}

Result<std::string> sweep_to_svg(const SweepResult& sweep, const std::string& metric, const std::string& title) {
  if (sweep.points.size() != sweep.total_points && sweep.total_points != 0) {
    return Result<std::string>::failure(rule::sweep_axis, "a plot of one shard cannot be drawn: merge the shards first");
  }
  const int found = find_study_metric(metric);
  if (found < 0) return Result<std::string>::failure(rule::sweep_metric, "unknown metric '" + metric + "' (known: " + study_metric_names() + ")");
  const auto column = static_cast<std::size_t>(found);
  std::vector<double> values;
  for (const auto& p : sweep.points) values.push_back(p.valid() ? p.metrics[column] : std::numeric_limits<double>::quiet_NaN());
  auto axis_label = [](const SweepAxis& a) { return a.parameter + (a.unit.empty() ? "" : " [" + a.unit + "]"); };
  PlotLabels labels;
  labels.title = title;
  labels.value_label = study_metric_label(study_metrics()[column]);
  if (sweep.axes.size() == 1) {
    labels.x_label = axis_label(sweep.axes[0]);
    labels.y_label = labels.value_label;
    return line_plot_svg(sweep.axes[0].values, values, labels);
  }
  if (sweep.axes.size() == 2) {
    // Points are row-major with the second axis fastest: x = second axis, y = first, as in the paper's maps.
    labels.x_label = axis_label(sweep.axes[1]);
    labels.y_label = axis_label(sweep.axes[0]);
    return heat_map_svg(sweep.axes[1].values, sweep.axes[0].values, values, labels);
  }
  return Result<std::string>::failure(rule::sweep_axis, "an SVG plot needs one or two axes");
}

}  // namespace gerotor

namespace gerotor {

Result<SweepResult> sweep_from_json(const std::string& text) {
  auto bad = [](const std::string& why) { return Result<SweepResult>::failure(rule::sweep_file, why); };
  try {
    auto parsed = parse_strict_json(text, rule::sweep_file);  // depth bounded, duplicate keys refused
    if (!parsed) return parsed.diagnostics();
    const nlohmann::json root = std::move(parsed).value();
    if (!root.is_object() || root.value("format", "") != "gerotor-studio-sweep") return bad("not a gerotor-studio-sweep JSON file");
    if (root.value("version", 0) != 1) return bad("unsupported sweep file version");
    SweepResult sweep;
    sweep.study = root.value("study", "sweep");
    sweep.metric = root.value("metric", "");
    if (!sweep.metric.empty() && find_study_metric(sweep.metric) < 0) return bad("unknown metric '" + one_line_excerpt(sweep.metric) + "'");
    sweep.shared_geometry = root.at("shared_geometry").get<bool>();
    sweep.cancelled = root.at("cancelled").get<bool>();
    sweep.total_points = root.at("total_points").get<std::size_t>();
    sweep.first_point = root.at("first_point").get<std::size_t>();
    sweep.shard.index = root.at("shard").at("index").get<std::size_t>();
    sweep.shard.count = root.at("shard").at("count").get<std::size_t>();
    sweep.design_json = root.at("design").dump(2) + "\n";
    for (const auto& a : root.at("axes")) {
      SweepAxis axis;
      axis.parameter = a.at("parameter").get<std::string>();
      axis.unit = a.at("unit").get<std::string>();
      axis.unit_factor = a.at("unit_factor").get<double>();
      axis.values = a.at("values").get<std::vector<double>>();
      sweep.axes.push_back(std::move(axis));
    }
    const std::size_t metric_count = sweep_metrics().size();
    if (root.at("metrics").size() != metric_count) return bad("the file's metrics differ from this version's");
    for (const auto& p : root.at("points")) {
      SweepPoint point;
      point.axis_values = p.at("axis_values").get<std::vector<double>>();
      if (p.at("valid").get<bool>()) {
        point.state = EvaluationState::valid;
        point.metrics = p.at("metrics").get<std::vector<double>>();
        if (point.metrics.size() != metric_count) return bad("a point has the wrong number of metrics");
      } else {
        const auto rule = p.at("rule").get<std::string>();
        point.rules = p.at("rules").get<std::vector<std::string>>();
        point.message = p.at("message").get<std::string>();
        // Only a cancel writes not_evaluated; a point's rule is the first of its rules.
        const bool cancelled = rule == rule::not_evaluated || (!point.rules.empty() && point.rules.front() == rule::not_evaluated);
        point.state = cancelled ? EvaluationState::cancelled : EvaluationState::invalid;
        if (cancelled) point.rules.clear();
        if (!cancelled && rule != (point.rules.empty() ? std::string() : point.rules.front())) {
          return bad("a point's rule '" + one_line_excerpt(rule) + "' is not the first of its rules");
        }
      }
      if (point.axis_values.size() != sweep.axes.size()) return bad("a point has the wrong number of axis values");
      sweep.points.push_back(std::move(point));
    }
    std::size_t grid = 1;
    for (const auto& axis : sweep.axes) {
      if (axis.values.empty() || axis.values.size() > max_sweep_points) return bad("an axis has no values or too many");
      grid *= axis.values.size();
      if (grid > max_sweep_points) return bad(strprintf("the grid has more than %zu points", max_sweep_points));
      const DesignParameter* p = find_design_parameter(axis.parameter);
      if (p == nullptr || !(axis.unit_factor > 0) || !std::isfinite(axis.unit_factor)) return bad("axis '" + one_line_excerpt(axis.parameter) + "' is not a parameter with a unit");
    }
    if (sweep.total_points != grid) return bad(strprintf("total_points %zu is not the grid's %zu", sweep.total_points, grid));
    if (sweep.shard.count == 0 || sweep.shard.count > 100000 || sweep.shard.index >= sweep.shard.count ||
        sweep.first_point != sweep.shard.begin(sweep.total_points) ||
        sweep.points.size() != sweep.shard.end(sweep.total_points) - sweep.first_point) {
      return bad(strprintf("the shard %zu/%zu does not hold its points of the %zu", sweep.shard.index, sweep.shard.count, sweep.total_points));
    }
    // Each point sits where its index says (the last axis varies fastest).
    for (std::size_t n = 0; n < sweep.points.size(); ++n) {
      std::size_t rest = sweep.first_point + n;
      for (std::size_t a = sweep.axes.size(); a-- > 0;) {
        const std::size_t i = rest % sweep.axes[a].values.size();
        rest /= sweep.axes[a].values.size();
        if (sweep.points[n].axis_values[a] != sweep.axes[a].values[i]) return bad(strprintf("point %zu is not at its grid position", sweep.first_point + n));
      }
      for (double v : sweep.points[n].metrics) {
        if (!std::isfinite(v)) return bad(strprintf("point %zu has a non-finite metric", sweep.first_point + n));
      }
    }
    return sweep;
  } catch (const nlohmann::json::exception& error) {
    return bad(std::string("malformed sweep file: ") + one_line_excerpt(error.what(), 200));
  }
}

Result<SweepResult> merge_sweeps(std::vector<SweepResult> shards) {
  auto bad = [](const std::string& why) { return Result<SweepResult>::failure(rule::merge, why); };
  if (shards.empty()) return bad("nothing to merge");
  std::sort(shards.begin(), shards.end(), [](const SweepResult& a, const SweepResult& b) { return a.shard.index < b.shard.index; });
  const SweepResult& first = shards.front();
  const std::size_t count = first.shard.count;
  std::vector<std::size_t> given;
  for (const auto& shard : shards) given.push_back(shard.shard.index);
  if (shards.size() != count) return bad(shard_count_message(given, count));
  SweepResult merged = first;
  merged.points.clear();
  merged.shard = Shard{};
  merged.first_point = 0;
  merged.seconds = 0;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    SweepResult& s = shards[i];
    if (s.shard.count != count || s.shard.index != i) return bad(shard_count_message(given, count));
    if (s.total_points != first.total_points || s.design_json != first.design_json || s.study != first.study ||
        s.metric != first.metric || s.axes.size() != first.axes.size()) {
      return bad(strprintf("shard %zu/%zu is from a different study (design or grid)", i, count));
    }
    for (std::size_t a = 0; a < s.axes.size(); ++a) {
      if (s.axes[a].parameter != first.axes[a].parameter || s.axes[a].unit != first.axes[a].unit ||
          s.axes[a].values != first.axes[a].values) {
        return bad(strprintf("shard %zu/%zu is from a different study (axis %s)", i, count, s.axes[a].parameter.c_str()));
      }
    }
    merged.cancelled = merged.cancelled || s.cancelled;
    merged.shared_geometry = merged.shared_geometry && s.shared_geometry;
    merged.seconds += s.seconds;
    for (auto& p : s.points) merged.points.push_back(std::move(p));
  }
  return merged;
}

}  // namespace gerotor
