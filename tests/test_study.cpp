// Design exploration: the exploration resolution against the default one, shards that merge into
// exactly the unsharded study (sweeps, maps, tolerance runs, optimisation islands), the Monte Carlo
// sampling and its statistics, tolerances in design files, the optimiser's derived dimensions and
// constraints, and the commands' exit codes.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <thread>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "gerotor/analysis.hpp"
#include "gerotor/data_import.hpp"
#include "gerotor/design_io.hpp"
#include "gerotor/pump.hpp"
#include "gerotor/optimize.hpp"
#include "gerotor/parameters.hpp"
#include "gerotor/ports.hpp"
#include "gerotor/sweep.hpp"
#include "gerotor/tolerance.hpp"
#include "gerotor/units.hpp"
#include "gerotor/validation.hpp"
#include "test_designs.hpp"

namespace gerotor {
namespace {

using testing::example_design;

std::size_t metric(const char* name) { return static_cast<std::size_t>(find_study_metric(name)); }

TEST(ExplorationResolution, StepDividesTheFlowPeriodNearThreeDegrees) {
  for (int Z = 3; Z <= 40; ++Z) {
    RotorGeometry g;
    g.tooth_count = Z;
    const double step = exploration_resolution(g).angular_step_rad;
    const double per_period = 2 * std::numbers::pi / (Z - 1) / step;
    EXPECT_NEAR(per_period, std::round(per_period), 1e-9) << "Z = " << Z;
    EXPECT_LE(step, 3.0 * units::degree * (1 + 1e-12)) << "Z = " << Z;
    EXPECT_GT(step, (Z > 100 ? 0.0 : 1.5 * units::degree)) << "Z = " << Z;
  }
}

TEST(ExplorationResolution, MetricsStayCloseToTheDefaultResolution) {
  // The error the optimiser accepts for its ~5x speed (stated in docs/exploration.md).
  std::vector<Design> designs;
  for (const auto& name : testing::example_file_names()) designs.push_back(example_design(name));
  for (int Z : {4, 6, 9, 12}) designs.push_back(testing::family_design(Z, OuterRotorKind::circular_arc));
  for (int Z : {4, 7, 10}) designs.push_back(testing::family_design(Z, OuterRotorKind::conjugate));
  for (const Design& d : designs) {
    Design coarse = d;
    coarse.resolution = exploration_resolution(d.geometry);
    const auto fine = evaluate_variants(d, {}, {}, StudyOptions{}).value().front();
    const auto fast = evaluate_variants(coarse, {}, {}, StudyOptions{}).value().front();
    ASSERT_TRUE(fine.valid() && fast.valid()) << d.name;
    EXPECT_NEAR(fast.metrics[metric("displacement")] / fine.metrics[metric("displacement")], 1.0, 1e-9) << d.name;
    EXPECT_NEAR(fast.metrics[metric("eta_vol")], fine.metrics[metric("eta_vol")], 2e-4) << d.name;
    EXPECT_NEAR(fast.metrics[metric("eta_total")], fine.metrics[metric("eta_total")], 5e-4) << d.name;
    EXPECT_NEAR(fast.metrics[metric("irregularity")] / fine.metrics[metric("irregularity")], 1.0, 1e-6) << d.name;
  }
}

TEST(Shards, CoverEveryItemExactlyOnceAndParse) {
  for (std::size_t total : {0u, 1u, 7u, 100u, 1681u}) {
    for (std::size_t count : {1u, 2u, 3u, 16u, 200u}) {
      std::size_t covered = 0, expected_begin = 0;
      for (std::size_t i = 0; i < count; ++i) {
        const Shard s{i, count};
        EXPECT_EQ(s.begin(total), expected_begin);
        covered += s.end(total) - s.begin(total);
        expected_begin = s.end(total);
      }
      EXPECT_EQ(covered, total);
    }
  }
  EXPECT_EQ(parse_shard("3/16").value().index, 3u);
  for (const char* bad : {"16/16", "-1/4", "1/0", "a/3", "2", "1/2/3", "", "1/200000"}) EXPECT_FALSE(parse_shard(bad).ok()) << bad;
}

TEST(Shards, ShardsOfASweepMergeIntoTheUnshardedSweep) {
  const Design d = example_design("automotive-lube-pump.json");
  const std::vector<SweepAxis> axes = {parse_sweep_axis("e=1.6:2.4:0.2mm").value(), parse_sweep_axis("jp=10,30um").value()};
  SweepOptions options;
  const SweepResult whole = run_sweep(d, axes, options).value();
  std::vector<SweepResult> shards;
  for (std::size_t i : {2u, 0u, 1u}) {  // any order
    options.shard = {i, 3};
    shards.push_back(sweep_from_json(sweep_to_json(run_sweep(d, axes, options).value())).value());
  }
  EXPECT_FALSE(sweep_to_svg(shards[0], "eta_vol", "one shard").ok()) << "a shard alone cannot be drawn";
  const SweepResult merged = merge_sweeps(shards).value();
  EXPECT_EQ(sweep_to_csv(merged), sweep_to_csv(whole));
  EXPECT_EQ(merged.points.size(), 10u);
  // Missing, doubled and foreign shards are refused.
  EXPECT_FALSE(merge_sweeps({shards[0], shards[1]}).ok());
  EXPECT_FALSE(merge_sweeps({shards[0], shards[1], shards[1]}).ok());
  SweepResult foreign = shards[0];
  foreign.design_json = design_to_json(example_design("aerospace-fuel-pump.json"));
  EXPECT_FALSE(merge_sweeps({foreign, shards[1], shards[2]}).ok());
  EXPECT_FALSE(sweep_from_json("{\"format\": \"something else\"}").ok());
  EXPECT_FALSE(sweep_from_json("not json").ok());
}

TEST(Study, ExplorationResolutionFollowsEachVariantsOwnToothCount) {
  const Design base = example_design("aerospace-fuel-pump.json");  // Z = 9
  StudyOptions options;
  options.exploration_resolution = true;
  const auto varied = evaluate_variants(base, {"Z", "e"}, {8, 1.1e-3}, options).value().front();
  Design z8 = base;
  z8.geometry.tooth_count = 8;
  z8.geometry.eccentricity_m = 1.1e-3;
  z8.resolution = exploration_resolution(z8.geometry);
  const auto direct = evaluate_variants(z8, {}, {}, StudyOptions{}).value().front();
  ASSERT_TRUE(varied.valid() && direct.valid());
  EXPECT_EQ(varied.metrics, direct.metrics);
  EXPECT_NE(exploration_resolution(z8.geometry).angular_step_rad, exploration_resolution(base.geometry).angular_step_rad);
}

TEST(Shards, HostileSweepFilesAreRefused) {
  const Design d = example_design("automotive-lube-pump.json");
  SweepOptions options;
  options.shard = {0, 2};
  const std::string good = sweep_to_json(run_sweep(d, {parse_sweep_axis("jp=10:40:10um").value()}, options).value());
  ASSERT_TRUE(sweep_from_json(good).ok());
  auto tampered = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return sweep_from_json(text);
  };
  EXPECT_FALSE(tampered("\"total_points\": 4", "\"total_points\": 8").ok()) << "total not the grid's";
  EXPECT_FALSE(tampered("\"axis_values\": [\n    20.0", "\"axis_values\": [\n    30.0").ok()) << "a point off its grid position";
  EXPECT_FALSE(tampered("\"parameter\": \"jp\"", "\"parameter\": \"nonsense\"").ok());
  EXPECT_FALSE(tampered("\"count\": 2", "\"count\": 0").ok());
}

TEST(Study, EveryBrokenRuleIsKeptAndTheFirstComesFirst) {
  Design d = example_design("aerospace-fuel-pump.json");
  const auto evaluated = evaluate_variants(d, {"e", "bore"}, {3e-3, 40e-3}, StudyOptions{}).value();
  ASSERT_FALSE(evaluated[0].valid());
  EXPECT_GE(evaluated[0].rules.size(), 2u);
  EXPECT_TRUE(evaluated[0].metrics.empty());
  EXPECT_FALSE(evaluate_variants(d, {"nonsense"}, {1.0}, StudyOptions{}).ok());
}

TEST(Tolerance, DeviationsFollowTheirDistributions) {
  const std::vector<Tolerance> t = {{"e", ToleranceDistribution::normal, 3e-6}, {"jp", ToleranceDistribution::uniform, 8e-6}};
  const int n = 40000;
  double s0 = 0, s00 = 0, low = 1, high = -1, s1 = 0, s11 = 0;
  for (int i = 0; i < n; ++i) {
    const auto d = tolerance_deviations(t, 7, static_cast<std::size_t>(i));
    s0 += d[0], s00 += d[0] * d[0];
    s1 += d[1], s11 += d[1] * d[1];
    low = std::min(low, d[1]), high = std::max(high, d[1]);
  }
  EXPECT_NEAR(std::sqrt(s00 / n) / 1e-6, 1.0, 0.02) << "normal: sigma = t/3";
  EXPECT_NEAR(s0 / n / 1e-6, 0.0, 0.02);
  EXPECT_NEAR(std::sqrt(s11 / n) / (8e-6 / std::sqrt(3.0)), 1.0, 0.02) << "uniform: sigma = t/sqrt(3)";
  EXPECT_GE(low, -8e-6);
  EXPECT_LE(high, 8e-6);
  EXPECT_EQ(tolerance_deviations(t, 7, 123), tolerance_deviations(t, 7, 123));
  EXPECT_NE(tolerance_deviations(t, 7, 123), tolerance_deviations(t, 8, 123));
}

TEST(Tolerance, PercentilesInterpolateBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(percentile({10, 20}, 0.25), 12.5);
  EXPECT_TRUE(std::isnan(percentile({}, 0.5)));
}

TEST(Tolerance, SameSeedSameStudyWithAnyThreadsOrShards) {
  Design d = example_design("aerospace-fuel-pump.json");
  ASSERT_FALSE(d.tolerances.empty()) << "the example carries tolerances";
  ToleranceOptions options;
  options.samples = 40;
  options.exploration_resolution = true;
  options.study.threads = 1;
  const ToleranceRun one_thread = run_tolerance_study(d, options).value();
  options.study.threads = 2;
  const ToleranceRun two_threads = run_tolerance_study(d, options).value();
  const auto summary = summarise_tolerance_run(one_thread).value();
  EXPECT_EQ(tolerance_summary_json(one_thread, summary), tolerance_summary_json(two_threads, summarise_tolerance_run(two_threads).value()));
  EXPECT_EQ(summary.corners, std::size_t{1} << d.tolerances.size());
  std::vector<ToleranceRun> shards;
  for (std::size_t i = 0; i < 3; ++i) {
    options.shard = {i, 3};
    shards.push_back(tolerance_run_from_json(tolerance_run_to_json(run_tolerance_study(d, options).value())).value());
  }
  const ToleranceRun merged = merge_tolerance_runs(shards).value();
  EXPECT_EQ(tolerance_summary_json(merged, summarise_tolerance_run(merged).value()), tolerance_summary_json(one_thread, summary));
  EXPECT_EQ(tolerance_samples_csv(merged, summary), tolerance_samples_csv(one_thread, summary));
  EXPECT_FALSE(merge_tolerance_runs({shards[0], shards[2]}).ok());
  ToleranceRun other_seed = shards[1];
  other_seed.seed = 99;
  EXPECT_FALSE(merge_tolerance_runs({shards[0], other_seed, shards[2]}).ok());
}

TEST(Tolerance, StatisticsOfAHandMadeRun) {
  // Four samples whose displacement is 1, 2, 3, 4 while e rises and S falls with it, and a fifth invalid.
  Design d = example_design("aerospace-fuel-pump.json");
  d.tolerances.resize(2);
  ToleranceRun run;
  run.design_json = design_to_json(d);
  run.total_samples = 5;
  const std::size_t m = study_metrics().size();
  run.nominal = Evaluation::valid_with(std::vector<double>(m, 2.0));
  for (int i = 0; i < 4; ++i) {
    Evaluation e = Evaluation::valid_with(std::vector<double>(m, 1.0));
    e.metrics[metric("displacement")] = i + 1.0;
    run.samples.push_back({static_cast<std::size_t>(i), {0.1 * (i + 1), 0.4 - 0.1 * i}, e});
  }
  run.samples.push_back({4, {0, 0}, Evaluation::invalid_with({"inner_undercut"}, "too deep")});
  const auto s = summarise_tolerance_run(run).value();
  EXPECT_EQ(s.valid_samples, 4u);
  ASSERT_EQ(s.invalid_by_rule.size(), 1u);
  EXPECT_EQ(s.invalid_by_rule[0].first, "inner_undercut");
  const auto& dsp = s.metrics[metric("displacement")];
  EXPECT_DOUBLE_EQ(dsp.mean, 2.5);
  EXPECT_NEAR(dsp.standard_deviation, std::sqrt(5.0 / 3.0), 1e-15) << "sample standard deviation (n - 1)";
  EXPECT_DOUBLE_EQ(dsp.percentiles[2], 2.5);
  EXPECT_DOUBLE_EQ(dsp.percentiles[1], 1.15);  // 1 + 0.05 * 3
  EXPECT_EQ(dsp.worst_sample, 0u);
  EXPECT_DOUBLE_EQ(dsp.worst_value, 1.0);
  EXPECT_NEAR(dsp.correlation[0], 1.0, 1e-12);
  EXPECT_NEAR(dsp.correlation[1], -1.0, 1e-12);
  const auto& leak = s.metrics[metric("leak_inter_face")];  // constant: no spread, no correlation
  EXPECT_EQ(leak.standard_deviation, 0.0);
  EXPECT_EQ(leak.correlation[0], 0.0);
}

TEST(Tolerance, TamperedRunFilesAreRefused) {
  Design d = example_design("aerospace-fuel-pump.json");
  ToleranceOptions options;
  options.samples = 4;
  options.exploration_resolution = true;
  options.corners = false;
  const std::string good = tolerance_run_to_json(run_tolerance_study(d, options).value());
  ASSERT_TRUE(tolerance_run_from_json(good).ok());
  auto tampered = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return tolerance_run_from_json(text);
  };
  EXPECT_FALSE(tampered("\"seed\": 1", "\"seed\": 2").ok()) << "deviations are not those of the seed";
  EXPECT_FALSE(tampered("\"total_samples\": 4", "\"total_samples\": 5").ok());
  EXPECT_FALSE(tampered("\"count\": 1", "\"count\": 1000001").ok());
}

