// Subcommands of `gerotor`. Thin: load a design, call the core, write what it returns.
#include "commands.hpp"
#include "command_table.hpp"
#include "exploration_commands.hpp"
#include "support.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>
#include <stdexcept>

#include <CLI/CLI.hpp>
#include <unistd.h>

#include "gerotor/geometric_analysis.hpp"
#include "gerotor/design_io.hpp"
#include "gerotor/profile_svg.hpp"
#include "gerotor/analyze.hpp"
#include "gerotor/results_io.hpp"
#include "gerotor/rotor_pair.hpp"
#include "gerotor/study_summary.hpp"
#include "gerotor/sweep.hpp"
#include "gerotor/text.hpp"

#ifdef GEROTOR_HAVE_CAD
#include "gerotor_cad/rotor_solids.hpp"
#endif

namespace gerotor::cli {
namespace {

std::optional<RotorPair> build(const LoadedDesign& loaded, std::ostream& err, int& exit_code) {
  Result<RotorPair> rotors = RotorPair::build(loaded.design);
  if (!rotors) {
    report_diagnostics(err, "invalid design", loaded.label, rotors.diagnostics());
    exit_code = exit_invalid;
    return std::nullopt;
  }
  return std::move(rotors).value();
}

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

int run(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err) {
  CLI::App app{"Gerotor Studio: design and fast analysis of trochoidal gerotor pumps.\n"
               "Without a design file, commands use the embedded example (examples/aerospace-fuel-pump.json).\n"
               "Exit codes: 0 ok, 1 I/O or internal error, 2 invalid design, file or arguments, 130 a study stopped by Ctrl-C.",
               "gerotor"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "gerotor 0.1.0");

  std::string design_path;
  bool json_output = false;
  std::string csv_path;
  auto* analyze = app.add_subcommand("analyze", "Analyse a design: validity, geometry, chamber volumes over a "
                                                "revolution, displacement, theoretical flow and ripple.");
  auto* analyze_design = analyze->add_option("design", design_path, "design file (JSON); default: the embedded example");
  analyze->add_flag("--json", json_output, "print the results as JSON (summary and per-angle table) instead of the report");
  auto* analyze_csv_option = analyze->add_option("--csv", csv_path,
                      "write the per-angle chamber volume table to FILE and the summary to FILE-summary.csv");
  bool torque_output = false;
  double analyze_angle_deg = 0;
  analyze->add_flag("--torques", torque_output,
                    "print the per-chamber pressure force and torque table at --angle (like the paper's Table 1); with "
                    "--json, as JSON");
  analyze->add_option("--angle", analyze_angle_deg, "shaft angle in degrees for --torques (default 0)");

  std::string check_path;
  auto* check = app.add_subcommand("check", "Validate a design file only: one line per violated rule.");
  auto* check_design = check->add_option("design", check_path, "design file (JSON); default: the embedded example");

  std::string profile_path;
  std::string svg_path;
  double angle_deg = 0;
  auto* profile = app.add_subcommand("profile", "Draw both rotors, the chambers coloured by volume and the "
                                                "contact points at one shaft angle, as SVG.");
  auto* profile_design = profile->add_option("design", profile_path, "design file (JSON); default: the embedded example");
  auto* profile_svg_option = profile->add_option("--svg", svg_path, "output SVG file")->required();
  profile->add_option("--angle", angle_deg, "shaft angle in degrees (default 0)");

  // A first word that is neither an option nor a command gets its own message (CLI11 would only say
  // that a subcommand is required).
  if (arguments.size() > 1 && !arguments[1].empty() && arguments[1][0] != '-' &&
      arguments[1] != "analyze" && arguments[1] != "check" && arguments[1] != "profile" && arguments[1] != "sweep" &&
      arguments[1] != "export" && arguments[1] != "map" && arguments[1] != "tolerance" && arguments[1] != "optimize" &&
      arguments[1] != "merge") {
    err << "error: unknown command '" << arguments[1]
        << "' (commands: analyze, check, profile, sweep, export, map, tolerance, optimize, merge)\n"
        << "Run 'gerotor --help' for usage.\n";
    return exit_invalid;
  }
  std::string export_path, export_step, export_stl, export_iges, export_dxf, export_parts = "inner,outer";
  double export_angle_deg = 0, export_chordal_mm = 0.01;
  auto* export_command = app.add_subcommand("export", "Export both rotors at a shaft angle as solids: STEP (exact arcs and "
                                                      "B-splines) and STL (meshed to a chordal deviation).");
  auto* export_design = export_command->add_option("design", export_path, "design file (JSON); default: the embedded example");
  export_command->add_option("--step", export_step, "write the rotors to this STEP file (millimetres)");
  export_command->add_option("--stl", export_stl, "write the rotors to this binary STL file (millimetres)");
  auto* export_chordal = export_command->add_option(
      "--chordal", export_chordal_mm,
      "STL chordal deviation in mm (default 0.01 for parts up to 100 mm, 1e-4 of their size above; allowed 1e-5 to 1e-2 of it)");
  export_command->add_option("--iges", export_iges, "write the parts to this IGES file (millimetres)");
  export_command->add_option("--dxf", export_dxf, "write the rotors' 2-D profiles to this DXF file (true arcs and splines)");
  std::string export_svg;
  export_command->add_option("--svg", export_svg, "write the rotors' 2-D profiles to this SVG file (true arcs, exact Béziers)");
  export_command->add_option("--parts", export_parts, "comma-separated parts for STEP/IGES/STL: inner, outer, ports, housing "
                                                      "(default inner,outer)");
  export_command->add_option("--angle", export_angle_deg, "shaft angle in degrees (default 0)");

  std::string sweep_path;
  std::vector<std::string> sweep_axes;
  std::string sweep_metric = "eta_vol";
  std::string sweep_model;
  std::string sweep_csv, sweep_json, sweep_svg;
  std::string sweep_threads_text = "0";
  const std::string sweep_parameter_help = parameter_help(sweepable);
  const std::string metric_help = study_metric_help();
  auto* sweep = app.add_subcommand("sweep", "Evaluate a design over one or two parameter axes (in parallel) and write "
                                            "CSV/JSON and an SVG heat map or line plot.");
  auto* sweep_design = sweep->add_option("design", sweep_path, "design file (JSON); default: the embedded example");
  sweep->add_option("--vary", sweep_axes,
                    "NAME=START:STOP:STEP[UNIT] or NAME=V1,V2,...[UNIT]; once or twice. Parameters:" + sweep_parameter_help)
      ->required()
      ->expected(1, 2);
  sweep->add_option("--metric", sweep_metric, "metric to plot and summarise (default eta_vol):" + metric_help);
  sweep->add_option("--model", sweep_model, "headline leakage model: paper or refined (default: the design's)");
  const std::vector<const CLI::Option*> sweep_paths = {
      sweep_design, sweep->add_option("--csv", sweep_csv, "write every point to this CSV file"),
      sweep->add_option("--json", sweep_json, "write every point to this JSON file"),
      sweep->add_option("--svg", sweep_svg, "write a heat map (two axes) or line plot (one axis) of the metric")};
  sweep->add_option("--threads", sweep_threads_text, strprintf("worker threads, 0 to %d (default 0: all cores)", max_study_threads));
  std::string sweep_shard;
  sweep->add_option("--shard", sweep_shard, "evaluate only shard I of N (I from 0); write it with --json and join the shards with "
                                            "'gerotor merge'");

  // The study commands: one row of the command table each (command_table.hpp).
  Arguments table_arguments;
  std::vector<std::pair<const Command*, CLI::App*>> table_commands;
  for (const Command& command : command_table()) {
    table_commands.emplace_back(&command, app.add_subcommand(command.name, command.description));
    command.setup(*table_commands.back().second, table_arguments);
  }

  std::vector<std::string> reversed(arguments.rbegin(), arguments.rend());
  if (!reversed.empty()) reversed.pop_back();  // argv[0]
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    return emit(out, err, app.help());  // help that cannot be written (a full disk) is not a success
  } catch (const CLI::CallForAllHelp&) {
    return emit(out, err, app.help("", CLI::AppFormatMode::All));
  } catch (const CLI::CallForVersion&) {
    return emit(out, err, "gerotor 0.1.0\n");
  } catch (const CLI::ParseError& error) {
    // A subcommand's --help arrives here as CallForHelp too; everything else is a usage error.
    if (error.get_exit_code() == 0) {
      return emit(out, err, app.get_subcommands().empty() ? app.help() : app.get_subcommands().front()->help());
    }
    err << "error: argument: " << one_line_excerpt(error.what(), 4096) << "\nRun 'gerotor --help' for usage.\n";
    return exit_invalid;
  }

