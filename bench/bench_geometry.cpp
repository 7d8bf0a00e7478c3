// Benchmarks of the geometric core. The budget: a full geometric analysis of the example
// design (profiles, 360 angles, all chambers, extremes, ripple) ≤ 1 ms median on one core.
// Run: build/release/bench/gerotor_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "gerotor/geometric_analysis.hpp"
#include "gerotor/design_io.hpp"
#include "gerotor/profile_svg.hpp"
#include "gerotor/analyze.hpp"
#include "gerotor/optimize.hpp"
#include "gerotor/process.hpp"
#include "gerotor/study.hpp"
#include "gerotor/sweep.hpp"
#include "test_designs.hpp"  // the tests' family of valid designs over Z

namespace {

gerotor::Design load(const char* name) {
  return gerotor::read_design_file(std::string(GEROTOR_EXAMPLES_DIR) + "/" + name).value();
}

/// Issue 11: the aerospace example with a small lobe radius, S/R2 = 0.003 (S = 0.045 mm; e = 0.03 mm
/// and G = 15.04 mm keep it valid, R2 + 2e − S ≤ G ≤ R2 + S). The root circle is then G/S ≈ 334 lobe
/// radii long per gap; its cost must not follow that ratio.
gerotor::Design small_lobe_design() {
  gerotor::Design design = load("aerospace-fuel-pump.json");
  design.name = "aerospace, S/R2 = 0.003";
  design.geometry.lobe_radius_m = 0.045 * gerotor::units::mm;
  design.geometry.eccentricity_m = 0.03 * gerotor::units::mm;
  design.geometry.root_radius_m = 15.04 * gerotor::units::mm;
  return design;
}

/// Validation, both profiles, 360 angles × Z exact chamber areas, refined extremes and flow ripple.
void full_analysis(benchmark::State& state, const char* file) {
  const gerotor::Design design = load(file);
  for (auto _ : state) {
    auto analysis = gerotor::analyze_geometry(design);
    benchmark::DoNotOptimize(analysis);
  }
}
BENCHMARK_CAPTURE(full_analysis, aerospace_fuel_pump_Z9_arcs, "aerospace-fuel-pump.json")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(full_analysis, automotive_lube_pump_Z7_arcs, "automotive-lube-pump.json")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(full_analysis, coolant_pump_Z6_conjugate, "conjugate-coolant-pump.json")->Unit(benchmark::kMicrosecond);

void build_rotor_pair(benchmark::State& state, const char* file) {
  const gerotor::Design design = load(file);
  for (auto _ : state) {
    auto rotors = gerotor::RotorPair::build(design);
    benchmark::DoNotOptimize(rotors);
  }
}
BENCHMARK_CAPTURE(build_rotor_pair, aerospace_fuel_pump_Z9_arcs, "aerospace-fuel-pump.json")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(build_rotor_pair, coolant_pump_Z6_conjugate, "conjugate-coolant-pump.json")->Unit(benchmark::kMicrosecond);

void chamber_areas_one_angle(benchmark::State& state) {
  const auto rotors = gerotor::RotorPair::build(load("aerospace-fuel-pump.json")).value();
  std::vector<double> areas;
  double phi = 0;
  for (auto _ : state) {
    rotors.chamber_areas(phi, areas);
    phi += 0.01;
    benchmark::DoNotOptimize(areas.data());
  }
}
BENCHMARK(chamber_areas_one_angle);

void chamber_polygons_one_angle(benchmark::State& state) {
  const auto rotors = gerotor::RotorPair::build(load("aerospace-fuel-pump.json")).value();
  for (auto _ : state) {
    auto polygons = rotors.chamber_polygons(0.3);
    benchmark::DoNotOptimize(polygons);
  }
}
BENCHMARK(chamber_polygons_one_angle)->Unit(benchmark::kMicrosecond);

void profile_svg(benchmark::State& state) {
  const gerotor::Design design = load("aerospace-fuel-pump.json");
  const auto analysis = gerotor::analyze(design).value();
  gerotor::ProfileSvgOptions options;
  for (auto _ : state) {
    auto svg = gerotor::render_profile_svg(analysis, options);
    benchmark::DoNotOptimize(svg);
  }
}
BENCHMARK(profile_svg)->Unit(benchmark::kMicrosecond);

/// Issue 3 budget: geometry, ports, flows and both leakage models ≤ 2 ms (no torques).
void flow_analysis(benchmark::State& state, const char* file) {
  const gerotor::Design design = load(file);
  for (auto _ : state) {
    auto rotors = gerotor::RotorPair::build(design).value();
    auto geometric = gerotor::analyze_geometry(rotors, design.operating);
    auto flow = gerotor::build_flow_geometry(rotors, design.ports, geometric.revolution).value();
    auto volumetric = gerotor::evaluate_volumetric(flow, design.geometry, design.operating, design.leakage);
    benchmark::DoNotOptimize(geometric);
    benchmark::DoNotOptimize(volumetric);
  }
}
BENCHMARK_CAPTURE(flow_analysis, aerospace_fuel_pump_Z9_arcs, "aerospace-fuel-pump.json")->Unit(benchmark::kMicrosecond);

/// Issue 4 budget: the whole analysis, with torques and mechanical efficiencies, ≤ 3 ms.
void full_pump_analysis(benchmark::State& state, const char* file) {
  const gerotor::Design design = load(file);
  for (auto _ : state) {
    auto analysis = gerotor::analyze(design);
    benchmark::DoNotOptimize(analysis);
  }
}
BENCHMARK_CAPTURE(full_pump_analysis, aerospace_fuel_pump_Z9_arcs, "aerospace-fuel-pump.json")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(full_pump_analysis, automotive_lube_pump_Z7_arcs, "automotive-lube-pump.json")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(full_pump_analysis, coolant_pump_Z6_conjugate, "conjugate-coolant-pump.json")->Unit(benchmark::kMicrosecond);

/// Issue 13: the cost in Z at the default 1° step, where 360°/(Z−1) is a whole number of steps (Z = 5,
/// 7, 9, 13, 16, 19, 21, 25: the port table and the contacts repeat with chamber 0's cycle) and where it
/// is not (Z = 8, 12, 15, 20, 24: every chamber at every angle). The tests' family design for each Z.
void full_pump_analysis_by_tooth_count(benchmark::State& state) {
  const gerotor::Design design = gerotor::testing::family_design(static_cast<int>(state.range(0)), gerotor::OuterRotorKind::circular_arc);
  for (auto _ : state) {
    auto analysis = gerotor::analyze(design);
    if (!analysis) state.SkipWithError("invalid design");
    benchmark::DoNotOptimize(analysis);
  }
}
BENCHMARK(full_pump_analysis_by_tooth_count)->ArgName("Z")->Arg(5)->Arg(7)->Arg(8)->Arg(9)->Arg(12)->Arg(13)->Arg(15)->Arg(16)->Arg(20)->Arg(21)->Arg(24)->Arg(25)->Unit(benchmark::kMicrosecond);

/// The same at other steps (tenths of a degree): the table's step is shortened so that Z − 1 divides
/// its count (revolution_step_rad), so no Z pays for every chamber at every angle at any step.
void full_pump_analysis_by_tooth_count_and_step(benchmark::State& state) {
  gerotor::Design design = gerotor::testing::family_design(static_cast<int>(state.range(0)), gerotor::OuterRotorKind::circular_arc);
  design.resolution.angular_step_rad = 0.1 * static_cast<double>(state.range(1)) * gerotor::units::degree;
  for (auto _ : state) {
    auto analysis = gerotor::analyze(design);
    if (!analysis) state.SkipWithError("invalid design");
    benchmark::DoNotOptimize(analysis);
  }
}
BENCHMARK(full_pump_analysis_by_tooth_count_and_step)
    ->ArgNames({"Z", "step_tenths_deg"})
    ->ArgsProduct({{5, 8, 9, 15, 24, 25}, {5, 25}})
    ->Unit(benchmark::kMicrosecond);

/// Issue 11: no valid design may take more than a second; a small S/R2 used to make the root circle,
/// and with it every chamber polygon and port overlap, ∝ G/S points long.
void full_pump_analysis_small_lobe(benchmark::State& state) {
  const gerotor::Design design = small_lobe_design();
  for (auto _ : state) {
    auto analysis = gerotor::analyze(design);
    benchmark::DoNotOptimize(analysis);
  }
}
BENCHMARK(full_pump_analysis_small_lobe)->Unit(benchmark::kMicrosecond);

void chamber_polygons_one_angle_small_lobe(benchmark::State& state) {
  const auto rotors = gerotor::RotorPair::build(small_lobe_design()).value();
  for (auto _ : state) {
    auto polygons = rotors.chamber_polygons(0.3);
    benchmark::DoNotOptimize(polygons);
  }
}
BENCHMARK(chamber_polygons_one_angle_small_lobe)->Unit(benchmark::kMicrosecond);

/// Issue 3 budget: a 41×41 (jp, jc) map ≤ 50 ms, end to end (one geometry build included), on one
/// thread and on all cores.
void clearance_map_41x41(benchmark::State& state) {
  const gerotor::Design design = load("aerospace-fuel-pump.json");
  const auto jp = gerotor::parse_sweep_axis("jp=10:100:2.25um").value();
  const auto jc = gerotor::parse_sweep_axis("jc=5:50:1.125um").value();
  gerotor::SweepOptions options;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto map = gerotor::run_sweep(design, {jp, jc}, options);
    benchmark::DoNotOptimize(map);
  }
  state.counters["points"] = static_cast<double>(jp.values.size() * jc.values.size());
}
BENCHMARK(clearance_map_41x41)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