TEST(Tolerance, StatisticsAreConsistentAndZeroTolerancesGiveTheNominal) {
  Design d = example_design("aerospace-fuel-pump.json");
  ToleranceOptions options;
  options.samples = 30;
  options.exploration_resolution = true;
  const auto summary = summarise_tolerance_run(run_tolerance_study(d, options).value()).value();
  for (const auto& m : summary.metrics) {
    ASSERT_EQ(m.percentiles.size(), 5u);
    EXPECT_LE(m.minimum, m.percentiles[0]);
    for (std::size_t i = 1; i < 5; ++i) EXPECT_LE(m.percentiles[i - 1], m.percentiles[i]) << m.name;
    EXPECT_LE(m.percentiles[4], m.maximum);
    EXPECT_GE(m.standard_deviation, 0.0);
    for (double r : m.correlation) EXPECT_LE(std::abs(r), 1.0 + 1e-12);
    EXPECT_EQ(m.worst_value, m.higher_is_better ? m.minimum : m.maximum) << m.name;
  }
  // Displacement follows e most of all (D grows with e), and the axial clearance drives eta_vol down.
  const auto& displacement = summary.metrics[metric("displacement")];
  EXPECT_GT(displacement.correlation[0], 0.8);
  EXPECT_LT(summary.metrics[metric("eta_vol")].correlation[6], -0.5);
  for (auto& t : d.tolerances) t.plus_minus_si = 0;
  options.corners = false;
  const ToleranceRun flat = run_tolerance_study(d, options).value();
  const auto flat_summary = summarise_tolerance_run(flat).value();
  for (const auto& m : flat_summary.metrics) {
    // Same values in every sample: only the rounding of the running sums is left.
    EXPECT_LE(m.standard_deviation, 1e-12 * std::abs(m.nominal) + 1e-300) << m.name;
    EXPECT_NEAR(m.mean, m.nominal, 1e-12 * std::abs(m.nominal)) << m.name;
  }
  Design none = d;
  none.tolerances.clear();
  EXPECT_FALSE(run_tolerance_study(none, options).ok());
  options.samples = 0;
  EXPECT_FALSE(run_tolerance_study(d, options).ok());
}

TEST(Tolerance, DesignFilesCarryTolerancesExactlyAndNameTheirMistakes) {
  const Design d = example_design("aerospace-fuel-pump.json");
  const Design back = parse_design_json(design_to_json(d)).value();
  ASSERT_EQ(back.tolerances.size(), d.tolerances.size());
  for (std::size_t i = 0; i < d.tolerances.size(); ++i) {
    EXPECT_EQ(back.tolerances[i].parameter, d.tolerances[i].parameter);
    EXPECT_EQ(back.tolerances[i].plus_minus_si, d.tolerances[i].plus_minus_si);
    EXPECT_EQ(back.tolerances[i].distribution, d.tolerances[i].distribution);
  }
  auto with = [&](const std::string& entry) {
    std::string text = design_to_json(example_design("automotive-lube-pump.json"));
    text.insert(text.rfind('}'), ", \"tolerances\": [" + entry + "]");
    return parse_design_json(text);
  };
  EXPECT_TRUE(with(R"({"parameter": "e", "plus_minus_mm": 0.002})").ok());
  auto rule_of = [&](const std::string& entry) {
    const auto r = with(entry);
    return r.ok() ? std::string("ok") : r.diagnostics().front().rule;
  };
  EXPECT_EQ(rule_of(R"({"parameter": "e", "plus_minus_um": 2})"), "unknown_key");
  EXPECT_EQ(rule_of(R"({"parameter": "eccentricity", "plus_minus_mm": 0.002})"), "tolerances");
  EXPECT_EQ(rule_of(R"({"parameter": "Z", "plus_minus": 1})"), "tolerances");
  EXPECT_EQ(rule_of(R"({"parameter": "e", "distribution": "gauss", "plus_minus_mm": 0.002})"), "wrong_type");
  EXPECT_EQ(rule_of(R"({"parameter": "e"})"), "missing_key");
  EXPECT_EQ(rule_of(R"(3)"), "wrong_type");
  Design negative = d;
  negative.tolerances[0].plus_minus_si = -1e-6;
  EXPECT_FALSE(validate(negative).empty());
  Design twice = d;
  twice.tolerances.push_back(twice.tolerances[0]);
  EXPECT_FALSE(validate(twice).empty());
}

