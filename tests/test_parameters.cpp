// The parameter schema (gerotor/parameters.hpp): one table from which the design file, the studies
// and the GUI panel are generated. These tests check the table against itself and against what it
// generates.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>

#include "gerotor/design_io.hpp"
#include "gerotor/file_io.hpp"
#include "gerotor/optimize.hpp"
#include "gerotor/parameters.hpp"
#include "gerotor/ports.hpp"
#include "gerotor/sweep.hpp"
#include "gerotor/validation.hpp"
#include "test_designs.hpp"

namespace gerotor {
namespace {

using testing::example_design;
using testing::example_file_names;

TEST(ParameterSchema, NamesAndFileKeysAreUniqueAndEveryStoredParameterHasItsSection) {
  std::set<std::string> names, paths;
  for (const DesignParameter& p : design_parameters()) {
    EXPECT_TRUE(names.insert(p.name).second) << "name given twice: " << p.name;
    ASSERT_NE(p.get, nullptr) << p.name;
    ASSERT_NE(p.set, nullptr) << p.name;
    EXPECT_TRUE(p.minimum_si < p.maximum_si) << p.name;
    if (p.section == nullptr) {
      EXPECT_TRUE(p.file_key().empty()) << p.name;
      continue;
    }
    EXPECT_TRUE(paths.insert(p.file_path()).second) << "file key given twice: " << p.file_path();
    // The file key ends with the display unit of its quantity kind, so files, CSV headers and the
    // command line spell a unit alike.
    const std::string unit = p.unit_key();
    if (!unit.empty()) {
      const std::string key = p.file_key();
      EXPECT_EQ(key.substr(key.size() - unit.size() - 1), "_" + unit) << p.name;
    }
    EXPECT_EQ(p.type == ValueType::choice, !p.choices.empty()) << p.name;
  }
  EXPECT_EQ(design_file_sections(),
            (std::vector<std::string>{"geometry", "operating_point", "resolution", "ports", "leakage", "contact", "face_films",
                                      "dynamics"}));
}

// The rule: every design quantity the panel can edit can be swept and toleranced (the
// resolution is a numerical setting and choices are not quantities; Z is a whole number). The face
// films and the chamber dynamics are not study metrics yet (docs/face-films.md §Limits,
// docs/chamber-dynamics.md §Limits): a study over their settings would report nothing that they
// change, so none of them is offered.
TEST(ParameterSchema, EveryEditableQuantityCanBeSweptAndToleranced) {
  for (const DesignParameter& p : design_parameters()) {
    if (p.section == nullptr || std::strcmp(p.section, "resolution") == 0 || p.type == ValueType::choice) continue;
    if (std::strcmp(p.section, "face_films") == 0 || std::strcmp(p.section, "dynamics") == 0) {
      EXPECT_EQ(p.study_uses, no_study) << p.name;
      continue;
    }
    EXPECT_TRUE(p.can(sweepable)) << p.name;
    EXPECT_EQ(p.can(tolerancable), p.type == ValueType::real) << p.name;
  }
  for (const char* name : {"keyway_width", "keyway_depth", "od_clearance", "outlet_open_advance", "outlet_close_delay",
                           "inlet_open_advance", "inlet_close_delay", "tip_k", "tip_re", "port_inner_radius"}) {
    const DesignParameter* p = find_design_parameter(name);
    ASSERT_NE(p, nullptr) << name;
    EXPECT_TRUE(p->can(sweepable) && p->can(tolerancable)) << name;
  }
  // The optimiser varies the geometry; H is solved for the displacement.
  for (const DesignParameter* p : parameters_for(optimisable)) {
    EXPECT_TRUE(p->changes_geometry) << p->name;
    EXPECT_STRNE(p->name, "H");
  }
}

/// A value for `p` unlike any default and inside its editor range, in SI.
double distinctive_value(const DesignParameter& p, int salt) {
  if (p.type == ValueType::choice) return static_cast<double>((salt + 1) % static_cast<int>(p.choices.size()));
  if (p.type == ValueType::integer) return std::round(p.minimum_si + 3 + salt);
  // An awkward decimal in the display unit, so the writer's shortest-decimal search is exercised.
  return (0.1234567 + 0.01 * salt) * p.unit().si_per_unit * (p.maximum_si > 0 ? 1 : -1);
}

TEST(ParameterSchema, GetReturnsWhatSetGaveForEveryParameter) {
  Design design = example_design("automotive-lube-pump.json");
  for (const DesignParameter& p : design_parameters()) {
    const double value = distinctive_value(p, 0);
    p.set(design, value);
    EXPECT_EQ(p.get(design), value) << p.name;
    EXPECT_EQ(design_parameter_value(design, p.name), value) << p.name;
  }
}

// Each stored parameter, changed alone, survives the file exactly and changes nothing else: the
// reader and writer generated from the table agree on every row.
TEST(ParameterSchema, EveryStoredParameterRoundTripsThroughTheDesignFileAlone) {
  for (const auto& file : example_file_names()) {
    const Design base = example_design(file);
    int salt = 0;
    for (const DesignParameter& p : design_parameters()) {
      if (p.section == nullptr) continue;
      Design changed = base;
      const double value = distinctive_value(p, salt++);
      p.set(changed, value);
      // A conjugate rotor needs no G; a circular-arc one must write it. A keyway needs both sizes.
      auto read = parse_design_json(design_to_json(changed));
      ASSERT_TRUE(read.ok()) << file << " " << p.name << ": " << format_diagnostics(read.diagnostics());
      for (const DesignParameter& q : design_parameters()) {
        if (q.section == nullptr) continue;
        const bool written = q.written_to_file == nullptr || q.written_to_file(changed);
        const double expected = written ? q.get(changed) : q.get(Design{});
        EXPECT_EQ(q.get(*read), expected) << file << ": after changing " << p.name << ", " << q.name << " differs";
      }
    }
  }
}

TEST(ParameterSchema, ExamplesAreWrittenBackByteForByte) {
  for (const auto& file : example_file_names()) {
    const std::string text = read_file_bounded(std::string(GEROTOR_EXAMPLES_DIR) + "/" + file, 1 << 20, "example");
    auto design = parse_design_json(text);
    ASSERT_TRUE(design.ok()) << file;
    EXPECT_EQ(design_to_json(*design), text) << file;
  }
}

/// Reads the automotive example's file text with its first `from` replaced by `to`.
Result<Design> read_example_with(const std::string& from, const std::string& to) {
  std::string text = design_to_json(example_design("automotive-lube-pump.json"));
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return parse_design_json(text);
}

TEST(ParameterSchema, UnknownKeysNameTheTablesKeysForTheirSection) {
  auto read = read_example_with("\"extra_land_deg\"", "\"extra_lands_deg\"");
  ASSERT_FALSE(read.ok());
  const std::string message = format_diagnostics(read.diagnostics());
  EXPECT_NE(message.find("unknown key 'ports.extra_lands_deg'"), std::string::npos) << message;
  for (const DesignParameter& p : design_parameters()) {
    if (p.section != nullptr && std::strcmp(p.section, "ports") == 0) {
      EXPECT_NE(message.find(p.file_key()), std::string::npos) << p.file_key() << " not offered in: " << message;
    }
  }
}

TEST(ParameterSchema, ChoicesAreReadByTheirTextAndWrongTextsNameTheChoices) {
  auto read = read_example_with("\"paper\"", "\"exact\"");
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.diagnostics().front().rule, rule::wrong_type);
  EXPECT_EQ(read.diagnostics().front().message, "'leakage.model' is \"exact\"; it must be \"paper\" or \"refined\"");
}

TEST(ParameterSchema, ParameterTextUsesTheDisplayUnitAndRefusesWhatTheStudyCannotUse) {
  auto jp = parse_parameter_text("jp=5", "r", "NAME=V", sweepable);
  ASSERT_TRUE(jp.ok());
  EXPECT_EQ(jp->unit, "um");
  EXPECT_DOUBLE_EQ(jp->unit_factor, 1e-6);
  auto in_mm = parse_parameter_text("od_clearance=0.05mm", "r", "NAME=V", tolerancable);
  ASSERT_TRUE(in_mm.ok());
  EXPECT_EQ(in_mm->body, "0.05");
  EXPECT_DOUBLE_EQ(in_mm->unit_factor, 1e-3);
  auto kind = parse_parameter_text("outer_kind=1", "rule_x", "NAME=V", sweepable);
  ASSERT_FALSE(kind.ok());
  EXPECT_EQ(kind.diagnostics().front().rule, "rule_x");
  EXPECT_NE(kind.diagnostics().front().message.find("'outer_kind' cannot be swept"), std::string::npos);
  auto width = parse_parameter_text("H=1:2", "r", "NAME=V", optimisable);
  ASSERT_FALSE(width.ok());
  EXPECT_NE(width.diagnostics().front().message.find("cannot be optimised"), std::string::npos);
  auto unknown = parse_parameter_text("zz=1", "r", "NAME=V", sweepable);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.diagnostics().front().message.find("unknown parameter 'zz'"), std::string::npos);
}

