// gerotor analyze | check | profile | export | sweep: thin faces over the core (and, for export, the CAD
// module over gerotor_cad). Each handler checks its arguments, loads the design, calls the core and
// writes and prints what it returns.
#include "design_commands.hpp"

#include <cmath>
#include <filesystem>
#include <optional>
#include <ostream>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "exploration_commands.hpp"
#include "gerotor/analyze.hpp"
#include "gerotor/design_io.hpp"
#include "gerotor/geometric_analysis.hpp"
#include "gerotor/parameters.hpp"
#include "gerotor/profile_svg.hpp"
#include "gerotor/results_io.hpp"
#include "gerotor/rotor_pair.hpp"
#include "gerotor/study.hpp"
#include "gerotor/study_summary.hpp"
#include "gerotor/sweep.hpp"
#include "gerotor/text.hpp"
#include "support.hpp"

#ifdef GEROTOR_HAVE_CAD
#include "cad_export_module.hpp"
#endif

namespace gerotor::cli {
namespace {

constexpr const char* design_help = "design file (JSON); default: the embedded example";

/// False (and the message) when the design file was named but the name is empty.
bool refuse_empty_design(const CLI::Option* design, std::ostream& err) {
  if (design->count() > 0 && design->as<std::string>().empty()) {
    err << "error: argument: the design file name is empty\n";
    return false;
  }
  return true;
}

/// An output named explicitly but empty is a mistake, not a request to write nothing: false (and the
/// message for the first such option) when there is one.
bool refuse_empty_outputs(const std::vector<const CLI::Option*>& outputs, std::ostream& err) {
  for (const CLI::Option* option : outputs) {
    if (option->count() > 0 && option->as<std::string>().empty()) {
      err << "error: argument: " << option->get_name() << " needs a file name, not an empty one\n";
      return false;
    }
  }
  return true;
}

/// A finite angle in degrees reduced to [0, 360): the mesh repeats every turn.
double reduced_angle_deg(double angle_deg) { return std::fmod(std::fmod(angle_deg, 360.0) + 360.0, 360.0); }

std::optional<Analysis> analyze_loaded(const LoadedDesign& loaded, std::ostream& err, int& exit_code) {
  Result<Analysis> analysis = analyze(loaded.design);
  if (!analysis) {
    report_diagnostics(err, "invalid design", loaded.label, analysis.diagnostics());
    exit_code = exit_invalid;
    return std::nullopt;
  }
  return std::move(analysis).value();
}

/// volumes.csv → volumes-summary.csv; a name without an extension gets ".csv".
std::filesystem::path summary_path_for(const std::filesystem::path& table_path) {
  std::filesystem::path summary = table_path;
  const std::string extension = table_path.has_extension() ? table_path.extension().string() : ".csv";
  summary.replace_filename(table_path.stem().string() + "-summary" + extension);
  return summary;
}

}  // namespace

void setup_analyze(CLI::App& analyze, AnalyzeArguments& a) {
  a.design = analyze.add_option("design", a.design_path, design_help);
  analyze.add_flag("--json", a.json, "print the results as JSON (summary and per-angle table) instead of the report");
  a.csv = analyze.add_option("--csv", a.csv_path, "write the per-angle chamber volume table to FILE and the summary to FILE-summary.csv");
  analyze.add_flag("--torques", a.torques,
                   "print the per-chamber pressure force and torque table at --angle (like the paper's Table 1); with "
                   "--json, as JSON");
  analyze.add_option("--angle", a.angle_deg, "shaft angle in degrees for --torques (default 0)");
  analyze.add_flag("--contact", a.contact,
                   "print the contact mechanics report (contact forces, Hertz pressure, sliding, wear indicator WRPF, friction "
                   "power, torque reversal, bearing loads); with --json as JSON, with --csv FILE the per-angle contact table");
  analyze.add_flag("--face-films", a.face_films,
                   "print the face films by the 2-D Reynolds equation on the real rotor faces (leakage per face, drag, axial "
                   "loads; docs/face-films.md); with --json as JSON, with --csv FILE one row per face");
  analyze.add_flag("--dynamics", a.dynamics,
                   "print the chamber pressure dynamics (compressible fluid, ports as orifices, air release and cavitation, to the "
                   "periodic steady state; docs/chamber-dynamics.md); with --json as JSON, with --csv FILE the per-angle chamber "
                   "pressures");
}

int run_analyze(AnalyzeArguments& a, std::ostream& out, std::ostream& err) {
  if (!refuse_empty_design(a.design, err) || !refuse_empty_outputs({a.csv}, err)) return exit_invalid;
  if (static_cast<int>(a.contact) + static_cast<int>(a.torques) + static_cast<int>(a.face_films) + static_cast<int>(a.dynamics) > 1) {
    err << "error: argument: --contact, --torques, --face-films and --dynamics are separate reports; give one of them\n";
    return exit_invalid;
  }
  int exit_code = exit_ok;
  auto loaded = load(a.design_path, err, exit_code);
  if (!loaded) return exit_code;
  auto analyzed = analyze_loaded(*loaded, err, exit_code);
  if (!analyzed) return exit_code;
  const Analysis& analysis = *analyzed;
  if (a.torques) {
    if (!std::isfinite(a.angle_deg)) {
      err << "error: argument: --angle must be a finite number of degrees\n";
      return exit_invalid;
    }
    const TorqueTable table = torque_table(analysis, reduced_angle_deg(a.angle_deg) * units::degree);
    return emit(out, err, a.json ? torque_table_json(table) : torque_table_text(table));
  }
  if (a.face_films && !analysis.face_films()) {
    report_diagnostics(err, "face films not computed", loaded->label, analysis.face_films().diagnostics());
    return exit_invalid;
  }
  if (a.dynamics && !analysis.dynamics()) {
    report_diagnostics(err, "chamber dynamics not computed", loaded->label, analysis.dynamics().diagnostics());
    return exit_invalid;
  }
  if (!a.csv_path.empty()) {
    if (!outputs_are_distinct(err, {{"design file", a.design_path}},
                              {{"--csv", a.csv_path}, {"--csv summary", summary_path_for(a.csv_path)}})) {
      return exit_invalid;
    }
    write_text_file(a.csv_path, a.contact      ? contact_revolution_to_csv(analysis)
                                : a.face_films ? face_films_to_csv(analysis)
                                : a.dynamics   ? dynamics_revolution_to_csv(analysis)
                                               : revolution_to_csv(analysis));
    write_text_file(summary_path_for(a.csv_path), a.contact      ? contact_summary_to_csv(analysis)
                                                  : a.face_films ? face_film_summary_to_csv(analysis)
                                                  : a.dynamics   ? dynamics_summary_to_csv(analysis)
                                                                 : summary_to_csv(analysis));
  }
  std::string text = a.contact      ? (a.json ? contact_to_json(analysis) : contact_report_text(analysis))
                     : a.face_films ? (a.json ? face_films_to_json(analysis) : face_films_report_text(analysis))
                     : a.dynamics   ? (a.json ? dynamics_to_json(analysis) : dynamics_report_text(analysis))
                                    : (a.json ? analysis_to_json(analysis) : analysis_report_text(analysis));
  if (!a.csv_path.empty() && !a.json) text += "\nWrote " + a.csv_path + " and " + summary_path_for(a.csv_path).string() + "\n";
  return emit(out, err, text);
}

void setup_check(CLI::App& check, CheckArguments& a) { a.design = check.add_option("design", a.design_path, design_help); }

int run_check(CheckArguments& a, std::ostream& out, std::ostream& err) {
  if (!refuse_empty_design(a.design, err)) return exit_invalid;
  int exit_code = exit_ok;
  auto loaded = load(a.design_path, err, exit_code);
  if (!loaded) return exit_code;
  if (const Diagnostics problems = gerotor::check(loaded->design); !problems.empty()) {  // the port rules too
    report_diagnostics(err, "invalid design", loaded->label, problems);
    return exit_invalid;
  }
  return emit(out, err,
              "valid: " + loaded->label + " (" + (loaded->design.name.empty() ? "unnamed" : loaded->design.name) +
                  ", Z = " + std::to_string(loaded->design.geometry.tooth_count) + ", " +
                  to_string(loaded->design.geometry.outer_kind) + " outer rotor)\n");
}

void setup_profile(CLI::App& profile, ProfileArguments& a) {
  a.design = profile.add_option("design", a.design_path, design_help);
  a.svg = profile.add_option("--svg", a.svg_path, "output SVG file")->required();
  profile.add_option("--angle", a.angle_deg, "shaft angle in degrees (default 0)");
}

int run_profile(ProfileArguments& a, std::ostream& out, std::ostream& err) {
  if (!refuse_empty_design(a.design, err) || !refuse_empty_outputs({a.svg}, err)) return exit_invalid;
  if (!std::isfinite(a.angle_deg)) {
    err << "error: argument: --angle must be a finite number of degrees\n";
    return exit_invalid;
  }
  double angle_deg = std::fmod(a.angle_deg, 360.0);  // the mesh repeats every turn; keeps the angle precise
  if (angle_deg < 0) angle_deg += 360.0;               // (-0 stays -0, unlike reduced_angle_deg: the printed angle)
  if (!outputs_are_distinct(err, {{"design file", a.design_path}}, {{"--svg", a.svg_path}})) return exit_invalid;
  int exit_code = exit_ok;
  auto loaded = load(a.design_path, err, exit_code);
  if (!loaded) return exit_code;
  auto analysis = analyze_loaded(*loaded, err, exit_code);
  if (!analysis) return exit_code;
  ProfileSvgOptions options;
  options.shaft_angle_rad = angle_deg * units::degree;
  write_text_file(a.svg_path, render_profile_svg(*analysis, options));
  return emit(out, err, "Wrote " + a.svg_path + " (shaft angle " + strprintf("%g", angle_deg) + " deg)\n");
}

void setup_export(CLI::App& command, ExportArguments& a) {
  a.design = command.add_option("design", a.design_path, design_help);
  const CLI::Option* step = command.add_option("--step", a.step, "write the rotors to this STEP file (millimetres)");
  const CLI::Option* stl = command.add_option("--stl", a.stl, "write the rotors to this binary STL file (millimetres)");
  a.chordal = command.add_option(
      "--chordal", a.chordal_mm,
      "STL chordal deviation in mm (default 0.01 for parts up to 100 mm, 1e-4 of their size above; allowed 1e-5 to 1e-2 of it)");
  const CLI::Option* iges = command.add_option("--iges", a.iges, "write the parts to this IGES file (millimetres)");
  const CLI::Option* dxf = command.add_option("--dxf", a.dxf, "write the rotors' 2-D profiles to this DXF file (true arcs and splines)");
  const CLI::Option* svg = command.add_option("--svg", a.svg, "write the rotors' 2-D profiles to this SVG file (true arcs, exact Béziers)");
  a.outputs = {step, stl, iges, dxf, svg};
  command.add_option("--parts", a.parts,
                     std::string("comma-separated parts for STEP/IGES/STL: ") + part_names + " (default " + default_part_list + ")");
  command.add_option("--angle", a.angle_deg, "shaft angle in degrees (default 0)");
}

int run_export(ExportArguments& a, std::ostream& out, std::ostream& err) {
  if (!refuse_empty_design(a.design, err) || !refuse_empty_outputs(a.outputs, err)) return exit_invalid;
  if (!outputs_are_distinct(err, {{"design file", a.design_path}},
                            {{"--step", a.step}, {"--iges", a.iges}, {"--stl", a.stl}, {"--dxf", a.dxf}, {"--svg", a.svg}})) {
    return exit_invalid;
  }
  if (a.step.empty() && a.stl.empty() && a.iges.empty() && a.dxf.empty() && a.svg.empty()) {
    err << "error: export needs at least one of --step, --iges, --stl, --dxf, --svg FILE\n";
    return exit_invalid;
  }
  const Result<PartSet> parts = parse_part_set(a.parts);
  if (!parts) {
    err << "error: " << parts.diagnostics().front().message << '\n';
    return exit_invalid;
  }
  if (!std::isfinite(a.angle_deg) || !(a.chordal_mm > 0 && std::isfinite(a.chordal_mm))) {
    err << "error: --angle must be finite and --chordal a positive number of mm\n";
    return exit_invalid;
  }
  int exit_code = exit_ok;
  auto loaded = load(a.design_path, err, exit_code);
  if (!loaded) return exit_code;
  Result<RotorPair> rotors = RotorPair::build(loaded->design);
  if (!rotors) {
    report_diagnostics(err, "invalid design", loaded->label, rotors.diagnostics());
    return exit_invalid;
  }
#ifdef GEROTOR_HAVE_CAD
  CadExportRequest request;
  request.design = &loaded->design;
  request.rotors = &*rotors;
  std::optional<Analysis> analysis;
  if (parts->needs_housing_parts()) {
    analysis = analyze_loaded(*loaded, err, exit_code);  // the ports: the port rules too
    if (!analysis) return exit_code;
    request.analysis = &*analysis;
  }
  request.parts = *parts;
  request.parts_text = a.parts;
  request.step = a.step;
  request.iges = a.iges;
  request.stl = a.stl;
  request.dxf = a.dxf;
  request.svg = a.svg;
  request.angle_deg = reduced_angle_deg(a.angle_deg);
  if (a.chordal->count() > 0) request.chordal_mm = a.chordal_mm;
  // The solids, the files and the summary: in the CAD module, so that only this command loads OpenCASCADE.
  return run_cad_export(request, out, err);
#else
  err << "error: this gerotor was built without OpenCASCADE (GEROTOR_BUILD_CAD=OFF)\n";
  return exit_io_error;
#endif
}

void setup_sweep(CLI::App& sweep, SweepArguments& a) {
  a.design = sweep.add_option("design", a.design_path, design_help);
  sweep.add_option("--vary", a.axes,
                   "NAME=START:STOP:STEP[UNIT] or NAME=V1,V2,...[UNIT]; once or twice. Parameters:" + parameter_help(sweepable))
      ->required()
      ->expected(1, 2);
  sweep.add_option("--metric", a.metric, "metric to plot and summarise (default eta_vol):" + study_metric_help());
  sweep.add_option("--model", a.model, "headline leakage model: paper or refined (default: the design's)");
  a.path_options = {a.design, sweep.add_option("--csv", a.csv, "write every point to this CSV file"),
                    sweep.add_option("--json", a.json, "write every point to this JSON file"),
                    sweep.add_option("--svg", a.svg, "write a heat map (two axes) or line plot (one axis) of the metric")};
  sweep.add_option("--threads", a.threads_text, strprintf("worker threads, 0 to %d (default 0: all cores)", max_study_threads));
  sweep.add_option("--shard", a.shard, "evaluate only shard I of N (I from 0); write it with --json and join the shards with "
                                       "'gerotor merge'");
}

int run_sweep(SweepArguments& a, std::ostream& out, std::ostream& err) {
  if (!refuse_empty_design(a.design, err)) return exit_invalid;
  // Argument checks shared with map, tolerance, optimize and merge (exploration_commands.hpp).
  if (!refuse_empty_paths(a.path_options, err)) return exit_invalid;
  const auto threads = parse_threads_argument(a.threads_text, err);
  if (!threads) return exit_invalid;
  std::vector<SweepAxis> axes;
  if (!parse_vary_arguments(a.axes, parse_sweep_axis, axes, err)) return exit_invalid;
  const int metric_index = find_study_metric(a.metric);
  if (metric_index < 0) {
    err << "error: argument: --metric: unknown metric '" << a.metric << "'; see 'gerotor sweep --help'\n";
    return exit_invalid;
  }
  std::vector<NamedPath> inputs;
  if (!a.design_path.empty()) inputs.push_back({"design file", a.design_path});
  if (!refuse_clashing_paths(inputs, {{"--csv", a.csv}, {"--json", a.json}, {"--svg", a.svg}}, err)) return exit_invalid;
  int exit_code = exit_ok;
  auto loaded = load(a.design_path, err, exit_code);
  if (!loaded) return exit_code;
  if (a.model == "paper") {
    loaded->design.leakage.model = LeakageModel::paper;
  } else if (a.model == "refined") {
    loaded->design.leakage.model = LeakageModel::refined;
  } else if (!a.model.empty()) {
    err << "error: argument: --model must be paper or refined, not '" << a.model << "'\n";
    return exit_invalid;
  }
  SweepOptions options;
  options.threads = *threads;
  if (!a.shard.empty()) {
    auto shard = parse_shard(a.shard);
    if (!shard) {
      err << "error: argument: " << shard.diagnostics().front().message << '\n';
      return exit_invalid;
    }
    if (!a.svg.empty()) {
      err << "error: argument: --svg needs the whole sweep: write each shard with --json and draw the merged sweep with 'gerotor merge'\n";
      return exit_invalid;
    }
    options.shard = *shard;
  }
  options.progress = progress_printer(err, "sweep");
  auto result = gerotor::run_sweep(loaded->design, axes, options);  // the core's, not this command's
  clear_progress(err, options.progress, 40);
  if (!result) {
    print_study_failure(err, loaded->label, result.diagnostics());
    return exit_invalid;
  }
  SweepResult s = std::move(result).value();
  const auto column = static_cast<std::size_t>(metric_index);
  const StudyMetric* metric = &study_metrics()[column];
  s.metric = metric->name;
  if (!a.csv.empty()) write_text_file(a.csv, sweep_to_csv(s));
  if (!a.json.empty()) write_text_file(a.json, sweep_to_json(s));
  if (!a.svg.empty()) {
    std::string title = (loaded->design.name.empty() ? std::string("design") : loaded->design.name) + ": " + metric->name +
                        " (" + to_string(loaded->design.leakage.model) + " leakage model)";
    write_text_file(a.svg, sweep_to_svg(s, metric->name, title).value());
  }
  // Summary: counts, the metric's range and where, the invalid points with their rules (core).
  return emit(out, err, sweep_report_text(s, summarize(s, column), *threads));
}

}  // namespace gerotor::cli
