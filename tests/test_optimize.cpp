// The design optimiser (core/src/optimize.cpp; NSGA-II itself is in test_nsga2.cpp): candidates that
// meet the target displacement, a feasible and deterministic front, islands that merge, run files
// and variables that are checked, feasibility as a value, and the command's behaviour on a cancel
// and with long design names.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "gerotor/geometric_analysis.hpp"
#include "gerotor/design_io.hpp"
#include "gerotor/optimize.hpp"
#include "gerotor/validation.hpp"
#include "study_test_support.hpp"

namespace gerotor {
namespace {

using testing::example_design;
using testing::metric;
using testing::CliRun;
using testing::gerotor;
using testing::scratch;
using testing::design_file;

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
  auto tampered = [&](const std::string& from, const std::string& to) { return optimization_run_from_json(testing::tampered(good, from, to)); };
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

// ---- issue 11.2: after a cancel, say what was not done ----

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

// ---- issue 11.2 (CLI) ----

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

// ---- issue 12: named metrics, states and rules ----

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