/// The named metric at each point of a one-axis sweep of the automotive example.
std::vector<double> swept_metric(const std::string& axis, const std::string& metric, std::vector<std::string>* rules = nullptr,
                                 const Design& base = example_design("automotive-lube-pump.json")) {
  auto parsed = parse_sweep_axis(axis);
  EXPECT_TRUE(parsed.ok()) << axis;
  if (!parsed.ok()) return {};
  SweepOptions options;
  options.threads = 1;
  auto sweep = run_sweep(base, {*parsed}, options);
  EXPECT_TRUE(sweep.ok()) << axis << ": " << (sweep.ok() ? "" : format_diagnostics(sweep.diagnostics()));
  std::vector<double> out;
  if (!sweep.ok()) return out;
  for (const auto& point : sweep->points) {
    out.push_back(point.valid() ? point.metric(metric) : std::nan(""));
    if (rules != nullptr) rules->push_back(point.rule());
  }
  return out;
}

// The newly sweepable parameters reach the models through the shared-geometry path (od_clearance,
// tip_k) and the full path (port timing), and the keyway through the rules.
TEST(ParameterSchema, NewlySweepableParametersChangeWhatTheyShould) {
  const auto power = swept_metric("od_clearance=0,20,40um", "shaft_power");
  ASSERT_EQ(power.size(), 3U);
  EXPECT_GT(power[1], power[2]) << "a thinner OD film drags more";
  EXPECT_GT(power[1], power[0]) << "0 means no OD film";
  const auto refined = swept_metric("tip_k=0.2,2", "eta_vol_refined");
  ASSERT_EQ(refined.size(), 2U);
  EXPECT_LT(refined[0], refined[1]) << "a larger inertial loss leaks less";
  // Closing the outlet earlier traps the chamber before its minimum: less real-port flow. (A later
  // close cross-connects the ports in this design: rule port_cross_connection.)
  std::vector<std::string> port_rules;
  const auto flow = swept_metric("outlet_close_delay=-3,0,4deg", "theoretical_flow", &port_rules);
  ASSERT_EQ(flow.size(), 3U);
  EXPECT_TRUE(std::isfinite(flow[0]) && std::isfinite(flow[1]));
  EXPECT_LT(flow[0], flow[1]) << "the port timing changes the real-port flow";
  EXPECT_EQ(port_rules[2], rule::port_cross_connection);
  std::vector<std::string> rules;
  Design keyed = example_design("automotive-lube-pump.json");
  keyed.geometry.keyway_width_m = 1 * units::mm;
  keyed.geometry.keyway_depth_m = 0.5 * units::mm;
  const auto keyway = swept_metric("keyway_width=2,500mm", "displacement", &rules, keyed);
  ASSERT_EQ(rules.size(), 2U);
  EXPECT_EQ(rules[0], "");
  EXPECT_TRUE(std::isnan(keyway[0]) == false);
  EXPECT_EQ(rules[1], rule::keyway);
}

