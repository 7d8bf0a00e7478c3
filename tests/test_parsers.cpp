// The text parsers of the studies and the data import, directly: sweep axes (parse_sweep_axis),
// optimisation variables (parse_optimization_variable), shards (parse_shard), tolerances in design
// files, the run files of the studies (sweep, tolerance and optimisation JSON), and the CSV/JSON
// comparison data. Good inputs with each accepted unit give the values in SI;
// each bad input gives a Diagnostic with its rule and a message that names the offending value.
#include <gtest/gtest.h>

#include <functional>
#include <numbers>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include "gerotor/data_import.hpp"
#include "gerotor/design_io.hpp"
#include "gerotor/optimize.hpp"
#include "gerotor/study.hpp"
#include "gerotor/sweep.hpp"
#include "gerotor/tolerance.hpp"
#include "test_designs.hpp"

namespace gerotor {
namespace {

constexpr double pi = std::numbers::pi;

template <typename T>
Diagnostics diagnostics_of(const Result<T>& result) {
  return result.ok() ? Diagnostics{} : result.diagnostics();
}

/// The automotive example with one tolerance entry (JSON text) added.
Result<Design> design_with_tolerance(const std::string& entry) {
  std::string text = design_to_json(testing::example_design("automotive-lube-pump.json"));
  text.insert(text.rfind('}'), ", \"tolerances\": [" + entry + "]");
  return parse_design_json(text);
}

TEST(ParseSweepAxis, EveryAcceptedUnitGivesSiValues) {
  struct Case {
    const char* text;
    const char* parameter;
    const char* unit;
    double factor;  ///< SI per unit, from the unit's definition
    std::vector<double> values;
  };
  const std::vector<Case> cases = {
      {"jp=10:30:10", "jp", "um", 1e-6, {10, 20, 30}},  // the default unit
      {"jp=10:30:10um", "jp", "um", 1e-6, {10, 20, 30}},
      {"jc=0.01,0.005mm", "jc", "mm", 1e-3, {0.005, 0.01}},  // sorted
      {"e=0.001m", "e", "m", 1.0, {0.001}},
      {"speed=100:300:100rad_s", "speed", "rad_s", 1.0, {100, 200, 300}},
      {"speed=3000rpm", "speed", "rpm", 2 * pi / 60, {3000}},
      {"inlet_pressure=100,200kPa", "inlet_pressure", "kPa", 1e3, {100, 200}},
      {"dp=1MPa", "dp", "MPa", 1e6, {1}},
      {"outlet_pressure=2e5Pa", "outlet_pressure", "Pa", 1.0, {2e5}},
      {"dp=5bar", "dp", "bar", 1e5, {5}},
      {"viscosity=1,2cP", "viscosity", "cP", 1e-3, {1, 2}},
      {"viscosity=0.001Pa_s", "viscosity", "Pa_s", 1.0, {0.001}},
      {"viscosity=30mPa_s", "viscosity", "mPa_s", 1e-3, {30}},
      {"extra_land=2deg", "extra_land", "deg", pi / 180, {2}},
      {"extra_land=0.05rad", "extra_land", "rad", 1.0, {0.05}},
      {"density=850kg_m3", "density", "kg_m3", 1.0, {850}},
      {"cc=0.5,0.7", "cc", "", 1.0, {0.5, 0.7}},
      {"Z=5:9:2", "Z", "", 1.0, {5, 7, 9}},
  };
  for (const Case& c : cases) {
    const auto axis = parse_sweep_axis(c.text);
    ASSERT_TRUE(axis.ok()) << c.text << ": " << format_diagnostics(axis.diagnostics());
    EXPECT_EQ(axis->parameter, c.parameter) << c.text;
    EXPECT_EQ(axis->unit, c.unit) << c.text;
    EXPECT_NEAR(axis->unit_factor / c.factor, 1.0, 1e-15) << c.text;
    ASSERT_EQ(axis->values.size(), c.values.size()) << c.text;
    for (std::size_t i = 0; i < c.values.size(); ++i) EXPECT_NEAR(axis->values[i], c.values[i], 1e-12 * c.values[i]) << c.text;
  }
  // A range whose step does not reach STOP exactly in floating point still ends at STOP.
  EXPECT_EQ(parse_sweep_axis("jp=0.1:0.3:0.1mm").value().values.size(), 3u);
  EXPECT_EQ(parse_sweep_axis("jp=1:2.5:1um").value().values, (std::vector<double>{1, 2}));
}

TEST(ParseOptimizationVariable, BoundsInEveryUnitAreSi) {
  struct Case {
    const char* text;
    const char* parameter;
    double lower_si, upper_si;
  };
  for (const Case& c : std::vector<Case>{{"R2=12:17mm", "R2", 12e-3, 17e-3},
                                         {"e=900:1500um", "e", 0.9e-3, 1.5e-3},
                                         {"S=0.002:0.004m", "S", 2e-3, 4e-3},
                                         {"extra_land=0:5deg", "extra_land", 0, 5 * pi / 180},
                                         {"od=40:50", "od", 40e-3, 50e-3},
                                         {"Z=5:9", "Z", 5, 9}}) {
    const auto v = parse_optimization_variable(c.text);
    ASSERT_TRUE(v.ok()) << c.text << ": " << format_diagnostics(v.diagnostics());
    EXPECT_EQ(v->parameter, c.parameter);
    EXPECT_NEAR(v->lower_si, c.lower_si, 1e-15 * c.upper_si) << c.text;
    EXPECT_NEAR(v->upper_si, c.upper_si, 1e-15 * c.upper_si) << c.text;
  }
}

TEST(ParseShard, IndexAndCount) {
  for (const auto& [text, index, count] : std::vector<std::tuple<const char*, std::size_t, std::size_t>>{
           {"0/1", 0, 1}, {"3/16", 3, 16}, {"007/8", 7, 8}, {"99999/100000", 99999, 100000}}) {
    const auto shard = parse_shard(text);
    ASSERT_TRUE(shard.ok()) << text;
    EXPECT_EQ(shard->index, index) << text;
    EXPECT_EQ(shard->count, count) << text;
  }
}

TEST(ParseTolerances, EachParameterTakesItsAmountInItsOwnUnit) {
  struct Case {
    const char* entry;
    const char* parameter;
    double plus_minus_si;
    ToleranceDistribution distribution;
  };
  for (const Case& c : std::vector<Case>{
           {R"({"parameter": "jp", "plus_minus_um": 3})", "jp", 3e-6, ToleranceDistribution::normal},
           {R"({"parameter": "e", "distribution": "uniform", "plus_minus_mm": 0.002})", "e", 2e-6, ToleranceDistribution::uniform},
           {R"({"parameter": "speed", "plus_minus_rpm": 60})", "speed", 60 * 2 * pi / 60, ToleranceDistribution::normal},
           {R"({"parameter": "dp", "plus_minus_bar": 0.5})", "dp", 0.5e5, ToleranceDistribution::normal},
           {R"({"parameter": "viscosity", "plus_minus_mPa_s": 0.1})", "viscosity", 1e-4, ToleranceDistribution::normal},
           {R"({"parameter": "extra_land", "plus_minus_deg": 1})", "extra_land", pi / 180, ToleranceDistribution::normal},
           {R"({"parameter": "cc", "distribution": "normal", "plus_minus": 0.01})", "cc", 0.01, ToleranceDistribution::normal}}) {
    const auto d = design_with_tolerance(c.entry);
    ASSERT_TRUE(d.ok()) << c.entry << ": " << format_diagnostics(d.diagnostics());
    ASSERT_EQ(d->tolerances.size(), 1u);
    EXPECT_EQ(d->tolerances[0].parameter, c.parameter);
    EXPECT_NEAR(d->tolerances[0].plus_minus_si, c.plus_minus_si, 1e-15 * c.plus_minus_si) << c.entry;
    EXPECT_EQ(d->tolerances[0].distribution, c.distribution) << c.entry;
  }
}

TEST(RunFiles, EachReaderRefusesAnotherStudysFileAndTruncatedText) {
  // The three run files (sweep, tolerance, optimisation; what `gerotor merge` reads) are all JSON
  // objects: each reader takes its own, refuses the other two under its own rule, and refuses every
  // prefix of its own file.
  const Design d = testing::example_design("aerospace-fuel-pump.json");
  ASSERT_FALSE(d.tolerances.empty());
  SweepOptions sweep;
  sweep.exploration_resolution = true;
  ToleranceOptions tolerance;
  tolerance.samples = 2;
  tolerance.exploration_resolution = true;
  tolerance.corners = false;
  OptimizationSettings optimization;
  optimization.variables = {parse_optimization_variable("e=0.9:1.5mm").value()};
  optimization.population = 8;
  optimization.generations = 1;
  struct Reader {
    const char* rule_name;
    std::string own;
    std::function<Diagnostics(const std::string&)> read;
  };
  const std::vector<Reader> readers = {
      {rule::sweep_file, sweep_to_json(run_sweep(d, {parse_sweep_axis("jp=10,20um").value()}, sweep).value()),
       [](const std::string& text) { return diagnostics_of(sweep_from_json(text)); }},
      {rule::tolerance_file, tolerance_run_to_json(run_tolerance_study(d, tolerance).value()),
       [](const std::string& text) { return diagnostics_of(tolerance_run_from_json(text)); }},
      {rule::optimization_file, optimization_run_to_json(run_optimization(d, optimization).value()),
       [](const std::string& text) { return diagnostics_of(optimization_run_from_json(text)); }},
  };
  for (const Reader& reader : readers) {
    EXPECT_TRUE(reader.read(reader.own).empty()) << reader.rule_name << ": " << format_diagnostics(reader.read(reader.own));
    for (const Reader& other : readers) {
      if (&other == &reader) continue;
      const Diagnostics refused = reader.read(other.own);
      ASSERT_FALSE(refused.empty()) << reader.rule_name << " accepted a " << other.rule_name;
      EXPECT_EQ(refused.front().rule, reader.rule_name) << refused.front().message;
    }
    const std::size_t n = reader.own.rfind('}');
    ASSERT_NE(n, std::string::npos);
    for (std::size_t cut : {std::size_t{0}, n / 7, 2 * n / 7, 3 * n / 7, 4 * n / 7, 5 * n / 7, 6 * n / 7, n}) {
      const Diagnostics refused = reader.read(reader.own.substr(0, cut));
      ASSERT_FALSE(refused.empty()) << reader.rule_name << " accepted its file cut at byte " << cut;
      EXPECT_EQ(refused.front().rule, reader.rule_name) << "cut at byte " << cut << ": " << refused.front().message;
    }
  }
}

/// One bad input: what parses it, the rule it must break and what its message must name.
struct BadInput {
  const char* name;
  std::function<Diagnostics()> parse;
  const char* rule;
  std::vector<std::string> named;  ///< substrings of the first message
};
/// How gtest shows a case (in ctest's test names): by its name, not its bytes.
void PrintTo(const BadInput& input, std::ostream* os) { *os << input.name; }

BadInput axis(const char* name, std::string text, std::vector<std::string> named = {}) {
  if (named.empty()) named = {"'" + text + "'"};
  return {name, [text] { return diagnostics_of(parse_sweep_axis(text)); }, rule::sweep_axis, named};
}
BadInput variable(const char* name, std::string text, std::vector<std::string> named = {}) {
  if (named.empty()) named = {"'" + text + "'"};
  return {name, [text] { return diagnostics_of(parse_optimization_variable(text)); }, rule::optimization_variable, named};
}
BadInput shard(const char* name, std::string text) {
  return {name, [text] { return diagnostics_of(parse_shard(text)); }, rule::shard, {"'" + text + "'"}};
}
BadInput tolerance(const char* name, std::string entry, const char* rule_name, std::vector<std::string> named) {
  return {name, [entry] { return diagnostics_of(design_with_tolerance(entry)); }, rule_name, named};
}
BadInput csv(const char* name, std::string text, const char* rule_name, std::vector<std::string> named) {
  return {name, [text] { return diagnostics_of(parse_csv_table(text)); }, rule_name, named};
}
BadInput json(const char* name, std::string text, const char* rule_name, std::vector<std::string> named) {
  return {name, [text] { return diagnostics_of(parse_json_table(text)); }, rule_name, named};
}
BadInput mapping(const char* name, ColumnMapping m, const char* rule_name, std::vector<std::string> named) {
  return {name, [m] { return diagnostics_of(map_columns(parse_csv_table("deg,lpm\n1,2\n").value(), m)); }, rule_name, named};
}

class BadInputs : public ::testing::TestWithParam<BadInput> {};

std::string bad_input_name(const ::testing::TestParamInfo<BadInput>& param) { return param.param.name; }

TEST_P(BadInputs, AreRefusedWithTheirRuleAndTheValueNamed) {
  const Diagnostics d = GetParam().parse();
  ASSERT_FALSE(d.empty()) << "accepted";
  EXPECT_EQ(d.front().rule, GetParam().rule) << d.front().message;
  for (const auto& part : GetParam().named) EXPECT_NE(d.front().message.find(part), std::string::npos) << "'" << part << "' not in: " << d.front().message;
  EXPECT_EQ(d.front().message.find('\n'), std::string::npos) << "one line: " << d.front().message;
}

INSTANTIATE_TEST_SUITE_P(
    Parsers, BadInputs,
    ::testing::Values(
        axis("axis_without_equals", "jp"), axis("axis_without_name", "=1:2:1"),
        axis("axis_unknown_parameter", "xyz=1:2:1", {"'xyz'", "jp"}), axis("axis_zero_step", "jp=1:2:0um"),
        axis("axis_descending", "jp=5:1:1um"), axis("axis_two_numbers", "jp=1:2um"),
        axis("axis_wrong_unit", "jp=1:2:1bar", {"'jp=1:2:1bar'", "unit", "um"}),
        axis("axis_unit_ending_like_another", "jp=10:100:10rpm", {"'jp=10:100:10rpm'", "unit"}),
        axis("axis_words", "jp=a,bum"), axis("axis_empty_value", "jp=10,,20um"), axis("axis_empty_body", "jp="),
        axis("axis_nan", "jp=nan,10um"), axis("axis_overflow", "jp=1e999um"), axis("axis_infinite_stop", "jp=1:1e999:1um"),
        axis("axis_too_many_values", "jp=0:1000000:1um", {"'jp=0:1000000:1um'", "100000"}),
        axis("axis_fractional_teeth", "Z=8.6", {"Z = 8.6"}), axis("axis_fractional_teeth_in_a_range", "Z=5:9:0.5", {"Z = 5.5"}),
        variable("variable_width", "H=5:10mm", {"H"}), variable("variable_not_geometry", "jp=10:20um", {"'jp'"}),
        variable("variable_descending", "e=2:1mm"), variable("variable_equal_bounds", "e=1:1mm"), variable("variable_one_bound", "e=1mm"),
        variable("variable_three_numbers", "e=1:2:3mm"), variable("variable_nan", "e=nan:1mm"),
        variable("variable_overflow", "e=1:1e999mm"), variable("variable_wrong_unit", "e=1:2kg", {"'e=1:2kg'", "unit"}),
        variable("variable_unknown", "x=1:2", {"'x'"}),
        shard("shard_index_too_large", "16/16"), shard("shard_negative", "-1/4"), shard("shard_zero_count", "1/0"),
        shard("shard_letters", "a/3"), shard("shard_no_slash", "2"), shard("shard_two_slashes", "1/2/3"), shard("shard_empty", ""),
        shard("shard_too_many", "1/200000"), shard("shard_space", " 1/2"), shard("shard_plus", "+1/2"),
        shard("shard_ten_digits", "1234567890/1234567891"),
        tolerance("tolerance_unknown_unit_key", R"({"parameter": "e", "plus_minus_um": 2})", rule::unknown_key, {"plus_minus_um"}),
        tolerance("tolerance_unknown_parameter", R"({"parameter": "eccentricity", "plus_minus_mm": 0.002})", rule::tolerances,
                  {"\"eccentricity\""}),
        tolerance("tolerance_tooth_count", R"({"parameter": "Z", "plus_minus": 1})", rule::tolerances, {"\"Z\""}),
        tolerance("tolerance_distribution", R"({"parameter": "e", "distribution": "gauss", "plus_minus_mm": 0.002})", rule::wrong_type,
                  {"\"gauss\""}),
        tolerance("tolerance_missing_amount", R"({"parameter": "e"})", rule::missing_key, {"tolerances[0].plus_minus_mm"}),
        tolerance("tolerance_amount_text", R"({"parameter": "e", "plus_minus_mm": "0.002"})", rule::wrong_type, {"plus_minus_mm"}),
        tolerance("tolerance_not_an_object", "3", rule::wrong_type, {"tolerances[0]"}),
        csv("csv_word", "angle,Q\n0,1\n10,abc\n", rule::import_bad_cell, {"line 3, column 2", "'Q'", "'abc'"}),
        csv("csv_nan", "a,b\n1,nan\n", rule::import_bad_cell, {"'nan'"}),
        csv("csv_overflow", "a,b\n1,1e999\n", rule::import_bad_cell, {"'1e999'"}),
        csv("csv_ragged", "a,b\n1,2\n1,2,3\n", rule::import_ragged_row, {"line 3", "3"}),
        csv("csv_duplicate", "a,a\n1,2\n", rule::import_duplicate_column, {"'a'"}),
        csv("csv_no_rows", "a,b\n", rule::import_empty, {"no data rows"}),
        csv("csv_numeric_header", "1,2\n3,4\n", rule::import_syntax, {"line 1"}),
        json("json_text_value", R"({"a": [1, "x"]})", rule::import_bad_cell, {"'a'", "value 2", R"(\"x\")"}),
        json("json_ragged", R"({"a": [1, 2], "b": [1]})", rule::import_ragged_row, {"'b'"}),
        json("json_not_an_array", R"({"volume": 3})", rule::import_syntax, {"'volume'"}),
        json("json_syntax", "{\"a\": [1, 2", rule::import_syntax, {"byte"}),
        mapping("mapping_unknown_column", {"deg", 1, "flow", 1}, rule::import_unknown_column, {"'flow'", "deg, lpm"}),
        mapping("mapping_zero_factor", {"deg", 0, "lpm", 1}, rule::import_unit_factor, {"0"})),
    bad_input_name);

}  // namespace
}  // namespace gerotor