/// One evaluation of the leakage models on a prepared geometry (what a map point costs).
void volumetric_evaluation(benchmark::State& state) {
  const gerotor::Design design = load("aerospace-fuel-pump.json");
  const auto rotors = gerotor::RotorPair::build(design).value();
  const auto flow =
      gerotor::build_flow_geometry(rotors, design.ports, gerotor::analyze_geometry(rotors, design.operating).revolution).value();
  for (auto _ : state) {
    auto v = gerotor::evaluate_volumetric(flow, design.geometry, design.operating, design.leakage, false);
    benchmark::DoNotOptimize(v);
  }
}
BENCHMARK(volumetric_evaluation)->Unit(benchmark::kMicrosecond);

}  // namespace

/// Issue 8 budget: >= 1000 design evaluations per second per core at the optimiser's resolution.
/// One iteration = one whole evaluation of a new geometry (validation, rotors, 360°/step angles, ports,
/// leakages, torques), single-threaded; items_per_second is the evaluations per second on one core.
void design_evaluation(benchmark::State& state, const char* file, bool exploration) {
  gerotor::Design design = load(file);
  if (exploration) design.resolution = gerotor::exploration_resolution(design.geometry);
  gerotor::StudyOptions one_core;
  one_core.threads = 1;
  const double e0 = design.geometry.eccentricity_m;
  std::size_t i = 0;
  for (auto _ : state) {
    // A different eccentricity each time: nothing can be cached between evaluations.
    const std::vector<double> value = {e0 * (1 + 1e-4 * static_cast<double>(i++ % 50))};
    auto evaluated = gerotor::evaluate_variants(design, {"e"}, value, one_core);
    benchmark::DoNotOptimize(evaluated);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK_CAPTURE(design_evaluation, aerospace_Z9_arcs_exploration, "aerospace-fuel-pump.json", true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(design_evaluation, aerospace_Z9_arcs_default, "aerospace-fuel-pump.json", false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(design_evaluation, automotive_Z7_arcs_exploration, "automotive-lube-pump.json", true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(design_evaluation, coolant_Z6_conjugate_exploration, "conjugate-coolant-pump.json", true)->Unit(benchmark::kMicrosecond);

// The allocator as the CLI, the GUI and the Python module set it (process.hpp), unless
// GEROTOR_BENCH_DEFAULT_ALLOCATOR=1 asks for glibc's defaults (to measure what that setting saves).
int main(int argc, char** argv) {
  const char* defaults = std::getenv("GEROTOR_BENCH_DEFAULT_ALLOCATOR");
  if (defaults == nullptr || std::string(defaults) != "1") gerotor::keep_freed_memory_for_reuse();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
