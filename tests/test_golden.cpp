// Golden files of what the CLI prints and writes for every shipped example: the report, the JSON,
// the per-angle and summary CSV, the per-chamber torque table. A change in any figure beyond rounding
// (1e-9 relative, 1e-9 absolute near zero) or in any word is a change in behaviour and must be
// explained. After an intended change, regenerate with
//   GEROTOR_REGENERATE_GOLDEN=1 build/release/tests/gerotor_tests --gtest_filter='*GoldenCli*'
// (the tests then write tests/golden/cli/ and skip) and review the diff before committing it.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "commands.hpp"
#include "gerotor/random.hpp"
#include "test_designs.hpp"

namespace gerotor {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

bool regenerating() {
  const char* flag = std::getenv("GEROTOR_REGENERATE_GOLDEN");
  return flag != nullptr && std::string(flag) == "1";
}

/// Splits text into number tokens and the text between them.
struct Token {
  bool number;
  std::string text;
};
std::vector<Token> tokens(const std::string& text) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < text.size()) {
    const bool starts_number = std::isdigit(static_cast<unsigned char>(text[i])) ||
                               ((text[i] == '-' || text[i] == '.') && i + 1 < text.size() &&
                                std::isdigit(static_cast<unsigned char>(text[i + 1])));
    if (starts_number && (i == 0 || !std::isalpha(static_cast<unsigned char>(text[i - 1])))) {
      std::size_t used = 0;
      try {
        (void)std::stod(text.substr(i, 40), &used);
      } catch (...) {
        used = 0;
      }
      if (used > 0) {
        out.push_back({true, text.substr(i, used)});
        i += used;
        continue;
      }
    }
    if (out.empty() || out.back().number) out.push_back({false, ""});
    out.back().text += text[i++];
  }
  return out;
}

/// Compares two outputs: equal words, numbers within 1e-9 relative (or 1e-9 absolute near zero).
/// Returns an empty string or the first difference.
std::string difference(const std::string& expected, const std::string& actual) {
  const auto a = tokens(expected), b = tokens(actual);
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    if (a[k].number != b[k].number) return "token " + std::to_string(k) + ": '" + a[k].text + "' vs '" + b[k].text + "'";
    if (!a[k].number) {
      if (a[k].text != b[k].text) return "text '" + a[k].text.substr(0, 80) + "' vs '" + b[k].text.substr(0, 80) + "'";
      continue;
    }
    const double x = std::stod(a[k].text), y = std::stod(b[k].text);
    if (std::abs(x - y) > 1e-9 * std::max({1.0, std::abs(x), std::abs(y)})) {
      std::string context;
      for (std::size_t j = k >= 3 ? k - 3 : 0; j < k; ++j) context += a[j].text;
      return "number " + a[k].text + " vs " + b[k].text + " after '" + context.substr(context.size() > 80 ? context.size() - 80 : 0) + "'";
    }
  }
  if (a.size() != b.size()) return "different lengths: " + std::to_string(a.size()) + " vs " + std::to_string(b.size()) + " tokens";
  return "";
}

struct Output {
  std::string kind;  ///< golden file suffix
  std::string text;
};

/// Runs the CLI in-process on an example and collects everything it prints and writes.
std::vector<Output> outputs_for(const std::string& example) {
  const std::string path = std::string(GEROTOR_EXAMPLES_DIR) + "/" + example;
  auto run = [](std::vector<std::string> arguments) {
    arguments.insert(arguments.begin(), "gerotor");
    std::ostringstream out, err;
    const int code = cli::run(arguments, out, err);
    EXPECT_EQ(code, 0) << err.str();
    return out.str();
  };
  std::vector<Output> outputs;
  outputs.push_back({"report.txt", run({"analyze", path})});
  outputs.push_back({"json", run({"analyze", path, "--json"})});
  outputs.push_back({"torques-20deg.txt", run({"analyze", path, "--torques", "--angle", "20"})});
  const fs::path csv = fs::temp_directory_path() / ("gerotor-golden-" + std::to_string(::getpid()) + ".csv");
  (void)run({"analyze", path, "--csv", csv.string()});
  const fs::path summary = csv.parent_path() / (csv.stem().string() + "-summary.csv");
  outputs.push_back({"csv", read_all(csv)});
  outputs.push_back({"summary.csv", read_all(summary)});
  fs::remove(csv);
  fs::remove(summary);
  return outputs;
}

