// Feasible-region maps (`gerotor map`, run_sweep over two axes and sweep_to_feasibility_svg in
// core/src/sweep.cpp): shards that merge into the same map, the bounding rules named, a shard that
// cannot draw, and maps with no valid point.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "study_test_support.hpp"

namespace gerotor {
namespace {

using testing::CliRun;
using testing::gerotor;
using testing::scratch;
using testing::contents;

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

}  // namespace
}  // namespace gerotor