OptimizationSettings small_settings() {
  OptimizationSettings s;
  s.variables = {parse_optimization_variable("e=0.9:1.5mm").value(), parse_optimization_variable("S=2.5:5mm").value()};
  s.population = 16;
  s.generations = 6;
  return s;
}

TEST(Optimization, CandidatesMeetTheTargetDisplacementAndKeepTheBasesClearanceAndWall) {
  const Design base = example_design("aerospace-fuel-pump.json");
  OptimizationSettings s = small_settings();
  s.target_displacement_m3 = 2.0 * units::cm3;
  const Design c = candidate_design(base, s, {1.3e-3, 3.5e-3});
  EXPECT_NEAR(closed_form_displacement_m3(c.geometry) / s.target_displacement_m3, 1.0, 1e-12);
  EXPECT_EQ(c.geometry.eccentricity_m, 1.3e-3);
  const auto& b = base.geometry;
  const auto& g = c.geometry;
  EXPECT_NEAR(g.root_radius_m - (g.lobe_centre_radius_m + 2 * g.eccentricity_m - g.lobe_radius_m),
              b.root_radius_m - (b.lobe_centre_radius_m + 2 * b.eccentricity_m - b.lobe_radius_m), 1e-15);
  EXPECT_NEAR(g.outer_diameter_m / 2 - g.root_radius_m, b.outer_diameter_m / 2 - b.root_radius_m, 1e-15);
  EXPECT_EQ(g.bore_diameter_m, b.bore_diameter_m);
  const Design analysed = candidate_design(base, s, {1.3e-3, 3.5e-3});
  EXPECT_NEAR(analyze_geometry(analysed).value().summary.displacement_m3_per_rev / s.target_displacement_m3, 1.0, 1e-9);
}

TEST(Optimization, FrontIsFeasibleDeterministicAndIslandsMerge) {
  const Design base = example_design("aerospace-fuel-pump.json");
  OptimizationSettings s = small_settings();
  s.max_outer_diameter_m = 38e-3;
  s.study.threads = 1;
  const OptimizationRun one = run_optimization(base, s).value();
  s.study.threads = 2;
  const OptimizationRun two = run_optimization(base, s).value();
  ASSERT_EQ(one.population.size(), two.population.size());
  for (std::size_t i = 0; i < one.population.size(); ++i) EXPECT_EQ(one.population[i].x, two.population[i].x);
  EXPECT_EQ(one.evaluations, 16u * 7u);
  const ParetoResult pareto = pareto_designs(base, one, 3).value();
  ASSERT_FALSE(pareto.front.empty());
  EXPECT_EQ(pareto.picked.size(), std::min<std::size_t>(3, pareto.front.size()));
  for (const auto& m : pareto.front) {
    EXPECT_LE(m.design.geometry.outer_diameter_m, s.max_outer_diameter_m * (1 + 1e-12));
    ASSERT_FALSE(m.metrics_checked.empty());
    EXPECT_NEAR(m.metrics_checked[metric("displacement")], base.geometry.width_m > 0 ? closed_form_displacement_m3(base.geometry) / units::cm3 : 0, 1e-6);
    EXPECT_TRUE(validate(m.design).empty());
  }
  EXPECT_LT(pareto.largest_eta_total_error, 5e-4);
  // Front members are mutually non-dominated and sorted by efficiency, best first.
  for (std::size_t i = 1; i < pareto.front.size(); ++i) {
    EXPECT_GE(pareto.front[i - 1].metrics[metric("eta_total")], pareto.front[i].metrics[metric("eta_total")]);
    EXPECT_GE(pareto.front[i].metrics[metric("irregularity")], 0.0);
    EXPECT_LE(pareto.front[i].metrics[metric("irregularity")], pareto.front[i - 1].metrics[metric("irregularity")]);
  }
  std::vector<OptimizationRun> islands;
  for (std::size_t i = 0; i < 2; ++i) {
    s.shard = {i, 2};
    islands.push_back(optimization_run_from_json(optimization_run_to_json(run_optimization(base, s).value())).value());
  }
  EXPECT_EQ(islands[0].population.size(), one.population.size());
  EXPECT_NE(islands[1].population[0].x, islands[0].population[0].x) << "island 1 has its own seed";
  for (std::size_t i = 0; i < one.population.size(); ++i) EXPECT_EQ(islands[0].population[i].x, one.population[i].x) << "island 0 = the unsharded run";
  const OptimizationRun merged = merge_optimization_runs(islands).value();
  EXPECT_EQ(merged.population.size(), 2 * one.population.size());
  const ParetoResult joint = pareto_designs(base, merged, 5).value();
  // The joint front is at least as good: each single-island front member is matched or dominated.
  for (const auto& m : pareto.front) {
    bool covered = false;
    for (const auto& j : joint.front) {
      covered = covered || (j.metrics[metric("eta_total")] >= m.metrics[metric("eta_total")] &&
                            j.metrics[metric("irregularity")] <= m.metrics[metric("irregularity")]);
    }
    EXPECT_TRUE(covered);
  }
  EXPECT_FALSE(merge_optimization_runs({islands[1]}).ok());
}

TEST(Optimization, ConjugateCandidatesKeepTheWallOverTheDeepestTip) {
  const Design base = example_design("conjugate-coolant-pump.json");
  OptimizationSettings s;
  s.variables = {parse_optimization_variable("e=1:3mm").value()};
  s.target_displacement_m3 = 5 * units::cm3;
  const Design c = candidate_design(base, s, {base.geometry.eccentricity_m * 1.1});
  const auto reach = [](const RotorGeometry& g) { return g.lobe_centre_radius_m + 2 * g.eccentricity_m - g.lobe_radius_m; };
  EXPECT_NEAR(c.geometry.outer_diameter_m / 2 - reach(c.geometry), base.geometry.outer_diameter_m / 2 - reach(base.geometry), 1e-15);
  EXPECT_NEAR(closed_form_displacement_m3(c.geometry) / s.target_displacement_m3, 1.0, 1e-12);
  EXPECT_EQ(c.geometry.root_radius_m, base.geometry.root_radius_m) << "G is not used by a conjugate rotor";
}

TEST(Optimization, HostileRunFilesAreRefused) {
  const Design base = example_design("aerospace-fuel-pump.json");
  OptimizationSettings s = small_settings();
  s.generations = 1;
  const std::string good = optimization_run_to_json(run_optimization(base, s).value());
  ASSERT_TRUE(optimization_run_from_json(good).ok());
  auto tampered = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return optimization_run_from_json(text);
  };
  EXPECT_FALSE(tampered("\"parameter\": \"e\"", "\"parameter\": \"foo\"").ok());
  EXPECT_FALSE(tampered("\"parameter\": \"e\"", "\"parameter\": \"H\"").ok());
  EXPECT_FALSE(tampered("\"unit_factor\": 0.001", "\"unit_factor\": 0").ok());
  EXPECT_FALSE(tampered("\"population\": 16", "\"population\": 3").ok());
  EXPECT_FALSE(tampered("\"count\": 1", "\"count\": 0").ok());
  EXPECT_FALSE(optimization_run_from_json("[]").ok());
}

TEST(Optimization, VariablesAreCheckedWithTheirRules) {
  EXPECT_TRUE(parse_optimization_variable("R2=12:17mm").ok());
  EXPECT_NEAR(parse_optimization_variable("e=900:1500um").value().upper_si, 1.5e-3, 1e-15);
  for (const char* bad : {"H=5:10mm", "jp=10:20um", "e=2:1mm", "e=1mm", "e=1:2kg", "x=1:2"}) {
    EXPECT_FALSE(parse_optimization_variable(bad).ok()) << bad;
  }
  const Design base = example_design("aerospace-fuel-pump.json");
  OptimizationSettings s = small_settings();
  s.variables.push_back(s.variables[0]);
  EXPECT_FALSE(run_optimization(base, s).ok()) << "a variable given twice";
  s = small_settings();
  s.target_displacement_m3 = -1;
  EXPECT_FALSE(run_optimization(base, s).ok());
}

struct CliRun {
  int exit_code;
  std::string out, err;
};

CliRun gerotor(std::vector<std::string> arguments) {
  arguments.insert(arguments.begin(), "gerotor");
  std::ostringstream out, err;
  const int code = cli::run(arguments, out, err);
  return {code, out.str(), err.str()};
}