  for (const auto* option : {analyze_design, check_design, profile_design, sweep_design, export_design}) {
    if (option->count() > 0 && option->as<std::string>().empty()) {
      err << "error: argument: the design file name is empty\n";
      return exit_invalid;
    }
  }
  // An output named explicitly but empty is a mistake, not a request to write nothing.
  for (const auto* option : {analyze_csv_option, profile_svg_option}) {
    if (option->count() > 0 && option->as<std::string>().empty()) {
      err << "error: argument: " << option->get_name() << " needs a file name, not an empty one\n";
      return exit_invalid;
    }
  }

  int exit_code = exit_ok;
  try {
    for (const auto& [command, parsed] : table_commands) {
      if (parsed->parsed()) return command->handler(table_arguments, out, err);
    }
    if (analyze->parsed()) {
      auto loaded = load(design_path, err, exit_code);
      if (!loaded) return exit_code;
      auto analyzed = analyze_loaded(*loaded, err, exit_code);
      if (!analyzed) return exit_code;
      const Analysis& analysis = *analyzed;
      if (torque_output) {
        if (!std::isfinite(analyze_angle_deg)) {
          err << "error: argument: --angle must be a finite number of degrees\n";
          return exit_invalid;
        }
        const double reduced = std::fmod(std::fmod(analyze_angle_deg, 360.0) + 360.0, 360.0);
        const TorqueTable table = torque_table(analysis, reduced * units::degree);
        return emit(out, err, json_output ? torque_table_json(table) : torque_table_text(table));
      }
      if (!csv_path.empty()) {
        if (!outputs_are_distinct(err, {{"design file", design_path}},
                                  {{"--csv", csv_path}, {"--csv summary", summary_path_for(csv_path)}})) {
          return exit_invalid;
        }
        write_text_file(csv_path, revolution_to_csv(analysis));
        write_text_file(summary_path_for(csv_path), summary_to_csv(analysis));
      }
      std::string text = json_output ? analysis_to_json(analysis) : analysis_report_text(analysis);
      if (!csv_path.empty() && !json_output) {
        text += "\nWrote " + csv_path + " and " + summary_path_for(csv_path).string() + "\n";
      }
      return emit(out, err, text);
    }
    if (check->parsed()) {
      auto loaded = load(check_path, err, exit_code);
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
    if (profile->parsed()) {
      if (!std::isfinite(angle_deg)) {
        err << "error: argument: --angle must be a finite number of degrees\n";
        return exit_invalid;
      }
      angle_deg = std::fmod(angle_deg, 360.0);  // the mesh repeats every turn; keeps the angle precise
      if (angle_deg < 0) angle_deg += 360.0;
      if (!outputs_are_distinct(err, {{"design file", profile_path}}, {{"--svg", svg_path}})) return exit_invalid;
      auto loaded = load(profile_path, err, exit_code);
      if (!loaded) return exit_code;
      auto analysis = analyze_loaded(*loaded, err, exit_code);
      if (!analysis) return exit_code;
      ProfileSvgOptions options;
      options.shaft_angle_rad = angle_deg * units::degree;
      write_text_file(svg_path, render_profile_svg(*analysis, options));
      return emit(out, err, "Wrote " + svg_path + " (shaft angle " + strprintf("%g", angle_deg) + " deg)\n");
    }
    if (export_command->parsed()) {
      for (const char* name : {"--step", "--stl", "--iges", "--dxf", "--svg"}) {
        const CLI::Option* option = export_command->get_option(name);
        if (option->count() > 0 && option->as<std::string>().empty()) {
          err << "error: argument: " << name << " needs a file name, not an empty one\n";
          return exit_invalid;
        }
      }
      if (!outputs_are_distinct(err, {{"design file", export_path}},
                                {{"--step", export_step}, {"--iges", export_iges}, {"--stl", export_stl},
                                 {"--dxf", export_dxf}, {"--svg", export_svg}})) {
        return exit_invalid;
      }
      if (export_step.empty() && export_stl.empty() && export_iges.empty() && export_dxf.empty() && export_svg.empty()) {
        err << "error: export needs at least one of --step, --iges, --stl, --dxf, --svg FILE\n";
        return exit_invalid;
      }
      bool want_inner = false, want_outer = false, want_ports = false, want_housing = false;
      for (std::size_t from = 0; from <= export_parts.size();) {
        const auto comma = std::min(export_parts.find(',', from), export_parts.size());
        const std::string part = export_parts.substr(from, comma - from);
        if (part == "inner") want_inner = true;
        else if (part == "outer") want_outer = true;
        else if (part == "ports") want_ports = true;
        else if (part == "housing") want_housing = true;
        else {
          err << "error: unknown part '" << part << "' (parts: inner, outer, ports, housing)\n";
          return exit_invalid;
        }
        from = comma + 1;
      }
      if (!std::isfinite(export_angle_deg) || !(export_chordal_mm > 0 && std::isfinite(export_chordal_mm))) {
        err << "error: --angle must be finite and --chordal a positive number of mm\n";
        return exit_invalid;
      }
      auto loaded = load(export_path, err, exit_code);
      if (!loaded) return exit_code;
      auto rotors = build(*loaded, err, exit_code);
      if (!rotors) return exit_code;
#ifdef GEROTOR_HAVE_CAD
      const double angle = std::fmod(std::fmod(export_angle_deg, 360.0) + 360.0, 360.0);
      auto solids = cad::build_rotor_solids(*rotors, angle * units::degree);
      if (!solids) {
        for (const Diagnostic& d : solids.diagnostics()) err << "error: " << d.rule << ": " << d.message << '\n';
        return exit_io_error;
      }
      std::vector<TopoDS_Shape> shapes;
      if (want_inner) shapes.push_back(solids->inner);
      if (want_outer) shapes.push_back(solids->outer);
      if (want_ports || want_housing) {
        auto analysis = analyze_loaded(*loaded, err, exit_code);  // the ports: the port rules too
        if (!analysis) return exit_code;
        auto housing = cad::build_housing_parts(*analysis);
        if (!housing) {
          for (const Diagnostic& d : housing.diagnostics()) err << "error: " << d.rule << ": " << d.message << '\n';
          return exit_io_error;
        }
        if (want_ports) shapes.push_back(housing->port_plate);
        if (want_housing) shapes.push_back(housing->housing);
      }
      // The STL's deviation and triangle count are checked before any file is written.
      double chordal_mm = export_chordal_mm;
      if (!export_stl.empty()) {
        const auto plan = cad::plan_stl_mesh(shapes, export_chordal->count() > 0 ? std::optional(export_chordal_mm) : std::nullopt);
        if (!plan) {
          for (const Diagnostic& d : plan.diagnostics()) err << "error: " << d.rule << ": " << d.message << '\n';
          return exit_io_error;
        }
        chordal_mm = plan->chordal_mm;
      }
      std::string text;
      if (!export_step.empty()) {
        cad::write_step(export_step, shapes);
        text += "Wrote " + export_step + " (STEP, mm: " + export_parts + ")\n";
      }
      if (!export_iges.empty()) {
        cad::write_iges(export_iges, shapes);
        text += "Wrote " + export_iges + " (IGES, mm: " + export_parts + ")\n";
      }
      if (!export_stl.empty()) {
        cad::write_stl(export_stl, shapes, chordal_mm);
        text += "Wrote " + export_stl + strprintf(" (binary STL, mm, chordal deviation %g mm: %s)\n", chordal_mm, export_parts.c_str());
      }
      if (!export_dxf.empty()) {
        write_text_file(export_dxf, cad::profiles_dxf(*rotors, angle * units::degree));
        text += "Wrote " + export_dxf + " (DXF AC1015, mm: the rotors' profiles with true arcs and B-splines)\n";
      }
      if (!export_svg.empty()) {
        write_text_file(export_svg, cad::profiles_svg(*rotors, angle * units::degree));
        text += "Wrote " + export_svg + " (SVG, mm: the rotors' profiles with true arcs and Bezier pieces)\n";
      }
      text += strprintf("Shaft angle %g deg; inner profile: periodic B-spline, %d poles, largest deviation from the analytic "
                        "curve %.3g um; outer rotor: true circular arcs%s\n",
                        angle, solids->inner_spline_poles, solids->inner_spline_deviation_mm * 1e3,
                        loaded->design.geometry.outer_kind == OuterRotorKind::conjugate ? " and B-spline roots" : "");
      return emit(out, err, text);
#else
      err << "error: this gerotor was built without OpenCASCADE (GEROTOR_BUILD_CAD=OFF)\n";
      return exit_io_error;
#endif
    }
    if (sweep->parsed()) {
      // Argument checks shared with map, tolerance, optimize and merge (exploration_commands.hpp).
      if (!refuse_empty_paths(sweep_paths, err)) return exit_invalid;
      const auto sweep_threads = parse_threads_argument(sweep_threads_text, err);
      if (!sweep_threads) return exit_invalid;
      std::vector<SweepAxis> axes;
      if (!parse_vary_arguments(sweep_axes, parse_sweep_axis, axes, err)) return exit_invalid;
      const int metric_index = find_study_metric(sweep_metric);
      if (metric_index < 0) {
        err << "error: argument: --metric: unknown metric '" << sweep_metric << "'; see 'gerotor sweep --help'\n";
        return exit_invalid;
      }
      std::vector<NamedPath> sweep_inputs;
      if (!sweep_path.empty()) sweep_inputs.push_back({"design file", sweep_path});
      if (!refuse_clashing_paths(sweep_inputs, {{"--csv", sweep_csv}, {"--json", sweep_json}, {"--svg", sweep_svg}}, err)) return exit_invalid;
      auto loaded = load(sweep_path, err, exit_code);
      if (!loaded) return exit_code;
      if (sweep_model == "paper") {
        loaded->design.leakage.model = LeakageModel::paper;
      } else if (sweep_model == "refined") {
        loaded->design.leakage.model = LeakageModel::refined;
      } else if (!sweep_model.empty()) {
        err << "error: argument: --model must be paper or refined, not '" << sweep_model << "'\n";
        return exit_invalid;
      }
      SweepOptions options;
      options.threads = *sweep_threads;
      if (!sweep_shard.empty()) {
        auto shard = parse_shard(sweep_shard);
        if (!shard) {
          err << "error: argument: " << shard.diagnostics().front().message << '\n';
          return exit_invalid;
        }
        if (!sweep_svg.empty()) {
          err << "error: argument: --svg needs the whole sweep: write each shard with --json and draw the merged sweep with 'gerotor merge'\n";
          return exit_invalid;
        }
        options.shard = *shard;
      }
      options.progress = progress_printer(err, "sweep");
      auto result = run_sweep(loaded->design, axes, options);
      clear_progress(err, options.progress, 40);
      if (!result) {
        print_study_failure(err, loaded->label, result.diagnostics());
        return exit_invalid;
      }
      SweepResult s = std::move(result).value();
      const auto column = static_cast<std::size_t>(metric_index);
      const StudyMetric* metric = &study_metrics()[column];
      s.metric = metric->name;
      if (!sweep_csv.empty()) write_text_file(sweep_csv, sweep_to_csv(s));
      if (!sweep_json.empty()) write_text_file(sweep_json, sweep_to_json(s));
      if (!sweep_svg.empty()) {
        std::string title = (loaded->design.name.empty() ? std::string("design") : loaded->design.name) + ": " + metric->name +
                            " (" + to_string(loaded->design.leakage.model) + " leakage model)";
        write_text_file(sweep_svg, sweep_to_svg(s, metric->name, title).value());
      }
      // Summary: counts, the metric's range and where, the invalid points with their rules (core).
      return emit(out, err, sweep_report_text(s, summarize(s, column), *sweep_threads));
    }
  } catch (const std::exception& error) {
    err << "error: " << error.what() << '\n';
    return exit_io_error;
  }
  return exit_ok;
}

}  // namespace gerotor::cli
