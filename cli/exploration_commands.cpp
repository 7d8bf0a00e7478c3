// gerotor map | tolerance | optimize | merge: thin faces over the core's studies.
#include "exploration_commands.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "commands.hpp"
#include "gerotor/design_io.hpp"
#include "gerotor/optimize.hpp"
#include "gerotor/sweep.hpp"
#include "gerotor/text.hpp"
#include "gerotor/tolerance.hpp"
#include "support.hpp"

namespace gerotor::cli {

struct ExplorationCommands {
  CLI::App* map = nullptr;
  CLI::App* tolerance = nullptr;
  CLI::App* optimize = nullptr;
  CLI::App* merge = nullptr;
  CLI::Option* merge_metric = nullptr;
  // shared
  std::string design_path;
  std::string shard_text;
  std::string threads_text = "0";
  int threads = 0;
  std::vector<const CLI::Option*> path_options;  ///< every option that names a file or folder
  bool fast = false;
  std::string csv, json, svg, run_file;
  // map
  std::vector<std::string> axes;
  std::string metric = "displacement";
  // tolerance
  std::size_t samples = 1000;
  std::string seed_text = "1";
  std::uint64_t seed = 1;
  bool no_corners = false;
  // optimize
  std::vector<std::string> variables;
  double target_displacement_cm3 = 0, max_od_mm = 0;
  std::size_t population = 60, generations = 40, best = 5;
  std::string resolution = "exploration";
  std::string out_dir;
  // merge
  std::vector<std::string> files;
};

void ExplorationCommandsDeleter::operator()(ExplorationCommands* commands) const { delete commands; }

namespace {

void print_diagnostics(std::ostream& err, const std::string& label, const Diagnostics& diagnostics, const char* prefix = "invalid design") {
  for (const Diagnostic& d : diagnostics) err << prefix << ": " << label << ": " << d.rule << ": " << d.message << '\n';
}

/// `--seed`: a whole number from 0 to 2^64 - 1, written in decimal digits (no sign, exponent or spaces).
std::optional<std::uint64_t> parse_seed_argument(const std::string& text, std::ostream& err) {
  const bool digits = !text.empty() && text.size() <= 20 && std::all_of(text.begin(), text.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
  if (digits) {
    errno = 0;
    const unsigned long long value = std::strtoull(text.c_str(), nullptr, 10);
    if (errno == 0) return static_cast<std::uint64_t>(value);
  }
  err << "error: argument: --seed '" << text << "': must be a whole number from 0 to "
      << std::numeric_limits<std::uint64_t>::max() << '\n';
  return std::nullopt;
}

std::function<void(std::size_t, std::size_t)> progress_printer(std::ostream& err, const char* what) {
  if (::isatty(2) == 0) return nullptr;
  return [&err, what](std::size_t done, std::size_t total) {
    err << strprintf("\r%s: %3.0f %% (%zu/%zu)", what, 100.0 * static_cast<double>(done) / static_cast<double>(total), done, total)
        << std::flush;
  };
}

void clear_progress(std::ostream& err, const std::function<void(std::size_t, std::size_t)>& progress) {
  if (progress) err << "\r" << std::string(50, ' ') << "\r";
}

/// A file-name stem from a design name, safe on any file system: lower-case ASCII letters and digits,
/// every other byte (a '/', a newline, UTF-8) as one '-' per run, none at either end ("design" if
/// nothing is left); beyond 64 bytes cut, with 8 hex digits of a hash of the whole name so that long
/// names which differ only at the end keep different files. At most 73 bytes.
std::string file_stem_of(const std::string& name) {
  constexpr std::size_t longest = 64;
  std::string stem;
  for (char ch : name) {
    const auto byte = static_cast<unsigned char>(ch);
    const bool keep = byte < 0x80 && std::isalnum(byte) != 0;
    if (keep) {
      stem += static_cast<char>(std::tolower(byte));
    } else if (!stem.empty() && stem.back() != '-') {
      stem += '-';
    }
  }
  while (!stem.empty() && stem.back() == '-') stem.pop_back();
  if (stem.empty()) return "design";
  if (stem.size() <= longest) return stem;
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a, 64 bits
  for (char ch : name) {
    hash ^= static_cast<unsigned char>(ch);
    hash *= 0x100000001b3ULL;
  }
  stem.resize(longest);
  while (stem.back() == '-') stem.pop_back();
  return stem + strprintf("-%08llx", static_cast<unsigned long long>(hash & 0xffffffffULL));
}

/// The design files `--out-dir` receives for the picked designs 1 … count of a base design.
std::vector<std::filesystem::path> out_dir_files(const std::string& out_dir, const std::string& design_name, std::size_t count) {
  std::vector<std::filesystem::path> paths;
  const std::string stem = file_stem_of(design_name);
  for (std::size_t p = 0; p < count; ++p) paths.push_back(std::filesystem::path(out_dir) / strprintf("%s-pareto-%zu.json", stem.c_str(), p + 1));
  return paths;
}

std::string title_of(const std::string& design_json, const std::string& what) {
  const auto design = parse_design_json(design_json);
  const std::string name = design && !design->name.empty() ? design->name : std::string("design");
  return name + ": " + what;
}

/// Outputs and summary of a feasible-region map (whole or one shard).
int finish_map(const SweepResult& s, const ExplorationCommands& c, std::ostream& out, std::ostream& err) {
  const int column = find_study_metric(c.metric);
  const bool whole = s.points.size() == s.total_points;
  if (!c.svg.empty() && !whole) {  // checked before the study too; nothing is written before a failure
    err << "error: argument: --svg needs the whole map: write each shard with --json and draw the merged map with 'gerotor merge'\n";
    return exit_invalid;
  }
  if (!c.csv.empty()) write_text_file(c.csv, sweep_to_csv(s));
  if (!c.json.empty()) write_text_file(c.json, sweep_to_json(s));
  if (!c.svg.empty()) {
    write_text_file(c.svg, sweep_to_feasibility_svg(s, c.metric, title_of(s.design_json, "feasible region and " + c.metric)).value());
  }
  std::size_t valid = 0;
  std::vector<std::pair<std::string, std::size_t>> rules;
  const SweepPoint* best = nullptr;
  const SweepPoint* worst = nullptr;
  for (const auto& p : s.points) {
    if (p.valid()) {
      ++valid;
      const double v = p.metrics[static_cast<std::size_t>(column)];
      if (best == nullptr || v > best->metrics[static_cast<std::size_t>(column)]) best = &p;
      if (worst == nullptr || v < worst->metrics[static_cast<std::size_t>(column)]) worst = &p;
      continue;
    }
    auto it = std::find_if(rules.begin(), rules.end(), [&](const auto& r) { return r.first == p.rule(); });
    if (it == rules.end()) {
      rules.emplace_back(p.rule(), 1);
    } else {
      ++it->second;
    }
  }
  auto where = [&](const SweepPoint& p) {
    std::string text;
    for (std::size_t a = 0; a < s.axes.size(); ++a) {
      text += strprintf("%s%s = %g %s", a ? ", " : "", s.axes[a].parameter.c_str(), p.axis_values[a], s.axes[a].unit.c_str());
    }
    return text;
  };
  std::string text = strprintf("map: %zu of %zu points%s, %zu valid (%.1f %%), %zu invalid%s\n", s.points.size(), s.total_points,
                               whole ? "" : strprintf(" (shard %zu/%zu)", s.shard.index, s.shard.count).c_str(), valid,
                               s.points.empty() ? 0.0 : 100.0 * static_cast<double>(valid) / static_cast<double>(s.points.size()),
                               s.points.size() - valid, s.seconds > 0 ? strprintf("; %.3f s", s.seconds).c_str() : "");
  // Which rules bound the valid region: those of invalid cells next to a valid one (whole 2-D maps).
  std::vector<std::string> bounding;
  if (whole && s.axes.size() == 2) {
    const std::size_t nx = s.axes[1].values.size(), ny = s.axes[0].values.size();
    for (std::size_t iy = 0; iy < ny; ++iy) {
      for (std::size_t ix = 0; ix < nx; ++ix) {
        const SweepPoint& p = s.points[iy * nx + ix];
        if (p.valid() || std::find(bounding.begin(), bounding.end(), p.rule()) != bounding.end()) continue;
        const bool next_to_valid = (ix > 0 && s.points[iy * nx + ix - 1].valid()) || (ix + 1 < nx && s.points[iy * nx + ix + 1].valid()) ||
                                   (iy > 0 && s.points[(iy - 1) * nx + ix].valid()) || (iy + 1 < ny && s.points[(iy + 1) * nx + ix].valid());
        if (next_to_valid) bounding.push_back(p.rule());
      }
    }
  }
  if (!rules.empty()) {
    text += "invalid points by the first rule they break (* = the rule also bounds the valid region):\n";
    std::sort(rules.begin(), rules.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    for (const auto& [r, n] : rules) {
      const bool bounds = std::find(bounding.begin(), bounding.end(), r) != bounding.end();
      text += strprintf("  %-26s %zu%s\n", r.c_str(), n, bounds ? "  *" : "");
    }
  }
  if (valid == 0 && !s.points.empty()) {
    // Still a result (where the rules fall), written and exit code 0, as for a sweep.
    const auto most = std::max_element(rules.begin(), rules.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    text += strprintf("no valid point in the map: every point breaks a rule (most often %s, %zu of %zu)\n", most->first.c_str(),
                      most->second, s.points.size());
  }
  if (best != nullptr) {
    const StudyMetric& m = study_metrics()[static_cast<std::size_t>(column)];
    text += strprintf("%s [%s] inside the valid region: highest %.6g at %s; lowest %.6g at %s\n", m.name, m.unit,
                      best->metrics[static_cast<std::size_t>(column)], where(*best).c_str(),
                      worst->metrics[static_cast<std::size_t>(column)], where(*worst).c_str());
  }
  if (s.cancelled) text += "(cancelled before the end)\n";
  return emit(out, err, text);
}

/// Why a tolerance run has no valid sample: "all 5 evaluated samples break a rule, most often
/// clearance_range (5 of 5)", with the samples a cancel left.
std::string no_valid_sample_reason(const ToleranceSummary& summary) {
  const std::size_t evaluated = summary.samples - summary.not_evaluated;
  std::string why;
  if (evaluated == 0) {
    why = summary.samples == 0 ? "the run holds no sample" : "cancelled before any sample was evaluated";
  } else {
    auto rules = summary.invalid_by_rule;
    std::stable_sort(rules.begin(), rules.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    why = strprintf("all %zu evaluated samples break a rule, most often %s (%zu of %zu)", evaluated, rules.front().first.c_str(),
                    rules.front().second, evaluated);
    for (std::size_t i = 1; i < rules.size() && i < 4; ++i) why += strprintf(", then %s (%zu)", rules[i].first.c_str(), rules[i].second);
    if (summary.not_evaluated > 0) why += strprintf("; %zu not evaluated (cancelled)", summary.not_evaluated);
  }
  return why;
}

int finish_tolerance(const ToleranceRun& run, const ExplorationCommands& c, std::ostream& out, std::ostream& err) {
  auto summary = summarise_tolerance_run(run);
  if (!summary) {
    print_diagnostics(err, "tolerance study", summary.diagnostics(), "error");
    return exit_invalid;
  }
  if (summary->valid_samples == 0 && run.shard.whole()) {
    // No statistics to give: say why and write nothing (a written output goes with a success code).
    err << "error: tolerance study: no valid sample: " << no_valid_sample_reason(*summary)
        << "; nothing written (narrow the tolerances or check the nominal design)\n";
    return summary->samples > summary->not_evaluated ? exit_invalid : exit_cancelled;
  }
  if (!c.run_file.empty()) write_text_file(c.run_file, tolerance_run_to_json(run));
  if (!c.json.empty()) write_text_file(c.json, tolerance_summary_json(run, *summary));
  if (!c.csv.empty()) write_text_file(c.csv, tolerance_samples_csv(run, *summary));
  if (!c.svg.empty()) {
    write_text_file(c.svg, tolerance_histograms_svg(*summary, title_of(run.design_json, strprintf("%zu Monte Carlo samples", summary->samples))));
  }
  std::string text;
  if (summary->valid_samples > 0) {
    text = tolerance_report(run, *summary);
  } else {
    // A shard with no valid sample is still a part of the study: its samples are written for the merge.
    text = strprintf("no valid sample in this shard: %s; 'gerotor merge' counts them with the other shards'\n",
                     no_valid_sample_reason(*summary).c_str());
  }
  if (!run.shard.whole()) {
    text = strprintf("(shard %zu/%zu: samples %zu to %zu of %zu, counted from 0; merge the shards' --run files with 'gerotor merge')\n",
                     run.shard.index, run.shard.count, run.shard.begin(run.total_samples), run.shard.end(run.total_samples) - 1,
                     run.total_samples) +
           text;
  }
  return emit(out, err, text);
}

int finish_optimization(const OptimizationRun& run, const ExplorationCommands& c, const StudyOptions& study, std::ostream& out,
                        std::ostream& err) {
  const Design base = parse_design_json(run.design_json).value();
  auto pareto = pareto_designs(base, run, c.best, study);
  if (!pareto) {
    print_diagnostics(err, "optimisation", pareto.diagnostics(), "error");
    return exit_io_error;
  }
  std::string text = optimization_report(run, *pareto);
  if (pareto->front.empty() && !run.settings.shard.whole()) {
    // An island with nothing feasible is still a part of the study: its population is written for the merge.
    if (!c.run_file.empty()) write_text_file(c.run_file, optimization_run_to_json(run));
    text = strprintf("(island %zu/%zu: no feasible design in its final population; merge the islands' --run files with "
                     "'gerotor merge' for the joint front)\n", run.settings.shard.index, run.settings.shard.count) + text;
    return emit(out, err, text);
  }
  if (pareto->front.empty()) {
    // Nothing feasible: say why (what the final population breaks) and fail, so a script notices.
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
    emit(out, err, text);
    err << "error: optimisation: no feasible design in the final population (" << why
        << "): widen the bounds, raise --max-od or lower --target-displacement; nothing written\n";
    return exit_invalid;
  }
  if (!c.run_file.empty()) write_text_file(c.run_file, optimization_run_to_json(run));
  if (!c.csv.empty()) write_text_file(c.csv, pareto_csv(run, *pareto));
  if (!c.svg.empty()) write_text_file(c.svg, pareto_svg(run, *pareto, title_of(run.design_json, "Pareto front")));
  if (!run.settings.shard.whole()) {
    text = strprintf("(island %zu/%zu: merge the islands' --run files with 'gerotor merge' for the joint front)\n",
                     run.settings.shard.index, run.settings.shard.count) + text;
  }
  if (!c.out_dir.empty()) {
    std::filesystem::create_directories(c.out_dir);
    const auto paths = out_dir_files(c.out_dir, base.name, pareto->picked.size());
    for (std::size_t p = 0; p < pareto->picked.size(); ++p) {
      write_design_file(paths[p], pareto->front[pareto->picked[p]].design);
      text += "wrote " + paths[p].string() + "\n";
    }
  }
  return emit(out, err, text);
}

/// The files a command writes: --csv, --json, --svg, --run, and (optimisation) the designs --out-dir
/// would receive for this base design name.
std::vector<NamedPath> outputs_of(const ExplorationCommands& c, const std::string* design_name = nullptr) {
  std::vector<NamedPath> outputs = {{"--csv", c.csv}, {"--json", c.json}, {"--svg", c.svg}, {"--run", c.run_file}};
  if (design_name != nullptr && !c.out_dir.empty()) {
    for (const auto& path : out_dir_files(c.out_dir, *design_name, c.best)) outputs.push_back({"--out-dir file", path});
  }
  return outputs;
}

std::vector<NamedPath> design_input(const ExplorationCommands& c) {
  if (c.design_path.empty()) return {};  // the embedded example
  return {{"design file", c.design_path}};
}

bool parse_shard_option(const ExplorationCommands& c, Shard& shard, std::ostream& err) {
  if (c.shard_text.empty()) return true;
  auto parsed = parse_shard(c.shard_text);
  if (!parsed) {
    err << "error: argument: " << parsed.diagnostics().front().message << '\n';
    return false;
  }
  shard = *parsed;
  return true;
}

}  // namespace

std::string study_metric_help() {
  std::string help;
  for (const auto& m : study_metrics()) help += strprintf("\n  %-20s %s [%s]", m.name, m.description, m.unit);
  return help;
}

std::optional<int> parse_threads_argument(const std::string& text, std::ostream& err) {
  const bool digits = !text.empty() && text.size() <= 9 && std::all_of(text.begin(), text.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
  if (digits) {
    const long value = std::strtol(text.c_str(), nullptr, 10);
    if (value <= max_study_threads) return static_cast<int>(value);
  }
  err << "error: argument: --threads '" << text << "': must be a whole number from 0 (all cores) to " << max_study_threads << '\n';
  return std::nullopt;
}

bool refuse_empty_paths(const std::vector<const CLI::Option*>& options, std::ostream& err) {
  bool none = true;
  for (const CLI::Option* option : options) {
    if (option == nullptr || option->count() == 0) continue;
    const auto& given = option->results();
    if (std::any_of(given.begin(), given.end(), [](const std::string& value) { return value.empty(); })) {
      err << "error: argument: " << option->get_name() << ": the file name is empty (give a path, or leave the option out)\n";
      none = false;
    }
  }
  return none;
}

bool refuse_clashing_paths(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs, std::ostream& err) {
  const auto clashes = output_path_clashes(inputs, outputs);
  for (const auto& clash : clashes) err << "error: argument: " << clash << '\n';
  return clashes.empty();
}

void print_study_failure(std::ostream& err, const std::string& label, const Diagnostics& diagnostics) {
  static const char* const argument_rules[] = {rule::sweep_axis,          rule::shard,
                                               rule::study_parameter,     rule::tolerance_samples,
                                               rule::optimization_variable, rule::optimization_target,
                                               rule::optimization_settings, rule::sweep_metric};
  for (const Diagnostic& d : diagnostics) {
    const bool argument = std::any_of(std::begin(argument_rules), std::end(argument_rules), [&](const char* r) { return d.rule == r; });
    if (argument) {
      err << "error: argument: " << d.message << '\n';
    } else {
      err << "invalid design: " << label << ": " << d.rule << ": " << d.message << '\n';
    }
  }
}

ExplorationCommandsPtr add_exploration_commands(CLI::App& app) {
  ExplorationCommandsPtr c(new ExplorationCommands);
  const std::string sweep_parameter_help = parameter_help(sweepable);
  const std::string variable_help = parameter_help(optimisable);
  const std::string metric_help = study_metric_help();
  const std::string threads_help = strprintf("worker threads, 0 to %d (default 0: all cores)", max_study_threads);
  const char* shard_help = "evaluate only shard I of N (I from 0 to N-1), e.g. --shard $SLURM_ARRAY_TASK_ID/16; join the shards' JSON "
                           "files with 'gerotor merge'";

  c->map = app.add_subcommand("map", "Feasible-region map over two design parameters: which designs are valid, which rule bounds the "
                                     "region, and a metric inside it (CSV/JSON and SVG).");
  c->map->add_option("design", c->design_path, "design file (JSON); default: the embedded example");
  c->map->add_option("--vary", c->axes, "NAME=START:STOP:STEP[UNIT] or NAME=V1,V2,...[UNIT], exactly twice. Any sweep "
                                        "parameter:" + sweep_parameter_help)
      ->required()
      ->expected(2, 2);
  c->map->add_option("--metric", c->metric, "metric coloured inside the valid region (default displacement):" + metric_help);
  c->map->add_option("--csv", c->csv, "write every point (valid flag, metrics, rule) to this CSV file");
  c->map->add_option("--json", c->json, "write every point to this JSON file (also the shard file to merge)");
  c->map->add_option("--svg", c->svg, "write the feasible-region map as SVG");
  c->map->add_option("--shard", c->shard_text, shard_help);
  c->map->add_flag("--fast", c->fast, "evaluate at the exploration resolution (about 3 deg, 32 samples per tooth) instead of the design's");
  c->map->add_option("--threads", c->threads_text, threads_help);

  c->tolerance = app.add_subcommand("tolerance", "Monte Carlo tolerance analysis over the design file's \"tolerances\": distributions, "
                                                 "percentiles, worst cases and what drives the spread.");
  c->tolerance->add_option("design", c->design_path, "design file (JSON) with a \"tolerances\" list; default: the embedded example");
  c->tolerance->add_option("--samples", c->samples, "Monte Carlo samples in the whole study (default 1000)")
      ->check(CLI::Range(std::size_t{1}, max_tolerance_samples));
  c->tolerance->add_option("--seed", c->seed_text, "random seed (default 1): the same seed gives the same samples on any machine");
  c->tolerance->add_option("--shard", c->shard_text, shard_help);
  c->tolerance->add_flag("--fast", c->fast, "evaluate at the exploration resolution instead of the design's");
  c->tolerance->add_flag("--no-corners", c->no_corners, "skip the corner study (every tolerance at -t or +t)");
  c->tolerance->add_option("--json", c->json, "write the summary (distributions, percentiles, worst cases) as JSON");
  c->tolerance->add_option("--csv", c->csv, "write every sample (deviations, metrics) as CSV");
  c->tolerance->add_option("--svg", c->svg, "write histograms of displacement, real flow and the efficiencies as SVG");
  c->tolerance->add_option("--run", c->run_file, "write the raw samples as JSON (needed to merge shards)");
  c->tolerance->add_option("--threads", c->threads_text, threads_help);

  c->optimize = app.add_subcommand("optimize", "Multi-objective optimisation (NSGA-II): meet a target displacement inside a largest "
                                               "outer diameter, maximise total efficiency, minimise flow irregularity.");
  c->optimize->add_option("design", c->design_path, "base design file (JSON); default: the embedded example");
  c->optimize->add_option("--vary", c->variables, "NAME=LOW:HIGH[UNIT]: a design variable and its bounds, once per variable. The "
                                                  "width H is solved for the displacement; G and od follow the base's root clearance "
                                                  "and wall unless they vary. Variables:" + variable_help)
      ->required();
  c->optimize->add_option("--target-displacement", c->target_displacement_cm3, "displacement to meet, cm3/rev (default: the base design's)");
  c->optimize->add_option("--max-od", c->max_od_mm, "largest outer diameter, mm (default: the base design's)");
  c->optimize->add_option("--population", c->population, "NSGA-II population, even (an odd one is rounded up; default 60)")
      ->check(CLI::Range(std::size_t{4}, max_optimization_population));
  c->optimize->add_option("--generations", c->generations, "NSGA-II generations (default 40)")
      ->check(CLI::Range(std::size_t{0}, max_optimization_generations));
  c->optimize->add_option("--seed", c->seed_text, "random seed (default 1)");
  c->optimize->add_option("--shard", c->shard_text, "run island I of N (its own seed); merge the islands' --run files with 'gerotor merge'");
  c->optimize->add_option("--resolution", c->resolution, "exploration (default; the front is re-checked at the design's) or design");
  c->optimize->add_option("--csv", c->csv, "write the Pareto front as CSV");
  c->optimize->add_option("--svg", c->svg, "write the Pareto front over every feasible design evaluated as SVG");
  c->optimize->add_option("--run", c->run_file, "write the final population as JSON (needed to merge islands)");
  c->optimize->add_option("--out-dir", c->out_dir, "write the best designs (spread along the front) as design files into this folder");
  c->optimize->add_option("--best", c->best, "how many designs to pick along the front (default 5)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000}));
  c->optimize->add_option("--threads", c->threads_text, threads_help);

  c->merge = app.add_subcommand("merge", "Join the shards of a sweep, map, tolerance study or optimisation (their JSON files, any order) "
                                         "and write the outputs of the whole study.");
  c->merge->add_option("files", c->files, "the shards' JSON files (sweep/map --json, tolerance/optimize --run)")->required();
  c->merge_metric = c->merge->add_option("--metric", c->metric, "metric of a merged sweep or map (default: the one its shards were run with)");
  c->merge->add_option("--csv", c->csv, "CSV of the whole study (as the unsharded command writes it)");
  c->merge->add_option("--json", c->json, "JSON of the whole study (sweep/map: points; tolerance: summary)");
  c->merge->add_option("--svg", c->svg, "SVG of the whole study");
  c->merge->add_option("--run", c->run_file, "tolerance/optimisation: write the merged raw run as JSON");
  c->merge->add_option("--out-dir", c->out_dir, "optimisation: write the best designs into this folder");
  c->merge->add_option("--best", c->best, "optimisation: designs to pick along the front (default 5)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000}));
  for (const CLI::App* command : {c->map, c->tolerance, c->optimize, c->merge}) {
    for (const char* name : {"design", "files", "--csv", "--json", "--svg", "--run", "--out-dir"}) {
      if (const CLI::Option* option = command->get_option_no_throw(name)) c->path_options.push_back(option);
    }
  }
  return c;
}

namespace {
std::optional<int> run_chosen(ExplorationCommands& c, const InterruptAsCancel& interrupt, std::ostream& out, std::ostream& err);
}  // namespace

std::optional<int> run_exploration_commands(ExplorationCommands& c, std::ostream& out, std::ostream& err) {
  InterruptAsCancel interrupt;
  const std::optional<int> code = run_chosen(c, interrupt, out, err);
  // Stopped by Ctrl-C: what was reached is reported and written, and the exit code says it is partial.
  if (code && *code == exit_ok && interrupt.flag()->load()) return exit_cancelled;
  return code;
}

namespace {

std::optional<int> run_chosen(ExplorationCommands& c, const InterruptAsCancel& interrupt, std::ostream& out, std::ostream& err) {
  const bool any = c.map->parsed() || c.tolerance->parsed() || c.optimize->parsed() || c.merge->parsed();
  if (!any) return std::nullopt;
  if (!refuse_empty_paths(c.path_options, err)) return exit_invalid;
  if (find_study_metric(c.metric) < 0) {
    err << "error: argument: --metric: unknown metric '" << c.metric << "' (known: " << study_metric_names() << ")\n";
    return exit_invalid;
  }
  Shard shard;
  if (!parse_shard_option(c, shard, err)) return exit_invalid;
  const auto threads = parse_threads_argument(c.threads_text, err);
  if (!threads) return exit_invalid;
  c.threads = *threads;
  if (c.tolerance->parsed() || c.optimize->parsed()) {
    const auto seed = parse_seed_argument(c.seed_text, err);
    if (!seed) return exit_invalid;
    c.seed = *seed;
  }
  StudyOptions study;
  study.threads = c.threads;
  study.cancel = interrupt.flag();
  int exit_code = exit_ok;

  if (c.map->parsed()) {
    if (!shard.whole() && !c.svg.empty()) {
      err << "error: argument: --svg needs the whole map: write each shard with --json and draw the merged map with 'gerotor merge'\n";
      return exit_invalid;
    }
    std::vector<SweepAxis> axes;
    for (const auto& text : c.axes) {
      auto axis = parse_sweep_axis(text);
      if (!axis) {
        err << "error: argument: --vary " << text << ": " << axis.diagnostics().front().message << '\n';
        return exit_invalid;
      }
      axes.push_back(std::move(axis).value());
    }
    if (!refuse_clashing_paths(design_input(c), outputs_of(c), err)) return exit_invalid;
    auto loaded = load(c.design_path, err, exit_code);
    if (!loaded) return exit_code;
    SweepOptions options;
    options.exploration_resolution = c.fast;
    options.threads = c.threads;
    options.cancel = interrupt.flag();
    options.shard = shard;
    options.progress = progress_printer(err, "map");
    auto result = run_sweep(loaded->design, axes, options);
    clear_progress(err, options.progress);
    if (!result) {
      print_study_failure(err, loaded->label, result.diagnostics());
      return exit_invalid;
    }
    SweepResult s = std::move(result).value();
    s.study = "map";
    s.metric = c.metric;
    return finish_map(s, c, out, err);
  }

  if (c.tolerance->parsed()) {
    if (!refuse_clashing_paths(design_input(c), outputs_of(c), err)) return exit_invalid;
    auto loaded = load(c.design_path, err, exit_code);
    if (!loaded) return exit_code;
    if (!shard.whole() && c.run_file.empty()) {
      err << "error: argument: a shard's samples must be saved with --run FILE so that 'gerotor merge' can join them\n";
      return exit_invalid;
    }
    if (!shard.whole() && (!c.json.empty() || !c.svg.empty())) {
      err << "error: argument: --json and --svg summarise the whole study: write each shard with --run and summarise with 'gerotor merge'\n";
      return exit_invalid;
    }
    ToleranceOptions options;
    options.samples = c.samples;
    options.seed = c.seed;
    options.shard = shard;
    options.exploration_resolution = c.fast;
    options.corners = !c.no_corners;
    options.study = study;
    options.study.progress = progress_printer(err, "tolerance");
    auto run = run_tolerance_study(loaded->design, options);
    clear_progress(err, options.study.progress);
    if (!run) {
      print_study_failure(err, loaded->label, run.diagnostics());
      return exit_invalid;
    }
    return finish_tolerance(*run, c, out, err);
  }

  if (c.optimize->parsed()) {
    OptimizationSettings settings;
    for (const auto& text : c.variables) {
      auto variable = parse_optimization_variable(text);
      if (!variable) {
        err << "error: argument: --vary " << text << ": " << variable.diagnostics().front().message << '\n';
        return exit_invalid;
      }
      settings.variables.push_back(std::move(variable).value());
    }
    if (c.resolution != "exploration" && c.resolution != "design") {
      err << "error: argument: --resolution must be exploration or design, not '" << c.resolution << "'\n";
      return exit_invalid;
    }
    if (!shard.whole() && c.run_file.empty()) {
      err << "error: argument: an island's population must be saved with --run FILE so that 'gerotor merge' can join them\n";
      return exit_invalid;
    }
    if (!refuse_clashing_paths(design_input(c), outputs_of(c), err)) return exit_invalid;
    auto loaded = load(c.design_path, err, exit_code);
    if (!loaded) return exit_code;
    if (!refuse_clashing_paths(design_input(c), outputs_of(c, &loaded->design.name), err)) return exit_invalid;  // --out-dir's files
    settings.target_displacement_m3 = c.target_displacement_cm3 * units::cm3;
    settings.max_outer_diameter_m = c.max_od_mm * units::mm;
    settings.population = c.population;
    settings.generations = c.generations;
    settings.seed = c.seed;
    settings.shard = shard;
    settings.exploration_resolution = c.resolution == "exploration";
    settings.study = study;
    settings.study.progress = progress_printer(err, "optimize (generations)");
    auto run = run_optimization(loaded->design, settings);
    clear_progress(err, settings.study.progress);
    if (!run) {
      print_study_failure(err, loaded->label, run.diagnostics());
      return exit_invalid;
    }
    return finish_optimization(*run, c, study, out, err);
  }

  // merge: no output onto a shard file or onto another output; the first file's format decides.
  std::vector<NamedPath> shard_files;
  for (const auto& file : c.files) shard_files.push_back({"shard file", file});
  if (!refuse_clashing_paths(shard_files, outputs_of(c), err)) return exit_invalid;
  std::vector<std::string> texts;
  for (const auto& file : c.files) texts.push_back(read_text_file(file));
  std::string format;
  try {
    format = nlohmann::json::parse(texts.front()).value("format", "");
  } catch (const nlohmann::json::exception&) {
    format.clear();
  }
  std::string files_label;
  for (const auto& f : c.files) files_label += (files_label.empty() ? "" : ", ") + f;
  auto report = [&](const std::string& file, const Diagnostics& d) {
    print_diagnostics(err, file, d, "error");
    return exit_invalid;
  };
  // A shard stopped by Ctrl-C makes the merged study partial: its outputs are written (marked as
  // cancelled, like the study's own after a Ctrl-C) and the exit code is the same, 130, not 0.
  std::vector<std::string> cancelled_files;
  auto partial = [&](int code) {
    if (cancelled_files.empty() || code != exit_ok) return code;
    std::string names;
    for (const auto& f : cancelled_files) names += (names.empty() ? "" : ", ") + f;
    err << "partial: merged study incomplete: " << cancelled_files.size() << " of " << c.files.size()
        << " shard file(s) were cancelled (stopped by Ctrl-C) before the end: " << names
        << "; the outputs cover what they reached; rerun those shards for the whole study\n";
    return exit_cancelled;
  };
  if (format == "gerotor-studio-sweep") {
    std::vector<SweepResult> shards;
    for (std::size_t i = 0; i < texts.size(); ++i) {
      auto s = sweep_from_json(texts[i]);
      if (!s) return report(c.files[i], s.diagnostics());
      if (s->cancelled) cancelled_files.push_back(c.files[i]);
      shards.push_back(std::move(s).value());
    }
    auto merged_result = merge_sweeps(std::move(shards));
    if (!merged_result) return report(files_label, merged_result.diagnostics());
    SweepResult whole = std::move(merged_result).value();
    if (c.merge_metric->count() == 0 && !whole.metric.empty()) c.metric = whole.metric;
    whole.metric = c.metric;
    const SweepResult* merged = &whole;
    if (merged->study == "map" && merged->axes.size() == 2) return partial(finish_map(*merged, c, out, err));
    if (!c.csv.empty()) write_text_file(c.csv, sweep_to_csv(*merged));
    if (!c.json.empty()) write_text_file(c.json, sweep_to_json(*merged));
    if (!c.svg.empty()) write_text_file(c.svg, sweep_to_svg(*merged, c.metric, title_of(merged->design_json, c.metric)).value());
    return partial(emit(out, err, strprintf("merged %zu shards: %zu points%s\n", c.files.size(), merged->points.size(),
                                            merged->cancelled ? " (partial: some shards were cancelled)" : "")));
  }
  if (format == "gerotor-studio-tolerance-run") {
    std::vector<ToleranceRun> shards;
    for (std::size_t i = 0; i < texts.size(); ++i) {
      auto r = tolerance_run_from_json(texts[i]);
      if (!r) return report(c.files[i], r.diagnostics());
      if (r->cancelled) cancelled_files.push_back(c.files[i]);
      shards.push_back(std::move(r).value());
    }
    auto merged = merge_tolerance_runs(std::move(shards));
    if (!merged) return report(files_label, merged.diagnostics());
    return partial(finish_tolerance(*merged, c, out, err));
  }
  if (format == "gerotor-studio-optimization-run") {
    std::vector<OptimizationRun> islands;
    for (std::size_t i = 0; i < texts.size(); ++i) {
      auto r = optimization_run_from_json(texts[i]);
      if (!r) return report(c.files[i], r.diagnostics());
      if (r->cancelled) cancelled_files.push_back(c.files[i]);
      islands.push_back(std::move(r).value());
    }
    auto merged = merge_optimization_runs(std::move(islands));
    if (!merged) return report(files_label, merged.diagnostics());
    const std::string base_name = parse_design_json(merged->design_json).value().name;
    if (!refuse_clashing_paths(shard_files, outputs_of(c, &base_name), err)) return exit_invalid;  // --out-dir's files
    return partial(finish_optimization(*merged, c, study, out, err));
  }
  err << "error: " << c.files.front()
      << ": not a shard file of gerotor (expected the JSON of 'sweep --json', 'map --json', 'tolerance --run' or 'optimize --run')\n";
  return exit_invalid;
}

}  // namespace

}  // namespace gerotor::cli
