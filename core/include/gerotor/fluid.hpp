// The fluid of the chamber-dynamics model (docs/chamber-dynamics.md §Fluid): a liquid whose bulk
// modulus grows with pressure, carrying undissolved air and dissolved air that comes out of solution
// below a saturation pressure (Henry's law, at equilibrium), with the vapour pressure as the floor
// below which the liquid gives way to vapour.
//
// The model is barotropic: one specific volume v(p) per pressure, per unit mass of the mixture,
//   v(p) = c_l/ρ_l(p) + c_g·(p_ref/p)^(1/n) + c_r·(p_s/p)^(1/n)·r(p/p_s),  r(y) = 1 − y below p_s (a C¹ ramp
//   over p_s·(1 ± 5 %), 0 above),
// with ρ_l(p) = ρ_0·(K(p)/K_0)^(1/K'), K(p) = K_0 + K'·(p − p_ref) (the tangent modulus growing with
// pressure; ρ_0·exp((p − p_ref)/K_0) for K' = 0); c_l the liquid's mass fraction, c_g the free air's
// volume per unit mass at p_ref, c_r = c_l·s/ρ_0 (s the Ostwald coefficient: the air a saturated
// liquid holds, as a volume at the saturation pressure p_s per volume of liquid; below p_s it keeps
// the share p/p_s). The released air's mass is not taken from the liquid's (it is ~1e-4 of it).
// Its enthalpy h(p) = ∫_{p_ref}^{p} v dp and its inverse p(ρ) are closed forms or a safeguarded Newton.
// Below the floor pressure (the vapour pressure), a chamber whose density falls below ρ(floor) holds
// vapour: its pressure stays at the floor and the void takes the rest of its volume.
#pragma once

#include "gerotor/design.hpp"
#include "gerotor/result.hpp"

namespace gerotor {

namespace rule {
inline constexpr const char* dynamics_settings = "dynamics_settings";
}  // namespace rule

/// The released air's onset is spread over p_s·(1 ± δ) (fluid.cpp's ramp), so that the compressibility
/// does not jump at the saturation pressure: δ = 5 %.
inline constexpr double release_onset_width = 0.05;
/// The pressure at which densities and air fractions are given: 1 atm.
inline constexpr double fluid_reference_pressure_Pa = 101325;

/// A fluid preset's compressibility, vapour pressure and air solubility, and where they come from.
struct FluidPreset {
  FluidKind kind;
  const char* name;         ///< the design file's text, e.g. "hydraulic_oil_vg32"
  const char* description;  ///< e.g. "ISO VG 32 mineral hydraulic oil at 40 °C"
  double bulk_modulus_Pa;   ///< isothermal tangent bulk modulus at 1 atm
  double bulk_modulus_pressure_slope;  ///< dK/dp
  double vapour_pressure_Pa;
  double air_solubility;    ///< Ostwald coefficient
  double typical_density_kg_m3;   ///< what the operating point would normally say (a report notes a mismatch)
  double typical_viscosity_Pa_s;
  const char* source;       ///< docs/chamber-dynamics.md §Fluid presets cites it in full
};

/// The preset of a fluid kind (custom: zeros).
const FluidPreset& fluid_preset(FluidKind kind);
/// The design-file texts of the fluid kinds, in enum order.
const char* fluid_kind_name(FluidKind kind);

/// Every property of the fluid in SI, resolved from the settings (the preset's values, or the custom
/// ones) and the operating point (density at 1 atm, viscosity).
struct FluidProperties {
  double liquid_density_kg_m3 = 800;  ///< ρ_0 at p_ref
  double viscosity_Pa_s = 1e-3;
  double bulk_modulus_Pa = 1.5e9;     ///< K_0 at p_ref
  double bulk_modulus_pressure_slope = 0;  ///< K'
  double vapour_pressure_Pa = 1000;
  double air_solubility = 0;          ///< Ostwald coefficient s
  double free_air_fraction = 0;       ///< volume fraction of undissolved air at p_ref
  double polytropic_index = 1;        ///< n
  double air_saturation_pressure_Pa = 0;  ///< p_s (0: no release)
};

/// Checks the dynamics settings by themselves (rule dynamics_settings, naming the setting and its
/// value; part of validate()): K_0 in (1, 1e6) MPa, dK/dp in [0, 20], vapour pressure in [0, 100] bar,
/// solubility in [0, 1], free air in [0, 0.5), polytropic index in [1, 1.4], saturation pressure in
/// [0, 1000] bar, Cd in (0, 1], critical flow number in [1, 1e5], pressure tolerance in (0, 10] bar, the
/// periodic one between it and 100 bar, periods in [2, 1000].
Diagnostics validate_dynamics_settings(const DynamicsSettings& settings);
/// Those checks, and the fluid's vapour pressure below the inlet pressure (else it would boil in the
/// inlet line) with a positive density and viscosity; then the fluid's properties.
Result<FluidProperties> resolve_fluid(const DynamicsSettings& settings, const OperatingPoint& operating);

class FluidModel {
 public:
  explicit FluidModel(const FluidProperties& properties);
  [[nodiscard]] const FluidProperties& properties() const { return properties_; }

