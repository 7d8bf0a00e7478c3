// The chamber dynamics as JSON, CSV and a readable report (engineering units, labelled; declared in
// results_io.hpp; docs/chamber-dynamics.md). Chambers are numbered from 1, as everywhere else.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gerotor/results_io.hpp"
#include "gerotor/text.hpp"
#include "quantity_rows.hpp"

namespace gerotor {
namespace {

using detail::Quantity;
constexpr double lpm = units::litre_per_min;
constexpr double bar = units::bar;

const ChamberDynamicsResult& dynamics_of(const Analysis& analysis) { return analysis.dynamics().value(); }

std::vector<std::string> model_notes(const Design& d, const ChamberDynamicsResult& r) {
  const FluidProperties& f = r.fluid;
  return {
      "0-D chambers: the mass in each chamber is the state, its pressure the fluid's p(m/V) (compressible liquid, free and "
      "released air, vapour below the vapour pressure)",
      strprintf("ports at fixed pressures; chamber-port flow through the port overlap by an orifice law (Cd %.3g x tanh(2 lambda / "
                "lambda_crit)); face leakage port to port outside the chambers (refined inter-face model)",
                d.dynamics.discharge_coefficient),
      "tip leakage between every pair of neighbouring chambers by the refined tip-gap law at their pressure difference",
      strprintf("air released at equilibrium below %.4g bar (Henry's law, Ostwald coefficient %.3g); no release time constant yet",
                f.air_saturation_pressure_Pa / bar, f.air_solubility),
      "periodic steady state by CVODE (BDF, analytic Jacobian), period after period until each chamber repeats its neighbour's "
      "state of one flow period before",
  };
}

std::vector<Quantity> dynamics_quantities(const ChamberDynamicsResult& r) {
  const ChamberDynamicsSummary& s = r.summary;
  return {
      {"theoretical_flow_L_min", s.theoretical_flow_m3_s / lpm, "L/min", "real ports, incompressible"},
      {"delivered_flow_L_min", s.delivered_flow_m3_s / lpm, "L/min", "into the outlet line, less the face leakage"},
      {"inlet_flow_L_min", s.inlet_flow_m3_s / lpm, "L/min", "out of the inlet line"},
      {"volumetric_efficiency", s.volumetric_efficiency, "1", "delivered / theoretical"},
      {"leakage_share", s.leakage_share, "1", "tip gaps across the lands and the faces, of the theoretical flow"},
      {"filling_share", s.filling_share, "1", "mass short at inlet closing, of the theoretical flow"},
      {"compression_share", s.compression_share, "1", "the rest: compression, backflow at outlet opening"},
      {"land_tip_leakage_L_min", s.land_tip_leakage_m3_s / lpm, "L/min", "tip gaps between chambers of the two sides"},
      {"face_leakage_L_min", s.face_leakage_m3_s / lpm, "L/min", "outlet port to inlet port over the faces"},
      {"peak_pressure_bar", s.peak.pressure_Pa / bar, "bar", "highest chamber pressure"},
      {"peak_pressure_angle_deg", s.peak.shaft_angle_rad / units::degree, "deg", "where"},
      {"peak_pressure_chamber", static_cast<double>(s.peak.chamber + 1), "1", "which chamber (from 1)"},
      {"minimum_pressure_bar", s.minimum.pressure_Pa / bar, "bar", "lowest chamber pressure"},
      {"minimum_pressure_angle_deg", s.minimum.shaft_angle_rad / units::degree, "deg", "where"},
      {"minimum_pressure_chamber", static_cast<double>(s.minimum.chamber + 1), "1", "which chamber (from 1)"},
      {"delivered_flow_ripple_L_min", s.delivered_flow_ripple_m3_s / lpm, "L/min", "peak to peak"},
      {"delivered_flow_harmonic_1_L_min", s.delivered_flow_harmonics_m3_s[0] / lpm, "L/min", "amplitude at (Z-1) x shaft frequency"},
      {"delivered_flow_harmonic_2_L_min", s.delivered_flow_harmonics_m3_s[1] / lpm, "L/min", "at 2 (Z-1) x shaft frequency"},
      {"delivered_flow_harmonic_3_L_min", s.delivered_flow_harmonics_m3_s[2] / lpm, "L/min", "at 3 (Z-1) x shaft frequency"},
      {"mean_shaft_torque_Nmm", s.mean_shaft_torque_Nm / units::N_mm, "N.mm", "from the chamber pressures"},
      {"shaft_torque_ripple_Nmm", s.shaft_torque_ripple_Nm / units::N_mm, "N.mm", "peak to peak"},
      {"below_saturation_share", s.below_saturation_share, "1", "of the revolution, some chamber below the air saturation pressure"},
      {"vapour_share", s.vapour_share, "1", "of the revolution, some chamber holding vapour"},
      {"max_void_fraction", s.max_void_fraction, "1", "largest air and vapour volume share of a chamber"},
      {"shaft_power_W", s.shaft_power_W, "W", "pressure work on the shaft"},
      {"hydraulic_power_W", s.hydraulic_power_W, "W", "enthalpy out of the outlet port less into the inlet port"},
      {"orifice_dissipation_W", s.orifice_dissipation_W, "W", "in the port openings"},
      {"tip_dissipation_W", s.tip_dissipation_W, "W", "in the tip gaps"},
      {"energy_residual_W", s.energy_residual_W, "W", "shaft - hydraulic - dissipations - stored change"},
      {"mass_in_g_per_rev", s.mass_in_kg_per_rev * 1e3, "g", "drawn through the inlet port per revolution"},
      {"mass_out_g_per_rev", s.mass_out_kg_per_rev * 1e3, "g", "delivered through the outlet port per revolution"},
      {"mass_residual", s.mass_residual, "1", "(in - out - stored change) / in"},
      {"flow_periods", static_cast<double>(r.solver.periods), "1", "integrated to the periodic steady state"},
      {"periodic_residual_bar", r.solver.periodic_residual_Pa / bar, "bar", "last period's largest change"},
      {"solver_steps", static_cast<double>(r.solver.steps), "1", "CVODE steps"},
      {"rhs_evaluations", static_cast<double>(r.solver.rhs_evaluations), "1", "right-hand sides evaluated"},
  };
}

const char* fluid_text(const Design& d) { return fluid_preset(d.dynamics.fluid).description; }

}  // namespace

std::string dynamics_to_json(const Analysis& analysis) {
  const Design& d = analysis.design();
  const ChamberDynamicsResult& r = dynamics_of(analysis);
  const FluidProperties& f = r.fluid;
  nlohmann::ordered_json root;
  root["format"] = dynamics_format;
  root["version"] = dynamics_format_version;
  root["design_name"] = d.name;
  root["fluid"] = {{"kind", fluid_kind_name(d.dynamics.fluid)},
                   {"description", fluid_text(d)},
                   {"density_kg_m3", f.liquid_density_kg_m3},
                   {"viscosity_mPa_s", f.viscosity_Pa_s / units::mPa_s},
                   {"bulk_modulus_MPa", f.bulk_modulus_Pa / units::MPa},
                   {"bulk_modulus_pressure_slope", f.bulk_modulus_pressure_slope},
                   {"vapour_pressure_bar", f.vapour_pressure_Pa / bar},
                   {"air_solubility", f.air_solubility},
                   {"free_air_fraction", f.free_air_fraction},
                   {"polytropic_index", f.polytropic_index},
                   {"air_saturation_pressure_bar", f.air_saturation_pressure_Pa / bar}};
  root["settings"] = {{"discharge_coefficient", d.dynamics.discharge_coefficient},
                      {"critical_flow_number", d.dynamics.critical_flow_number},
                      {"pressure_tolerance_bar", d.dynamics.pressure_tolerance_Pa / bar},
                      {"periodic_tolerance_bar", d.dynamics.periodic_tolerance_Pa / bar},
                      {"max_periods", d.dynamics.max_periods}};
  root["model"] = model_notes(d, r);
  nlohmann::ordered_json summary = nlohmann::ordered_json::object();
  for (const Quantity& q : dynamics_quantities(r)) summary[q.key] = q.value;
  root["summary"] = summary;
  nlohmann::ordered_json angles = nlohmann::ordered_json::array();
  for (std::size_t j = 0; j < r.angle_count(); ++j) {
    nlohmann::ordered_json pressures = nlohmann::ordered_json::array(), voids = nlohmann::ordered_json::array();
    for (int k = 0; k < r.chamber_count; ++k) {
      pressures.push_back(r.chamber_pressure_Pa[r.index(j, k)] / bar);
      voids.push_back(r.chamber_void_fraction[r.index(j, k)]);
    }
    angles.push_back({{"shaft_angle_deg", r.shaft_angle_rad[j] / units::degree},
                      {"delivered_flow_L_min", r.delivered_flow_m3_s[j] / lpm},
                      {"inlet_flow_L_min", r.inlet_flow_m3_s[j] / lpm},
                      {"shaft_torque_Nmm", r.shaft_torque_Nm[j] / units::N_mm},
                      {"chamber_pressure_bar", pressures},
                      {"chamber_void_fraction", voids}});
  }
  root["per_angle"] = angles;
  return root.dump(2) + "\n";
}

std::string dynamics_revolution_to_csv(const Analysis& analysis) {
  const ChamberDynamicsResult& r = dynamics_of(analysis);
  const int Z = r.chamber_count;
  std::string csv = "shaft_angle_deg,delivered_flow_L_min,inlet_flow_L_min,shaft_torque_Nmm";
  for (int k = 1; k <= Z; ++k) csv += strprintf(",chamber_%d_pressure_bar", k);
  for (int k = 1; k <= Z; ++k) csv += strprintf(",chamber_%d_void_fraction", k);
  for (int k = 1; k <= Z; ++k) csv += strprintf(",chamber_%d_inlet_flow_L_min,chamber_%d_outlet_flow_L_min", k, k);
  csv += "\n";
  for (std::size_t j = 0; j < r.angle_count(); ++j) {
    csv += strprintf("%.10g,%.10g,%.10g,%.10g", r.shaft_angle_rad[j] / units::degree, r.delivered_flow_m3_s[j] / lpm,
                     r.inlet_flow_m3_s[j] / lpm, r.shaft_torque_Nm[j] / units::N_mm);
    for (int k = 0; k < Z; ++k) csv += strprintf(",%.10g", r.chamber_pressure_Pa[r.index(j, k)] / bar);
    for (int k = 0; k < Z; ++k) csv += strprintf(",%.6g", r.chamber_void_fraction[r.index(j, k)]);
    for (int k = 0; k < Z; ++k) {
      csv += strprintf(",%.10g,%.10g", r.inlet_port_flow_m3_s[r.index(j, k)] / lpm, r.outlet_port_flow_m3_s[r.index(j, k)] / lpm);
    }
    csv += "\n";
  }
  return csv;
}

std::string dynamics_summary_to_csv(const Analysis& analysis) { return detail::quantities_to_csv(dynamics_quantities(dynamics_of(analysis))); }

std::string dynamics_report_text(const Analysis& analysis) {
  const Design& d = analysis.design();
  const ChamberDynamicsResult& r = dynamics_of(analysis);
  const ChamberDynamicsSummary& s = r.summary;
  const FluidProperties& f = r.fluid;
  const FluidPreset& preset = fluid_preset(d.dynamics.fluid);
  const int Z = d.geometry.tooth_count;
  std::string t;
  t += strprintf("Gerotor Studio chamber dynamics: %s\n", d.name.empty() ? "(unnamed design)" : d.name.c_str());
  t += strprintf("  %.4g bar -> %.4g bar at %.6g rpm; fluid: %s\n", d.operating.inlet_pressure_Pa / bar, d.operating.outlet_pressure_Pa / bar,
                 d.operating.speed_rad_s / units::rpm, fluid_text(d));
  t += strprintf("  bulk modulus %.5g MPa (dK/dp %.3g), vapour pressure %.4g bar, air solubility %.3g, free air %.3g %%, air saturated "
                 "at %.4g bar; density %.5g kg/m3, viscosity %.4g mPa.s (the operating point's)\n",
                 f.bulk_modulus_Pa / units::MPa, f.bulk_modulus_pressure_slope, f.vapour_pressure_Pa / bar, f.air_solubility,
                 100 * f.free_air_fraction, f.air_saturation_pressure_Pa / bar, f.liquid_density_kg_m3, f.viscosity_Pa_s / units::mPa_s);
  if (d.dynamics.fluid != FluidKind::custom &&
      (std::abs(f.liquid_density_kg_m3 / preset.typical_density_kg_m3 - 1) > 0.1 ||
       std::abs(std::log(f.viscosity_Pa_s / preset.typical_viscosity_Pa_s)) > std::log(3.0))) {
    t += strprintf("  NOTE: this fluid is typically %.4g kg/m3 and %.3g mPa.s: check that the operating point's density and viscosity "
                   "describe it\n",
                   preset.typical_density_kg_m3, preset.typical_viscosity_Pa_s / units::mPa_s);
  }
  t += "\nModel (docs/chamber-dynamics.md)\n";
  for (const std::string& note : model_notes(d, r)) t += "  - " + note + "\n";
  const VolumetricResult& v = analysis.volumetric();
  t += "\nDelivery\n";
  t += strprintf("  theoretical flow (real ports, incompressible)  %10.4f L/min\n", s.theoretical_flow_m3_s / lpm);
  t += strprintf("  delivered flow                                 %10.4f L/min   eta_vol %.2f %%\n", s.delivered_flow_m3_s / lpm,
                 100 * s.volumetric_efficiency);
  t += strprintf("    losses: leakage %.2f %% (tip gaps across the lands %.4f L/min, faces %.4f L/min), filling %.2f %%, compression "
                 "%.2f %%\n",
                 100 * s.leakage_share, s.land_tip_leakage_m3_s / lpm, s.face_leakage_m3_s / lpm, 100 * s.filling_share,
                 100 * s.compression_share);
  t += strprintf("  incompressible, real ports (refined leakage)  %10.4f L/min   eta_vol %.2f %%\n", v.refined.real_flow_m3_s / lpm,
                 100 * v.refined.volumetric_efficiency);
  t += "\nChamber pressures\n";
  t += strprintf("  peak     %8.4f bar (chamber %d at %.2f deg)\n", s.peak.pressure_Pa / bar, s.peak.chamber + 1,
                 s.peak.shaft_angle_rad / units::degree);
  t += strprintf("  minimum  %8.4f bar (chamber %d at %.2f deg)\n", s.minimum.pressure_Pa / bar, s.minimum.chamber + 1,
                 s.minimum.shaft_angle_rad / units::degree);
  t += strprintf("  some chamber below the air saturation pressure during %.1f %% of the revolution, holding vapour during %.1f %%; "
                 "largest void fraction %.2f %%\n",
                 100 * s.below_saturation_share, 100 * s.vapour_share, 100 * s.max_void_fraction);
  const double shaft_hz = d.operating.speed_rad_s / (2 * std::numbers::pi);
  t += "\nRipple\n";
  t += strprintf("  delivered flow %.4f L/min peak to peak (%.2f %% of its mean); harmonics %.4f, %.4f, %.4f L/min at %.5g, %.5g, %.5g Hz\n",
                 s.delivered_flow_ripple_m3_s / lpm,
                 s.delivered_flow_m3_s != 0 ? 100 * s.delivered_flow_ripple_m3_s / std::abs(s.delivered_flow_m3_s) : 0.0,
                 s.delivered_flow_harmonics_m3_s[0] / lpm, s.delivered_flow_harmonics_m3_s[1] / lpm, s.delivered_flow_harmonics_m3_s[2] / lpm,
                 (Z - 1) * shaft_hz, 2 * (Z - 1) * shaft_hz, 3 * (Z - 1) * shaft_hz);
  t += strprintf("  shaft torque from the chamber pressures: mean %.4f N.mm, ripple %.4f N.mm peak to peak (incompressible, real "
                 "ports: %.4f N.mm)\n",
                 s.mean_shaft_torque_Nm / units::N_mm, s.shaft_torque_ripple_Nm / units::N_mm,
                 analysis.mechanical().mean_shaft_pressure_torque_Nm / units::N_mm);
  t += "\nPower balance, W\n";
  t += strprintf("  shaft %.5g = hydraulic %.5g + port orifices %.5g + tip gaps %.5g (residual %.3g)\n", s.shaft_power_W,
                 s.hydraulic_power_W, s.orifice_dissipation_W, s.tip_dissipation_W, s.energy_residual_W);
  t += strprintf("\nSolver: CVODE BDF, %d flow periods to the periodic state (last change %.3g bar), %ld steps, %ld right-hand sides; "
                 "mass balance residual %.2g\n",
                 r.solver.periods, r.solver.periodic_residual_Pa / bar, r.solver.steps, r.solver.rhs_evaluations, s.mass_residual);
  return t;
}

}  // namespace gerotor