std::string scratch(const std::string& name) {
  const auto directory = std::filesystem::temp_directory_path() / ("gerotor-study-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(directory);
  return (directory / name).string();
}

std::string contents(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ExplorationCli, MapShardsMergeIntoTheSameMapAndNameTheBoundingRules) {
  const std::vector<std::string> common = {"--vary", "e=0.8:2.0:0.3mm", "--vary", "S=2:8:1.5mm", "--fast"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = {"map"};
    a.insert(a.end(), common.begin(), common.end());
    a.insert(a.end(), extra.begin(), extra.end());
    return gerotor(a);
  };
  const CliRun whole = with({"--csv", scratch("map.csv"), "--svg", scratch("map.svg")});
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_NE(whole.out.find("also bounds the valid region"), std::string::npos) << whole.out;
  EXPECT_NE(whole.out.find("  *"), std::string::npos) << whole.out;
  EXPECT_NE(contents(scratch("map.svg")).find("inner_undercut"), std::string::npos);
  ASSERT_EQ(with({"--shard", "0/2", "--json", scratch("m0.json")}).exit_code, 0);
  ASSERT_EQ(with({"--shard", "1/2", "--json", scratch("m1.json")}).exit_code, 0);
  EXPECT_EQ(with({"--shard", "1/2", "--svg", scratch("x.svg")}).exit_code, 2) << "a shard cannot draw the whole map";
  const CliRun merged = gerotor({"merge", scratch("m1.json"), scratch("m0.json"), "--csv", scratch("merged.csv"), "--svg", scratch("merged.svg")});
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(contents(scratch("merged.csv")), contents(scratch("map.csv")));
  EXPECT_NE(contents(scratch("merged.svg")).find("feasible region and displacement"), std::string::npos) << "the shards' metric";
  ASSERT_EQ(with({"--metric", "eta_total", "--shard", "0/2", "--json", scratch("t0.json")}).exit_code, 0);
  ASSERT_EQ(with({"--metric", "eta_total", "--shard", "1/2", "--json", scratch("t1.json")}).exit_code, 0);
  ASSERT_EQ(gerotor({"merge", scratch("t0.json"), scratch("t1.json"), "--svg", scratch("t.svg")}).exit_code, 0);
  EXPECT_NE(contents(scratch("t.svg")).find("feasible region and eta_total"), std::string::npos) << "the metric travels with the shards";
  const CliRun mixed = gerotor({"merge", scratch("t0.json"), scratch("m1.json")});
  EXPECT_EQ(mixed.exit_code, 2) << "shards of two studies (another metric)";
  EXPECT_EQ(gerotor({"merge", scratch("m0.json")}).exit_code, 2) << "a shard is missing";
  EXPECT_EQ(with({"--shard", "2/2"}).exit_code, 2);
  EXPECT_EQ(with({"--metric", "nonsense"}).exit_code, 2);
}

TEST(ExplorationCli, ToleranceAndOptimizeWriteTheirOutputsAndRefuseBadInput) {
  const CliRun t = gerotor({"tolerance", "--samples", "20", "--fast", "--svg", scratch("t.svg"), "--json", scratch("t.json")});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find("eta_total"), std::string::npos);
  EXPECT_NE(contents(scratch("t.svg")).find("<rect"), std::string::npos);
  EXPECT_NE(contents(scratch("t.json")).find("\"percentiles\""), std::string::npos);
  const CliRun no_tolerances = gerotor({"tolerance", std::string(GEROTOR_EXAMPLES_DIR) + "/automotive-lube-pump.json"});
  EXPECT_EQ(no_tolerances.exit_code, 2);
  EXPECT_NE(no_tolerances.err.find("tolerances"), std::string::npos);
  EXPECT_EQ(gerotor({"tolerance", "--shard", "0/2"}).exit_code, 2) << "a shard needs --run";
  const CliRun o = gerotor({"optimize", "--vary", "e=0.9:1.5mm", "--vary", "S=2.5:5mm", "--population", "12", "--generations", "3",
                            "--out-dir", scratch("best"), "--best", "2", "--csv", scratch("front.csv"), "--svg", scratch("front.svg")});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(read_design_file(scratch("best") + "/aerospace-fuel-pump-pareto-1.json").ok());
  EXPECT_NE(contents(scratch("front.csv")).find("eta_total_checked"), std::string::npos);
  EXPECT_EQ(gerotor({"optimize", "--vary", "H=5:10mm"}).exit_code, 2);
  const CliRun infeasible = gerotor({"optimize", "--vary", "e=0.8:1.8mm", "--max-od", "20", "--population", "8", "--generations", "1"});
  EXPECT_EQ(infeasible.exit_code, 2) << "nothing feasible is a failure a script notices";
  EXPECT_NE(infeasible.err.find("outer diameter above 20 mm"), std::string::npos) << infeasible.err;
  EXPECT_EQ(gerotor({"optimize", "--vary", "e=1:2mm", "--resolution", "coarse"}).exit_code, 2);
  EXPECT_EQ(gerotor({"merge", std::string(GEROTOR_EXAMPLES_DIR) + "/automotive-lube-pump.json"}).exit_code, 2);
  EXPECT_EQ(gerotor({"merge", scratch("does-not-exist.json")}).exit_code, 1);
}

TEST(ExplorationCli, CtrlCStopsAStudyWhichReportsWhatItReachedAndExits130) {
  std::thread interrupter([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    std::raise(SIGINT);
  });
  const CliRun r = gerotor({"tolerance", "--samples", "20000", "--no-corners", "--json", scratch("cancelled.json")});
  interrupter.join();
  EXPECT_EQ(r.exit_code, cli::exit_cancelled) << r.err;
  EXPECT_NE(r.out.find("not evaluated: cancelled"), std::string::npos) << r.out;
  EXPECT_NE(contents(scratch("cancelled.json")).find("\"not_evaluated_samples\""), std::string::npos);
  EXPECT_EQ(std::signal(SIGINT, SIG_DFL), SIG_DFL) << "the default handler is back";
}


// ---- issue 11.1: a shared geometry must not refuse a valid design with a small R2 ----

/// The aerospace example scaled down to R2 = 0.4 mm (valid: the clearances scaled into their range).
Design small_design() {
  Design d = example_design("aerospace-fuel-pump.json");
  const double s = 0.4 / 15.0;
  RotorGeometry& g = d.geometry;
  for (double* v : {&g.lobe_centre_radius_m, &g.eccentricity_m, &g.lobe_radius_m, &g.root_radius_m, &g.width_m, &g.bore_diameter_m,
                    &g.outer_diameter_m}) {
    *v *= s;
  }
  g.profile_clearance_m = 2 * units::um;
  g.axial_clearance_m = 2 * units::um;
  g.outer_diameter_clearance_m = 0;
  d.name = "Small pump";
  d.tolerances = {{"jc", ToleranceDistribution::uniform, 1 * units::um}, {"speed", ToleranceDistribution::normal, 100 * units::rpm}};
  return d;
}

/// A design file in the scratch folder.
std::string design_file(const std::string& name, const Design& d) {
  const std::string path = scratch(name);
  write_design_file(path, d);
  return path;
}

TEST(Study, SharedGeometryAcceptsAValidDesignWithASmallR2) {
  const Design d = small_design();
  ASSERT_LT(d.geometry.lobe_centre_radius_m, 0.5 * units::mm);
  ASSERT_TRUE(validate(d).empty()) << format_diagnostics(validate(d));
  ASSERT_TRUE(analyze_pump(d).ok()) << "the design is valid for 'gerotor check'";
  const auto speed = evaluate_variants(d, {"speed"}, {1000 * units::rpm}, StudyOptions{});
  ASSERT_TRUE(speed.ok()) << format_diagnostics(speed.diagnostics());
  EXPECT_TRUE(speed->front().valid()) << speed->front().message;
  const auto sweep = run_sweep(d, {parse_sweep_axis("jc=1,2,4um").value()}, {});
  ASSERT_TRUE(sweep.ok()) << format_diagnostics(sweep.diagnostics());
  for (const auto& p : sweep->points) EXPECT_TRUE(p.valid()) << p.rule() << ": " << p.message;
  // The shared geometry gives the same metrics as a full analysis of the design.
  const auto full = analyze_pump(d).value();
  const auto nominal = evaluate_variants(d, {}, {}, StudyOptions{}).value().front();
  ASSERT_TRUE(nominal.valid()) << nominal.message;
  EXPECT_NEAR(nominal.metrics[metric("eta_vol")], full.volumetric.headline_breakdown().volumetric_efficiency, 1e-12);
  ToleranceOptions options;
  options.samples = 20;
  const auto run = run_tolerance_study(d, options);
  ASSERT_TRUE(run.ok()) << format_diagnostics(run.diagnostics());
  EXPECT_EQ(summarise_tolerance_run(*run).value().valid_samples, 20u);
}

// ---- issue 11.2: after a cancel, say what was not done ----

TEST(Tolerance, CornersCutShortByACancelAreNotClaimed) {
  const Design d = example_design("aerospace-fuel-pump.json");
  ToleranceOptions options;
  options.samples = 6;
  options.exploration_resolution = true;
  ToleranceRun run = run_tolerance_study(d, options).value();
  ASSERT_FALSE(run.corners.empty());
  // As a Ctrl-C leaves it: the samples done, the corners (evaluated last) only partly.
  for (std::size_t i = run.corners.size() / 2; i < run.corners.size(); ++i) run.corners[i].evaluation = Evaluation::left_by_cancel();
  run.cancelled = true;
  const auto summary = summarise_tolerance_run(run).value();
  const std::string report = tolerance_report(run, summary);
  EXPECT_EQ(report.find("combinations of -t/+t evaluated"), std::string::npos) << report;
  EXPECT_NE(report.find("Corners: not evaluated (cancelled"), std::string::npos) << report;
  const auto json = nlohmann::json::parse(tolerance_summary_json(run, summary));
  EXPECT_EQ(json["corners"], "not evaluated (cancelled)");
  for (const auto& m : json["metrics"]) EXPECT_FALSE(m.contains("worst_corner")) << m["name"];
  // Not cut short: the corners are counted and the worst one named.
  const ToleranceRun whole = run_tolerance_study(d, options).value();
  const auto complete = nlohmann::json::parse(tolerance_summary_json(whole, summarise_tolerance_run(whole).value()));
  EXPECT_EQ(complete["corners"], 1u << d.tolerances.size());
  EXPECT_TRUE(complete["metrics"][0].contains("worst_corner"));
}