  /// The floor pressure: the vapour pressure, at least 1 Pa (the air's law needs p > 0).
  [[nodiscard]] double floor_pressure_Pa() const { return floor_pressure_; }
  /// v(p) per unit mass of the mixture (m³/kg), for p ≥ the floor.
  [[nodiscard]] double specific_volume(double pressure_Pa) const;
  /// dv/dp (m³/(kg·Pa), negative).
  [[nodiscard]] double specific_volume_slope(double pressure_Pa) const;
  [[nodiscard]] double density(double pressure_Pa) const { return 1.0 / specific_volume(pressure_Pa); }
  /// The mixture's density at the floor: below it a chamber holds vapour.
  [[nodiscard]] double floor_density() const { return floor_density_; }
  /// The pressure of the mixture at a density (the floor below floor_density()); `guess` speeds up the
  /// Newton iteration where one is needed (the liquid alone has a closed form).
  [[nodiscard]] double pressure(double density_kg_m3, double guess_Pa) const;
  /// dp/dρ at a density (0 below the floor density: vapour holds the pressure).
  [[nodiscard]] double pressure_density_slope(double density_kg_m3, double pressure_Pa) const;
  /// Pressure, dp/dρ and enthalpy at a density at once (the solver's need): for the liquid alone by
  /// closed forms without powers.
  struct State {
    double pressure_Pa = 0, pressure_density_slope = 0, enthalpy_J_kg = 0;
  };
  [[nodiscard]] State state(double density_kg_m3, double guess_Pa) const;
  /// K_eff = ρ·dp/dρ at a pressure above the floor.
  [[nodiscard]] double effective_bulk_modulus(double pressure_Pa) const;
  /// h(p) = ∫_{p_ref}^{p} v dp (J/kg); h(floor) below the floor.
  [[nodiscard]] double enthalpy(double pressure_Pa) const;
  /// The volume share of air (free and released) in the mixture at a pressure above the floor.
  [[nodiscard]] double air_volume_fraction(double pressure_Pa) const;
  /// The volume share of everything not liquid at a density: air, and vapour below the floor density.
  [[nodiscard]] double void_fraction(double density_kg_m3, double pressure_Pa) const;
  /// True when the fluid is the liquid alone above the saturation pressure (no air at all).
  [[nodiscard]] bool liquid_only() const { return free_air_volume_ == 0 && released_air_volume_ == 0; }

 private:
  [[nodiscard]] double liquid_specific_volume(double pressure_Pa) const;  ///< 1/ρ_l(p)
  [[nodiscard]] double gas_expansion(double pressure_ratio) const;         ///< ratio^(1/n)
  [[nodiscard]] double liquid_enthalpy(double pressure_Pa) const;         ///< ∫ dp/ρ_l
  [[nodiscard]] double released_volume(double pressure_Pa) const;         ///< v_r(p)
  [[nodiscard]] double released_volume_slope(double pressure_Pa) const;   ///< dv_r/dp
  [[nodiscard]] double released_enthalpy(double pressure_Pa) const;       ///< ∫_{(1+δ)p_s}^{p} v_r dp
  FluidProperties properties_;
  double liquid_mass_fraction_ = 1;  ///< c_l
  double free_air_volume_ = 0;       ///< c_g (m³/kg at p_ref)
  double released_air_volume_ = 0;   ///< c_r (m³/kg)
  double floor_pressure_ = 1;
  double floor_density_ = 0;
};

}  // namespace gerotor
