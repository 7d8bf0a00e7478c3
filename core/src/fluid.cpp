// The barotropic fluid of the chamber-dynamics model (fluid.hpp; docs/chamber-dynamics.md §Fluid).
#include "gerotor/fluid.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "gerotor/text.hpp"
#include "gerotor/units.hpp"

namespace gerotor {
namespace {

constexpr double p_ref = fluid_reference_pressure_Pa;
/// Air at 1 atm and 20 °C (kg/m³): only the free air's (tiny) share of the mixture's mass needs it.
constexpr double air_density_at_reference = 1.204;

// Representative round values; docs/chamber-dynamics.md §Fluid presets gives the sources in full.
const std::array<FluidPreset, 5> presets = {{
    {FluidKind::hydraulic_oil_vg32, "hydraulic_oil_vg32", "ISO VG 32 mineral hydraulic oil at 40 °C", 1.6e9, 10.0, 1000.0,
     0.09, 860.0, 0.028, "Totten & De Negri, Handbook of Hydraulic Fluid Technology (2011), ch. 'Physical properties'"},
    {FluidKind::jet_fuel, "jet_fuel", "Jet A / JP-8 kerosene at 40 °C", 1.25e9, 10.0, 1000.0, 0.16, 790.0, 0.0012,
     "CRC Report 635, Handbook of Aviation Fuel Properties (2004)"},
    {FluidKind::hot_engine_oil, "hot_engine_oil", "SAE 5W-30 engine oil at 110 °C", 1.15e9, 10.0, 2000.0, 0.09, 800.0, 0.0075,
     "Totten & De Negri (2011); SAE J300 viscosity grades"},
    {FluidKind::water_glycol, "water_glycol", "50/50 ethylene glycol-water coolant at 90 °C", 2.5e9, 7.0, 55000.0, 0.015,
     1030.0, 0.0011, "ASHRAE Handbook - Fundamentals (2017), ch. 31 'Physical properties of secondary coolants'"},
    {FluidKind::custom, "custom", "properties from the design file", 0, 0, 0, 0, 0, 0, "the design file"},
}};

/// (x^a − 1)/a for x > 0, a ≠ 0, accurate near x = 1 (ln x when a = 0).
double power_primitive(double log_x, double a) { return a == 0 ? log_x : std::expm1(a * log_x) / a; }

}  // namespace

const FluidPreset& fluid_preset(FluidKind kind) {
  const auto index = static_cast<std::size_t>(kind);
  return presets[std::min(index, presets.size() - 1)];
}

const char* fluid_kind_name(FluidKind kind) { return fluid_preset(kind).name; }

const char* to_string(FluidKind fluid) { return fluid_kind_name(fluid); }

Diagnostics validate_dynamics_settings(const DynamicsSettings& s) {
  Diagnostics out;
  auto fail = [&](std::string message) { out.push_back({rule::dynamics_settings, std::move(message)}); };
  auto inside = [](double v, double low, double high) { return std::isfinite(v) && v >= low && v <= high; };
  const bool custom = s.fluid == FluidKind::custom;
  const FluidPreset& preset = fluid_preset(s.fluid);
  const double K0 = custom ? s.bulk_modulus_Pa : preset.bulk_modulus_Pa;
  const double slope = custom ? s.bulk_modulus_pressure_slope : preset.bulk_modulus_pressure_slope;
  const double vapour = custom ? s.vapour_pressure_Pa : preset.vapour_pressure_Pa;
  const double solubility = custom ? s.air_solubility : preset.air_solubility;
  if (!(std::isfinite(K0) && K0 > 1e6 && K0 < 1e12)) {
    fail(strprintf("bulk modulus %g MPa must lie in (1, 1e6) MPa", K0 / units::MPa));
  }
  if (!inside(slope, 0, 20)) fail(strprintf("bulk modulus pressure slope dK/dp %g must lie in [0, 20]", slope));
  if (std::isfinite(K0) && K0 > 1e6 && inside(slope, 0, 20) && !(K0 - slope * p_ref > 0)) {
    fail(strprintf("bulk modulus %g MPa with dK/dp %g would fall to zero above vacuum: K0 must exceed dK/dp x 1 atm", K0 / units::MPa,
                   slope));
  }
  if (!inside(vapour, 0, 1e7)) fail(strprintf("vapour pressure %g bar must lie in [0, 100] bar", vapour / units::bar));
  if (!inside(solubility, 0, 1)) fail(strprintf("air solubility (Ostwald coefficient) %g must lie in [0, 1]", solubility));
  if (!(std::isfinite(s.free_air_fraction) && s.free_air_fraction >= 0 && s.free_air_fraction < 0.5)) {
    fail(strprintf("free air fraction %g must lie in [0, 0.5)", s.free_air_fraction));
  }
  if (!inside(s.polytropic_index, 1, 1.4)) fail(strprintf("polytropic index %g must lie in [1, 1.4]", s.polytropic_index));
  if (!inside(s.air_saturation_pressure_Pa, 0, 1e8)) {
    fail(strprintf("air saturation pressure %g bar must lie in [0, 1000] bar", s.air_saturation_pressure_Pa / units::bar));
  }
  if (!(std::isfinite(s.discharge_coefficient) && s.discharge_coefficient > 0 && s.discharge_coefficient <= 1)) {
    fail(strprintf("discharge coefficient %g must lie in (0, 1]", s.discharge_coefficient));
  }
  if (!inside(s.critical_flow_number, 1, 1e5)) fail(strprintf("critical flow number %g must lie in [1, 1e5]", s.critical_flow_number));
  if (!(std::isfinite(s.pressure_tolerance_Pa) && s.pressure_tolerance_Pa > 0 && s.pressure_tolerance_Pa <= 1e6)) {
    fail(strprintf("pressure tolerance %g bar must lie in (0, 10] bar", s.pressure_tolerance_Pa / units::bar));
  }
  if (!(std::isfinite(s.periodic_tolerance_Pa) && s.periodic_tolerance_Pa >= s.pressure_tolerance_Pa && s.periodic_tolerance_Pa <= 1e7)) {
    fail(strprintf("periodic tolerance %g bar must lie between the pressure tolerance %g bar and 100 bar",
                   s.periodic_tolerance_Pa / units::bar, s.pressure_tolerance_Pa / units::bar));
  }
  if (s.max_periods < 2 || s.max_periods > 1000) fail(strprintf("max periods %d must lie in [2, 1000]", s.max_periods));
  return out;
}

Result<FluidProperties> resolve_fluid(const DynamicsSettings& s, const OperatingPoint& op) {
  Diagnostics problems = validate_dynamics_settings(s);
  const bool custom = s.fluid == FluidKind::custom;
  const FluidPreset& preset = fluid_preset(s.fluid);
  const double vapour = custom ? s.vapour_pressure_Pa : preset.vapour_pressure_Pa;
  if (problems.empty() && !(vapour < op.inlet_pressure_Pa)) {
    problems.push_back({rule::dynamics_settings, strprintf("the fluid's vapour pressure %g bar is not below the inlet pressure %g bar: it "
                                                           "would boil in the inlet line",
                                                           vapour / units::bar, op.inlet_pressure_Pa / units::bar)});
  }
  if (!(std::isfinite(op.density_kg_m3) && op.density_kg_m3 > 0 && std::isfinite(op.viscosity_Pa_s) && op.viscosity_Pa_s > 0)) {
    problems.push_back({rule::dynamics_settings, strprintf("the operating point's density %g kg/m3 and viscosity %g mPa.s must be positive",
                                                           op.density_kg_m3, op.viscosity_Pa_s / units::mPa_s)});
  }
  if (!problems.empty()) return problems;
  FluidProperties f;
  f.liquid_density_kg_m3 = op.density_kg_m3;
  f.viscosity_Pa_s = op.viscosity_Pa_s;
  f.bulk_modulus_Pa = custom ? s.bulk_modulus_Pa : preset.bulk_modulus_Pa;
  f.bulk_modulus_pressure_slope = custom ? s.bulk_modulus_pressure_slope : preset.bulk_modulus_pressure_slope;
  f.vapour_pressure_Pa = custom ? s.vapour_pressure_Pa : preset.vapour_pressure_Pa;
  f.air_solubility = custom ? s.air_solubility : preset.air_solubility;
  f.free_air_fraction = s.free_air_fraction;
  f.polytropic_index = s.polytropic_index;
  f.air_saturation_pressure_Pa = s.air_saturation_pressure_Pa;
  return f;
}

FluidModel::FluidModel(const FluidProperties& f) : properties_(f) {
  const double alpha = f.free_air_fraction, rho0 = f.liquid_density_kg_m3;
  const double mass_at_reference = (1 - alpha) * rho0 + alpha * air_density_at_reference;  // per m³ at p_ref
  liquid_mass_fraction_ = (1 - alpha) * rho0 / mass_at_reference;
  free_air_volume_ = alpha / mass_at_reference;
  released_air_volume_ = f.air_saturation_pressure_Pa > 0 ? liquid_mass_fraction_ * f.air_solubility / rho0 : 0.0;
  floor_pressure_ = std::max(1.0, f.vapour_pressure_Pa);
  floor_density_ = density(floor_pressure_);
}

double FluidModel::liquid_specific_volume(double p) const {
  const double K0 = properties_.bulk_modulus_Pa, slope = properties_.bulk_modulus_pressure_slope;
  const double rho0 = properties_.liquid_density_kg_m3;
  // 1/ρ_l = (1/ρ_0)·(K/K_0)^(−1/K'), ln(K/K_0) = log1p(K'·(p − p_ref)/K_0); exp(−(p − p_ref)/K_0) for K' = 0.
  const double exponent = slope == 0 ? -(p - p_ref) / K0 : -std::log1p(slope * (p - p_ref) / K0) / slope;
  return std::exp(exponent) / rho0;
}

double FluidModel::liquid_enthalpy(double p) const {
  const double K0 = properties_.bulk_modulus_Pa, slope = properties_.bulk_modulus_pressure_slope;
  const double rho0 = properties_.liquid_density_kg_m3;
  if (slope == 0) return -K0 / rho0 * std::expm1(-(p - p_ref) / K0);
  // ∫ (K/K_0)^(−1/K') dp/ρ_0 = K_0/(ρ_0·K')·((K/K_0)^(1 − 1/K') − 1)/(1 − 1/K').
  const double log_ratio = std::log1p(slope * (p - p_ref) / K0);
  return K0 / (rho0 * slope) * power_primitive(log_ratio, 1 - 1 / slope);
}

namespace {
/// The released share's ramp r(y) of y = p/p_s: 1 − y below 1 − δ, 0 above 1 + δ, (1 + δ − y)²/(4δ) between
/// (continuous with its slope, so the mixture's compressibility has no jump at the onset); and r'(y).
double release_ramp(double y) {
  constexpr double d = release_onset_width;
  if (y >= 1 + d) return 0.0;
  if (y <= 1 - d) return 1 - y;
  return (1 + d - y) * (1 + d - y) / (4 * d);
}
double release_ramp_slope(double y) {
  constexpr double d = release_onset_width;
  if (y >= 1 + d) return 0.0;
  if (y <= 1 - d) return -1.0;
  return -(1 + d - y) / (2 * d);
}
/// ∫_{y1}^{y2} t^e dt.
double power_integral(double y1, double y2, double e) {
  return power_primitive(std::log(y2), e + 1) - power_primitive(std::log(y1), e + 1);
}
/// G(y) = ∫_{1+δ}^{y} t^(−a)·r(t) dt.
double release_primitive(double y, double a) {
  constexpr double d = release_onset_width;
  const double top = 1 + d, bottom = 1 - d;
  auto blend = [&](double to) {
    return (top * top * power_integral(top, to, -a) - 2 * top * power_integral(top, to, 1 - a) + power_integral(top, to, 2 - a)) /
           (4 * d);
  };
  if (y >= top) return 0.0;
  if (y >= bottom) return blend(y);
  return blend(bottom) + power_integral(bottom, y, -a) - power_integral(bottom, y, 1 - a);
}
}  // namespace

double FluidModel::released_volume(double p) const {
  if (released_air_volume_ == 0) return 0.0;
  const double y = p / properties_.air_saturation_pressure_Pa;
  const double r = release_ramp(y);
  return r == 0 ? 0.0 : released_air_volume_ * gas_expansion(1 / y) * r;
}

double FluidModel::released_volume_slope(double p) const {
  if (released_air_volume_ == 0) return 0.0;
  const double ps = properties_.air_saturation_pressure_Pa, y = p / ps, a = 1 / properties_.polytropic_index;
  const double r = release_ramp(y);
  if (r == 0) return 0.0;
  const double power = gas_expansion(1 / y);
  return released_air_volume_ / ps * (-a * power / y * r + power * release_ramp_slope(y));
}

double FluidModel::released_enthalpy(double p) const {
  // ∫ v_r dp = c_r·p_s·∫ y^(−1/n)·r(y) dy.
  if (released_air_volume_ == 0) return 0.0;
  const double ps = properties_.air_saturation_pressure_Pa;
  return released_air_volume_ * ps * release_primitive(p / ps, 1 / properties_.polytropic_index);
}

double FluidModel::specific_volume(double p) const {
  double v = liquid_mass_fraction_ * liquid_specific_volume(p);
  if (free_air_volume_ > 0) v += free_air_volume_ * gas_expansion(p_ref / p);
  return v + released_volume(p);
}

double FluidModel::specific_volume_slope(double p) const {
  const double K0 = properties_.bulk_modulus_Pa, slope = properties_.bulk_modulus_pressure_slope;
  const double inverse_n = 1 / properties_.polytropic_index;
  double dv = -liquid_mass_fraction_ * liquid_specific_volume(p) / (K0 + slope * (p - p_ref));
  if (free_air_volume_ > 0) dv -= inverse_n * free_air_volume_ * gas_expansion(p_ref / p) / p;
  return dv + released_volume_slope(p);
}

double FluidModel::effective_bulk_modulus(double p) const { return -specific_volume(p) / specific_volume_slope(p); }

double FluidModel::enthalpy(double p) const {
  p = std::max(p, floor_pressure_);
  double h = liquid_mass_fraction_ * liquid_enthalpy(p);
  if (free_air_volume_ > 0) {
    h += free_air_volume_ * p_ref * power_primitive(std::log(p / p_ref), 1 - 1 / properties_.polytropic_index);
  }
  h += released_enthalpy(p) - released_enthalpy(p_ref);
  return h;
}

double FluidModel::pressure(double rho, double guess) const {
  if (!(rho > floor_density_)) return floor_pressure_;
  const double K0 = properties_.bulk_modulus_Pa, slope = properties_.bulk_modulus_pressure_slope;
  const double rho0 = properties_.liquid_density_kg_m3;
  if (free_air_volume_ == 0) {
    // The liquid alone: K = K_0·(ρ/ρ_0)^K', p = p_ref + (K_0/K')·((ρ/ρ_0)^K' − 1) (K' = 0: K_0·ln(ρ/ρ_0)).
    const double log_ratio = std::log(rho * liquid_mass_fraction_ / rho0);
    const double p = p_ref + K0 * power_primitive(log_ratio, slope);
    if (released_air_volume_ == 0 || p >= (1 + release_onset_width) * properties_.air_saturation_pressure_Pa) {
      return std::max(p, floor_pressure_);
    }
  }
  // Safeguarded Newton on ln v(p) = −ln ρ, bracketed between the floor and a pressure where v is small enough.
  const double target = -std::log(rho);
  double low = floor_pressure_, high = std::max(guess, 2 * p_ref);
  while (std::log(specific_volume(high)) > target && high < 1e12) high *= 4;
  double p = guess > low && guess < high ? guess : 0.5 * (low + high);
  for (int i = 0; i < 100; ++i) {
    const double v = specific_volume(p);
    const double residual = std::log(v) - target;  // decreasing in p
    if (residual > 0) low = p; else high = p;
    const double step = residual / (specific_volume_slope(p) / v);
    double next = p - step;
    if (!(next > low && next < high)) next = 0.5 * (low + high);
    if (std::abs(next - p) <= 1e-13 * p) return next;
    p = next;
  }
  return p;
}

double FluidModel::gas_expansion(double pressure_ratio) const {
  const double n = properties_.polytropic_index;
  return n == 1 ? pressure_ratio : std::pow(pressure_ratio, 1 / n);
}

FluidModel::State FluidModel::state(double rho, double guess) const {
  State out;
  out.pressure_Pa = pressure(rho, guess);
  const double p = out.pressure_Pa;
  if (!(rho > floor_density_)) {
    out.enthalpy_J_kg = enthalpy(p);
    return out;
  }
  const double K0 = properties_.bulk_modulus_Pa, slope = properties_.bulk_modulus_pressure_slope;
  const double rho0 = properties_.liquid_density_kg_m3;
  const bool liquid = free_air_volume_ == 0 && (released_air_volume_ == 0 || p >= (1 + release_onset_width) * properties_.air_saturation_pressure_Pa);
  if (liquid && std::abs(slope - 1) > 1e-3) {  // (near K' = 1 the difference would lose digits)
    // The liquid alone: dp/dρ = K(p)/ρ, and since (K/K_0)^(1/K') = ρ/ρ_0 the enthalpy needs no power:
    // h = (K/ρ − K_0/ρ_0)/(K' − 1) (K' = 0: (K_0/ρ_0)·(1 − ρ_0/ρ)).
    const double K = K0 + slope * (p - p_ref);
    out.pressure_density_slope = K / rho;
    out.enthalpy_J_kg = (K / rho - K0 / rho0) / (slope - 1) - released_enthalpy(p_ref);
    return out;
  }
  out.pressure_density_slope = pressure_density_slope(rho, p);
  out.enthalpy_J_kg = enthalpy(p);
  return out;
}

double FluidModel::pressure_density_slope(double rho, double p) const {
  if (!(rho > floor_density_)) return 0.0;
  const double v = specific_volume(p);
  return -v * v / specific_volume_slope(p);  // ρ = 1/v: dρ/dp = −(dv/dp)/v²
}

double FluidModel::air_volume_fraction(double p) const {
  p = std::max(p, floor_pressure_);
  double air = 0;
  if (free_air_volume_ > 0) air += free_air_volume_ * gas_expansion(p_ref / p);
  return (air + released_volume(p)) / specific_volume(p);
}

double FluidModel::void_fraction(double rho, double p) const {
  if (rho > floor_density_) return air_volume_fraction(p);
  const double vapour = 1 - rho / floor_density_;
  return vapour + (1 - vapour) * air_volume_fraction(floor_pressure_);
}

}  // namespace gerotor