TEST(ParameterSchema, ToleranceOnANewParameterIsReadValidatedAndWritten) {
  Design design = example_design("automotive-lube-pump.json");
  design.tolerances = {{"od_clearance", ToleranceDistribution::uniform, 3 * units::um}, {"tip_re", ToleranceDistribution::normal, 0.5}};
  const std::string text = design_to_json(design);
  EXPECT_NE(text.find("\"plus_minus_um\": 3"), std::string::npos) << text;
  EXPECT_NE(text.find("\"plus_minus\": 0.5"), std::string::npos) << text;
  auto read = parse_design_json(text);
  ASSERT_TRUE(read.ok()) << format_diagnostics(read.diagnostics());
  ASSERT_EQ(read->tolerances.size(), 2U);
  EXPECT_EQ(read->tolerances[0].plus_minus_si, 3 * units::um);
  EXPECT_TRUE(validate_tolerances(read->tolerances).empty());
  design.tolerances = {{"outer_kind", ToleranceDistribution::normal, 1}};
  const auto problems = validate_tolerances(design.tolerances);
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_NE(problems[0].message.find("od_clearance"), std::string::npos) << "the message lists what can be toleranced";
}

TEST(ParameterSchema, OptimiserVariablesComeFromTheTable) {
  EXPECT_TRUE(parse_optimization_variable("outlet_close_delay=0:5deg").ok());
  auto jp = parse_optimization_variable("jp=1:5");
  ASSERT_FALSE(jp.ok());
  EXPECT_NE(jp.diagnostics().front().message.find(parameter_names_for(optimisable)), std::string::npos);
  auto width = parse_optimization_variable("H=1:5");
  ASSERT_FALSE(width.ok());
  EXPECT_NE(width.diagnostics().front().message.find("solved for the target displacement"), std::string::npos);
}

// docs/design-file.md carries the schema's own rendering; regenerate it with GEROTOR_REGENERATE_GOLDEN=1.
TEST(ParameterSchema, TheDesignFileDocumentShowsTheTable) {
  const std::string path = std::string(GEROTOR_EXAMPLES_DIR) + "/../docs/design-file.md";
  std::string doc = read_file_bounded(path, 1 << 20, "document");
  const std::string begin = "<!-- parameter-table:begin -->\n", end = "<!-- parameter-table:end -->";
  const auto from = doc.find(begin), to = doc.find(end);
  ASSERT_TRUE(from != std::string::npos && to != std::string::npos && from < to) << "markers missing in " << path;
  const std::string shown = doc.substr(from + begin.size(), to - from - begin.size());
  if (std::getenv("GEROTOR_REGENERATE_GOLDEN") != nullptr) {
    doc.replace(from + begin.size(), to - from - begin.size(), parameter_table_markdown());
    write_file_atomically(path, doc);
    GTEST_SKIP() << "rewrote the table in " << path;
  }
  EXPECT_EQ(shown, parameter_table_markdown()) << "docs/design-file.md is out of date: rerun with GEROTOR_REGENERATE_GOLDEN=1";
}

}  // namespace
}  // namespace gerotor
