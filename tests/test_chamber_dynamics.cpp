// The chamber dynamics (chamber_dynamics.hpp): the analytic Jacobian against differences, mass and
// energy balances, the incompressible limit (today's model), a sealed chamber against the fluid's law,
// trapped-volume peaks with wider lands and their relief, convergence in the tolerance, the failure
// when no periodic state is reached, and the design file's section.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "gerotor/analyze.hpp"
#include "gerotor/chamber_dynamics.hpp"
#include "gerotor/design_io.hpp"
#include "gerotor/validation.hpp"
#include "test_designs.hpp"

namespace gerotor {
namespace {

using testing::example_design;
constexpr double bar = units::bar;

const ChamberDynamicsResult& dynamics_of(const Analysis& a) {
  const auto& r = a.dynamics();
  if (!r) ADD_FAILURE() << format_diagnostics(r.diagnostics());
  return r.value();
}

Design liquid_only(Design d) {
  d.dynamics.air_saturation_pressure_Pa = 0;
  return d;
}

TEST(ChamberDynamics, TheAnalyticJacobianMatchesDifferencesOfTheRates) {
  // At angles where chambers open, close and sit sealed, with pressures off their ports' (so that the
  // orifices, the tip gaps and the fluid's air all act), liquid alone, with free air and with release.
  for (const char* file : {"aerospace-fuel-pump.json", "automotive-lube-pump.json"}) {
    const Design base = example_design(file);
    const Analysis a = analyze(base).value();
    std::vector<Design> variants = {liquid_only(base), base, base, base};
    variants[2].dynamics.free_air_fraction = 0.02;
    // A soft liquid (K = 20 MPa): the flows' upstream-density terms are then Δp/K ≈ 1 % of a row.
    Design& soft = variants[3];
    soft.dynamics.fluid = FluidKind::custom;
    soft.dynamics.bulk_modulus_Pa = 2e7;
    soft.dynamics.bulk_modulus_pressure_slope = 0;
    soft.dynamics.vapour_pressure_Pa = 1000;
    soft.dynamics.air_solubility = 0;
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const Design& d = variants[v];
      for (double angle_deg : {0.0, 3.3, 17.0, 21.9, 177.4, 181.1}) {
        std::vector<double> offsets;
        for (int k = 0; k < d.geometry.tooth_count; ++k) offsets.push_back((k % 2 == 0 ? 0.35 : -0.6) * bar * (1 + 0.1 * k));
        const double mismatch = dynamics_jacobian_mismatch(a.rotors(), a.geometry().revolution, a.flow(), d.operating, d.leakage,
                                                           d.dynamics, angle_deg * units::degree, offsets);
        EXPECT_GE(mismatch, 0.0) << file;
        EXPECT_LT(mismatch, 1e-5) << file << " variant " << v << " at " << angle_deg << " deg";
      }
    }
  }
}

TEST(ChamberDynamics, MassIsConservedAndTheEnergyBalanceCloses) {
  for (const std::string& file : testing::example_file_names()) {
    for (bool release : {false, true}) {
      const Design base = example_design(file);
      const Design d = release ? base : liquid_only(base);
      const Analysis a = analyze(d).value();
      const ChamberDynamicsResult& r = dynamics_of(a);
      const ChamberDynamicsSummary& s = r.summary;
      EXPECT_LT(std::abs(s.mass_residual), 1e-9) << file << " release " << release;
      // Periodic: in = out per revolution, to what the periodic tolerance lets the Z chambers' masses
      // differ from a period before (relative p_tol/K each), against one period's throughput.
      const double chamber_mass = d.operating.density_kg_m3 * a.geometry().summary.maximum.volume_m3;
      const double throughput = s.mass_out_kg_per_rev / (d.geometry.tooth_count - 1);
      // (the softest modulus the periodic test uses: the fluid's at the inlet pressure)
      const double modulus = FluidModel(r.fluid).effective_bulk_modulus(d.operating.inlet_pressure_Pa);
      const double bound = d.geometry.tooth_count * chamber_mass * d.dynamics.periodic_tolerance_Pa / modulus / throughput;
      EXPECT_LT(std::abs(s.mass_in_kg_per_rev / s.mass_out_kg_per_rev - 1), bound) << file << " release " << release;
      EXPECT_LT(std::abs(s.energy_residual_W), 1e-3 * s.shaft_power_W) << file << " release " << release;
      EXPECT_GT(s.orifice_dissipation_W, 0.0);
      EXPECT_GT(s.tip_dissipation_W, 0.0);
      // Two ways to the mean delivered flow and torque: the solver's tallies and the table's samples.
      double flow = 0, torque = 0;
      for (std::size_t j = 0; j < r.angle_count(); ++j) {
        flow += r.delivered_flow_m3_s[j];
        torque += r.shaft_torque_Nm[j];
      }
      flow /= static_cast<double>(r.angle_count());
      torque /= static_cast<double>(r.angle_count());
      EXPECT_NEAR(flow / s.delivered_flow_m3_s, 1.0, 0.01) << file;
      EXPECT_NEAR(torque / s.mean_shaft_torque_Nm, 1.0, 0.01) << file;
    }
  }
}

/// The design with a custom fluid all but incompressible, no air, no vapour floor to speak of, ports
/// that throttle as little as the orifice law allows, at `speed_rpm` and a small Δp.
Design incompressible(Design d, double speed_rpm) {
  d.dynamics.fluid = FluidKind::custom;
  d.dynamics.bulk_modulus_Pa = 1e11;
  d.dynamics.bulk_modulus_pressure_slope = 0;
  d.dynamics.vapour_pressure_Pa = 0;
  d.dynamics.air_solubility = 0;
  d.dynamics.air_saturation_pressure_Pa = 0;
  d.dynamics.discharge_coefficient = 1;
  d.operating.speed_rad_s = speed_rpm * units::rpm;
  d.operating.outlet_pressure_Pa = d.operating.inlet_pressure_Pa + 1.5 * bar;
  return d;
}

TEST(ChamberDynamics, TheIncompressibleLimitIsTodaysModel) {
  // As the fluid stiffens and the ports' throttling vanishes against Δp (ω → 0), the chambers sit at
  // their ports' pressures and the delivered flow and the mean shaft torque become today's: the real
  // flow less the face leakage, and the pressure torque of the chambers at their pressure sides. With
  // no tip gap (jp = 0) nothing else differs; the designs' minimal lands trap no volume (else a
  // sealed, shrinking chamber locks as K → ∞).
  for (const char* file : {"aerospace-fuel-pump.json", "automotive-lube-pump.json"}) {
    double previous_torque_error = 1, previous_flow_error = 1;
    for (double speed : {1600.0, 400.0}) {
      Design d = incompressible(example_design(file), speed);
      d.geometry.profile_clearance_m = 0;
      const Analysis a = analyze(d).value();
      ASSERT_LT(a.flow().trapped_volume_per_rev_m3, 0.02 * a.geometry().summary.displacement_m3_per_rev) << file;
      const ChamberDynamicsResult& r = dynamics_of(a);
      const double today_flow = a.volumetric().refined.real_flow_m3_s;
      const double today_torque = a.mechanical().mean_shaft_pressure_torque_Nm;
      const double flow_error = std::abs(r.summary.delivered_flow_m3_s / today_flow - 1);
      const double torque_error = std::abs(r.summary.mean_shaft_torque_Nm / today_torque - 1);
      // Measured: 0.08 % / 0.04 % (aerospace) and 0.29 % / 0.17 % (automotive) at 1600 / 400 rpm.
      EXPECT_LT(flow_error, speed > 1000 ? 4e-3 : 2.5e-3) << file << " at " << speed << " rpm: " << r.summary.delivered_flow_m3_s << " vs " << today_flow;
      EXPECT_LT(torque_error, speed > 1000 ? 0.05 : 0.015) << file << " at " << speed << " rpm: " << r.summary.mean_shaft_torque_Nm << " vs " << today_torque;
      EXPECT_LT(torque_error, 0.6 * previous_torque_error) << file << " at " << speed << " rpm";  // the throttling's share falls
      EXPECT_LT(flow_error, previous_flow_error) << file << " at " << speed << " rpm";
      previous_torque_error = torque_error;
      previous_flow_error = flow_error;
      // Chambers well open to a port sit at its pressure, to a few hundredths of a bar.
      const PortTable& ports = a.port_table();
      double worst = 0;
      for (std::size_t j = 0; j < r.angle_count(); ++j) {
        for (int k = 0; k < r.chamber_count; ++k) {
          const double overlap = std::max(ports.inlet_overlap_m2[ports.index(j, k)], ports.outlet_overlap_m2[ports.index(j, k)]);
          if (overlap < 0.2 * a.geometry().summary.maximum.volume_m3 / d.geometry.width_m) continue;
          const double port = ports.connection[ports.index(j, k)] == PortSide::outlet ? d.operating.outlet_pressure_Pa
                                                                                        : d.operating.inlet_pressure_Pa;
          worst = std::max(worst, std::abs(r.chamber_pressure_Pa[r.index(j, k)] - port));
        }
      }
      EXPECT_LT(worst, 0.03 * bar) << file << " at " << speed << " rpm";
    }
    // With the tip gaps: across the lands the refined model's leakage, less what the chambers passing
    // a land lose by sitting between the two pressures while their port opens (their pressure follows
    // the opening over several degrees whatever the speed: both flows are pressure-driven). Measured:
    // 9 % (aerospace) and 7 % (automotive) below at 400 rpm; docs/chamber-dynamics.md §Limits.
    const Design d = incompressible(example_design(file), 400);
    const Analysis a = analyze(d).value();
    const double ratio = dynamics_of(a).summary.land_tip_leakage_m3_s / a.volumetric().refined.inter_profile_m3_s;
    EXPECT_GT(ratio, 0.85) << file;
    EXPECT_LT(ratio, 1.0) << file;
  }
}

TEST(ChamberDynamics, ASealedChamberFollowsTheFluidsLaw) {
  // Wide lands trap each chamber between the ports; with no tip gap (jp = 0) its mass stays as it was
  // when it closed. A liquid of constant modulus K then follows the closed form p = p0 + K·ln(V0/V)
  // (ρ ∝ exp(p/K)), for a small change Δp = K·ΔV/V; with 5 % free air, the fluid's own p(m/V).
  for (double air : {0.0, 0.05}) {
    Design d = example_design("aerospace-fuel-pump.json");
    d.geometry.profile_clearance_m = 0;
    d.ports.extra_land_rad = 8 * units::degree;
    d.dynamics.fluid = FluidKind::custom;
    d.dynamics.bulk_modulus_Pa = 1.5e9;
    d.dynamics.bulk_modulus_pressure_slope = 0;
    d.dynamics.vapour_pressure_Pa = 1000;
    d.dynamics.air_solubility = 0;
    d.dynamics.air_saturation_pressure_Pa = 0;
    d.dynamics.free_air_fraction = air;
    const Analysis a = analyze(d).value();
    const ChamberDynamicsResult& r = dynamics_of(a);
    const PortTable& ports = a.port_table();
    const RevolutionTable& rev = a.geometry().revolution;
    const FluidModel fluid(r.fluid);
    int checked = 0, small_changes = 0;
    auto closed = [&](std::size_t j, int k) {
      return ports.inlet_overlap_m2[ports.index(j, k)] == 0 && ports.outlet_overlap_m2[ports.index(j, k)] == 0;
    };
    for (int k = 0; k < r.chamber_count; ++k) {
      // The first run of closed angles of chamber k (no overlap at all) that follows an open one.
      std::size_t j0 = r.angle_count();
      for (std::size_t j = 1; j < r.angle_count() && j0 == r.angle_count(); ++j) {
        if (!closed(j - 1, k) && closed(j, k)) j0 = j;
      }
      if (j0 == r.angle_count()) continue;
      const double p0 = r.chamber_pressure_Pa[r.index(j0, k)], v0 = rev.volume(j0, k);
      const double mass = fluid.density(p0) * v0;
      for (std::size_t j = j0 + 1; j < r.angle_count() && closed(j, k); ++j) {
        const bool vapour = p0 < 10 * fluid.floor_pressure_Pa();
        const double expected = air == 0 && !vapour ? p0 + 1.5e9 * std::log(v0 / rev.volume(j, k)) : fluid.pressure(mass / rev.volume(j, k), p0);
        if (air == 0 && !vapour && !(expected > 10 * fluid.floor_pressure_Pa())) break;  // it reached the vapour floor
        EXPECT_NEAR(r.chamber_pressure_Pa[r.index(j, k)], expected, 2e-4 * expected + 5 * d.dynamics.pressure_tolerance_Pa)
            << "air " << air << " chamber " << k << " angle " << j;
        const double dv = v0 - rev.volume(j, k);
        if (j == j0 + 1 && air == 0 && dv > 0 && !vapour) {  // compressed, not holding vapour
          EXPECT_NEAR((r.chamber_pressure_Pa[r.index(j, k)] - p0) / (1.5e9 * dv / v0), 1.0, 0.02);
          ++small_changes;
        }
        ++checked;
      }
    }
    EXPECT_GT(checked, 10) << air;
    if (air == 0) {
      EXPECT_GT(small_changes, 0);
    }
  }
}

TEST(ChamberDynamics, WiderLandsRaiseTheTrappedPeakAndALaterClosingRelievesIt) {
  // The paper's model sees no penalty in a wide land; here the chamber squeezed between the outlet's
  // closing and the smallest volume peaks above the outlet pressure, the more the wider the land, and
  // letting the outlet close later (a relief groove's effect) takes much of the peak away again.
  // Measured (aerospace, jet fuel): 7.81, 8.27, 9.55 bar for 0, 3, 6 deg of extra land; 8.21 with 3 deg of delay.
  Design d = example_design("aerospace-fuel-pump.json");
  auto peak_of = [](const Design& x) { return dynamics_of(analyze(x).value()).summary.peak.pressure_Pa; };
  const double minimal = peak_of(d);
  d.ports.extra_land_rad = 3 * units::degree;
  const double wide = peak_of(d);
  d.ports.extra_land_rad = 6 * units::degree;
  const double wider = peak_of(d);
  d.ports.outlet_close_delay_rad = 3 * units::degree;
  const double relieved = peak_of(d);
  EXPECT_GT(wide, minimal + 0.2 * bar) << minimal / bar << " " << wide / bar;
  EXPECT_GT(wider, wide + 0.8 * bar) << wide / bar << " " << wider / bar;
  EXPECT_LT(relieved, wider - 0.6 * bar) << wider / bar << " " << relieved / bar;
}

TEST(ChamberDynamics, TheResultsConvergeAsTheToleranceTightens) {
  Design d = example_design("aerospace-fuel-pump.json");
  const ChamberDynamicsSummary coarse = dynamics_of(analyze(d).value()).summary;
  d.dynamics.pressure_tolerance_Pa = 20;
  d.dynamics.periodic_tolerance_Pa = 200;
  const ChamberDynamicsSummary fine = dynamics_of(analyze(d).value()).summary;
  EXPECT_NEAR(coarse.volumetric_efficiency, fine.volumetric_efficiency, 2e-4);
  EXPECT_NEAR(coarse.peak.pressure_Pa, fine.peak.pressure_Pa, 0.01 * bar);
  EXPECT_NEAR(coarse.minimum.pressure_Pa, fine.minimum.pressure_Pa, 0.01 * bar);
  EXPECT_NEAR(coarse.delivered_flow_ripple_m3_s / fine.delivered_flow_ripple_m3_s, 1.0, 0.01);
  EXPECT_NEAR(coarse.mean_shaft_torque_Nm / fine.mean_shaft_torque_Nm, 1.0, 1e-3);
}

TEST(ChamberDynamics, NoPeriodicStateWithinTheAllowedPeriodsIsAFailureThatSaysSo) {
  Design d = example_design("aerospace-fuel-pump.json");  // with air release: about five periods
  d.dynamics.max_periods = 2;
  const Analysis a = analyze(d).value();
  ASSERT_FALSE(a.dynamics().ok());
  EXPECT_EQ(a.dynamics().diagnostics().front().rule, rule::dynamics_solver);
  EXPECT_NE(a.dynamics().diagnostics().front().message.find("after 2 flow periods"), std::string::npos)
      << a.dynamics().diagnostics().front().message;
}

TEST(ChamberDynamics, TheDesignFileReadsWritesAndRefusesTheSection) {
  const Design base = example_design("automotive-lube-pump.json");
  const std::string plain = design_to_json(base);
  EXPECT_EQ(plain.find("\"dynamics\""), std::string::npos);  // defaults are not written
  const auto leakage = plain.find("  \"leakage\"");
  const auto after = plain.find("\n  }", leakage) + 4;
  auto with = [&](const std::string& section) { return plain.substr(0, after) + ",\n" + section + plain.substr(after); };
  const std::string text = with("  \"dynamics\": {\n    \"fluid\": \"custom\",\n    \"bulk_modulus_MPa\": 1450.5,\n"
                                "    \"bulk_modulus_pressure_slope\": 9.1,\n    \"vapour_pressure_bar\": 0.021,\n"
                                "    \"air_solubility\": 0.085,\n    \"free_air_fraction\": 0.003,\n    \"polytropic_index\": 1.2,\n"
                                "    \"air_saturation_pressure_bar\": 1.1,\n    \"discharge_coefficient\": 0.62,\n"
                                "    \"critical_flow_number\": 800,\n    \"pressure_tolerance_bar\": 0.001,\n"
                                "    \"periodic_tolerance_bar\": 0.01,\n    \"max_periods\": 40\n  }");
  const auto read = parse_design_json(text);
  ASSERT_TRUE(read.ok()) << format_diagnostics(read.diagnostics());
  const DynamicsSettings& s = read->dynamics;
  EXPECT_EQ(s.fluid, FluidKind::custom);
  EXPECT_EQ(s.bulk_modulus_Pa, 1450.5e6);
  EXPECT_EQ(s.vapour_pressure_Pa, 0.021e5);
  EXPECT_EQ(s.free_air_fraction, 0.003);
  EXPECT_EQ(s.max_periods, 40);
  EXPECT_TRUE(validate(*read).empty()) << format_diagnostics(validate(*read));
  const std::string written = design_to_json(*read);
  EXPECT_NE(written.find("\"bulk_modulus_MPa\": 1450.5"), std::string::npos) << written;
  EXPECT_NE(written.find("\"vapour_pressure_bar\": 0.021"), std::string::npos) << written;
  EXPECT_EQ(design_to_json(parse_design_json(written).value()), written);
  // A preset does not write (or need) the custom properties.
  const auto preset = parse_design_json(with("  \"dynamics\": {\n    \"fluid\": \"jet_fuel\"\n  }"));
  ASSERT_TRUE(preset.ok()) << format_diagnostics(preset.diagnostics());
  EXPECT_EQ(preset->dynamics.fluid, FluidKind::jet_fuel);
  EXPECT_EQ(design_to_json(*preset).find("bulk_modulus"), std::string::npos);
  // A custom fluid must give its properties; an unknown fluid names the known ones; a bad value its rule.
  const auto missing = parse_design_json(with("  \"dynamics\": {\n    \"fluid\": \"custom\"\n  }"));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(format_diagnostics(missing.diagnostics()).find("bulk_modulus_MPa"), std::string::npos)
      << format_diagnostics(missing.diagnostics());
  const auto unknown = parse_design_json(with("  \"dynamics\": {\n    \"fluid\": \"diesel\"\n  }"));
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(format_diagnostics(unknown.diagnostics()).find("\"jet_fuel\""), std::string::npos) << format_diagnostics(unknown.diagnostics());
  const auto bad = parse_design_json(with("  \"dynamics\": {\n    \"discharge_coefficient\": 1.3\n  }"));
  ASSERT_TRUE(bad.ok());
  const Diagnostics problems = validate(*bad);
  ASSERT_FALSE(problems.empty());
  EXPECT_EQ(problems.front().rule, rule::dynamics_settings);
  EXPECT_NE(problems.front().message.find("discharge coefficient 1.3"), std::string::npos) << problems.front().message;
}

}  // namespace
}  // namespace gerotor