TEST(Optimization, AFrontNotReCheckedAfterACancelIsNotReportedAsChecked) {
  const Design base = example_design("aerospace-fuel-pump.json");
  OptimizationSettings s = small_settings();
  OptimizationRun run = run_optimization(base, s).value();
  run.cancelled = true;
  const std::atomic<bool> cancelled{true};  // Ctrl-C was pressed: the re-check cannot run
  StudyOptions study;
  study.cancel = &cancelled;
  const ParetoResult pareto = pareto_designs(base, run, 3, study).value();
  ASSERT_FALSE(pareto.front.empty());
  const std::string report = optimization_report(run, pareto);
  EXPECT_EQ(report.find("Checked at the design's resolution"), std::string::npos) << report;
  EXPECT_NE(report.find("not re-checked"), std::string::npos) << report;
  const ParetoResult checked = pareto_designs(base, run, 3).value();
  EXPECT_NE(optimization_report(run, checked).find("Checked at the design's resolution"), std::string::npos);
}


// ---- issue 11.1 (CLI) ----

TEST(ExplorationCli, StudiesOverOperatingValuesAcceptEveryDesignThatCheckAccepts) {
  const std::string small = design_file("small.json", small_design());
  ASSERT_EQ(gerotor({"check", small}).exit_code, 0) << gerotor({"check", small}).err;
  const CliRun sweep = gerotor({"sweep", small, "--vary", "speed=1000,2000rpm"});
  EXPECT_EQ(sweep.exit_code, 0) << sweep.err;
  EXPECT_NE(sweep.out.find("2 valid"), std::string::npos) << sweep.out;
  const CliRun map = gerotor({"map", small, "--vary", "speed=1000,2000rpm", "--vary", "jc=1,2um"});
  EXPECT_EQ(map.exit_code, 0) << map.err;
  EXPECT_NE(map.out.find("4 valid"), std::string::npos) << map.out;
  const CliRun tolerance = gerotor({"tolerance", small, "--samples", "10"});
  EXPECT_EQ(tolerance.exit_code, 0) << tolerance.err;
  EXPECT_NE(tolerance.out.find("Valid samples: 10 of 10"), std::string::npos) << tolerance.out;
}

// ---- issue 11.2 (CLI) ----

TEST(ExplorationCli, MergingACancelledShardIsReportedAsPartialAndExits130) {
  const std::string a = scratch("tc0.json"), b = scratch("tc1.json");
  ASSERT_EQ(gerotor({"tolerance", "--samples", "6", "--fast", "--shard", "0/2", "--run", a}).exit_code, 0);
  ASSERT_EQ(gerotor({"tolerance", "--samples", "6", "--fast", "--shard", "1/2", "--run", b}).exit_code, 0);
  // Shard 1 as a Ctrl-C leaves it: its last sample not evaluated, the file marked cancelled.
  auto shard = nlohmann::json::parse(contents(b));
  shard["cancelled"] = true;
  auto& last = shard["samples"].back();
  last["valid"] = false;
  last.erase("metrics");
  last["rules"] = {"not_evaluated"};
  last["message"] = "";
  std::ofstream(b) << shard.dump(1);
  const CliRun merged = gerotor({"merge", a, b, "--json", scratch("tc.json")});
  EXPECT_EQ(merged.exit_code, cli::exit_cancelled) << merged.out << merged.err;
  EXPECT_NE(merged.err.find("partial"), std::string::npos) << merged.err;
  EXPECT_NE(merged.err.find(b), std::string::npos) << "names the cancelled shard: " << merged.err;
  // Maps and sweeps too.
  const std::vector<std::string> grid = {"--vary", "jp=10,20um", "--vary", "jc=10,20um"};
  auto map = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {"map"};
    args.insert(args.end(), grid.begin(), grid.end());
    args.insert(args.end(), extra.begin(), extra.end());
    return gerotor(args);
  };
  ASSERT_EQ(map({"--shard", "0/2", "--json", scratch("mc0.json")}).exit_code, 0);
  ASSERT_EQ(map({"--shard", "1/2", "--json", scratch("mc1.json")}).exit_code, 0);
  auto points = nlohmann::json::parse(contents(scratch("mc1.json")));
  points["cancelled"] = true;
  points["points"].back() = {{"axis_values", points["points"].back()["axis_values"]}, {"valid", false}, {"rule", "not_evaluated"},
                             {"rules", {"not_evaluated"}}, {"message", ""}};
  std::ofstream(scratch("mc1.json")) << points.dump(1);
  const CliRun merged_map = gerotor({"merge", scratch("mc0.json"), scratch("mc1.json")});
  EXPECT_EQ(merged_map.exit_code, cli::exit_cancelled) << merged_map.out << merged_map.err;
  EXPECT_NE(merged_map.err.find("partial"), std::string::npos) << merged_map.err;
  // Complete shards still merge with 0.
  ASSERT_EQ(map({"--shard", "1/2", "--json", scratch("mc1.json")}).exit_code, 0);
  EXPECT_EQ(gerotor({"merge", scratch("mc0.json"), scratch("mc1.json")}).exit_code, 0);
}

TEST(ExplorationCli, CtrlCDuringAnOptimisationSaysTheFrontWasNotReChecked) {
  std::thread interrupter([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    std::raise(SIGINT);
  });
  const CliRun r = gerotor({"optimize", "--vary", "e=0.9:1.5mm", "--vary", "S=2.5:5mm", "--population", "12", "--generations", "100000",
                            "--threads", "1"});
  interrupter.join();
  EXPECT_EQ(r.exit_code, cli::exit_cancelled) << r.err;
  EXPECT_EQ(r.out.find("Checked at the design's resolution"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("not re-checked"), std::string::npos) << r.out;
}

// ---- issue 11.3: no valid sample, empty shards ----

TEST(ExplorationCli, ToleranceStudyWithNoValidSampleSaysWhyAndExits2) {
  Design d = example_design("aerospace-fuel-pump.json");
  d.tolerances = {{"jc", ToleranceDistribution::uniform, 10000 * units::um}};  // far beyond jc's range on either side
  const std::size_t samples = 5;
  std::uint64_t seed = 1;
  auto all_invalid = [&](std::uint64_t s) {
    for (std::size_t i = 0; i < samples; ++i) {
      const double jc = d.geometry.axial_clearance_m + tolerance_deviations(d.tolerances, s, i)[0];
      if (jc >= min_film_clearance_m && jc <= max_clearance_fraction_of_R2 * d.geometry.lobe_centre_radius_m) return false;
    }
    return true;
  };
  while (!all_invalid(seed)) ++seed;
  const std::string path = design_file("wide-jc.json", d);
  const std::string json = scratch("no-valid.json");
  std::filesystem::remove(json);
  const CliRun r = gerotor({"tolerance", path, "--samples", std::to_string(samples), "--seed", std::to_string(seed), "--json", json});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("no valid sample"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("clearance_range"), std::string::npos) << "names the rule: " << r.err;
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(json)) << "nothing written for a failed study";
}

