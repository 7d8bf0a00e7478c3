// The study summaries (counts, extremes, rules, the rules that bound a map) and their report texts,
// and the merge of shard files per study kind: checked against hand-built grids and unsharded runs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "gerotor/file_io.hpp"
#include "gerotor/study_files.hpp"
#include "gerotor/study_summary.hpp"
#include "gerotor/units.hpp"
#include "test_designs.hpp"

namespace gerotor {
namespace {

using testing::example_design;

/// A valid point whose every metric is `value`.
SweepPoint valid_point(std::vector<double> axis_values, double value) {
  SweepPoint p;
  static_cast<Evaluation&>(p) = Evaluation::valid_with(std::vector<double>(study_metrics().size(), value));
  p.axis_values = std::move(axis_values);
  return p;
}

SweepPoint invalid_point(std::vector<double> axis_values, const std::string& rule) {
  SweepPoint p;
  static_cast<Evaluation&>(p) = Evaluation::invalid_with({rule, "other_rule"}, "message of " + rule);
  p.axis_values = std::move(axis_values);
  return p;
}

/// A whole 3 × 4 map over (e, S): rows along e (the first axis), S fastest. Layout ('.' valid with its
/// value, letters the first rule broken):
///   e = 1:  A  5  7  B
///   e = 2:  A  9  D  C
///   e = 3:  A  A  D  C
SweepResult hand_map() {
  SweepResult m;
  m.study = "map";
  m.axes = {SweepAxis{"e", "mm", units::mm, {1, 2, 3}}, SweepAxis{"S", "mm", units::mm, {10, 20, 30, 40}}};
  const char* layout[3][4] = {{"A", "5", "7", "B"}, {"A", "9", "D", "C"}, {"A", "A", "D", "C"}};
  for (std::size_t iy = 0; iy < 3; ++iy) {
    for (std::size_t ix = 0; ix < 4; ++ix) {
      const std::string cell = layout[iy][ix];
      std::vector<double> at = {m.axes[0].values[iy], m.axes[1].values[ix]};
      if (std::isdigit(static_cast<unsigned char>(cell[0]))) {
        m.points.push_back(valid_point(at, std::stod(cell)));
      } else {
        m.points.push_back(invalid_point(at, "rule_" + cell));
      }
    }
  }
  m.total_points = m.points.size();
  return m;
}

TEST(StudySummary, CountsExtremesAndRulesOfAHandMadeMap) {
  const SweepResult m = hand_map();
  const SweepSummary s = summarize(m, "eta_vol");
  EXPECT_EQ(s.metric, study_metric_index("eta_vol"));
  EXPECT_EQ(s.points, 12u);
  EXPECT_EQ(s.valid, 3u);
  EXPECT_EQ(s.invalid(), 9u);
  ASSERT_TRUE(s.highest && s.lowest);
  EXPECT_EQ(*s.highest, 5u);  // the 9 at e = 2, S = 20
  EXPECT_EQ(*s.lowest, 1u);   // the 5 at e = 1, S = 20
  ASSERT_EQ(s.invalid_by_rule.size(), 4u);
  EXPECT_EQ(s.invalid_by_rule[0].rule, "rule_A");
  EXPECT_EQ(s.invalid_by_rule[0].count, 4u);
  EXPECT_EQ(s.invalid_by_rule[1].rule, "rule_B");
  EXPECT_EQ(s.invalid_by_rule[2].rule, "rule_D");  // row-major order of first occurrence: D (e = 2, S = 30) before C
  EXPECT_EQ(s.invalid_by_rule[2].count, 2u);
  EXPECT_EQ(s.invalid_by_rule[3].rule, "rule_C");
  EXPECT_EQ(s.invalid_by_rule[3].count, 2u);
  ASSERT_NE(s.most_common_rule(), nullptr);
  EXPECT_EQ(s.most_common_rule()->rule, "rule_A");
  // Every rule touches a valid cell except C (its cells neighbour B, D and each other only); D's
  // upper cell touches the 9 and the 7.
  EXPECT_EQ(s.bounding_rules, (std::vector<std::string>{"rule_A", "rule_B", "rule_D"}));
  EXPECT_EQ(bounding_rules(m), s.bounding_rules);
}

TEST(StudySummary, NoBoundingRulesForAShardOrOneAxis) {
  SweepResult shard = hand_map();
  shard.total_points = 24;  // half of a larger map
  EXPECT_TRUE(bounding_rules(shard).empty());
  SweepResult line;
  line.axes = {SweepAxis{"jp", "um", units::um, {1, 2}}};
  line.points = {invalid_point({1}, "r"), valid_point({2}, 1)};
  line.total_points = 2;
  EXPECT_TRUE(bounding_rules(line).empty());
}

TEST(StudySummary, MapReportText) {
  SweepResult m = hand_map();
  m.seconds = 0.25;
  const std::string expected =
      "map: 12 of 12 points, 3 valid (25.0 %), 9 invalid; 0.250 s\n"
      "invalid points by the first rule they break (* = the rule also bounds the valid region):\n"
      "  rule_A                     4  *\n"
      "  rule_D                     2  *\n"
      "  rule_C                     2\n"
      "  rule_B                     1  *\n"
      "eta_vol [1] inside the valid region: highest 9 at e = 2 mm, S = 20 mm; lowest 5 at e = 1 mm, S = 20 mm\n";
  const std::string text = map_report_text(m, summarize(m, "eta_vol"));
  // Rules by descending count; D and C (2 each) keep their order of first occurrence here.
  EXPECT_EQ(text, expected);
}

TEST(StudySummary, MapWithoutAValidPointNamesTheCommonestRule) {
  SweepResult m;
  m.study = "map";
  m.axes = {SweepAxis{"e", "mm", units::mm, {1, 2}}, SweepAxis{"S", "mm", units::mm, {1, 2}}};
  m.points = {invalid_point({1, 1}, "x"), invalid_point({1, 2}, "y"), invalid_point({2, 1}, "y"), invalid_point({2, 2}, "y")};
  m.total_points = 4;
  const SweepSummary s = summarize(m, "displacement");
  EXPECT_FALSE(s.highest);
  EXPECT_TRUE(s.bounding_rules.empty());
  const std::string text = map_report_text(m, s);
  EXPECT_NE(text.find("no valid point in the map: every point breaks a rule (most often y, 3 of 4)\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("inside the valid region"), std::string::npos);
}

TEST(StudySummary, SweepReportText) {
  SweepResult s;
  s.axes = {SweepAxis{"jp", "um", units::um, {10, 20, 30}}};
  s.points = {valid_point({10}, 0.97), invalid_point({20}, "clearance_range"), valid_point({30}, 0.91)};
  s.total_points = 3;
  s.shared_geometry = true;
  s.seconds = 0.0125;
  EXPECT_EQ(sweep_report_text(s, summarize(s, "eta_vol"), 2),
            "sweep: 3 points, 2 valid, 1 invalid; one shared geometry; 0.013 s on 2 thread(s)\n"
            "eta_vol [1]: highest 0.97 at jp = 10 um; lowest 0.91 at jp = 30 um\n"
            "  invalid at jp = 20 um: clearance_range: message of clearance_range\n");
  s.points = {invalid_point({10}, "a"), invalid_point({20}, "b"), invalid_point({30}, "b")};
  s.cancelled = true;
  EXPECT_EQ(sweep_report_text(s, summarize(s, "eta_vol"), 0),
            "sweep: 3 points, 0 valid, 3 invalid; one shared geometry; 0.013 s on all cores\n"
            "no valid point in the sweep: every point breaks a rule (most often b, 2 of 3)\n"
            "  invalid at jp = 10 um: a: message of a\n"
            "  invalid at jp = 20 um: b: message of b\n"
            "  invalid at jp = 30 um: b: message of b\n"
            "  (cancelled before the end)\n");
}

TEST(StudySummary, PointLocationAndMergedSweepReport) {
  SweepResult s;
  s.axes = {SweepAxis{"jp", "um", units::um, {10}}, SweepAxis{"speed", "rpm", units::rpm, {1500}}};
  s.points = {valid_point({10, 1500}, 1)};
  s.total_points = 1;
  EXPECT_EQ(sweep_point_location(s, s.points[0]), "jp = 10 um, speed = 1500 rpm");
  EXPECT_EQ(merged_sweep_report_text(s, 3), "merged 3 shards: 1 points\n");
  s.cancelled = true;
  EXPECT_EQ(merged_sweep_report_text(s, 2), "merged 2 shards: 1 points (partial: some shards were cancelled)\n");
}

TEST(StudySummary, SweepReportListsTenInvalidPointsAtMost) {
  SweepResult s;
  s.axes = {SweepAxis{"jp", "um", units::um, {}}};
  for (int i = 0; i < 13; ++i) {
    s.axes[0].values.push_back(i);
    s.points.push_back(invalid_point({static_cast<double>(i)}, "r"));
  }
  s.total_points = 13;
  const std::string text = sweep_report_text(s, summarize(s, "eta_vol"), 1);
  std::size_t listed = 0;
  for (std::size_t at = text.find("  invalid at"); at != std::string::npos; at = text.find("  invalid at", at + 1)) ++listed;
  EXPECT_EQ(listed, 10u);
  EXPECT_NE(text.find("  ... and 3 more invalid points\n"), std::string::npos);
}

TEST(StudySummary, ToleranceReasonsAndInfeasiblePopulation) {
  ToleranceSummary t;
  t.samples = 10;
  t.not_evaluated = 2;
  t.invalid_by_rule = {{"a", 1}, {"b", 5}, {"c", 2}};
  EXPECT_EQ(no_valid_sample_reason(t),
            "all 8 evaluated samples break a rule, most often b (5 of 8), then c (2), then a (1); 2 not evaluated (cancelled)");
  t.not_evaluated = 10;
  EXPECT_EQ(no_valid_sample_reason(t), "cancelled before any sample was evaluated");

  // A shard without a valid sample: its range of samples first, then why.
  ToleranceRun shard;
  shard.total_samples = 100;
  shard.shard = Shard{1, 4};
  t.samples = 25;
  t.not_evaluated = 0;
  t.valid_samples = 0;
  t.invalid_by_rule = {{"clearance_range", 25}};
  EXPECT_EQ(tolerance_outcome_text(shard, t),
            "(shard 1/4: samples 25 to 49 of 100, counted from 0; merge the shards' --run files with 'gerotor merge')\n"
            "no valid sample in this shard: all 25 evaluated samples break a rule, most often clearance_range (25 of 25); "
            "'gerotor merge' counts them with the other shards'\n");

  OptimizationRun run;
  run.settings.max_outer_diameter_m = 42 * units::mm;
  run.population.resize(5);
  run.population[0].feasibility = Feasibility::too_large;
  for (std::size_t i = 1; i < 5; ++i) run.population[i].feasibility = Feasibility::invalid;
  EXPECT_EQ(infeasible_population_reason(run),
            "1 with outer diameter above 42 mm; 4 with a validity rule broken (see 'gerotor map' over the same bounds)");
}

// ---- merging shard files -------------------------------------------------------------------------

SweepResult clearance_sweep(const Design& d, Shard shard) {
  SweepOptions options;
  options.threads = 1;
  options.shard = shard;
  return run_sweep(d, {parse_sweep_axis("jp=10:40:10um").value(), parse_sweep_axis("jc=5,10,20um").value()}, options).value();
}

TEST(StudyFiles, KindOfAFile) {
  EXPECT_EQ(study_file_kind(R"({"format": "gerotor-studio-sweep"})"), StudyFileKind::sweep);
  EXPECT_EQ(study_file_kind(R"({"format": "gerotor-studio-tolerance-run"})"), StudyFileKind::tolerance_run);
  EXPECT_EQ(study_file_kind(R"({"format": "gerotor-studio-optimization-run"})"), StudyFileKind::optimization_run);
  EXPECT_EQ(study_file_kind(R"({"format": "gerotor-studio-design"})"), StudyFileKind::unknown);
  EXPECT_EQ(study_file_kind("not json {"), StudyFileKind::unknown);
  EXPECT_EQ(study_file_kind("[1, 2]"), StudyFileKind::unknown);
  EXPECT_EQ(unknown_study_file_message("a.csv"),
            "error: a.csv: not a shard file of gerotor (expected the JSON of 'sweep --json', 'map --json', 'tolerance --run' or "
            "'optimize --run')\n");
}

TEST(StudyFiles, MergedSweepShardsEqualTheWholeSweep) {
  const Design d = example_design("aerospace-fuel-pump.json");
  const SweepResult whole = clearance_sweep(d, {});
  std::vector<StudyFile> files;
  for (std::size_t i : {2u, 0u, 1u}) files.push_back({"part-" + std::to_string(i), sweep_to_json(clearance_sweep(d, {i, 3}))});
  const MergedStudy<SweepResult> merged = merge_sweep_files(files);
  ASSERT_TRUE(merged.run) << format_diagnostics(merged.diagnostics);
  EXPECT_EQ(sweep_to_csv(*merged.run), sweep_to_csv(whole));
  EXPECT_TRUE(merged.cancelled_files.empty());
  EXPECT_EQ(cancelled_shards_message(merged.cancelled_files, files.size()), "");
}

TEST(StudyFiles, AWrongFileOrAMissingShardIsNamed) {
  const Design d = example_design("aerospace-fuel-pump.json");
  std::vector<StudyFile> files = {{"a.json", sweep_to_json(clearance_sweep(d, {0, 3}))}, {"b.json", "{}"}};
  MergedStudy<SweepResult> merged = merge_sweep_files(files);
  EXPECT_FALSE(merged.run);
  EXPECT_EQ(merged.failed, "b.json");
  EXPECT_FALSE(merged.diagnostics.empty());
  files[1] = {"c.json", sweep_to_json(clearance_sweep(d, {2, 3}))};  // shard 1 of 3 missing
  merged = merge_sweep_files(files);
  EXPECT_FALSE(merged.run);
  EXPECT_EQ(merged.failed, "a.json, c.json");
  ASSERT_FALSE(merged.diagnostics.empty());
}

TEST(StudyFiles, CancelledShardsAreNamed) {
  const Design d = example_design("aerospace-fuel-pump.json");
  SweepResult second = clearance_sweep(d, {1, 2});
  second.cancelled = true;
  const std::vector<StudyFile> files = {{"p0", sweep_to_json(clearance_sweep(d, {0, 2}))}, {"p1", sweep_to_json(second)}};
  const MergedStudy<SweepResult> merged = merge_sweep_files(files);
  ASSERT_TRUE(merged.run) << format_diagnostics(merged.diagnostics);
  EXPECT_EQ(merged.cancelled_files, std::vector<std::string>{"p1"});
  EXPECT_EQ(cancelled_shards_message(merged.cancelled_files, 2),
            "partial: merged study incomplete: 1 of 2 shard file(s) were cancelled (stopped by Ctrl-C) before the end: p1; the "
            "outputs cover what they reached; rerun those shards for the whole study\n");
}

TEST(StudyFiles, MergedToleranceShardsEqualTheWholeStudy) {
  const Design d = example_design("aerospace-fuel-pump.json");
  ToleranceOptions options;
  options.samples = 12;
  options.exploration_resolution = true;
  options.corners = false;
  options.study.threads = 1;
  const ToleranceRun whole = run_tolerance_study(d, options).value();
  std::vector<StudyFile> files;
  for (std::size_t i : {1u, 0u}) {
    options.shard = {i, 2};
    files.push_back({"t" + std::to_string(i), tolerance_run_to_json(run_tolerance_study(d, options).value())});
  }
  const MergedStudy<ToleranceRun> merged = merge_tolerance_files(files);
  ASSERT_TRUE(merged.run) << format_diagnostics(merged.diagnostics);
  const ToleranceSummary a = summarise_tolerance_run(whole).value(), b = summarise_tolerance_run(*merged.run).value();
  EXPECT_EQ(tolerance_summary_json(*merged.run, b), tolerance_summary_json(whole, a));
  EXPECT_FALSE(merge_tolerance_files({files[0]}).run);  // shard 0 missing
  EXPECT_FALSE(merge_sweep_files(files).run);          // not sweep files
}

TEST(StudyFiles, MergedOptimizationIslandsHoldEveryPopulation) {
  const Design d = example_design("aerospace-fuel-pump.json");
  OptimizationSettings s;
  s.variables = {parse_optimization_variable("e=0.9:1.5mm").value(), parse_optimization_variable("S=2.5:5mm").value()};
  s.population = 8;
  s.generations = 2;
  s.study.threads = 1;
  std::vector<StudyFile> files;
  std::size_t members = 0;
  for (std::size_t i : {0u, 1u}) {
    s.shard = {i, 2};
    const OptimizationRun island = run_optimization(d, s).value();
    members += island.population.size();
    files.push_back({"i" + std::to_string(i), optimization_run_to_json(island)});
  }
  const MergedStudy<OptimizationRun> merged = merge_optimization_files(files);
  ASSERT_TRUE(merged.run) << format_diagnostics(merged.diagnostics);
  EXPECT_EQ(merged.run->population.size(), members);
}

TEST(StudyFiles, ReadsFilesAndNamesAMissingOne) {
  const auto dir = std::filesystem::temp_directory_path() / "gerotor-study-files-test";
  std::filesystem::create_directories(dir);
  const auto path = (dir / "shard.json").string();
  std::ofstream(path) << "{\"format\": \"x\"}";
  const auto files = read_study_files({path});
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].name, path);
  EXPECT_EQ(files[0].text, "{\"format\": \"x\"}");
  EXPECT_THROW(read_study_files({path, (dir / "missing.json").string()}), FileError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gerotor
