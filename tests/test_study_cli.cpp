// What every study command (`gerotor sweep`, `map`, `tolerance`, `optimize`, `merge`) does alike:
// outputs written and bad input refused, designs that `check` accepts, partial merges of cancelled
// shards, seeds and thread counts, argument errors, empty paths and outputs that clash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gerotor/design_io.hpp"
#include "study_test_support.hpp"

namespace gerotor {
namespace {

using testing::example_design;
using testing::small_design;
using testing::CliRun;
using testing::gerotor;
using testing::scratch;
using testing::contents;
using testing::design_file;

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

}  // namespace
}  // namespace gerotor