TEST(ExplorationCli, AnEmptyShardIsRefused) {
  const std::string run_file = scratch("empty-shard.json");
  std::filesystem::remove(run_file);
  const CliRun r = gerotor({"tolerance", "--samples", "1", "--fast", "--shard", "1/2", "--run", run_file});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("no sample"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("18446744073709551615"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(run_file));
  const CliRun map = gerotor({"map", "--vary", "jp=10,20um", "--vary", "jc=10,20um", "--shard", "0/8", "--json", scratch("empty-map.json")});
  EXPECT_EQ(map.exit_code, 2) << map.out << map.err;
  EXPECT_NE(map.err.find("no point"), std::string::npos) << map.err;
}

// ---- issue 11.4: an output written goes with a success code ----

TEST(ExplorationCli, AMapShardWithSvgIsRefusedBeforeAnythingIsWritten) {
  const std::string csv = scratch("shard-svg.csv");
  std::filesystem::remove(csv);
  const CliRun r = gerotor({"map", "--vary", "jp=10,20um", "--vary", "jc=10,20um", "--shard", "0/2", "--csv", csv, "--svg", scratch("shard.svg")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(csv)) << "an exit code 2 with a file written";
}

TEST(ExplorationCli, MapsAndSweepsWithNoValidPointWriteTheirOutputsSayItAndExit0) {
  const std::string map_svg = scratch("all-invalid-map.svg"), sweep_csv = scratch("all-invalid-sweep.csv");
  const CliRun map = gerotor({"map", "--vary", "jp=400,500um", "--vary", "jc=10,20um", "--svg", map_svg});
  EXPECT_EQ(map.exit_code, 0) << map.err;
  EXPECT_NE(map.out.find("no valid point"), std::string::npos) << map.out;
  EXPECT_NE(map.out.find("clearance_range"), std::string::npos) << map.out;
  EXPECT_EQ(contents(map_svg).find("nan"), std::string::npos);
  const CliRun sweep = gerotor({"sweep", "--vary", "jp=400,500um", "--csv", sweep_csv});
  EXPECT_EQ(sweep.exit_code, 0) << sweep.err;
  EXPECT_NE(sweep.out.find("no valid point"), std::string::npos) << sweep.out;
  EXPECT_NE(sweep.out.find("clearance_range"), std::string::npos) << sweep.out;
  EXPECT_TRUE(std::filesystem::exists(sweep_csv));
}

// ---- issue 11.5: safe, bounded file names for --out-dir ----

TEST(ExplorationCli, OutDirFileNamesAreSafeAndBoundedForAnyDesignName) {
  const std::string dir = scratch("long-names");
  std::filesystem::remove_all(dir);
  std::string prefix;
  while (prefix.size() < 1000) prefix += "Pump/..\n\xc3\xa9t\xc3\xa9 ";  // '/', '..', a newline, non-ASCII (UTF-8 "été")
  std::vector<std::vector<std::string>> written(2);
  for (std::size_t k = 0; k < 2; ++k) {
    Design d = example_design("aerospace-fuel-pump.json");
    d.name = prefix.substr(0, 999) + (k == 0 ? "A" : "B");
    ASSERT_EQ(d.name.size(), 1000u);
    const std::string path = design_file("long-name-" + std::to_string(k) + ".json", d);
    const CliRun r = gerotor({"optimize", path, "--vary", "e=0.9:1.5mm", "--vary", "S=2.5:5mm", "--population", "12", "--generations", "3",
                              "--best", "2", "--out-dir", dir});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("wrote ", 0) == 0) written[k].push_back(line.substr(6));
    }
    ASSERT_FALSE(written[k].empty()) << r.out;
  }
  for (const auto& path : written[0]) {
    EXPECT_EQ(std::find(written[1].begin(), written[1].end(), path), written[1].end()) << "two names that differ only at the end share " << path;
  }
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    EXPECT_TRUE(entry.is_regular_file()) << "nothing but files, no folder made from a '/': " << entry.path();
    EXPECT_EQ(entry.path().parent_path(), std::filesystem::path(dir));
    const std::string name = entry.path().filename().string();
    EXPECT_LE(name.size(), 255u) << name;
    EXPECT_EQ(name.find_first_of("/\n"), std::string::npos) << name;
    EXPECT_TRUE(std::all_of(name.begin(), name.end(), [](char c) { return static_cast<unsigned char>(c) < 0x80; })) << name;
    EXPECT_NE(name.front(), '.') << name;
    EXPECT_TRUE(read_design_file(entry.path()).ok()) << name;
    ++files;
  }
  EXPECT_EQ(files, written[0].size() + written[1].size());
}

// ---- issue 11.6: seeds out of range ----

TEST(ExplorationCli, SeedsOutOfRangeAreRefusedNamingTheRange) {
  for (const char* command : {"tolerance", "optimize"}) {
    for (const char* seed : {"1e30", "-1", "99999999999999999999", "18446744073709551616", "1.5", "", "0x10", " 7"}) {
      std::vector<std::string> args = {command, "--seed", seed};
      if (std::string(command) == "optimize") args.insert(args.end(), {"--vary", "e=0.9:1.5mm"});
      const CliRun r = gerotor(args);
      EXPECT_EQ(r.exit_code, 2) << command << " --seed '" << seed << "'";
      EXPECT_NE(r.err.find("--seed"), std::string::npos) << r.err;
      EXPECT_NE(r.err.find("18446744073709551615"), std::string::npos) << "names the allowed range: " << r.err;
    }
  }
  const std::string json = scratch("largest-seed.json");
  const CliRun largest = gerotor({"tolerance", "--samples", "2", "--fast", "--no-corners", "--seed", "18446744073709551615", "--json", json});
  ASSERT_EQ(largest.exit_code, 0) << largest.err;
  EXPECT_EQ(nlohmann::json::parse(contents(json))["seed"].get<std::uint64_t>(), 18446744073709551615ULL);
}

// ---- issue 11.7 and the labels of argument errors ----

TEST(ExplorationCli, EveryStudyCommandValidatesThreadsAlike) {
  const std::vector<std::vector<std::string>> commands = {{"sweep", "--vary", "jp=10,20um"},
                                                          {"map", "--vary", "jp=10,20um", "--vary", "jc=10,20um"},
                                                          {"tolerance", "--samples", "2", "--fast", "--no-corners"},
                                                          {"optimize", "--vary", "e=0.9:1.5mm", "--vary", "S=2.5:5mm", "--population", "12", "--generations", "1"}};
  for (const char* threads : {"-1", "100000", "257", "two"}) {
    std::string first_message;
    for (auto args : commands) {
      args.insert(args.end(), {"--threads", threads});
      const CliRun r = gerotor(args);
      EXPECT_EQ(r.exit_code, 2) << args.front() << " --threads " << threads;
      EXPECT_NE(r.err.find("error: argument: --threads"), std::string::npos) << r.err;
      if (first_message.empty()) first_message = r.err;
      EXPECT_EQ(r.err, first_message) << "one message for every command";
    }
  }
  for (auto args : commands) {
    args.insert(args.end(), {"--threads", "2"});
    EXPECT_EQ(gerotor(args).exit_code, 0) << args.front();
  }
}

TEST(ExplorationCli, ArgumentErrorsAreLabelledAsSuch) {
  const CliRun twice = gerotor({"sweep", "--vary", "jp=10,20um", "--vary", "jp=30um"});
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_EQ(twice.err.find("invalid design"), std::string::npos) << twice.err;
  EXPECT_EQ(twice.err.rfind("error: argument: ", 0), 0u) << twice.err;
  const CliRun map_twice = gerotor({"map", "--vary", "jp=10,20um", "--vary", "jp=30um"});
  EXPECT_EQ(map_twice.exit_code, 2);
  EXPECT_EQ(map_twice.err.rfind("error: argument: ", 0), 0u) << map_twice.err;
  const CliRun shard = gerotor({"tolerance", "--shard", "3/2", "--run", scratch("x.json")});
  EXPECT_EQ(shard.exit_code, 2);
  EXPECT_EQ(shard.err.rfind("error: argument: ", 0), 0u) << shard.err;
}

// ---- issue 11.8: an empty path is an argument error ----

TEST(ExplorationCli, AnExplicitlyEmptyPathIsAnArgumentError) {
  const std::string shard0 = scratch("ep0.json"), shard1 = scratch("ep1.json");
  ASSERT_EQ(gerotor({"map", "--vary", "jp=10,20um", "--vary", "jc=10um", "--shard", "0/2", "--json", shard0}).exit_code, 0);
  ASSERT_EQ(gerotor({"map", "--vary", "jp=10,20um", "--vary", "jc=10um", "--shard", "1/2", "--json", shard1}).exit_code, 0);
  const std::vector<std::vector<std::string>> cases = {
      {"sweep", "--vary", "jp=10,20um", "--csv", ""},
      {"sweep", "--vary", "jp=10,20um", "--json", ""},
      {"sweep", "--vary", "jp=10,20um", "--svg", ""},
      {"map", "", "--vary", "jp=10,20um", "--vary", "jc=10um"},
      {"map", "--vary", "jp=10,20um", "--vary", "jc=10um", "--csv", ""},
      {"map", "--vary", "jp=10,20um", "--vary", "jc=10um", "--json", ""},
      {"tolerance", "--samples", "2", "--fast", "--svg", ""},
      {"tolerance", "--samples", "2", "--fast", "--run", ""},
      {"tolerance", "", "--samples", "2"},
      {"optimize", "--vary", "e=0.9:1.5mm", "--vary", "S=2.5:5mm", "--population", "12", "--generations", "1", "--out-dir", ""},
      {"optimize", "--vary", "e=0.9:1.5mm", "--vary", "S=2.5:5mm", "--population", "12", "--generations", "1", "--csv", ""},
      {"merge", shard0, shard1, "--csv", ""},
      {"merge", shard0, "", shard1},
  };
  for (const auto& args : cases) {
    const CliRun r = gerotor(args);
    std::string line;
    for (const auto& a : args) line += "'" + a + "' ";
    EXPECT_EQ(r.exit_code, 2) << line;
    EXPECT_NE(r.err.find("error: argument: "), std::string::npos) << line << ": " << r.err;
    EXPECT_NE(r.err.find("empty"), std::string::npos) << line << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << line << ": " << r.out;
  }
}

// ---- issue 11.9: no output may overwrite an input or another output ----

