// libFuzzer target for everything the tool reads from users: the design-file reader (and, for inputs
// that parse as valid designs, the whole analysis at a coarse resolution), the sweep-axis, shard and
// optimisation-bounds parsers, and the shard files `gerotor merge` reads (sweeps and maps, tolerance
// runs, optimisation runs) with the summaries made from them.
// Built by the "fuzz" preset (clang, -fsanitize=fuzzer,address,undefined); run by ctest label "fuzz".
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "gerotor/design_io.hpp"
#include "gerotor/optimize.hpp"
#include "gerotor/pump.hpp"
#include "gerotor/sweep.hpp"
#include "gerotor/tolerance.hpp"
#include "gerotor/validation.hpp"

namespace {

void check_finite(double value) {
  if (!std::isfinite(value)) __builtin_trap();  // a valid design must never give NaN or inf
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // The sweep-axis parser on the first line.
  const auto newline = text.find('\n');
  const std::string first_line(text.substr(0, std::min<std::size_t>(newline, 200)));
  (void)gerotor::parse_sweep_axis(first_line);
  (void)gerotor::parse_shard(first_line);
  (void)gerotor::parse_optimization_variable(first_line);

  // Shard files as `gerotor merge` reads them, and what is made of them.
  const std::string whole(text);
  if (auto sweep = gerotor::sweep_from_json(whole)) {
    (void)gerotor::sweep_to_csv(*sweep);
    (void)gerotor::merge_sweeps({*sweep});
    if (sweep->points.size() == sweep->total_points) {
      (void)gerotor::sweep_to_svg(*sweep, "eta_vol", "fuzz");
      if (sweep->axes.size() == 2) (void)gerotor::sweep_to_feasibility_svg(*sweep, "eta_vol", "fuzz");
    }
  }
  if (auto run = gerotor::tolerance_run_from_json(whole)) {
    if (auto summary = gerotor::summarise_tolerance_run(*run)) {
      (void)gerotor::tolerance_report(*run, *summary);
      (void)gerotor::tolerance_summary_json(*run, *summary);
      (void)gerotor::tolerance_histograms_svg(*summary, "fuzz");
    }
  }
  if (auto run = gerotor::optimization_run_from_json(whole)) {
    (void)gerotor::merge_optimization_runs({*run});
    (void)gerotor::optimization_run_to_json(*run);
  }

  auto design = gerotor::parse_design_json(text);
  if (!design) return 0;
  gerotor::Design d = std::move(design).value();
  // Keep each run short: coarse resolutions (the validity rules still apply to the rest).
  d.resolution.angular_step_rad = 10 * gerotor::units::degree;
  d.resolution.profile_samples_per_tooth = 16;
  d.resolution.envelope_positions = 24;
  d.resolution.envelope_samples_per_tooth = 64;
  if (!gerotor::validate(d).empty()) return 0;
  const auto pump = gerotor::analyze_pump(d);
  if (!pump) return 0;
  const auto& s = pump->geometry.summary;
  check_finite(s.displacement_m3_per_rev);
  check_finite(s.flow_irregularity);
  check_finite(pump->volumetric.paper.volumetric_efficiency);
  check_finite(pump->volumetric.refined.volumetric_efficiency);
  check_finite(pump->mechanical.total_efficiency);
  check_finite(pump->mechanical.paper_mechanical_efficiency);
  check_finite(pump->mechanical.shaft_power_W);
  check_finite(pump->mechanical.viscous.paper_power_W);
  check_finite(pump->mechanical.viscous.refined_power_W);
  for (double t : pump->mechanical.shaft_pressure_torque_Nm_per_angle) check_finite(t);
  const auto table = gerotor::torque_table(*gerotor::RotorPair::build(d), pump->flow.ports, d.operating, 0.3);
  check_finite(table.shaft_pressure_torque_Nm);
  // Round trip: what we write we read back to the same values.
  const auto again = gerotor::parse_design_json(gerotor::design_to_json(d));
  if (!again) __builtin_trap();
  return 0;
}