class GoldenCli : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenCli, OutputsMatchTheStoredFiles) {
  const std::string example = GetParam();
  const std::string stem = example.substr(0, example.size() - 5);
  const fs::path directory = fs::path(GEROTOR_GOLDEN_DIR) / "cli";
  const auto outputs = outputs_for(example);
  if (regenerating()) {
    fs::create_directories(directory);
    for (const Output& o : outputs) std::ofstream(directory / (stem + "." + o.kind), std::ios::binary) << o.text;
    GTEST_SKIP() << "regenerated " << outputs.size() << " golden files of " << example << " in " << directory;
  }
  for (const Output& o : outputs) {
    const fs::path file = directory / (stem + "." + o.kind);
    ASSERT_TRUE(fs::exists(file)) << "missing golden file " << file << " (regenerate: see the top of tests/test_golden.cpp)";
    ASSERT_FALSE(o.text.empty()) << o.kind;
    const std::string why = difference(read_all(file), o.text);
    EXPECT_TRUE(why.empty()) << example << " " << o.kind << ": " << why;
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, GoldenCli, ::testing::ValuesIn(testing::example_file_names()),
                         [](const ::testing::TestParamInfo<std::string>& case_info) {
                           std::string name = case_info.param.substr(0, case_info.param.size() - 5);
                           for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

TEST(GoldenComparison, CatchesAChangedDigitAWordAndALengthButNotRounding) {
  // The comparison itself: it must not be a test that cannot fail.
  EXPECT_EQ(difference("mean flow 18.4020 L/min", "mean flow 18.4020 L/min"), "");
  EXPECT_EQ(difference("D 1.635735000000", "D 1.635735000001"), "");  // 6e-13 relative: rounding
  EXPECT_NE(difference("D 1.635735", "D 1.635736"), "");
  EXPECT_NE(difference("flow 18.4 L/min", "flow 18.4 L/s"), "");
  EXPECT_NE(difference("a 1, b 2", "a 1, b 2, c 3"), "");
  EXPECT_NE(difference("torque -3.5e-3 N*m", "torque 3.5e-3 N*m"), "");
  EXPECT_EQ(difference("overlap 1e-15 mm2", "overlap -2e-15 mm2"), "");  // zero, as computed
}

TEST(RandomStream, KnownAnswersPinTheStudiesRandomNumbers) {
  // Tolerance samples and optimiser runs are reproducible from their seed on every machine only if
  // the stream never changes. SplitMix64 from state 0 against its published reference outputs; the
  // seeded xoshiro256** streams against an independent implementation (Python, arbitrary-precision
  // integers) of the same seeding, computed once and written here.
  std::uint64_t state = 0;
  EXPECT_EQ(splitmix64(state), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(splitmix64(state), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(splitmix64(state), 0x06c45d188009454fULL);
  Random seven(7, 0);
  for (const std::uint64_t expected : {0x41735e386e83315aULL, 0xb6549e035b28aa96ULL, 0xcad9afa49d1106c0ULL, 0x2966dc27f696ddbeULL}) {
    EXPECT_EQ(seven.bits(), expected);
  }
  Random other(20261215, 3);
  for (const std::uint64_t expected : {0xfe8436e026403585ULL, 0x4938c1ee6c9a3bdbULL, 0xd0056545d54fd611ULL, 0x86deaea839319a47ULL}) {
    EXPECT_EQ(other.bits(), expected);
  }
  EXPECT_EQ(Random(7, 0).uniform(), 0.2556666267178229);
}

}  // namespace
}  // namespace gerotor