TEST(ExplorationCli, OutputsThatClashWithAnInputOrEachOtherAreRefusedBeforeAnythingIsWritten) {
  const std::string design = design_file("clash-design.json", example_design("aerospace-fuel-pump.json"));
  const std::string original = contents(design);
  const std::string dot_design = (std::filesystem::path(design).parent_path() / "." / "clash-design.json").string();
  const std::string out = scratch("clash-out.csv"), other = scratch("clash-other.svg");
  std::filesystem::remove(out);
  std::filesystem::remove(other);
  const std::vector<std::vector<std::string>> cases = {
      {"sweep", design, "--vary", "jp=10,20um", "--csv", dot_design},
      {"sweep", design, "--vary", "jp=10,20um", "--csv", out, "--json", out, "--svg", other},
      {"map", design, "--vary", "jp=10,20um", "--vary", "jc=10um", "--json", design},
      {"map", "--vary", "jp=10,20um", "--vary", "jc=10um", "--csv", out, "--svg", other, "--json", other},
      {"tolerance", design, "--samples", "2", "--fast", "--run", design},
      {"tolerance", "--samples", "2", "--fast", "--json", out, "--csv", out},
      {"optimize", design, "--vary", "e=0.9:1.5mm", "--vary", "S=2.5:5mm", "--population", "12", "--generations", "1", "--svg", design},
      {"optimize", "--vary", "e=0.9:1.5mm", "--vary", "S=2.5:5mm", "--population", "12", "--generations", "1", "--csv", out, "--run", out},
  };
  for (const auto& args : cases) {
    const CliRun r = gerotor(args);
    std::string line;
    for (const auto& a : args) line += a + " ";
    EXPECT_EQ(r.exit_code, 2) << line;
    EXPECT_NE(r.err.find("error: argument: "), std::string::npos) << line << ": " << r.err;
    EXPECT_EQ(contents(design), original) << line;
    EXPECT_FALSE(std::filesystem::exists(out)) << line;
    EXPECT_FALSE(std::filesystem::exists(other)) << line;
  }
  // --out-dir: every design file it would write is checked, against the input and the other outputs.
  const std::string dir = scratch("clash-dir");
  std::filesystem::create_directories(dir);
  Design named = example_design("aerospace-fuel-pump.json");
  const std::string in_dir = design_file("clash-dir/aerospace-fuel-pump-pareto-1.json", named);
  const std::string in_dir_text = contents(in_dir);
  const CliRun into_input = gerotor({"optimize", in_dir, "--vary", "e=0.9:1.5mm", "--vary", "S=2.5:5mm", "--population", "12",
                                     "--generations", "2", "--out-dir", dir});
  EXPECT_EQ(into_input.exit_code, 2) << into_input.err;
  EXPECT_EQ(contents(in_dir), in_dir_text);
  const CliRun onto_csv = gerotor({"optimize", "--vary", "e=0.9:1.5mm", "--vary", "S=2.5:5mm", "--population", "12", "--generations", "2",
                                   "--out-dir", dir, "--csv", dir + "/aerospace-fuel-pump-pareto-2.json"});
  EXPECT_EQ(onto_csv.exit_code, 2) << onto_csv.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/aerospace-fuel-pump-pareto-2.json"));
  // merge: no output onto a shard, none onto another.
  const std::string s0 = scratch("cs0.json"), s1 = scratch("cs1.json");
  ASSERT_EQ(gerotor({"tolerance", "--samples", "4", "--fast", "--shard", "0/2", "--run", s0}).exit_code, 0);
  ASSERT_EQ(gerotor({"tolerance", "--samples", "4", "--fast", "--shard", "1/2", "--run", s1}).exit_code, 0);
  const std::string shard_text = contents(s1);
  EXPECT_EQ(gerotor({"merge", s0, s1, "--json", s1}).exit_code, 2);
  EXPECT_EQ(contents(s1), shard_text);
  EXPECT_EQ(gerotor({"merge", s0, s1, "--json", out, "--svg", out}).exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(out));
  // Distinct outputs still work, and a device may take several.
  EXPECT_EQ(gerotor({"merge", s0, s1, "--json", out, "--svg", "/dev/null", "--csv", "/dev/null"}).exit_code, 0);
}


// ---- issue 12: named metrics, states and rules ----

TEST(Rules, EveryRuleNameIsUniqueAndSnakeCase) {
  // Every rule:: constant of the core's public headers (the CAD rules are in gerotor_cad's header and
  // its tests). A new rule belongs here too.
  const std::vector<std::string> names = {
      rule::finite_numbers, rule::tooth_count, rule::positive_size, rule::size_range, rule::arc_centre_path_loop,
      rule::inner_undercut, rule::outer_arcs_overlap, rule::root_circle_range, rule::bore_inside_inner_root,
      rule::outer_rotor_wall, rule::clearance_range, rule::operating_point, rule::resolution, rule::outer_profile,
      rule::leakage_settings, rule::keyway, rule::tolerances,                                             // validation.hpp
      rule::import_too_large, rule::import_syntax, rule::import_empty, rule::import_bad_cell, rule::import_ragged_row,
      rule::import_duplicate_column, rule::import_unknown_column, rule::import_unit_factor, rule::import_model_curve,  // data_import.hpp
      rule::file_syntax, rule::file_format, rule::file_version, rule::unknown_key, rule::missing_key, rule::wrong_type,
      rule::file_too_large, rule::duplicate_key,                                                          // design_io.hpp
      rule::port_geometry, rule::ports_overlap, rule::port_cross_connection,                              // ports.hpp
      rule::internal_error,                                                                               // result.hpp
      rule::shard, rule::study_parameter, rule::merge, rule::invalid, rule::not_evaluated,                // study.hpp
      rule::sweep_axis, rule::sweep_metric, rule::sweep_file,                                             // sweep.hpp
      rule::tolerance_samples, rule::tolerance_file,                                                      // tolerance.hpp
      rule::optimization_variable, rule::optimization_target, rule::optimization_settings, rule::optimization_file,  // optimize.hpp
  };
  std::vector<std::string> sorted = names;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "two rules share a name";
  for (const auto& name : names) {
    bool snake = !name.empty() && name.front() >= 'a' && name.front() <= 'z' && name.back() != '_';
    for (std::size_t i = 0; i < name.size(); ++i) {
      const char c = name[i];
      snake = snake && ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || (c == '_' && name[i - 1] != '_'));
    }
    EXPECT_TRUE(snake) << "'" << name << "' is not snake_case";
  }
}

TEST(Rules, StudyFailuresCarryTheirRuleAndTheLinesNameIt) {
  auto rule_of = [](const Diagnostics& d) { return d.empty() ? std::string() : d.front().rule; };
  auto names = [](const Diagnostics& d, const char* rule_name) {
    return format_diagnostics(d).rfind(std::string(rule_name) + ": ", 0) == 0;  // "rule: message"
  };
  const auto axis = parse_sweep_axis("jp=100:10:10um");
  EXPECT_EQ(rule_of(axis.diagnostics()), rule::sweep_axis);
  EXPECT_TRUE(names(axis.diagnostics(), rule::sweep_axis)) << format_diagnostics(axis.diagnostics());
  EXPECT_EQ(rule_of(parse_shard("3/2").diagnostics()), rule::shard);
  EXPECT_EQ(rule_of(parse_optimization_variable("jp=1:2um").diagnostics()), rule::optimization_variable);
  const auto file = sweep_from_json("{}");
  EXPECT_EQ(rule_of(file.diagnostics()), rule::sweep_file);
  EXPECT_TRUE(names(file.diagnostics(), rule::sweep_file)) << format_diagnostics(file.diagnostics());
  EXPECT_EQ(rule_of(tolerance_run_from_json("[]").diagnostics()), rule::tolerance_file);
  EXPECT_EQ(rule_of(optimization_run_from_json("not json").diagnostics()), rule::optimization_file);
  EXPECT_EQ(rule_of(merge_sweeps({}).diagnostics()), rule::merge);
  EXPECT_EQ(rule_of(merge_tolerance_runs({}).diagnostics()), rule::merge);
  EXPECT_EQ(rule_of(merge_optimization_runs({}).diagnostics()), rule::merge);
  const Design base = example_design("aerospace-fuel-pump.json");
  EXPECT_EQ(rule_of(evaluate_variants(base, {"no_such_parameter"}, {1.0}, StudyOptions{}).diagnostics()), rule::study_parameter);
  SweepAxis jp = parse_sweep_axis("jp=10,20um").value();
  const SweepResult sweep = run_sweep(base, {jp}, SweepOptions{}).value();
  EXPECT_EQ(rule_of(sweep_to_svg(sweep, "no_such_metric", "t").diagnostics()), rule::sweep_metric);
  ToleranceOptions too_many;
  too_many.samples = max_tolerance_samples + 1;
  EXPECT_EQ(rule_of(run_tolerance_study(base, too_many).diagnostics()), rule::tolerance_samples);
  // The CLI's lines name the rule: a merge with a shard missing.
  const std::string s0 = scratch("rule-s0.json");
  ASSERT_EQ(gerotor({"sweep", "--vary", "jp=10,20,30um", "--shard", "0/2", "--json", s0}).exit_code, 0);
  const CliRun merged = gerotor({"merge", s0});
  EXPECT_EQ(merged.exit_code, 2);
  EXPECT_NE(merged.err.find(std::string(": ") + rule::merge + ": "), std::string::npos) << merged.err;
}

