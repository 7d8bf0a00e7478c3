// Monte Carlo tolerance analysis (core/src/tolerance.cpp): the sampling and its distributions, the
// statistics, shards and threads that give the same study, run files that are refused when tampered
// with, tolerances in design files, corners cut short by a cancel, and the command's exit codes.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <thread>

#include <nlohmann/json.hpp>

#include "gerotor/design_io.hpp"
#include "gerotor/tolerance.hpp"
#include "gerotor/validation.hpp"
#include "study_test_support.hpp"

namespace gerotor {
namespace {

using testing::example_design;
using testing::metric;
using testing::CliRun;
using testing::gerotor;
using testing::scratch;
using testing::contents;
using testing::design_file;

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
  auto tampered = [&](const std::string& from, const std::string& to) { return tolerance_run_from_json(testing::tampered(good, from, to)); };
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

}  // namespace
}  // namespace gerotor
