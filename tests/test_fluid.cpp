// The chamber dynamics' fluid (fluid.hpp): the liquid's tangent modulus, the enthalpy as the integral
// of the specific volume, the gas law of the air, the release ramp's continuity, the vapour floor and
// the settings' rules.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gerotor/fluid.hpp"
#include "gerotor/units.hpp"

namespace gerotor {
namespace {

constexpr double bar = units::bar, p_ref = fluid_reference_pressure_Pa;

FluidProperties liquid(double modulus, double slope) {
  FluidProperties f;
  f.liquid_density_kg_m3 = 850;
  f.bulk_modulus_Pa = modulus;
  f.bulk_modulus_pressure_slope = slope;
  f.vapour_pressure_Pa = 2000;
  f.air_saturation_pressure_Pa = 0;
  return f;
}

FluidProperties airy(double free_air, double saturation, double index) {
  FluidProperties f = liquid(1.6e9, 10);
  f.free_air_fraction = free_air;
  f.air_saturation_pressure_Pa = saturation;
  f.air_solubility = 0.09;
  f.polytropic_index = index;
  return f;
}

TEST(Fluid, TheLiquidAloneFollowsItsTangentModulusAndInvertsExactly) {
  for (double slope : {0.0, 1.0, 8.0}) {
    const FluidModel fluid(liquid(1.5e9, slope));
    for (double p : {0.05 * bar, 1 * bar, 10 * bar, 100 * bar, 400 * bar}) {
      EXPECT_NEAR(fluid.effective_bulk_modulus(p) / (1.5e9 + slope * (p - p_ref)), 1.0, 1e-12) << slope << " " << p;
      const double rho = fluid.density(p);
      EXPECT_NEAR(fluid.pressure(rho, 1e5), p, 1e-9 * p + 1e-6) << slope << " " << p;
      EXPECT_NEAR(fluid.air_volume_fraction(p), 0.0, 0.0);
    }
    EXPECT_DOUBLE_EQ(fluid.density(p_ref), 850.0);
  }
  // K' = 0: ρ = ρ0·exp((p − p_ref)/K0); K' = 1: ρ = ρ0·K/K0.
  EXPECT_NEAR(FluidModel(liquid(1.5e9, 0)).density(301 * bar) / (850 * std::exp((301 * bar - p_ref) / 1.5e9)), 1, 1e-14);
  EXPECT_NEAR(FluidModel(liquid(1.5e9, 1)).density(301 * bar) / (850 * (1.5e9 + 301 * bar - p_ref) / 1.5e9), 1, 1e-14);
}

TEST(Fluid, TheEnthalpyIsTheIntegralOfTheSpecificVolume) {
  // dh/dp = v everywhere (central differences), and h(b) − h(a) = ∫ v dp by Simpson's rule across the
  // release ramp's pieces; the volume's slope and the density's slope against differences too.
  const std::vector<FluidProperties> fluids = {liquid(1.5e9, 0), liquid(1.5e9, 10), airy(0.05, 0, 1.0), airy(0.05, 0, 1.4),
                                               airy(0, 2 * bar, 1.0), airy(0.02, 2 * bar, 1.2)};
  for (std::size_t i = 0; i < fluids.size(); ++i) {
    const FluidModel fluid(fluids[i]);
    for (double p : {0.1 * bar, 0.8 * bar, 1.88 * bar, 1.95 * bar, 2.0 * bar, 2.06 * bar, 2.2 * bar, 30 * bar}) {
      const double h = 1e-5 * p;
      const double dh = (fluid.enthalpy(p + h) - fluid.enthalpy(p - h)) / (2 * h);
      EXPECT_NEAR(dh / fluid.specific_volume(p), 1.0, 1e-7) << i << " at " << p;
      const double dv = (fluid.specific_volume(p + h) - fluid.specific_volume(p - h)) / (2 * h);
      EXPECT_NEAR(dv / fluid.specific_volume_slope(p), 1.0, 1e-5) << i << " at " << p;
      const double rho = fluid.density(p), drho = 1e-7 * rho;
      // The solver's state at once: its closed forms agree with the general ones.
      const FluidModel::State at = fluid.state(rho, p);
      EXPECT_NEAR(at.pressure_Pa / p, 1.0, 1e-9) << i << " at " << p;
      EXPECT_NEAR(at.pressure_density_slope / fluid.pressure_density_slope(rho, p), 1.0, 1e-9) << i << " at " << p;
      EXPECT_NEAR(at.enthalpy_J_kg, fluid.enthalpy(p), 1e-9 * std::abs(fluid.enthalpy(p)) + 1e-9) << i << " at " << p;
      const double dp_drho = (fluid.pressure(rho + drho, p) - fluid.pressure(rho - drho, p)) / (2 * drho);
      EXPECT_NEAR(dp_drho / fluid.pressure_density_slope(rho, p), 1.0, 1e-4) << i << " at " << p;
    }
    const double a = 0.05 * bar, b = 50 * bar;
    const int n = 200000;
    // Simpson on a logarithmic grid (the air's volume varies like 1/p).
    double integral = 0;
    const double la = std::log(a), lb = std::log(b), step = (lb - la) / n;
    for (int k = 0; k <= n; ++k) {
      const double p = std::exp(la + k * step);
      const double weight = k == 0 || k == n ? 1 : (k % 2 == 1 ? 4 : 2);
      integral += weight * fluid.specific_volume(p) * p;
    }
    integral *= step / 3;
    EXPECT_NEAR((fluid.enthalpy(b) - fluid.enthalpy(a)) / integral, 1.0, 1e-9) << i;
    EXPECT_EQ(fluid.enthalpy(p_ref), 0.0) << i;
  }
}

TEST(Fluid, AirFollowsTheGasLawIsothermalAndPolytropic) {
  // A sealed mixture of an all but incompressible liquid and 20 % air at 1 atm, its volume cut by half
  // the air's: the pressure doubles (isothermal) or rises by 2^1.4 (adiabatic).
  for (double index : {1.0, 1.4}) {
    FluidProperties f = airy(0.2, 0, index);
    f.bulk_modulus_Pa = 1e11;
    f.bulk_modulus_pressure_slope = 0;
    const FluidModel fluid(f);
    EXPECT_NEAR(fluid.air_volume_fraction(p_ref), 0.2, 1e-12);
    const double volume = 1.0, mass = fluid.density(p_ref) * volume;
    const double compressed = volume - 0.5 * 0.2 * volume;
    const double p = fluid.pressure(mass / compressed, p_ref);
    EXPECT_NEAR(p / (p_ref * std::pow(2.0, index)), 1.0, 2e-5) << index;
    // Expanded instead: the air takes twice its volume at half the pressure (isothermal).
    const double expanded = volume + 0.2 * volume;
    EXPECT_NEAR(fluid.pressure(mass / expanded, p_ref) / (p_ref * std::pow(0.5, index)), 1.0, 2e-5) << index;
  }
}

TEST(Fluid, AirComesOutOfSolutionBelowTheSaturationPressureWithoutAJump) {
  const double ps = 2 * bar;
  const FluidModel fluid(airy(0, ps, 1.0));
  EXPECT_EQ(fluid.air_volume_fraction(ps * (1 + release_onset_width) * 1.0001), 0.0);
  EXPECT_GT(fluid.air_volume_fraction(ps), 0.0);
  // Henry at equilibrium: at p ≤ p_s(1 − δ) the released air, as a volume at p per volume of liquid,
  // is s·(p_s/p)·(1 − p/p_s) (isothermal): the liquid keeps the share p/p_s of what it held.
  for (double p : {0.3 * bar, 1.0 * bar, 1.85 * bar}) {
    const double air = fluid.air_volume_fraction(p);
    const double expected = 0.09 * (ps / p) * (1 - p / ps);  // the liquid's density change (~1e-4) aside
    EXPECT_NEAR(air / (1 - air) / expected, 1.0, 2e-4) << p;
  }
  // The volume and its slope are continuous at both ends of the ramp.
  for (double edge : {1 - release_onset_width, 1 + release_onset_width}) {
    const double p = edge * ps, e = 1e-9 * p;
    EXPECT_LE(std::abs(fluid.specific_volume(p + e) - fluid.specific_volume(p - e)), 4 * e * std::abs(fluid.specific_volume_slope(p)))
        << edge;
    EXPECT_NEAR(fluid.specific_volume_slope(p + e) / fluid.specific_volume_slope(p - e), 1.0, 1e-5) << edge;
  }
}

TEST(Fluid, BelowTheFloorDensityTheChamberHoldsVapourAtTheVapourPressure) {
  const FluidModel fluid(liquid(1.5e9, 10));
  EXPECT_DOUBLE_EQ(fluid.floor_pressure_Pa(), 2000.0);
  const double floor = fluid.floor_density();
  EXPECT_EQ(fluid.pressure(0.9 * floor, 1e5), 2000.0);
  EXPECT_EQ(fluid.pressure_density_slope(0.9 * floor, 2000.0), 0.0);
  EXPECT_NEAR(fluid.void_fraction(0.9 * floor, 2000.0), 0.1, 1e-12);
  EXPECT_GT(fluid.pressure(1.0000001 * floor, 1e5), 2000.0);
  EXPECT_EQ(fluid.enthalpy(500.0), fluid.enthalpy(2000.0));
}

TEST(Fluid, PresetsAreValidAndMistakesAreNamedWithTheirValues) {
  OperatingPoint op;  // 1.2 bar inlet
  for (FluidKind kind : {FluidKind::hydraulic_oil_vg32, FluidKind::jet_fuel, FluidKind::hot_engine_oil, FluidKind::water_glycol}) {
    DynamicsSettings s;
    s.fluid = kind;
    const auto f = resolve_fluid(s, op);
    ASSERT_TRUE(f.ok()) << fluid_kind_name(kind) << ": " << format_diagnostics(f.diagnostics());
    EXPECT_EQ(f->bulk_modulus_Pa, fluid_preset(kind).bulk_modulus_Pa);
    EXPECT_EQ(f->liquid_density_kg_m3, op.density_kg_m3);
  }
  auto message_of = [&](const DynamicsSettings& s, const OperatingPoint& at) {
    const auto f = resolve_fluid(s, at);
    return f.ok() ? std::string() : format_diagnostics(f.diagnostics());
  };
  DynamicsSettings glycol;
  glycol.fluid = FluidKind::water_glycol;
  OperatingPoint low = op;
  low.inlet_pressure_Pa = 0.5 * bar;
  EXPECT_NE(message_of(glycol, low).find("vapour pressure 0.55 bar is not below the inlet pressure 0.5 bar"), std::string::npos)
      << message_of(glycol, low);
  EXPECT_TRUE(validate_dynamics_settings(glycol).empty());  // the settings alone are fine
  DynamicsSettings custom;
  custom.fluid = FluidKind::custom;  // every property 0
  EXPECT_NE(message_of(custom, op).find("bulk modulus 0 MPa"), std::string::npos) << message_of(custom, op);
  DynamicsSettings bad;
  bad.discharge_coefficient = 1.5;
  bad.free_air_fraction = 0.7;
  bad.periodic_tolerance_Pa = 10;
  const std::string text = message_of(bad, op);
  EXPECT_NE(text.find("discharge coefficient 1.5"), std::string::npos) << text;
  EXPECT_NE(text.find("free air fraction 0.7"), std::string::npos) << text;
  EXPECT_NE(text.find("periodic tolerance 0.0001 bar"), std::string::npos) << text;
  DynamicsSettings nan;
  nan.polytropic_index = std::nan("");
  EXPECT_NE(message_of(nan, op).find("polytropic index nan"), std::string::npos) << message_of(nan, op);
}

}  // namespace
}  // namespace gerotor