TEST(Metrics, OneTableGivesTheValuesColumnsAndLabels) {
  const auto& table = study_metrics();
  ASSERT_FALSE(table.empty());
  for (std::size_t i = 0; i < table.size(); ++i) {
    EXPECT_EQ(find_study_metric(table[i].name), static_cast<int>(i));
    EXPECT_EQ(study_metric_index(table[i].name), i);
    ASSERT_NE(table[i].value, nullptr) << table[i].name;
  }
  EXPECT_EQ(find_study_metric("no_such_metric"), -1);
  EXPECT_THROW((void)study_metric_index("no_such_metric"), std::logic_error);
  // The accessors read the analysis: the same numbers as the pump's own results.
  const Design d = example_design("aerospace-fuel-pump.json");
  const auto pump = analyze_pump(d).value();
  const auto values = study_metric_values({pump.volumetric, pump.mechanical, pump.geometry.summary.displacement_m3_per_rev,
                                           pump.geometry.summary.flow_irregularity});
  ASSERT_EQ(values.size(), table.size());
  EXPECT_EQ(values[metric("eta_total")], pump.mechanical.total_efficiency);
  EXPECT_EQ(values[metric("displacement")], pump.geometry.summary.displacement_m3_per_rev / units::cm3);
  EXPECT_EQ(values[metric("real_flow")], pump.volumetric.headline_breakdown().real_flow_m3_s / units::litre_per_min);
  const Evaluation e = evaluate_variants(d, {}, {}, StudyOptions{}).value().front();
  EXPECT_EQ(e.metrics, values) << "a study evaluates the table";
  EXPECT_EQ(e.metric("eta_total"), pump.mechanical.total_efficiency);
  // Column names and labels follow from name and unit (what the CSV, JSON and SVG use).
  const StudyMetric& flow = table[metric("real_flow")];
  const StudyMetric& eta = table[metric("eta_vol")];
  const StudyMetric& disp = table[metric("displacement")];
  EXPECT_EQ(study_metric_column(flow), "real_flow_L_min");
  EXPECT_EQ(study_metric_column(eta), "eta_vol");
  EXPECT_EQ(study_metric_column(disp), "displacement_cm3_per_rev");
  EXPECT_EQ(study_metric_label(flow), "real_flow [L/min]");
  EXPECT_EQ(study_metric_label(eta), "eta_vol");
  std::string header = "jp_um,valid";
  for (const auto& m : table) header += "," + study_metric_column(m);
  const SweepResult sweep = run_sweep(d, {parse_sweep_axis("jp=10,20um").value()}, SweepOptions{}).value();
  EXPECT_EQ(sweep_to_csv(sweep).substr(0, sweep_to_csv(sweep).find('\n')), header + ",rule");
}

TEST(States, EachVariantHasAStateAndTheFilesKeepTheirWords) {
  const Design d = example_design("aerospace-fuel-pump.json");
  // Valid, invalid (jc far too large), and cancelled (a cancel before the start leaves all three).
  const std::vector<double> jc = {20e-6, 5e-3};
  const auto evaluated = evaluate_variants(d, {"jc"}, jc, StudyOptions{}).value();
  EXPECT_EQ(evaluated[0].state, EvaluationState::valid);
  EXPECT_EQ(evaluated[0].rule(), "");
  EXPECT_EQ(evaluated[1].state, EvaluationState::invalid);
  EXPECT_EQ(evaluated[1].rule(), rule::clearance_range);
  EXPECT_TRUE(std::isnan(evaluated[1].metric("eta_vol")));
  const std::atomic<bool> stop{true};
  StudyOptions cancelled;
  cancelled.cancel = &stop;
  const auto left = evaluate_variants(d, {"jc"}, jc, cancelled).value();
  for (const auto& e : left) {
    EXPECT_EQ(e.state, EvaluationState::cancelled);
    EXPECT_TRUE(e.rules.empty());
    EXPECT_EQ(e.rule(), rule::not_evaluated) << "the files' word for it";
  }
  EXPECT_EQ(Evaluation{}.state, EvaluationState::not_evaluated);
  EXPECT_STREQ(to_string(EvaluationState::cancelled), "cancelled");
  // A cancelled sweep point is written as today (rule and rules "not_evaluated") and read back cancelled.
  SweepOptions options;
  options.cancel = &stop;
  SweepResult sweep = run_sweep(d, {parse_sweep_axis("jc=10,20um").value()}, options).value();
  EXPECT_TRUE(sweep.cancelled);
  const std::string json = sweep_to_json(sweep);
  const auto point = nlohmann::json::parse(json)["points"][0];
  EXPECT_EQ(point["valid"], false);
  EXPECT_EQ(point["rule"], "not_evaluated");
  EXPECT_EQ(point["rules"], nlohmann::json::array({"not_evaluated"}));
  EXPECT_EQ(point["message"], "");
  EXPECT_NE(sweep_to_csv(sweep).find(",not_evaluated\n"), std::string::npos);
  const SweepResult read = sweep_from_json(json).value();
  EXPECT_EQ(read.points[0].state, EvaluationState::cancelled);
  auto points_of = [](const std::string& text) { return nlohmann::ordered_json::parse(text)["points"].dump(1); };
  EXPECT_EQ(points_of(sweep_to_json(read)), points_of(json)) << "the points read and written again, byte for byte";
  // An invalid point keeps its rules through the file; a rule that is not the first of its rules is refused.
  SweepResult invalid = run_sweep(d, {parse_sweep_axis("jc=20,5000um").value()}, SweepOptions{}).value();
  ASSERT_EQ(invalid.points[1].state, EvaluationState::invalid);
  const std::string invalid_json = sweep_to_json(invalid);
  EXPECT_EQ(points_of(sweep_to_json(sweep_from_json(invalid_json).value())), points_of(invalid_json));
  auto edited = nlohmann::json::parse(invalid_json);
  edited["points"][1]["rule"] = "inner_undercut";
  EXPECT_EQ(sweep_from_json(edited.dump()).diagnostics().front().rule, rule::sweep_file);
  // Tolerance run files alike: a cancelled sample reads back cancelled and is written as before.
  ToleranceOptions t;
  t.samples = 4;
  t.exploration_resolution = true;
  t.corners = false;
  ToleranceRun run = run_tolerance_study(d, t).value();
  run.samples.back().evaluation = Evaluation::left_by_cancel();
  run.cancelled = true;
  const std::string run_json = tolerance_run_to_json(run);
  EXPECT_NE(run_json.find("\"rules\": [\n    \"not_evaluated\"\n   ]"), std::string::npos) << run_json.substr(0, 2000);
  const ToleranceRun back = tolerance_run_from_json(run_json).value();
  EXPECT_EQ(back.samples.back().evaluation.state, EvaluationState::cancelled);
  EXPECT_EQ(tolerance_run_to_json(back), run_json);
  EXPECT_EQ(summarise_tolerance_run(back).value().not_evaluated, 1u);
}

TEST(Optimization, FeasibilityIsAValueAndTheRunFileKeepsItsNumber) {
  // Invalid designs are behind valid ones that are too large, however large: levels, not magnitudes.
  Candidate too_large, invalid, feasible;
  too_large.feasibility = Feasibility::too_large;
  too_large.violation_amount = 25;  // 26 times the largest diameter: once read as "invalid" (>= 10)
  invalid.feasibility = Feasibility::invalid;
  invalid.violation_amount = 1;
  EXPECT_TRUE(feasible.violation().feasible());
  EXPECT_FALSE(too_large.violation().feasible());
  EXPECT_TRUE(too_large.violation() < invalid.violation());
  Individual a, b;
  a.objectives = b.objectives = {0, 0};
  a.violation = too_large.violation();
  b.violation = invalid.violation();
  EXPECT_TRUE(constrained_dominates(a, b));
  EXPECT_FALSE(constrained_dominates(b, a));
  EXPECT_STREQ(to_string(Feasibility::too_large), "too_large");
  // A run: every member's state survives the run file, whose "violation" is 0, the excess, or 10 + rules.
  const Design base = example_design("aerospace-fuel-pump.json");
  OptimizationSettings s = small_settings();
  s.max_outer_diameter_m = 0.9 * base.geometry.outer_diameter_m;  // some too large
  const OptimizationRun run = run_optimization(base, s).value();
  const std::string json = optimization_run_to_json(run);
  const OptimizationRun back = optimization_run_from_json(json).value();
  ASSERT_EQ(back.population.size(), run.population.size());
  const auto file = nlohmann::json::parse(json);
  const auto too_large_members = std::count_if(run.population.begin(), run.population.end(),
                                               [](const Candidate& c) { return c.feasibility == Feasibility::too_large; });
  EXPECT_GT(too_large_members, 0) << "the test needs a design that is too large";
  for (std::size_t i = 0; i < run.population.size(); ++i) {
    const Candidate& c = run.population[i];
    EXPECT_EQ(back.population[i].feasibility, c.feasibility);
    EXPECT_EQ(back.population[i].violation_amount, c.violation_amount);
    const double written = file["population"][i]["violation"].get<double>();
    switch (c.feasibility) {
      case Feasibility::feasible: EXPECT_EQ(written, 0.0); break;
      case Feasibility::too_large:
        EXPECT_EQ(written, c.violation_amount);
        EXPECT_GT(written, 0.0);
        break;
      case Feasibility::invalid: EXPECT_EQ(written, 10.0 + c.violation_amount); break;
    }
  }
  EXPECT_EQ(optimization_run_to_json(back), json);
}

}  // namespace
}  // namespace gerotor
