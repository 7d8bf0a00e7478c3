// Checks the output of examples/library_use.cpp against `gerotor analyze --json` of the same design:
// every "key = value unit" line must name a key of the JSON summary and agree with it to 1e-12
// (relative), the design must have been checked valid, and the headline numbers must all be there.
//   library_example_check EXAMPLE_OUTPUT.txt CLI_ANALYSIS.json
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: library_example_check EXAMPLE_OUTPUT CLI_JSON\n");
    return 2;
  }
  std::ifstream example(argv[1]), cli(argv[2]);
  if (!example || !cli) {
    std::fprintf(stderr, "cannot read %s or %s\n", argv[1], argv[2]);
    return 2;
  }
  nlohmann::json analysis;
  try {
    analysis = nlohmann::json::parse(cli);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s: not JSON: %s\n", argv[2], error.what());
    return 1;
  }
  const nlohmann::json& summary = analysis.at("summary");
  bool checked_valid = false, ok = true;
  std::set<std::string> seen;
  for (std::string line; std::getline(example, line);) {
    if (line.find("check: valid") != std::string::npos) checked_valid = true;
    std::istringstream fields(line);
    std::string key, equals;
    double value = 0;
    if (!(fields >> key >> equals >> value) || equals != "=") continue;
    if (!summary.contains(key)) {
      std::fprintf(stderr, "%s: not a key of the CLI's summary\n", key.c_str());
      ok = false;
      continue;
    }
    const double expected = summary.at(key).get<double>();
    const double difference = std::abs(value - expected);
    std::printf("%-32s library %.17g  cli %.17g\n", key.c_str(), value, expected);
    if (!(difference <= 1e-12 * std::max(std::abs(expected), 1e-300))) {
      std::fprintf(stderr, "%s: the library gives %.17g, the CLI %.17g\n", key.c_str(), value, expected);
      ok = false;
    }
    seen.insert(key);
  }
  for (const char* key : {"displacement_cm3_per_rev", "theoretical_flow_L_min", "paper_real_flow_L_min",
                          "paper_volumetric_efficiency", "refined_volumetric_efficiency", "paper_mechanical_efficiency",
                          "hydromechanical_efficiency", "total_efficiency"}) {
    if (seen.count(key) == 0) {
      std::fprintf(stderr, "the example did not print %s\n", key);
      ok = false;
    }
  }
  if (!checked_valid) {
    std::fprintf(stderr, "the example did not report check: valid\n");
    ok = false;
  }
  return ok ? 0 : 1;
}
