// Sweeps: axis parsing with units, shared-geometry points equal full analyses, invalid points kept
// and named, thread count does not change results, outputs, shards that merge into the unsharded
// sweep and hostile shard files, and the CLI face.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <thread>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "gerotor/analyze.hpp"
#include "gerotor/design_io.hpp"
#include "gerotor/sweep.hpp"
#include "study_test_support.hpp"
#include "test_designs.hpp"

namespace gerotor {
namespace {

using testing::example_design;

TEST(SweepAxis, ParsesRangesListsAndUnits) {
  auto a = parse_sweep_axis("jp=10:100:10um").value();
  EXPECT_EQ(a.parameter, "jp");
  EXPECT_EQ(a.unit, "um");
  ASSERT_EQ(a.values.size(), 10U);
  EXPECT_DOUBLE_EQ(a.values.back(), 100);
  EXPECT_DOUBLE_EQ(a.unit_factor, units::um);
  a = parse_sweep_axis("jc=0.005,0.01,0.02mm").value();
  EXPECT_EQ(a.values.size(), 3U);
  EXPECT_DOUBLE_EQ(a.unit_factor, units::mm);
  a = parse_sweep_axis("speed=1000:3000:1000").value();  // default unit
  EXPECT_EQ(a.unit, "rpm");
  a = parse_sweep_axis("density=800,900kg_m3").value();
  EXPECT_EQ(a.values.size(), 2U);
  a = parse_sweep_axis("Z=5:9:1").value();
  EXPECT_EQ(a.values.size(), 5U);
  for (const char* bad : {"jp", "=1:2:1", "xyz=1:2:1", "jp=1:2:0um", "jp=5:1:1um", "jp=1:2:1bar", "jp=a,bum", "jp=1:2um", "Z=8.6"}) {
    EXPECT_FALSE(parse_sweep_axis(bad).ok()) << bad;
  }
  // A unit that ends like an accepted one ("rpm" ends in "m") is named as a unit problem.
  const auto wrong_unit = parse_sweep_axis("jp=10:100:10rpm");
  ASSERT_FALSE(wrong_unit.ok());
  EXPECT_NE(wrong_unit.diagnostics().front().message.find("unit"), std::string::npos);
  // Lists are sorted and deduplicated.
  EXPECT_EQ(parse_sweep_axis("jp=50,10,20,10um").value().values, (std::vector<double>{10, 20, 50}));
}

TEST(Sweep, AxisOrderDoesNotMatterAndConflictingAxesAreRefused) {
  const Design base = testing::example_design("aerospace-fuel-pump.json");
  const auto inlet = parse_sweep_axis("inlet_pressure=1,2bar").value(), dp = parse_sweep_axis("dp=3,5bar").value();
  const auto ab = run_sweep(base, {inlet, dp}, {}).value(), ba = run_sweep(base, {dp, inlet}, {}).value();
  // Same set of points in transposed order: (inlet i, dp j) ↔ (dp j, inlet i).
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < 2; ++j) EXPECT_EQ(ab.points[i * 2 + j].metrics, ba.points[j * 2 + i].metrics);
  }
  const auto jp = parse_sweep_axis("jp=10,20um").value();
  EXPECT_FALSE(run_sweep(base, {jp, jp}, {}).ok());
  EXPECT_FALSE(run_sweep(base, {parse_sweep_axis("outlet_pressure=5,6bar").value(), dp}, {}).ok());
}

TEST(Sweep, AnOutOfRangeBaseValueThatIsSweptDoesNotBlockTheSweep) {
  Design base = testing::example_design("aerospace-fuel-pump.json");
  base.geometry.profile_clearance_m = 500e-6;  // beyond clearance_range, but the sweep replaces it
  base.operating.speed_rad_s = 0;              // invalid, swept below
  const auto sweep = run_sweep(base, {parse_sweep_axis("jp=10:30:10um").value(), parse_sweep_axis("speed=1000,2000rpm").value()}, {});
  ASSERT_TRUE(sweep.ok()) << format_diagnostics(sweep.diagnostics());
  for (const auto& p : sweep->points) EXPECT_TRUE(p.valid()) << p.rule() << " " << p.message;
}

TEST(Sweep, LeakageSettingsAreValidatedPerPoint) {
  const Design base = testing::example_design("aerospace-fuel-pump.json");
  const auto sweep = run_sweep(base, {parse_sweep_axis("cc=0.61,50").value()}, {}).value();
  EXPECT_TRUE(sweep.points[0].valid());
  EXPECT_FALSE(sweep.points[1].valid());
  EXPECT_EQ(sweep.points[1].rule(), "leakage_settings");
}

