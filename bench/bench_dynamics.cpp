// Chamber dynamics (docs/chamber-dynamics.md): the periodic steady state of the examples' chamber
// pressures, the liquid alone and with air coming out of solution (the default), and a 41-point speed
// sweep of the aerospace pump from 10 % to 150 % of its speed (the budgets: 20 ms, 50 ms, 1 s).
#include <benchmark/benchmark.h>

#include <string>

#include "gerotor/analyze.hpp"
#include "gerotor/chamber_dynamics.hpp"
#include "gerotor/design_io.hpp"

namespace {

gerotor::Design example(const char* file) {
  return gerotor::read_design_file(std::string(GEROTOR_EXAMPLES_DIR) + "/" + file).value();
}

void run_dynamics(benchmark::State& state, const gerotor::Design& design) {
  const gerotor::Analysis a = gerotor::analyze(design).value();
  long steps = 0;
  for (auto _ : state) {
    auto r = gerotor::evaluate_chamber_dynamics(a.rotors(), a.geometry().revolution, a.flow(), design.operating, design.leakage,
                                                design.dynamics, a.volumetric().refined.inter_face_m3_s);
    if (!r) state.SkipWithError("dynamics failed");
    steps = r ? r->solver.steps : 0;
    benchmark::DoNotOptimize(r);
  }
  state.counters["steps"] = static_cast<double>(steps);
}

void chamber_dynamics_liquid_only(benchmark::State& state, const char* file) {
  gerotor::Design d = example(file);
  d.dynamics.air_saturation_pressure_Pa = 0;
  run_dynamics(state, d);
}

void chamber_dynamics_with_air_release(benchmark::State& state, const char* file) { run_dynamics(state, example(file)); }

/// 41 speeds, each a whole analysis (the tables change only with the resolution, not the speed, but
/// a sweep as the CLI runs it rebuilds them) and its dynamics.
void chamber_dynamics_speed_sweep_41(benchmark::State& state) {
  const gerotor::Design base = example("aerospace-fuel-pump.json");
  for (auto _ : state) {
    for (int i = 0; i < 41; ++i) {
      gerotor::Design d = base;
      d.operating.speed_rad_s = base.operating.speed_rad_s * (0.1 + 1.4 * i / 40.0);
      const gerotor::Analysis a = gerotor::analyze(d).value();
      benchmark::DoNotOptimize(a.dynamics());
    }
  }
}

}  // namespace

BENCHMARK_CAPTURE(chamber_dynamics_liquid_only, aerospace, "aerospace-fuel-pump.json")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(chamber_dynamics_liquid_only, automotive, "automotive-lube-pump.json")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(chamber_dynamics_liquid_only, conjugate, "conjugate-coolant-pump.json")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(chamber_dynamics_with_air_release, aerospace, "aerospace-fuel-pump.json")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(chamber_dynamics_with_air_release, automotive, "automotive-lube-pump.json")->Unit(benchmark::kMillisecond);
BENCHMARK(chamber_dynamics_speed_sweep_41)->Unit(benchmark::kMillisecond)->Iterations(3);
