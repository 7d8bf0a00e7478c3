// Benchmarks of the CAD exports (issue 5 budget: STEP of both rotors ≤ 0.5 s).
// Run: build/release/bench/gerotor_cad_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "gerotor/design_io.hpp"
#include "gerotor_cad/rotor_solids.hpp"

namespace {

void step_of_both_rotors(benchmark::State& state, const char* file) {
  const auto design = gerotor::read_design_file(std::string(GEROTOR_EXAMPLES_DIR) + "/" + file).value();
  const auto rotors = gerotor::RotorPair::build(design).value();
  const auto path = std::filesystem::temp_directory_path() / "gerotor-bench.step";
  for (auto _ : state) {
    const auto solids = gerotor::cad::build_rotor_solids(rotors, 0.3).value();
    gerotor::cad::write_step(path, {solids.inner, solids.outer});
  }
  std::filesystem::remove(path);
}
BENCHMARK_CAPTURE(step_of_both_rotors, aerospace_fuel_pump_Z9_arcs, "aerospace-fuel-pump.json")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(step_of_both_rotors, coolant_pump_Z6_conjugate, "conjugate-coolant-pump.json")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
