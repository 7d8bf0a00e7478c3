// The design commands of `gerotor`: analyze, check, profile, export (with gerotor_cad, in the CAD module
// loaded at run time: cad_export_module.hpp) and sweep. Each has a setup (its options) and a handler for
// the command table (command_table.hpp): check the arguments, call the core (or the CAD module), write
// and print what it returns.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "gerotor/part_set.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace gerotor::cli {

struct AnalyzeArguments {
  std::string design_path;
  const CLI::Option* design = nullptr;
  bool json = false;
  std::string csv_path;
  const CLI::Option* csv = nullptr;
  bool torques = false;
  double angle_deg = 0;
  bool contact = false;
  bool face_films = false;
  bool dynamics = false;
};

struct CheckArguments {
  std::string design_path;
  const CLI::Option* design = nullptr;
};

struct ProfileArguments {
  std::string design_path;
  const CLI::Option* design = nullptr;
  std::string svg_path;
  const CLI::Option* svg = nullptr;
  double angle_deg = 0;
};

struct ExportArguments {
  std::string design_path;
  const CLI::Option* design = nullptr;
  std::string step, stl, iges, dxf, svg;
  std::vector<const CLI::Option*> outputs;  ///< --step, --stl, --iges, --dxf, --svg
  std::string parts = default_part_list;
  double angle_deg = 0;
  double chordal_mm = 0.01;
  const CLI::Option* chordal = nullptr;
};

struct SweepArguments {
  std::string design_path;
  const CLI::Option* design = nullptr;
  std::vector<std::string> axes;
  std::string metric = "eta_vol";
  std::string model;
  std::string csv, json, svg;
  std::string threads_text = "0";
  std::string shard;
  std::vector<const CLI::Option*> path_options;  ///< design, --csv, --json, --svg
};

void setup_analyze(CLI::App& command, AnalyzeArguments& arguments);
void setup_check(CLI::App& command, CheckArguments& arguments);
void setup_profile(CLI::App& command, ProfileArguments& arguments);
void setup_export(CLI::App& command, ExportArguments& arguments);
void setup_sweep(CLI::App& command, SweepArguments& arguments);
int run_analyze(AnalyzeArguments& arguments, std::ostream& out, std::ostream& err);
int run_check(CheckArguments& arguments, std::ostream& out, std::ostream& err);
int run_profile(ProfileArguments& arguments, std::ostream& out, std::ostream& err);
int run_export(ExportArguments& arguments, std::ostream& out, std::ostream& err);
int run_sweep(SweepArguments& arguments, std::ostream& out, std::ostream& err);

}  // namespace gerotor::cli
