// Monte Carlo tolerance analysis: sampling, shards and merge, distributions, report and outputs.
#include "gerotor/tolerance.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "gerotor/design_io.hpp"
#include "gerotor/parameters.hpp"
#include "gerotor/random.hpp"
#include "gerotor/svg_plot.hpp"
#include "gerotor/text.hpp"
#include "gerotor/validation.hpp"
#include "strict_json.hpp"

namespace gerotor {
namespace {

using nlohmann::ordered_json;

/// An evaluation as the run file holds it: valid and its metrics, or its rules and message (a sample a
/// cancel left: rules ["not_evaluated"]).
ordered_json evaluation_json(const Evaluation& e) {
  ordered_json j;
  j["valid"] = e.valid();
  if (e.valid()) {
    j["metrics"] = e.metrics;
  } else {
    j["rules"] = e.unevaluated() ? std::vector<std::string>{rule::not_evaluated} : e.rules;
    j["message"] = e.message;
  }
  return j;
}

Evaluation evaluation_from(const nlohmann::json& j) {
  if (j.at("valid").get<bool>()) {
    Evaluation e = Evaluation::valid_with(j.at("metrics").get<std::vector<double>>());
    if (e.metrics.size() != study_metrics().size()) throw std::runtime_error("an evaluation has the wrong number of metrics");
    return e;
  }
  Evaluation e = Evaluation::invalid_with(j.at("rules").get<std::vector<std::string>>(), j.at("message").get<std::string>());
  if (!e.rules.empty() && e.rules.front() == rule::not_evaluated) {  // only a cancel writes it
    e.state = EvaluationState::cancelled;
    e.rules.clear();
  }
  return e;
}

ordered_json samples_json(const std::vector<ToleranceSample>& samples) {
  ordered_json list = ordered_json::array();
  for (const auto& s : samples) {
    ordered_json j = evaluation_json(s.evaluation);
    j["index"] = s.index;
    j["deviation_si"] = s.deviation_si;
    list.push_back(j);
  }
  return list;
}

std::vector<ToleranceSample> samples_from(const nlohmann::json& list, std::size_t width) {
  std::vector<ToleranceSample> samples;
  for (const auto& j : list) {
    ToleranceSample s;
    s.index = j.at("index").get<std::size_t>();
    s.deviation_si = j.at("deviation_si").get<std::vector<double>>();
    if (s.deviation_si.size() != width) throw std::runtime_error("a sample has the wrong number of deviations");
    s.evaluation = evaluation_from(j);
    samples.push_back(std::move(s));
  }
  return samples;
}

const char* unit_label(const DesignParameter& p) { return *p.unit_key() ? p.unit_key() : "-"; }

}  // namespace

std::vector<double> tolerance_deviations(const std::vector<Tolerance>& tolerances, std::uint64_t seed, std::size_t index) {
  Random random(seed, index);
  std::vector<double> deviations;
  deviations.reserve(tolerances.size());
  for (const Tolerance& t : tolerances) {
    if (t.distribution == ToleranceDistribution::normal) {
      deviations.push_back(t.plus_minus_si / 3 * random.normal());
    } else {
      deviations.push_back(t.plus_minus_si * (2 * random.uniform() - 1));
    }
  }
  return deviations;
}

Result<ToleranceRun> run_tolerance_study(const Design& design, const ToleranceOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (design.tolerances.empty()) {
    return Result<ToleranceRun>::failure(rule::tolerances, "the design has no tolerances: add a \"tolerances\" list to the design file "
                                                           "(see docs/exploration.md)");
  }
  if (options.samples < 1 || options.samples > max_tolerance_samples) {
    return Result<ToleranceRun>::failure(rule::tolerance_samples, strprintf("--samples %zu must be between 1 and %zu", options.samples,
                                                                       max_tolerance_samples));
  }
  if (options.shard.count == 0 || options.shard.count > 100000 || options.shard.index >= options.shard.count) {
    return Result<ToleranceRun>::failure(rule::shard, "the shard does not exist (0 <= I < N <= 100000)");
  }
  if (options.shard.count > options.samples) {
    // Some shards would hold no sample (and could not be summarised or merged): refuse every one alike.
    return Result<ToleranceRun>::failure(rule::shard, strprintf("--shard %zu/%zu: %zu shards of %zu samples would leave shards with no sample; "
                                                            "use at most %zu shards",
                                                            options.shard.index, options.shard.count, options.shard.count,
                                                            options.samples, options.samples));
  }
  const std::size_t in_shard = options.shard.end(options.samples) - options.shard.begin(options.samples);
  if (in_shard > max_tolerance_samples_per_shard) {
    return Result<ToleranceRun>::failure(rule::tolerance_samples, strprintf("%zu samples in one run is more than %zu: split the study with "
                                                                       "--shard I/N (N >= %zu)", in_shard, max_tolerance_samples_per_shard,
                                                                       (options.samples + max_tolerance_samples_per_shard - 1) / max_tolerance_samples_per_shard));
  }
  Design base = design;
  if (options.exploration_resolution) base.resolution = exploration_resolution(base.geometry);
  Diagnostics problems = validate(base);
  if (!problems.empty()) return problems;

  ToleranceRun run;
  run.design_json = design_to_json(design);
  run.total_samples = options.samples;
  run.seed = options.seed;
  run.shard = options.shard;
  run.exploration_resolution = options.exploration_resolution;
  std::vector<std::string> names;
  std::vector<double> nominal;
  for (const Tolerance& t : design.tolerances) {
    names.push_back(t.parameter);
    nominal.push_back(design_parameter_value(base, t.parameter));
  }
  const std::size_t width = names.size();

  auto nominal_run = evaluate_variants(base, {}, {}, StudyOptions{});
  if (!nominal_run) return nominal_run.diagnostics();
  run.nominal = nominal_run->front();
  if (!run.nominal.valid()) {
    return Result<ToleranceRun>::failure(run.nominal.rule().empty() ? std::string(rule::invalid) : run.nominal.rule(),
                                         "the nominal design cannot be analysed: " + run.nominal.message);
  }

  // This shard's samples, then (shard 0) the corners, in one parallel batch.
  const std::size_t first = options.shard.begin(options.samples), last = options.shard.end(options.samples);
  for (std::size_t i = first; i < last; ++i) {
    ToleranceSample s;
    s.index = i;
    s.deviation_si = tolerance_deviations(design.tolerances, options.seed, i);
    run.samples.push_back(std::move(s));
  }
  if (options.corners && options.shard.index == 0 && width <= max_corner_tolerances) {
    for (std::size_t mask = 0; mask < (std::size_t{1} << width); ++mask) {
      ToleranceSample s;
      s.index = mask;
      for (std::size_t k = 0; k < width; ++k) s.deviation_si.push_back(((mask >> k) & 1U) != 0 ? design.tolerances[k].plus_minus_si
                                                                                                : -design.tolerances[k].plus_minus_si);
      run.corners.push_back(std::move(s));
    }
  }
  std::vector<double> values;
  values.reserve((run.samples.size() + run.corners.size()) * width);
  for (const auto* list : {&run.samples, &run.corners}) {
    for (const auto& s : *list) {
      for (std::size_t k = 0; k < width; ++k) values.push_back(nominal[k] + s.deviation_si[k]);
    }
  }
  auto evaluated = evaluate_variants(base, names, values, options.study);
  if (!evaluated) return evaluated.diagnostics();
  std::size_t n = 0;
  for (auto* list : {&run.samples, &run.corners}) {
    for (auto& s : *list) {
      s.evaluation = std::move((*evaluated)[n++]);
      if (s.evaluation.unevaluated()) run.cancelled = true;
    }
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

std::string tolerance_run_to_json(const ToleranceRun& run) {
  ordered_json root;
  root["format"] = "gerotor-studio-tolerance-run";
  root["version"] = 1;
  root["seed"] = run.seed;
  root["total_samples"] = run.total_samples;
  root["shard"] = {{"index", run.shard.index}, {"count", run.shard.count}};
  root["exploration_resolution"] = run.exploration_resolution;
  root["cancelled"] = run.cancelled;
  root["seconds"] = run.seconds;
  ordered_json metrics = ordered_json::array();
  for (const auto& m : study_metrics()) metrics.push_back(m.name);
  root["metrics"] = metrics;
  root["design"] = ordered_json::parse(run.design_json);
  root["nominal"] = evaluation_json(run.nominal);
  root["samples"] = samples_json(run.samples);
  root["corners"] = samples_json(run.corners);
  return root.dump(1) + "\n";
}

Result<ToleranceRun> tolerance_run_from_json(const std::string& text) {
  auto bad = [](const std::string& why) { return Result<ToleranceRun>::failure(rule::tolerance_file, why); };
  try {
    auto parsed = parse_strict_json(text, rule::tolerance_file);  // depth bounded, duplicate keys refused
    if (!parsed) return parsed.diagnostics();
    const nlohmann::json root = std::move(parsed).value();
    if (!root.is_object() || root.value("format", "") != "gerotor-studio-tolerance-run") {
      return bad("not a gerotor-studio-tolerance-run JSON file");
    }
    if (root.value("version", 0) != 1) return bad("unsupported tolerance file version");
    if (root.at("metrics").size() != study_metrics().size()) return bad("the file's metrics differ from this version's");
    ToleranceRun run;
    run.seed = root.at("seed").get<std::uint64_t>();
    run.total_samples = root.at("total_samples").get<std::size_t>();
    run.shard.index = root.at("shard").at("index").get<std::size_t>();
    run.shard.count = root.at("shard").at("count").get<std::size_t>();
    run.exploration_resolution = root.at("exploration_resolution").get<bool>();
    run.cancelled = root.at("cancelled").get<bool>();
    run.seconds = root.at("seconds").get<double>();
    run.design_json = root.at("design").dump(2) + "\n";
    auto design = parse_design_json(run.design_json);
    if (!design) return bad("the embedded design does not parse: " + design.diagnostics().front().message);
    run.design_json = design_to_json(*design);
    const std::size_t width = design->tolerances.size();
    if (width == 0 || !validate_tolerances(design->tolerances).empty()) return bad("the embedded design's tolerances are missing or invalid");
    if (run.total_samples < 1 || run.total_samples > max_tolerance_samples || run.shard.count == 0 || run.shard.count > 100000 ||
        run.shard.index >= run.shard.count) {
      return bad(strprintf("%zu samples in shard %zu/%zu is out of range", run.total_samples, run.shard.index, run.shard.count));
    }
    run.nominal = evaluation_from(root.at("nominal"));
    if (!run.nominal.valid()) return bad("the nominal design is not valid");
    run.samples = samples_from(root.at("samples"), width);
    run.corners = samples_from(root.at("corners"), width);
    if (run.samples.size() != run.shard.end(run.total_samples) - run.shard.begin(run.total_samples)) {
      return bad(strprintf("shard %zu/%zu does not hold its samples of the %zu", run.shard.index, run.shard.count, run.total_samples));
    }
    // Each sample's deviations are those its seed and index give: anything else is not this study.
    for (std::size_t i = 0; i < run.samples.size(); ++i) {
      if (run.samples[i].index != run.shard.begin(run.total_samples) + i) return bad("the samples are not in index order");
      if (run.samples[i].deviation_si != tolerance_deviations(design->tolerances, run.seed, run.samples[i].index)) {
        return bad(strprintf("sample %zu's deviations are not those of seed %llu", run.samples[i].index,
                             static_cast<unsigned long long>(run.seed)));
      }
    }
    if (!run.corners.empty()) {
      if (run.shard.index != 0 || width > max_corner_tolerances || run.corners.size() != (std::size_t{1} << width)) {
        return bad("the corners are not the 2^n corners of shard 0");
      }
      for (std::size_t mask = 0; mask < run.corners.size(); ++mask) {
        const ToleranceSample& c = run.corners[mask];
        bool ok = c.index == mask;
        for (std::size_t k = 0; ok && k < width; ++k) {
          const double t = design->tolerances[k].plus_minus_si;
          ok = c.deviation_si[k] == (((mask >> k) & 1U) != 0 ? t : -t);
        }
        if (!ok) return bad(strprintf("corner %zu is not the corner of its mask", mask));
      }
    }
    return run;
  } catch (const std::exception& error) {
    return bad(std::string("malformed tolerance file: ") + one_line_excerpt(error.what(), 200));
  }
}

Result<ToleranceRun> merge_tolerance_runs(std::vector<ToleranceRun> shards) {
  auto bad = [](const std::string& why) { return Result<ToleranceRun>::failure(rule::merge, why); };
  if (shards.empty()) return bad("nothing to merge");
  std::sort(shards.begin(), shards.end(), [](const ToleranceRun& a, const ToleranceRun& b) { return a.shard.index < b.shard.index; });
  const std::size_t count = shards.front().shard.count;
  std::vector<std::size_t> given;
  for (const auto& shard : shards) given.push_back(shard.shard.index);
  if (shards.size() != count) return bad(shard_count_message(given, count));
  ToleranceRun merged = shards.front();
  merged.samples.clear();
  merged.shard = Shard{};
  merged.seconds = 0;
  for (std::size_t i = 0; i < count; ++i) {
    ToleranceRun& s = shards[i];
    if (s.shard.count != count || s.shard.index != i) return bad(shard_count_message(given, count));
    const char* differs = s.design_json != merged.design_json                       ? "its design"
                          : s.seed != merged.seed                                     ? "its seed"
                          : s.total_samples != merged.total_samples                   ? "its number of samples"
                          : s.exploration_resolution != merged.exploration_resolution ? "its resolution"
                                                                                      : nullptr;
    if (differs != nullptr) return bad(strprintf("shard %zu/%zu is from a different study (%s differs from shard 0's)", i, count, differs));
    merged.cancelled = merged.cancelled || s.cancelled;
    merged.seconds += s.seconds;
    for (auto& sample : s.samples) merged.samples.push_back(std::move(sample));
  }
  return merged;
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double position = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double f = position - static_cast<double>(below);
  return values[below] + f * (values[above] - values[below]);
}

Result<ToleranceSummary> summarise_tolerance_run(const ToleranceRun& run) {
  auto design = parse_design_json(run.design_json);
  if (!design) return design.diagnostics();
  ToleranceSummary summary;
  for (const auto& t : design->tolerances) summary.parameters.push_back(t.parameter);
  const std::size_t width = summary.parameters.size();
  summary.samples = run.samples.size();
  summary.corners = run.corners.size();
  std::vector<const ToleranceSample*> valid;
  for (const auto& s : run.samples) {
    if (s.evaluation.valid()) {
      valid.push_back(&s);
      continue;
    }
    if (s.evaluation.unevaluated()) {
      ++summary.not_evaluated;
      continue;
    }
    const std::string r = s.evaluation.rule().empty() ? std::string(rule::invalid) : s.evaluation.rule();
    auto it = std::find_if(summary.invalid_by_rule.begin(), summary.invalid_by_rule.end(), [&](const auto& p) { return p.first == r; });
    if (it == summary.invalid_by_rule.end()) {
      summary.invalid_by_rule.emplace_back(r, 1);
    } else {
      ++it->second;
    }
  }
  summary.valid_samples = valid.size();
  for (const auto& c : run.corners) {
    summary.valid_corners += c.evaluation.valid() ? 1 : 0;
    summary.not_evaluated_corners += c.evaluation.unevaluated() ? 1 : 0;
  }
  // The worst of a part of the corners is not the worst corner: a corner study cut short gives none.
  const bool corners_complete = summary.not_evaluated_corners == 0;
  const auto& metrics = study_metrics();
  for (std::size_t m = 0; m < metrics.size(); ++m) {
    MetricDistribution d;
    d.name = metrics[m].name;
    d.unit = metrics[m].unit;
    d.higher_is_better = metrics[m].higher_is_better;
    d.nominal = run.nominal.valid() ? run.nominal.metrics[m] : std::numeric_limits<double>::quiet_NaN();
    for (const auto* s : valid) d.values.push_back(s->evaluation.metrics[m]);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    d.mean = d.standard_deviation = d.minimum = d.maximum = d.worst_value = nan;
    d.correlation.assign(width, 0.0);
    if (!d.values.empty()) {
      const auto count = static_cast<double>(d.values.size());
      double sum = 0;
      for (double v : d.values) sum += v;
      d.mean = sum / count;
      double squares = 0;
      for (double v : d.values) squares += (v - d.mean) * (v - d.mean);
      d.standard_deviation = d.values.size() > 1 ? std::sqrt(squares / (count - 1)) : 0.0;
      d.minimum = *std::min_element(d.values.begin(), d.values.end());
      d.maximum = *std::max_element(d.values.begin(), d.values.end());
      for (double q : tolerance_percentile_levels) d.percentiles.push_back(percentile(d.values, q));
      std::size_t worst = 0;
      for (std::size_t i = 1; i < valid.size(); ++i) {
        const bool worse = d.higher_is_better ? d.values[i] < d.values[worst] : d.values[i] > d.values[worst];
        if (worse) worst = i;
      }
      d.worst_sample = valid[worst]->index;
      d.worst_value = d.values[worst];
      for (std::size_t k = 0; k < width; ++k) {
        double mean_x = 0;
        for (const auto* s : valid) mean_x += s->deviation_si[k] / count;
        double sxy = 0, sxx = 0;
        for (std::size_t i = 0; i < valid.size(); ++i) {
          const double dx = valid[i]->deviation_si[k] - mean_x, dy = d.values[i] - d.mean;
          sxy += dx * dy;
          sxx += dx * dx;
        }
        d.correlation[k] = sxx > 0 && squares > 0 ? sxy / std::sqrt(sxx * squares) : 0.0;
      }
    } else {
      d.percentiles.assign(std::size(tolerance_percentile_levels), nan);
    }
    for (const auto& c : run.corners) {
      if (!corners_complete || !c.evaluation.valid()) continue;
      const double v = c.evaluation.metrics[m];
      const bool worse = !d.corners_evaluated || (d.higher_is_better ? v < d.worst_corner_value : v > d.worst_corner_value);
      if (worse) {
        d.worst_corner = c.index;
        d.worst_corner_value = v;
        d.corners_evaluated = true;
      }
    }
    summary.metrics.push_back(std::move(d));
  }
  return summary;
}

namespace {

/// The metrics the report, the histograms and the headline of the JSON show.
const char* const key_metrics[] = {"displacement", "real_flow", "eta_vol", "eta_mec_paper", "eta_hm", "eta_total"};

const MetricDistribution& metric_named(const ToleranceSummary& summary, const std::string& name) {
  return *std::find_if(summary.metrics.begin(), summary.metrics.end(), [&](const MetricDistribution& d) { return d.name == name; });
}

/// Efficiencies in %, others as they are.
double shown(const MetricDistribution& d, double v) { return d.unit == "1" ? 100 * v : v; }
std::string shown_unit(const MetricDistribution& d) { return d.unit == "1" ? "%" : d.unit; }

std::string corner_text(const ToleranceSummary& summary, std::size_t mask) {
  std::string text;
  for (std::size_t k = 0; k < summary.parameters.size(); ++k) {
    text += (k ? " " : "") + summary.parameters[k] + (((mask >> k) & 1U) != 0 ? "+" : "-");
  }
  return text;
}

}  // namespace

std::string tolerance_report(const ToleranceRun& run, const ToleranceSummary& summary) {
  const Design design = parse_design_json(run.design_json).value();
  std::string text = strprintf("Tolerance analysis of %s: %zu Monte Carlo samples, seed %llu, %s resolution, %.2f s\n",
                               design.name.empty() ? "the design" : design.name.c_str(), summary.samples,
                               static_cast<unsigned long long>(run.seed), run.exploration_resolution ? "exploration" : "the design's",
                               run.seconds);
  text += "Tolerances (normal: +-t is +-3 sigma; uniform: on [-t, +t]):\n";
  for (const auto& t : design.tolerances) {
    const DesignParameter& p = *find_design_parameter(t.parameter);
    const double f = default_unit_factor(p);
    text += strprintf("  %-16s %-34s nominal %-10.6g +- %-8.4g %-6s %s\n", t.parameter.c_str(), p.description,
                      design_parameter_value(design, t.parameter) / f, t.plus_minus_si / f, unit_label(p), to_string(t.distribution));
  }
  text += strprintf("Valid samples: %zu of %zu", summary.valid_samples, summary.samples - summary.not_evaluated);
  if (summary.not_evaluated > 0) text += strprintf(" evaluated (%zu not evaluated: cancelled)", summary.not_evaluated);
  for (const auto& [r, n] : summary.invalid_by_rule) text += strprintf("; %zu break %s", n, r.c_str());
  text += "\n\n";
  text += strprintf("  %-14s %-8s %10s %10s %9s %10s %10s %10s %10s %10s  %s\n", "metric", "unit", "nominal", "mean", "std",
                    "P1", "P5", "P50", "P95", "P99", "worst sample (#) / worst corner");
  for (const char* name : key_metrics) {
    const MetricDistribution& d = metric_named(summary, name);
    text += strprintf("  %-14s %-8s %10.5g %10.5g %9.3g", d.name.c_str(), shown_unit(d).c_str(), shown(d, d.nominal), shown(d, d.mean),
                      shown(d, d.standard_deviation));
    for (double p : d.percentiles) text += strprintf(" %10.5g", shown(d, p));
    text += strprintf("  %.5g (#%zu)", shown(d, d.worst_value), d.worst_sample);
    if (d.corners_evaluated) text += strprintf(" / %.5g (%s)", shown(d, d.worst_corner_value), corner_text(summary, d.worst_corner).c_str());
    text += "\n";
  }
  if (summary.not_evaluated_corners > 0) {
    text += strprintf("Corners: not evaluated (cancelled: %zu of the %zu combinations of -t/+t reached; no worst corner is given).\n",
                      summary.corners - summary.not_evaluated_corners, summary.corners);
  } else if (summary.corners > 0) {
    text += strprintf("Corners: all %zu combinations of -t/+t evaluated, %zu valid.\n", summary.corners, summary.valid_corners);
  } else if (summary.parameters.size() > max_corner_tolerances) {
    text += strprintf("Corners: not evaluated (more than %zu tolerances).\n", max_corner_tolerances);
  }
  text += "\nWhat drives the spread (correlation of each tolerance's deviation with the metric, -1 to 1):\n";
  text += strprintf("  %-16s %12s %12s %12s %12s\n", "tolerance", "displacement", "real_flow", "eta_vol", "eta_total");
  for (std::size_t k = 0; k < summary.parameters.size(); ++k) {
    text += strprintf("  %-16s", summary.parameters[k].c_str());
    for (const char* name : {"displacement", "real_flow", "eta_vol", "eta_total"}) text += strprintf(" %12.3f", metric_named(summary, name).correlation[k]);
    text += "\n";
  }
  if (run.cancelled) text += "(cancelled before the end: the figures cover the samples evaluated)\n";
  return text;
}

std::string tolerance_summary_json(const ToleranceRun& run, const ToleranceSummary& summary) {
  ordered_json root;
  root["format"] = "gerotor-studio-tolerance-summary";
  root["version"] = 1;
  root["seed"] = run.seed;
  root["samples"] = summary.samples;
  root["valid_samples"] = summary.valid_samples;
  root["not_evaluated_samples"] = summary.not_evaluated;
  ordered_json invalid = ordered_json::object();
  for (const auto& [r, n] : summary.invalid_by_rule) invalid[r] = n;
  root["invalid_samples_by_rule"] = invalid;
  root["exploration_resolution"] = run.exploration_resolution;
  root["parameters"] = summary.parameters;
  root["percentile_levels"] = std::vector<double>(std::begin(tolerance_percentile_levels), std::end(tolerance_percentile_levels));
  if (summary.not_evaluated_corners > 0) {
    root["corners"] = "not evaluated (cancelled)";
    root["valid_corners"] = nullptr;
  } else {
    root["corners"] = summary.corners;
    root["valid_corners"] = summary.valid_corners;
  }
  ordered_json metrics = ordered_json::array();
  for (const auto& d : summary.metrics) {
    ordered_json m;
    m["name"] = d.name;
    m["unit"] = d.unit;
    m["higher_is_better"] = d.higher_is_better;
    auto number = [](double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); };
    m["nominal"] = number(d.nominal);
    m["mean"] = number(d.mean);
    m["standard_deviation"] = number(d.standard_deviation);
    m["minimum"] = number(d.minimum);
    m["maximum"] = number(d.maximum);
    ordered_json p = ordered_json::array();
    for (double v : d.percentiles) p.push_back(number(v));
    m["percentiles"] = p;
    m["worst_sample"] = {{"index", d.worst_sample}, {"value", number(d.worst_value)}};
    if (d.corners_evaluated) m["worst_corner"] = {{"mask", d.worst_corner}, {"value", d.worst_corner_value}};
    m["correlation_with_tolerances"] = d.correlation;
    metrics.push_back(m);
  }
  root["metrics"] = metrics;
  return root.dump(1) + "\n";
}

std::string tolerance_samples_csv(const ToleranceRun& run, const ToleranceSummary& summary) {
  std::string csv = "sample";
  for (const auto& name : summary.parameters) {
    const DesignParameter& p = *find_design_parameter(name);
    csv += "," + name + "_deviation" + (*p.unit_key() ? "_" + std::string(p.unit_key()) : "");
  }
  csv += ",valid";
  for (const auto& m : study_metrics()) csv += std::string(",") + m.name;
  csv += ",rule\n";
  for (const auto& s : run.samples) {
    csv += std::to_string(s.index);
    for (std::size_t k = 0; k < summary.parameters.size(); ++k) {
      csv += strprintf(",%.10g", s.deviation_si[k] / default_unit_factor(*find_design_parameter(summary.parameters[k])));
    }
    csv += s.evaluation.valid() ? ",1" : ",0";
    for (std::size_t m = 0; m < study_metrics().size(); ++m) csv += s.evaluation.valid() ? strprintf(",%.10g", s.evaluation.metrics[m]) : ",";
    csv += "," + s.evaluation.rule() + "\n";
  }
  return csv;
}

std::string tolerance_histograms_svg(const ToleranceSummary& summary, const std::string& title) {
  std::vector<HistogramPanel> panels;
  for (const char* name : key_metrics) {
    const MetricDistribution& d = metric_named(summary, name);
    HistogramPanel panel;
    panel.label = d.name + " [" + shown_unit(d) + "]";
    for (double v : d.values) panel.values.push_back(shown(d, v));
    panel.nominal = shown(d, d.nominal);
    panel.low_marker = d.percentiles.size() == 5 ? shown(d, d.percentiles[1]) : std::numeric_limits<double>::quiet_NaN();
    panel.high_marker = d.percentiles.size() == 5 ? shown(d, d.percentiles[3]) : std::numeric_limits<double>::quiet_NaN();
    panels.push_back(std::move(panel));
  }
  return histograms_svg(panels, title);
}

}  // namespace gerotor