TEST(Sweep, PerPointGeometryResultsDoNotDependOnTheThreadCount) {
  const Design base = testing::example_design("automotive-lube-pump.json");
  const auto e = parse_sweep_axis("e=2.0:3.0:0.25mm").value();
  SweepOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = run_sweep(base, {e}, one).value(), b = run_sweep(base, {e}, two).value();
  EXPECT_FALSE(a.shared_geometry);
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].valid(), b.points[i].valid());
    EXPECT_EQ(a.points[i].metrics, b.points[i].metrics);
  }
}

TEST(Sweep, SharedGeometryPointsEqualFullAnalyses) {
  const Design base = testing::example_design("automotive-lube-pump.json");
  const auto jp = parse_sweep_axis("jp=20,60um").value(), jc = parse_sweep_axis("jc=10,40um").value();
  const auto sweep = run_sweep(base, {jp, jc}, {}).value();
  EXPECT_TRUE(sweep.shared_geometry);
  ASSERT_EQ(sweep.points.size(), 4U);
  for (const auto& point : sweep.points) {
    Design d = base;
    d.geometry.profile_clearance_m = point.axis_values[0] * units::um;
    d.geometry.axial_clearance_m = point.axis_values[1] * units::um;
    const auto full = analyze(d).value();
    ASSERT_TRUE(point.valid());
    EXPECT_NEAR(point.metrics[0], full.volumetric().headline_breakdown().volumetric_efficiency, 1e-12);
    EXPECT_NEAR(point.metrics[2], full.volumetric().refined.volumetric_efficiency, 1e-12);
  }
}

TEST(Sweep, InvalidPointsAreKeptAndNamed) {
  const Design base = testing::example_design("aerospace-fuel-pump.json");
  // e beyond R2/Z makes the arc-centre path loop; a geometry axis: per-point analysis.
  const auto e = parse_sweep_axis("e=1.0,1.2,1.8mm").value();
  const auto sweep = run_sweep(base, {e}, {}).value();
  EXPECT_FALSE(sweep.shared_geometry);
  ASSERT_EQ(sweep.points.size(), 3U);
  EXPECT_TRUE(sweep.points[1].valid());
  EXPECT_FALSE(sweep.points[2].valid());
  EXPECT_EQ(sweep.points[2].rule(), "arc_centre_path_loop");
  // Clearances beyond the rule on a shared geometry: invalid too.
  const auto jp = parse_sweep_axis("jp=20,500um").value();
  const auto shared = run_sweep(base, {jp}, {}).value();
  EXPECT_TRUE(shared.points[0].valid());
  EXPECT_FALSE(shared.points[1].valid());
  EXPECT_EQ(shared.points[1].rule(), "clearance_range");
  EXPECT_NE(sweep_to_csv(shared).find(",clearance_range"), std::string::npos);
}

TEST(Sweep, ResultsDoNotDependOnTheThreadCount) {
  const Design base = testing::example_design("aerospace-fuel-pump.json");
  const auto jp = parse_sweep_axis("jp=10:100:5um").value(), jc = parse_sweep_axis("jc=5:50:5um").value();
  SweepOptions one, many;
  one.threads = 1;
  many.threads = 4;
  const auto a = run_sweep(base, {jp, jc}, one).value(), b = run_sweep(base, {jp, jc}, many).value();
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) EXPECT_EQ(a.points[i].metrics, b.points[i].metrics);
}

TEST(Sweep, EfficiencyFallsAlongBothClearanceAxes) {
  const Design base = testing::example_design("aerospace-fuel-pump.json");
  const auto sweep = run_sweep(base, {parse_sweep_axis("jp=10:90:20um").value(), parse_sweep_axis("jc=5:45:10um").value()}, {}).value();
  const std::size_t nx = 5;
  for (std::size_t iy = 0; iy < 5; ++iy) {
    for (std::size_t ix = 0; ix < nx; ++ix) {
      const double here = sweep.points[iy * nx + ix].metrics[0];
      if (ix + 1 < nx) {
        EXPECT_GT(here, sweep.points[iy * nx + ix + 1].metrics[0]);
      }
      if (iy + 1 < 5) {
        EXPECT_GT(here, sweep.points[(iy + 1) * nx + ix].metrics[0]);
      }
    }
  }
}

