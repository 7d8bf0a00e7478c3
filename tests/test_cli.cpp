// The command line as a user meets it: outputs, files written, exit codes (0 ok, 1 I/O, 2 invalid).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>

#include <unistd.h>
#include <sstream>

#include <nlohmann/json.hpp>

#include "command_table.hpp"
#include "commands.hpp"
#include "gerotor/analyze.hpp"
#include "gerotor/design_io.hpp"
#include "test_designs.hpp"

#ifdef GEROTOR_HAVE_CAD
#include <dlfcn.h>

#include <cstdlib>

#include "cad_export_module.hpp"
#endif

namespace gerotor {
namespace {

struct CliRun {
  int exit_code;
  std::string out;
  std::string err;
};

CliRun run(std::vector<std::string> arguments) {
  arguments.insert(arguments.begin(), "gerotor");
  std::ostringstream out, err;
  const int code = cli::run(arguments, out, err);
  return {code, out.str(), err.str()};
}

std::string example(const std::string& name) { return std::string(GEROTOR_EXAMPLES_DIR) + "/" + name; }
std::string data(const std::string& name) { return std::string(GEROTOR_EXAMPLES_DIR) + "/../tests/data/" + name; }

std::filesystem::path scratch(const std::string& name) {
  const auto directory = std::filesystem::temp_directory_path() / ("gerotor-cli-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(directory);
  return directory / name;
}

TEST(Cli, AnalyzeWithoutArgumentsReportsTheEmbeddedExample) {
  const CliRun r = run({"analyze"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Aerospace fuel pump"), std::string::npos);
  EXPECT_NE(r.out.find("VALID"), std::string::npos);
  EXPECT_NE(r.out.find("cm3/rev"), std::string::npos);
  EXPECT_NE(r.out.find("L/min"), std::string::npos);
  EXPECT_TRUE(r.err.empty());
}

TEST(Cli, JsonOutputParsesAndCarriesTheTableAndSummary) {
  const CliRun r = run({"analyze", example("automotive-lube-pump.json"), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json["format"], "gerotor-studio-analysis");
  EXPECT_EQ(json["revolution"]["shaft_angle_deg"].size(), 360U);
  EXPECT_EQ(json["revolution"]["chamber_volume_mm3"][0].size(), 7U);
  const double d = json["summary"]["displacement_cm3_per_rev"];
  const double q = json["summary"]["theoretical_flow_L_min"];
  EXPECT_NEAR(q, d * 1e-3 * 3000, 1e-9 * q);  // L/min = cm3/rev · rpm / 1000
}

TEST(Cli, CsvWritesTableAndSummaryFiles) {
  const auto path = scratch("table.csv");
  const CliRun r = run({"analyze", example("conjugate-coolant-pump.json"), "--csv", path.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream table(path);
  std::string header, line;
  std::getline(table, header);
  EXPECT_EQ(header.rfind("shaft_angle_deg,chamber_1_volume_mm3", 0), 0U);
  // Z volumes, total, 3 flows (ideal, real ports, real), 2Z port overlaps (Z = 6) after the angle.
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 6 + 1 + 3 + 12);
  EXPECT_NE(header.find("chamber_6_outlet_mm2"), std::string::npos);
  int rows = 0;
  while (std::getline(table, line)) ++rows;
  EXPECT_EQ(rows, 360);
  std::ifstream summary(scratch("table-summary.csv"));
  std::getline(summary, header);
  EXPECT_EQ(header, "quantity,value,unit");
}

TEST(Cli, CheckValidAndInvalidDesigns) {
  CliRun r = run({"check", example("automotive-lube-pump.json")});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("valid"), std::string::npos);
  r = run({"check", data("invalid-overlapping-arcs.json")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty()) << "nothing printed as if it were a result";
  EXPECT_NE(r.err.find("outer_arcs_overlap"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bore_inside_inner_root"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("inner_undercut"), std::string::npos) << r.err;  // S = 5.5 mm > rho_min too
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 3) << "one line per violated rule:\n" << r.err;
  EXPECT_EQ(r.err.find("{}"), std::string::npos) << "unformatted placeholder in a message";
}

TEST(Cli, AnalyzeOfAnInvalidDesignPrintsNoResult) {
  const CliRun r = run({"analyze", data("invalid-overlapping-arcs.json"), "--json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty());
}

TEST(Cli, MissingFileIsExitOneAndBadArgumentsExitTwo) {
  CliRun r = run({"analyze", "/nonexistent/x.json"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot open"), std::string::npos);
  r = run({"analyze", "--no-such-flag"});
  EXPECT_EQ(r.exit_code, 2);
  r = run({});
  EXPECT_EQ(r.exit_code, 2);
  r = run({"profile", example("aerospace-fuel-pump.json")});  // --svg is required
  EXPECT_EQ(r.exit_code, 2);
  r = run({"profile", "--svg", scratch("x.svg").string(), "--angle", "abc"});
  EXPECT_EQ(r.exit_code, 2);
}

TEST(Cli, InputMistakesGetTheirOwnMessageAndExitCode) {
  CliRun r = run({"bogus"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown command 'bogus'"), std::string::npos) << r.err;
  r = run({"analyze", ""});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("empty"), std::string::npos) << r.err;
  r = run({"analyze", std::filesystem::temp_directory_path().string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("directory"), std::string::npos) << r.err;
}

TEST(Cli, AFailedWriteToStandardOutputIsAnIoError) {
  std::ostream broken(nullptr);  // every write fails, like a full disk or a closed pipe
  std::ostringstream err;
  EXPECT_EQ(cli::run({"gerotor", "analyze"}, broken, err), 1);
  EXPECT_NE(err.str().find("cannot write"), std::string::npos);
}

TEST(Cli, AngleIsReducedToOneTurnAndSummaryGetsCsvExtension) {
  const auto svg = scratch("angle.svg");
  CliRun r = run({"profile", "--svg", svg.string(), "--angle", "-370"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("shaft angle 350 deg"), std::string::npos) << r.out;
  const auto table = scratch("volumes");
  r = run({"analyze", "--csv", table.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(scratch("volumes-summary.csv")));
}

TEST(Cli, HelpEverywhereExitsZero) {
  for (const auto& args : std::vector<std::vector<std::string>>{{"--help"}, {"analyze", "--help"}, {"check", "--help"}, {"profile", "--help"}}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.exit_code, 0) << args.front();
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
  }
}

TEST(Cli, TheCommandTableIsEveryCommandInHelpOrder) {
  std::vector<std::string> names;
  for (const cli::Command& command : cli::command_table()) names.emplace_back(command.name);
  EXPECT_EQ(names, (std::vector<std::string>{"analyze", "check", "profile", "export", "sweep", "map", "tolerance", "optimize", "merge"}));
  // The unknown-command message names every command of the table (in its own order).
  const CliRun unknown = run({"nonsense"});
  EXPECT_EQ(unknown.exit_code, 2);
  for (const std::string& name : names) EXPECT_NE(unknown.err.find(" " + name + (name == "merge" ? ")" : ",")), std::string::npos) << name;
  const CliRun r = run({"--help"});
  ASSERT_EQ(r.exit_code, 0);
  std::size_t at = 0;
  for (const char* name : {"analyze", "check", "profile", "export", "sweep", "map", "tolerance", "optimize", "merge"}) {
    const std::size_t found = r.out.find(std::string("\n  ") + name + " ", at);
    ASSERT_NE(found, std::string::npos) << name << " after " << at << " in\n" << r.out;
    at = found + 1;
  }
  for (const cli::Command& command : cli::command_table()) {
    const CliRun help = run({command.name, "--help"});
    EXPECT_EQ(help.exit_code, 0) << command.name;
    EXPECT_NE(help.out.find(command.description), std::string::npos) << help.out;
  }
}

TEST(Cli, ProfileWritesAnSvgWithEveryChamberAndContact) {
  const auto path = scratch("profile.svg");
  const CliRun r = run({"profile", example("aerospace-fuel-pump.json"), "--svg", path.string(), "--angle", "12.5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string svg = buffer.str();
  EXPECT_EQ(svg.rfind("<svg", 0), 0U);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  std::size_t contacts = 0;
  for (std::size_t at = svg.find("fill=\"#d62828\""); at != std::string::npos; at = svg.find("fill=\"#d62828\"", at + 1)) ++contacts;
  EXPECT_EQ(contacts, 9U);
  std::size_t chambers = 0;
  for (std::size_t at = svg.find("fill-opacity=\"0.85\""); at != std::string::npos; at = svg.find("fill-opacity=\"0.85\"", at + 1)) ++chambers;
  EXPECT_EQ(chambers, 9U);
  EXPECT_FALSE(std::regex_search(svg, std::regex("(^|[^a-z])(nan|inf)([^a-z]|$)"))) << "a NaN or infinity in the drawing";
  EXPECT_NE(svg.find("shaft angle 12.50 deg"), std::string::npos);
}

// `gerotor export` runs its CAD part in a module it loads at run time (cli/cad_export_module.hpp); these
// run it in this process, which finds the module where the build put it.
#ifdef GEROTOR_HAVE_CAD
struct ScopedEnvironment {
  ScopedEnvironment(const char* name, const std::string& value) : name_(name) { ::setenv(name, value.c_str(), 1); }
  ~ScopedEnvironment() { ::unsetenv(name_); }
  ScopedEnvironment(const ScopedEnvironment&) = delete;
  ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

 private:
  const char* name_;
};

TEST(CliExport, WritesEveryFormatThroughTheCadModule) {
  const auto step = scratch("module.step"), dxf = scratch("module.dxf"), svg = scratch("module.svg");
  const CliRun r = run({"export", "--step", step.string(), "--dxf", dxf.string(), "--svg", svg.string(), "--parts",
                        "inner,outer,ports,housing", "--angle", "-350"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_EQ(r.out.rfind("Wrote " + step.string() + " (STEP, mm: inner,outer,ports,housing)\nWrote " + dxf.string() +
                            " (DXF AC1015, mm: the rotors' profiles with true arcs and B-splines)\nWrote " + svg.string() +
                            " (SVG, mm: the rotors' profiles with true arcs and Bezier pieces)\nShaft angle 10 deg; inner profile: "
                            "periodic B-spline, ",
                        0),
            0U)
      << r.out;
  EXPECT_NE(r.out.find("outer rotor: true circular arcs\n"), std::string::npos) << r.out;
  for (const auto& path : {step, dxf, svg}) EXPECT_GT(std::filesystem::file_size(path), 1000U) << path;
}

TEST(CliExport, AModuleThatCannotBeLoadedIsAnIoErrorAfterTheChecks) {
  const ScopedEnvironment module(cli::cad_module_environment_variable, "/nonexistent/gerotor-cad.so");
  const auto svg = scratch("no-module.svg");
  std::filesystem::remove(svg);
  CliRun r = run({"export", "--svg", svg.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(r.err.rfind("error: export: the CAD module /nonexistent/gerotor-cad.so could not be loaded: /nonexistent/gerotor-cad.so: ", 0), 0U)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(svg));
  // The arguments and the design are checked before the module is looked for: their own messages and codes.
  r = run({"export", data("invalid-overlapping-arcs.json"), "--svg", svg.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.find("CAD module"), std::string::npos) << r.err;
  r = run({"export"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("export needs at least one of"), std::string::npos) << r.err;
}

TEST(CliExport, AModuleOfAnotherInterfaceVersionIsRefusedOnBothSides) {
  {  // the CLI's side: a module that answers with another version
    const ScopedEnvironment module(cli::cad_module_environment_variable, GEROTOR_FAKE_CAD_MODULE);
    const CliRun r = run({"export", "--svg", scratch("fake-module.svg").string()});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, std::string("error: export: the CAD module ") + GEROTOR_FAKE_CAD_MODULE +
                         " has interface version 0, this gerotor needs version 1 (a module of another build?)\n");
  }
  // The module's side: a request of another version is not read, and the reply is left as it was.
  void* handle = ::dlopen(GEROTOR_CAD_MODULE_FILE, RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(handle, nullptr) << ::dlerror();
  const auto entry = reinterpret_cast<decltype(&gerotor_cad_export_entry)>(::dlsym(handle, cli::cad_export_entry_name));
  ASSERT_NE(entry, nullptr);
  cli::CadExportRequest request;  // no design, no rotors: reading them would crash
  request.interface_version = cli::cad_export_interface_version + 1;
  cli::CadExportReply reply;
  reply.exit_code = 42;
  EXPECT_EQ(entry(&request, &reply), cli::cad_export_interface_version);
  EXPECT_EQ(reply.exit_code, 42);
  EXPECT_TRUE(reply.out.empty() && reply.err.empty());
}
#else
TEST(CliExport, WithoutOpenCascadeTheExportSaysSo) {
  const CliRun r = run({"export", "--svg", scratch("no-cad.svg").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "error: this gerotor was built without OpenCASCADE (GEROTOR_BUILD_CAD=OFF)\n");
}
#endif

// ---------------------------------------------------------------------------------------------------
// `gerotor analyze --contact`: the report, JSON and CSV on the examples, and every input mistake a clear
// message with a non-zero exit (docs/results-schema.md §Contact analysis).

TEST(ContactCli, ReportNamesTheModelAndGivesTheMaxima) {
  for (const auto& name : testing::example_file_names()) {
    const CliRun r = run({"analyze", example(name), "--contact"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    for (const char* expected : {"contact analysis", "load model: load sharing", "peak pressure p0, max", "WRPF", "friction power",
                                 "Torque reversal", "shaft side load", "E = 210000 MPa"}) {
      EXPECT_NE(r.out.find(expected), std::string::npos) << name << ": " << expected;
    }
    // The report's maximum is the analysis' own.
    const Analysis a = analyze(testing::example_design(name)).value();
    char peak[64];
    std::snprintf(peak, sizeof peak, "%.2f MPa", a.contact().summary.max_peak_pressure_Pa / 1e6);
    EXPECT_NE(r.out.find(peak), std::string::npos) << name << " " << peak;
  }
}

TEST(ContactCli, JsonCarriesTheSummaryAndTheRevolution) {
  const CliRun r = run({"analyze", example("automotive-lube-pump.json"), "--contact", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json["format"], "gerotor-studio-contact");
  EXPECT_EQ(json["version"], 1);
  EXPECT_EQ(json["load_model"], "load_sharing");
  EXPECT_GE(json["assumptions"].size(), 3U);
  EXPECT_EQ(json["materials"]["inner"]["material"], "steel");
  const auto& revolution = json["revolution"];
  ASSERT_EQ(revolution["shaft_angle_deg"].size(), 360U);
  EXPECT_EQ(revolution["lobe_normal_force_N"][0].size(), 7U);
  // The summary's maxima are those of the per-angle table.
  double peak = 0, wrpf = 0;
  for (std::size_t j = 0; j < 360; ++j) {
    peak = std::max(peak, revolution["peak_pressure_MPa"][j].get<double>());
    wrpf = std::max(wrpf, revolution["wrpf_MPa_m_s"][j].get<double>());
    double total = 0;
    for (const auto& f : revolution["lobe_normal_force_N"][j]) total += f.get<double>();
    EXPECT_NEAR(total, revolution["total_normal_force_N"][j].get<double>(), 1e-12 * total);
  }
  EXPECT_EQ(json["summary"]["max_peak_pressure_MPa"].get<double>(), peak);
  EXPECT_EQ(json["summary"]["max_wrpf_MPa_m_s"].get<double>(), wrpf);
  EXPECT_TRUE(json["warnings"].is_array());
  // Without --contact the analysis JSON is what it was: no contact block.
  const auto plain = nlohmann::json::parse(run({"analyze", example("automotive-lube-pump.json"), "--json"}).out);
  EXPECT_EQ(plain["format"], "gerotor-studio-analysis");
  EXPECT_FALSE(plain.contains("load_model"));
}

TEST(ContactCli, CsvWritesThePerAngleTableAndTheSummary) {
  const auto path = scratch("contact.csv");
  const CliRun r = run({"analyze", example("aerospace-fuel-pump.json"), "--contact", "--csv", path.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Wrote"), std::string::npos);
  std::ifstream table(path);
  std::string header, line;
  std::getline(table, header);
  EXPECT_EQ(header.rfind("shaft_angle_deg,load_torque_Nmm,side,loaded_lobe,contacts_loaded,normal_force_N", 0), 0U) << header;
  EXPECT_NE(header.find(",lobe_9_normal_force_N"), std::string::npos);
  int rows = 0;
  while (std::getline(table, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), std::count(header.begin(), header.end(), ','));
  }
  EXPECT_EQ(rows, 360);
  std::ifstream summary(scratch("contact-summary.csv"));
  std::getline(summary, header);
  EXPECT_EQ(header, "quantity,value,unit");
  std::getline(summary, line);
  EXPECT_EQ(line.rfind("contact_modulus_MPa,", 0), 0U) << line;
  std::filesystem::remove(path);
  std::filesystem::remove(scratch("contact-summary.csv"));
}

TEST(ContactCli, InputMistakesAreClearMessagesWithExitTwo) {
  // Two reports at once.
  CliRun r = run({"analyze", "--contact", "--torques"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("error: argument: --contact, --torques, --face-films and --dynamics are separate reports"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  // Invalid contact settings in the design: the rule, its values, nothing on stdout.
  Design d = testing::example_design("automotive-lube-pump.json");
  d.contact.friction_coefficient = -0.2;
  d.contact.outer_material = RotorMaterial::custom;
  d.contact.outer_youngs_modulus_Pa = 0;
  d.contact.outer_poisson_ratio = 0.7;
  const auto bad = scratch("bad-contact.json");
  write_design_file(bad, d);
  r = run({"analyze", bad.string(), "--contact"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("contact_settings: friction coefficient mu = -0.2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("outer rotor: custom Young's modulus E = 0 MPa must be positive"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nu = 0.7 must lie strictly between -1 and 0.5"), std::string::npos) << r.err;
  // An unknown material in the file.
  std::string text = design_to_json(testing::example_design("automotive-lube-pump.json"));
  const auto end = text.rfind('}');
  text = text.substr(0, text.rfind('}', end - 1) + 1) + ",\n  \"contact\": {\n    \"inner_material\": \"unobtainium\"\n  }\n}\n";
  std::ofstream(scratch("unknown-material.json")) << text;
  r = run({"analyze", scratch("unknown-material.json").string(), "--contact"});
  EXPECT_EQ(r.exit_code, 2);
  // (the CLI quotes the file's text escaped: \" for ")
  EXPECT_NE(r.err.find(R"('contact.inner_material' is \"unobtainium\"; it must be \"steel\", \"sintered_steel\")"), std::string::npos)
      << r.err;
  std::filesystem::remove(bad);
  std::filesystem::remove(scratch("unknown-material.json"));
}

// ---------------------------------------------------------------------------------------------------
// `gerotor analyze --face-films`: the report, JSON and CSV, and mistakes (docs/results-schema.md §Face films).

TEST(FaceFilmCli, ReportJsonAndCsvCarryTheAnalysisOwnNumbers) {
  const Design d = testing::example_design("automotive-lube-pump.json");
  const Analysis a = analyze(d).value();
  const FaceFilmResult& films = a.face_films().value();
  const CliRun r = run({"analyze", example("automotive-lube-pump.json"), "--face-films"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  for (const char* expected : {"face films", "2-D Reynolds", "inner rotor, port plate", "outer rotor, cover", "paper's Eq. 5",
                               "bore vented to: inlet", "gap round the outer rotor"}) {
    EXPECT_NE(r.out.find(expected), std::string::npos) << expected;
  }
  char total[64];
  std::snprintf(total, sizeof total, "%11.5f L/min", films.total_leakage_m3_s / units::litre_per_min);
  EXPECT_NE(r.out.find(total), std::string::npos) << total;
  const CliRun j = run({"analyze", example("automotive-lube-pump.json"), "--face-films", "--json"});
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const auto json = nlohmann::json::parse(j.out);
  EXPECT_EQ(json["format"], "gerotor-studio-face-films");
  EXPECT_EQ(json["version"], 1);
  EXPECT_EQ(json["settings"]["bore_vented_to"], "inlet");
  ASSERT_EQ(json["faces"].size(), 4U);
  double sum = 0;
  for (const auto& face : json["faces"]) sum += face["from_outlet_L_min"].get<double>();
  EXPECT_NEAR(sum, json["summary"]["total_leakage_L_min"].get<double>(), 1e-12 * sum);
  EXPECT_EQ(json["summary"]["total_leakage_L_min"].get<double>(), films.total_leakage_m3_s / units::litre_per_min);
  EXPECT_GT(json["summary"]["ratio_to_paper"].get<double>(), 1);
  EXPECT_EQ(json["journal"]["journal_mean_eccentricity_ratio"].get<double>(), a.journal_bearing()->mean_eccentricity_ratio);
  EXPECT_NE(r.out.find("The outer rotor's journal in its housing"), std::string::npos);
  const auto path = scratch("films.csv");
  const CliRun c = run({"analyze", example("automotive-lube-pump.json"), "--face-films", "--csv", path.string()});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  std::ifstream table(path);
  std::string header, line;
  std::getline(table, header);
  EXPECT_EQ(header.rfind("rotor,side,from_outlet_L_min,", 0), 0U) << header;
  int rows = 0;
  while (std::getline(table, line)) ++rows;
  EXPECT_EQ(rows, 4);
  std::ifstream summary(scratch("films-summary.csv"));
  std::getline(summary, header);
  EXPECT_EQ(header, "quantity,value,unit");
  std::filesystem::remove(path);
  std::filesystem::remove(scratch("films-summary.csv"));
}

TEST(FaceFilmCli, MistakesAreClearMessagesWithExitTwo) {
  CliRun r = run({"analyze", "--face-films", "--contact"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--contact, --torques, --face-films and --dynamics are separate reports"), std::string::npos) << r.err;
  Design d = testing::example_design("aerospace-fuel-pump.json");
  d.face_films.layers = 1;
  d.face_films.drain_pressure_Pa = -1;
  const auto bad = scratch("bad-films.json");
  write_design_file(bad, d);
  r = run({"analyze", bad.string(), "--face-films"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("face_film_settings: face-film mesh 360 columns × 1 layers"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("drain pressure -1e-05 bar"), std::string::npos) << r.err;
  std::filesystem::remove(bad);
}

TEST(DynamicsCli, TheReportJsonAndCsvCarryTheChamberPressures) {
  const Analysis a = analyze(testing::example_design("aerospace-fuel-pump.json")).value();
  const ChamberDynamicsResult& d = a.dynamics().value();
  const CliRun r = run({"analyze", example("aerospace-fuel-pump.json"), "--dynamics"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* expected : {"chamber dynamics", "Delivery", "Chamber pressures", "Ripple", "Power balance", "CVODE BDF"}) {
    EXPECT_NE(r.out.find(expected), std::string::npos) << expected;
  }
  char peak[64];
  std::snprintf(peak, sizeof peak, "peak     %8.4f bar (chamber %d", d.summary.peak.pressure_Pa / units::bar, d.summary.peak.chamber + 1);
  EXPECT_NE(r.out.find(peak), std::string::npos) << peak << "\n" << r.out;
  const CliRun j = run({"analyze", example("aerospace-fuel-pump.json"), "--dynamics", "--json"});
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const auto json = nlohmann::json::parse(j.out);
  EXPECT_EQ(json["format"], "gerotor-studio-dynamics");
  EXPECT_EQ(json["summary"]["volumetric_efficiency"].get<double>(), d.summary.volumetric_efficiency);
  ASSERT_EQ(json["per_angle"].size(), d.angle_count());
  EXPECT_EQ(json["per_angle"][7]["chamber_pressure_bar"][2].get<double>(), d.chamber_pressure_Pa[d.index(7, 2)] / units::bar);
  const auto path = scratch("dynamics.csv");
  const CliRun c = run({"analyze", example("aerospace-fuel-pump.json"), "--dynamics", "--csv", path.string()});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  std::ifstream table(path);
  std::string header, line;
  std::getline(table, header);
  EXPECT_EQ(header.rfind("shaft_angle_deg,delivered_flow_L_min,inlet_flow_L_min,shaft_torque_Nmm,chamber_1_pressure_bar,", 0), 0U) << header;
  std::size_t rows = 0;
  while (std::getline(table, line)) ++rows;
  EXPECT_EQ(rows, d.angle_count());
  std::filesystem::remove(path);
  std::filesystem::remove(scratch("dynamics-summary.csv"));
}

TEST(DynamicsCli, AFluidThatWouldBoilInTheInletIsRefusedWithItsValues) {
  Design d = testing::example_design("conjugate-coolant-pump.json");
  d.dynamics.fluid = FluidKind::water_glycol;
  d.operating.inlet_pressure_Pa = 0.5 * units::bar;
  d.operating.outlet_pressure_Pa = 2 * units::bar;
  const auto path = scratch("boiling.json");
  write_design_file(path, d);
  const CliRun r = run({"analyze", path.string(), "--dynamics"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("dynamics_settings: the fluid's vapour pressure 0.55 bar is not below the inlet pressure 0.5 bar"), std::string::npos)
      << r.err;
  // The rest of the analysis does not need the dynamics: it still runs.
  EXPECT_EQ(run({"analyze", path.string()}).exit_code, 0);
  std::filesystem::remove(path);
}

TEST(FaceFilmCli, TheJournalWarnsBeyondItsTheory) {
  // A long rotor (L/D > 0.5) is outside the short-bearing theory; a vanishing clearance overloads it.
  Design d = testing::example_design("conjugate-coolant-pump.json");
  CliRun r = run({"analyze", example("conjugate-coolant-pump.json"), "--face-films"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("WARNING"), std::string::npos) << r.out;
  d.geometry.width_m = 0.6 * d.geometry.outer_diameter_m;
  const auto path = scratch("long-rotor.json");
  write_design_file(path, d);
  r = run({"analyze", path.string(), "--face-films"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("WARNING: L/D = 0.6 is beyond the short-bearing theory's range"), std::string::npos) << r.out;
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace gerotor