TEST(Sweep, CancelDuringARunStopsItAndMarksTheRest) {
  const Design base = testing::example_design("automotive-lube-pump.json");
  std::atomic<bool> cancel{false};
  SweepOptions options;
  options.cancel = &cancel;
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    cancel = true;
  });
  // A per-point geometry sweep long enough (≈ 2 ms a point) to be cut short.
  const auto sweep = run_sweep(base, {parse_sweep_axis("e=2.0:3.0:0.002mm").value()}, options).value();
  canceller.join();
  EXPECT_TRUE(sweep.cancelled);
  std::size_t evaluated = 0, not_evaluated = 0;
  for (const auto& p : sweep.points) {
    if (p.rule() == "not_evaluated") ++not_evaluated;
    else ++evaluated;
  }
  EXPECT_GT(evaluated, 0U);
  EXPECT_GT(not_evaluated, 0U);
}

TEST(Sweep, OutputsAreComplete) {
  const Design base = testing::example_design("aerospace-fuel-pump.json");
  const auto sweep = run_sweep(base, {parse_sweep_axis("jp=20,500um").value(), parse_sweep_axis("jc=10,20,30um").value()}, {}).value();
  const auto json = nlohmann::json::parse(sweep_to_json(sweep));
  EXPECT_EQ(json["points"].size(), 6U);
  EXPECT_EQ(json["points"][5]["valid"], false);
  const std::string svg = sweep_to_svg(sweep, "eta_vol", "test").value();
  EXPECT_NE(svg.find("invalid design"), std::string::npos);
  std::size_t cells = 0;
  for (std::size_t at = svg.find("<title>"); at != std::string::npos; at = svg.find("<title>", at + 1)) ++cells;
  EXPECT_EQ(cells, 6U);  // one cell per point
  // Uneven value lists: axis labels are the values themselves, never extrapolated ones.
  const auto uneven = run_sweep(base, {parse_sweep_axis("jp=10,20,50,150um").value(), parse_sweep_axis("jc=10,40um").value()}, {}).value();
  const std::string uneven_svg = sweep_to_svg(uneven, "eta_vol", "t").value();
  EXPECT_NE(uneven_svg.find(">150</text>"), std::string::npos);
  EXPECT_EQ(uneven_svg.find(">-"), std::string::npos);
  EXPECT_FALSE(sweep_to_svg(sweep, "no_such_metric", "x").ok());
  const std::string line = sweep_to_svg(run_sweep(base, {parse_sweep_axis("jc=10,20,30um").value()}, {}).value(), "real_flow", "t").value();
  EXPECT_NE(line.find("<path d=\"M"), std::string::npos);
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

TEST(Shards, HostileSweepFilesAreRefused) {
  const Design d = example_design("automotive-lube-pump.json");
  SweepOptions options;
  options.shard = {0, 2};
  const std::string good = sweep_to_json(run_sweep(d, {parse_sweep_axis("jp=10:40:10um").value()}, options).value());
  ASSERT_TRUE(sweep_from_json(good).ok());
  auto tampered = [&](const std::string& from, const std::string& to) { return sweep_from_json(testing::tampered(good, from, to)); };
  EXPECT_FALSE(tampered("\"total_points\": 4", "\"total_points\": 8").ok()) << "total not the grid's";
  EXPECT_FALSE(tampered("\"axis_values\": [\n    20.0", "\"axis_values\": [\n    30.0").ok()) << "a point off its grid position";
  EXPECT_FALSE(tampered("\"parameter\": \"jp\"", "\"parameter\": \"nonsense\"").ok());
  EXPECT_FALSE(tampered("\"count\": 2", "\"count\": 0").ok());
}

TEST(SweepCli, WritesFilesAndSummarises) {
  const auto dir = std::filesystem::temp_directory_path() / ("gerotor-sweep-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ostringstream out, err;
  const int code = cli::run({"gerotor", "sweep", "--vary", "jp=10:100:10um", "--vary", "jc=5:50:5um", "--metric", "eta_vol",
                             "--csv", (dir / "m.csv").string(), "--svg", (dir / "m.svg").string(), "--json", (dir / "m.json").string()},
                            out, err);
  EXPECT_EQ(code, 0) << err.str();
  EXPECT_NE(out.str().find("100 points, 100 valid"), std::string::npos) << out.str();
  EXPECT_TRUE(std::filesystem::exists(dir / "m.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "m.svg"));
  EXPECT_TRUE(std::filesystem::exists(dir / "m.json"));
  std::ostringstream out2, err2;
  EXPECT_EQ(cli::run({"gerotor", "sweep", "--vary", "jp=1:2:0um"}, out2, err2), 2);
  EXPECT_EQ(cli::run({"gerotor", "sweep", "--vary", "jp=10um", "--metric", "nope"}, out2, err2), 2);
  EXPECT_EQ(cli::run({"gerotor", "sweep"}, out2, err2), 2);  // --vary is required
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gerotor
