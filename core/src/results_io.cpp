// Analysis results as JSON, CSV and a readable text report (engineering units, labelled).
#include "gerotor/results_io.hpp"

#include <vector>

#include <nlohmann/json.hpp>

#include "gerotor/text.hpp"
#include "quantity_rows.hpp"

namespace gerotor {
namespace {

using detail::Quantity;

std::vector<Quantity> summary_quantities(const Analysis& analysis) {
  const Design& design = analysis.design();
  const GeometricAnalysis& a = analysis.geometry();
  const GeometricFigures& f = a.figures;
  const GeometricSummary& s = a.summary;
  const VolumetricResult& v = analysis.volumetric();
  const PortGeometry& p = analysis.flow().ports;
  const double speed_rpm = design.operating.speed_rad_s / units::rpm;
  return {
      {"inner_tip_radius_mm", f.inner_tip_radius_m / units::mm, "mm", "inner rotor tip radius R2+e-S"},
      {"inner_root_radius_mm", f.inner_root_radius_m / units::mm, "mm", "inner rotor root radius R2-e-S"},
      {"outer_lobe_tip_radius_mm", f.outer_lobe_tip_radius_m / units::mm, "mm", "outer lobe tip radius R2-S"},
      {"outer_root_radius_mm", f.outer_root_radius_m / units::mm, "mm", "outer root radius (G or envelope)"},
      {"inner_pitch_radius_mm", f.inner_pitch_radius_m / units::mm, "mm", "inner pitch radius (Z-1)e"},
      {"outer_pitch_radius_mm", f.outer_pitch_radius_m / units::mm, "mm", "outer pitch radius Z*e"},
      {"min_curvature_radius_mm", f.min_curvature_radius_m / units::mm, "mm",
       "least curvature radius of the arc-centre path (S must stay below)"},
      {"inner_profile_area_mm2", f.inner_profile_area_m2 / units::mm2, "mm2", "area inside the inner profile"},
      {"outer_profile_area_mm2", f.outer_profile_area_m2 / units::mm2, "mm2", "area inside the outer profile"},
      {"chamber_area_sum_mm2", f.chamber_area_sum_m2 / units::mm2, "mm2", "sum of all chamber areas (constant)"},
      {"displacement_cm3_per_rev", s.displacement_m3_per_rev / units::cm3, "cm3/rev",
       "displacement (Z-1)*H*(A_max-A_min)"},
      {"displacement_closed_form_cm3_per_rev", s.displacement_closed_form_m3_per_rev / units::cm3, "cm3/rev",
       "displacement from the closed form (check)"},
      {"chamber_volume_min_mm3", s.minimum.volume_m3 / units::mm3, "mm3", "least chamber volume (dead volume)"},
      {"chamber_volume_min_shaft_angle_deg", s.minimum.shaft_angle_rad / units::degree, "deg",
       "a shaft angle where the least volume occurs"},
      {"chamber_volume_min_position_deg", s.minimum.gap_centre_angle_rad / units::degree, "deg",
       "where the smallest chamber is centred, about the outer centre (0 = +x)"},
      {"chamber_volume_max_mm3", s.maximum.volume_m3 / units::mm3, "mm3", "largest chamber volume"},
      {"chamber_volume_max_shaft_angle_deg", s.maximum.shaft_angle_rad / units::degree, "deg",
       "a shaft angle where the largest volume occurs"},
      {"chamber_volume_max_position_deg", s.maximum.gap_centre_angle_rad / units::degree, "deg",
       "where the largest chamber is centred, about the outer centre (0 = +x)"},
      {"speed_rpm", speed_rpm, "rpm", "shaft speed"},
      {"theoretical_flow_L_min", s.mean_theoretical_flow_m3_s / units::litre_per_min, "L/min",
       "mean theoretical flow D*n"},
      {"ideal_flow_max_L_min", s.ideal_flow_max_m3_s / units::litre_per_min, "L/min",
       "largest instantaneous theoretical flow, ideal ports"},
      {"ideal_flow_min_L_min", s.ideal_flow_min_m3_s / units::litre_per_min, "L/min",
       "least instantaneous theoretical flow, ideal ports"},
      {"flow_irregularity", s.flow_irregularity, "1", "(Q_max-Q_min)/Q_mean with ideal ports"},
      {"flow_period_deg", s.flow_period_rad / units::degree, "deg", "period of the flow pattern, 360/(Z-1)"},
      {"outlet_open_deg", p.outlet_open_rad / units::degree, "deg", "outlet port opening edge, about the outer centre"},
      {"outlet_close_deg", p.outlet_close_rad / units::degree, "deg", "outlet port closing edge"},
      {"inlet_open_deg", p.inlet_open_rad / units::degree, "deg", "inlet port opening edge"},
      {"inlet_close_deg", p.inlet_close_rad / units::degree, "deg", "inlet port closing edge"},
      {"port_inner_radius_mm", p.inner_radius_m / units::mm, "mm", "ports' inner bound, about the inner centre"},
      {"port_outer_radius_mm", p.outer_radius_m / units::mm, "mm", "ports' outer bound, about the outer centre"},
      {"outlet_area_mm2", p.outlet_area_m2 / units::mm2, "mm2", "outlet port area"},
      {"inlet_area_mm2", p.inlet_area_m2 / units::mm2, "mm2", "inlet port area"},
      {"land_length_sup_mm", p.land_length_at_largest_m / units::mm, "mm",
       "l_sup: least distance between the ports across the land at the largest chamber (x > e)"},
      {"land_length_inf_mm", p.land_length_at_smallest_m / units::mm, "mm",
       "l_inf: least distance between the ports across the land at the smallest chamber (x < e)"},
      {"film_width_sup_mm", p.film_width_at_largest_m / units::mm, "mm", "b_sup: bore to outside diameter along +x"},
      {"film_width_inf_mm", p.film_width_at_smallest_m / units::mm, "mm", "b_inf: bore to outside diameter along -x"},
      {"theoretical_flow_real_ports_L_min", v.theoretical_flow_real_ports_m3_s / units::litre_per_min, "L/min",
       "mean theoretical flow with the real ports (Eq. 3)"},
      {"flow_irregularity_real_ports", v.irregularity_real_ports, "1", "(Q_max-Q_min)/Q_mean, real ports, table angles"},
      {"trapped_volume_cm3_per_rev", analysis.flow().trapped_volume_per_rev_m3 / units::cm3, "cm3/rev",
       "volume change of sealed chambers per revolution (trapped volume)"},
      {"leak_paths", v.mean_leak_paths, "1", "transition contacts between chambers of different pressure, per angle"},
      {"leak_path_equivalent_radius_mm", v.mean_equivalent_radius_m / units::mm, "mm",
       "mean equivalent radius 1/(1/S + curvature of the flank) at the leak paths"},
      {"paper_inter_profile_leakage_L_min", v.paper.inter_profile_m3_s / units::litre_per_min, "L/min",
       "paper model: vena contracta through jp (Eq. 4)"},
      {"paper_inter_face_leakage_L_min", v.paper.inter_face_m3_s / units::litre_per_min, "L/min",
       "paper model: four Poiseuille films (Eqs. 5-7)"},
      {"paper_real_flow_L_min", v.paper.real_flow_m3_s / units::litre_per_min, "L/min", "paper model: Q_r"},
      {"paper_volumetric_efficiency", v.paper.volumetric_efficiency, "1", "paper model: Q_r/Q_th"},
      {"refined_inter_profile_leakage_L_min", v.refined.inter_profile_m3_s / units::litre_per_min, "L/min",
       "refined model: viscous + inertial tip-gap flow"},
      {"refined_inter_face_leakage_L_min", v.refined.inter_face_m3_s / units::litre_per_min, "L/min",
       "refined model: Poiseuille films over the rotor faces"},
      {"refined_couette_sup_L_min", v.refined.couette_at_largest_m3_s / units::litre_per_min, "L/min",
       "refined model: Couette drag across the land at the largest chamber (negative: into the outlet)"},
      {"refined_couette_inf_L_min", v.refined.couette_at_smallest_m3_s / units::litre_per_min, "L/min",
       "refined model: Couette drag across the land at the smallest chamber"},
      {"refined_real_flow_L_min", v.refined.real_flow_m3_s / units::litre_per_min, "L/min", "refined model: Q_r"},
      {"refined_volumetric_efficiency", v.refined.volumetric_efficiency, "1", "refined model: Q_r/Q_th"},
      {"inner_pressure_torque_Nmm", analysis.mechanical().mean_inner_pressure_torque_Nm * 1e3, "N.mm",
       "mean pressure torque on the inner rotor, opposing the rotation"},
      {"outer_pressure_torque_Nmm", analysis.mechanical().mean_outer_pressure_torque_Nm * 1e3, "N.mm",
       "mean pressure torque on the outer rotor, about its centre"},
      {"shaft_pressure_torque_Nmm", analysis.mechanical().mean_shaft_pressure_torque_Nm * 1e3, "N.mm",
       "mean pressure torque at the shaft, inner + (Z-1)/Z outer"},
      {"ideal_shaft_pressure_torque_Nmm", analysis.mechanical().ideal_shaft_pressure_torque_Nm * 1e3, "N.mm", "dP*D/(2 pi)"},
      {"pressure_power_W", analysis.mechanical().pressure_power_W, "W", "W_pt (Eq. 15)"},
      {"hydraulic_power_W", analysis.mechanical().hydraulic_power_W, "W", "W_hyd = Q_r dP (Eq. 8)"},
      {"equivalent_ring_radius_inner_mm", analysis.mechanical().viscous.ring_radius_inner_m / units::mm, "mm", "r_er of the inner rotor"},
      {"equivalent_ring_radius_outer_mm", analysis.mechanical().viscous.ring_radius_outer_m / units::mm, "mm", "r_er of the outer rotor"},
      {"face_area_inner_mm2", analysis.mechanical().viscous.face_area_inner_m2 / units::mm2, "mm2", "one face of the inner rotor"},
      {"face_area_outer_mm2", analysis.mechanical().viscous.face_area_outer_m2 / units::mm2, "mm2", "one face of the outer rotor"},
      {"viscous_gradient_length_mm", analysis.mechanical().viscous.gradient_length_m / units::mm, "mm",
       "L in dp/dx = dP/L (paper viscous model): the mean land length"},
      {"paper_viscous_torque_inner_Nmm", analysis.mechanical().viscous.paper_torque_inner_Nm * 1e3, "N.mm", "Eq. 10, two faces"},
      {"paper_viscous_torque_outer_Nmm", analysis.mechanical().viscous.paper_torque_outer_Nm * 1e3, "N.mm", "Eq. 11, two faces"},
      {"paper_viscous_power_W", analysis.mechanical().viscous.paper_power_W, "W", "W_vt (Eq. 9), equivalent rings"},
      {"refined_viscous_torque_inner_Nmm", analysis.mechanical().viscous.refined_torque_inner_Nm * 1e3, "N.mm",
       "exact Couette face integrals, two faces"},
      {"refined_viscous_torque_outer_Nmm",
       (analysis.mechanical().viscous.refined_torque_outer_faces_Nm + analysis.mechanical().viscous.refined_torque_outer_diameter_Nm) * 1e3,
       "N.mm", "exact Couette face integrals and the outside-diameter film"},
      {"refined_viscous_power_W", analysis.mechanical().viscous.refined_power_W, "W", "refined W_vt"},
      {"paper_mechanical_efficiency", analysis.mechanical().paper_mechanical_efficiency, "1",
       "W_hyd/(W_hyd + W_vt + W_pt), as the paper defines it"},
      {"hydromechanical_efficiency_paper_viscous", analysis.mechanical().hydromechanical_efficiency_paper_viscous, "1",
       "W_pt/(W_pt + W_vt), energy-consistent, paper viscous model"},
      {"hydromechanical_efficiency", analysis.mechanical().hydromechanical_efficiency_refined_viscous, "1",
       "W_pt/(W_pt + W_vt), energy-consistent, refined viscous model"},
      {"total_efficiency", analysis.mechanical().total_efficiency, "1", "eta_vol (headline) x eta_hm"},
      {"shaft_power_W", analysis.mechanical().shaft_power_W, "W", "W_pt + W_vt (refined)"},
  };
}

}  // namespace

std::string analysis_to_json(const Analysis& analysis) {
  const Design& design = analysis.design();
  const GeometricAnalysis& a = analysis.geometry();
  nlohmann::ordered_json root;
  root["format"] = analysis_format;
  root["version"] = analysis_format_version;
  root["design_name"] = design.name;
  root["valid"] = true;
  root["outer_rotor"] = to_string(design.geometry.outer_kind);
  root["tooth_count"] = design.geometry.tooth_count;
  nlohmann::ordered_json summary = nlohmann::ordered_json::object();
  for (const Quantity& q : summary_quantities(analysis)) summary[q.key] = q.value;
  root["summary"] = summary;
  root["headline_leakage_model"] = to_string(design.leakage.model);
  const RevolutionTable& t = a.revolution;
  nlohmann::ordered_json revolution;
  // The table's step (revolution_step_rad), and the requested one where that had to be shortened.
  const double step_rad = analysis.rotors().resolution().angular_step_rad;
  revolution["angular_step_deg"] = step_rad / units::degree;
  if (step_rad != design.resolution.angular_step_rad) {
    revolution["requested_angular_step_deg"] = design.resolution.angular_step_rad / units::degree;
  }
  std::vector<double> angles;
  std::vector<std::vector<double>> volumes;
  std::vector<double> flows, theoretical, real;
  std::vector<std::vector<double>> inlet, outlet;
  const PortTable& ports = analysis.flow().port_table;
  for (std::size_t j = 0; j < t.angle_count(); ++j) {
    angles.push_back(t.shaft_angle_rad[j] / units::degree);
    std::vector<double> row, row_in, row_out;
    for (int k = 0; k < t.chamber_count; ++k) {
      row.push_back(t.volume(j, k) / units::mm3);
      row_in.push_back(ports.inlet_overlap_m2[ports.index(j, k)] / units::mm2);
      row_out.push_back(ports.outlet_overlap_m2[ports.index(j, k)] / units::mm2);
    }
    volumes.push_back(std::move(row));
    inlet.push_back(std::move(row_in));
    outlet.push_back(std::move(row_out));
    flows.push_back(t.ideal_flow_m3_s[j] / units::litre_per_min);
    theoretical.push_back(analysis.volumetric().theoretical_flow_real_ports_m3_s_per_angle[j] / units::litre_per_min);
    real.push_back(analysis.volumetric().real_flow_m3_s_per_angle[j] / units::litre_per_min);
  }
  revolution["shaft_angle_deg"] = angles;
  revolution["chamber_volume_mm3"] = volumes;
  revolution["ideal_flow_L_min"] = flows;
  revolution["theoretical_flow_L_min"] = theoretical;
  revolution["real_flow_L_min"] = real;
  revolution["chamber_inlet_overlap_mm2"] = inlet;
  revolution["chamber_outlet_overlap_mm2"] = outlet;
  std::vector<double> shaft_torque;
  for (double t_Nm : analysis.mechanical().shaft_pressure_torque_Nm_per_angle) shaft_torque.push_back(t_Nm * 1e3);
  revolution["shaft_pressure_torque_Nmm"] = shaft_torque;
  root["revolution"] = revolution;
  return root.dump(2) + "\n";
}

std::string revolution_to_csv(const Analysis& analysis) {
  const RevolutionTable& t = analysis.geometry().revolution;
  const PortTable& ports = analysis.flow().port_table;
  std::string csv = "shaft_angle_deg";
  for (int k = 0; k < t.chamber_count; ++k) csv += strprintf(",chamber_%d_volume_mm3", k + 1);
  csv += ",total_volume_mm3,ideal_flow_L_min,theoretical_flow_L_min,real_flow_L_min";
  for (int k = 0; k < t.chamber_count; ++k) csv += strprintf(",chamber_%d_inlet_mm2,chamber_%d_outlet_mm2", k + 1, k + 1);
  csv += "\n";
  for (std::size_t j = 0; j < t.angle_count(); ++j) {
    csv += strprintf("%.10g", t.shaft_angle_rad[j] / units::degree);
    double total = 0;
    for (int k = 0; k < t.chamber_count; ++k) {
      csv += strprintf(",%.10g", t.volume(j, k) / units::mm3);
      total += t.volume(j, k);
    }
    csv += strprintf(",%.10g,%.10g,%.10g,%.10g", total / units::mm3, t.ideal_flow_m3_s[j] / units::litre_per_min,
                     analysis.volumetric().theoretical_flow_real_ports_m3_s_per_angle[j] / units::litre_per_min,
                     analysis.volumetric().real_flow_m3_s_per_angle[j] / units::litre_per_min);
    for (int k = 0; k < t.chamber_count; ++k) {
      csv += strprintf(",%.10g,%.10g", ports.inlet_overlap_m2[ports.index(j, k)] / units::mm2,
                       ports.outlet_overlap_m2[ports.index(j, k)] / units::mm2);
    }
    csv += "\n";
  }
  return csv;
}

std::string summary_to_csv(const Analysis& analysis) { return detail::quantities_to_csv(summary_quantities(analysis)); }

std::string analysis_report_text(const Analysis& analysis) {
  const Design& design = analysis.design();
  const GeometricAnalysis& a = analysis.geometry();
  const VolumetricResult& v = analysis.volumetric();
  const PortGeometry& p = analysis.flow().ports;
  const RotorGeometry& g = design.geometry;
  const OperatingPoint& o = design.operating;
  const GeometricFigures& f = a.figures;
  const GeometricSummary& s = a.summary;
  std::string r;
  r += strprintf("Gerotor Studio analysis: %s\n", design.name.empty() ? "(unnamed design)" : design.name.c_str());
  r += "Design is VALID (every validity rule of docs/geometry.md passes).\n\n";
  r += "Design\n";
  r += strprintf("  teeth Z (outer / inner)        %d / %d\n", g.tooth_count, g.tooth_count - 1);
  r += strprintf("  lobe centre radius R2          %10.4f mm\n", g.lobe_centre_radius_m / units::mm);
  r += strprintf("  eccentricity e                 %10.4f mm\n", g.eccentricity_m / units::mm);
  r += strprintf("  lobe radius S                  %10.4f mm\n", g.lobe_radius_m / units::mm);
  if (g.outer_kind == OuterRotorKind::circular_arc) {
    r += strprintf("  outer rotor                    circular arcs, root circle G = %.4f mm\n", g.root_radius_m / units::mm);
  } else {
    r += "  outer rotor                    conjugate (envelope of the inner profile)\n";
  }
  r += strprintf("  width H                        %10.4f mm\n", g.width_m / units::mm);
  r += strprintf("  bore / outer diameter          %10.4f / %.4f mm\n", g.bore_diameter_m / units::mm,
                 g.outer_diameter_m / units::mm);
  r += strprintf("  operating point                %.4g bar -> %.4g bar at %.6g rpm\n", o.inlet_pressure_Pa / units::bar,
                 o.outlet_pressure_Pa / units::bar, o.speed_rad_s / units::rpm);
  r += "\nGeometry\n";
  r += strprintf("  inner tip / root radius        %10.4f / %.4f mm\n", f.inner_tip_radius_m / units::mm,
                 f.inner_root_radius_m / units::mm);
  r += strprintf("  outer lobe tip / root radius   %10.4f / %.4f mm\n", f.outer_lobe_tip_radius_m / units::mm,
                 f.outer_root_radius_m / units::mm);
  r += strprintf("  pitch radii r1 / r2            %10.4f / %.4f mm\n", f.inner_pitch_radius_m / units::mm,
                 f.outer_pitch_radius_m / units::mm);
  r += strprintf("  undercut margin S / rho_min    %10.4f / %.4f mm\n", g.lobe_radius_m / units::mm,
                 f.min_curvature_radius_m / units::mm);
  r += strprintf("  chamber area sum               %10.4f mm2 (constant over the revolution)\n",
                 f.chamber_area_sum_m2 / units::mm2);
  r += "\nChambers over a revolution\n";
  const double table_step = analysis.rotors().resolution().angular_step_rad, asked_step = design.resolution.angular_step_rad;
  if (table_step != asked_step) {
    r += strprintf("  table step                     %.6g deg, %zu steps (asked %.10g deg; the steps are a whole fraction\n"
                   "                                 of the flow period 360/%d deg)\n",
                   table_step / units::degree, a.revolution.angle_count(), asked_step / units::degree, g.tooth_count - 1);
  }
  r += strprintf("  min volume (dead volume)       %10.4f mm3, chamber centred at %.2f deg\n",
                 s.minimum.volume_m3 / units::mm3, s.minimum.gap_centre_angle_rad / units::degree);
  r += strprintf("  max volume                     %10.4f mm3, chamber centred at %.2f deg\n",
                 s.maximum.volume_m3 / units::mm3, s.maximum.gap_centre_angle_rad / units::degree);
  r += strprintf("  displacement                   %10.6f cm3/rev (closed form %.6f, rel. diff %.1e)\n",
                 s.displacement_m3_per_rev / units::cm3, s.displacement_closed_form_m3_per_rev / units::cm3,
                 s.displacement_m3_per_rev / s.displacement_closed_form_m3_per_rev - 1);
  r += "\nTheoretical flow (ideal porting: ports switch at the extreme volumes)\n";
  r += strprintf("  mean flow at %.6g rpm         %10.4f L/min\n", o.speed_rad_s / units::rpm,
                 s.mean_theoretical_flow_m3_s / units::litre_per_min);
  r += strprintf("  instantaneous min / max        %10.4f / %.4f L/min\n", s.ideal_flow_min_m3_s / units::litre_per_min,
                 s.ideal_flow_max_m3_s / units::litre_per_min);
  r += strprintf("  irregularity (Qmax-Qmin)/Qmean %10.4f %%  (period %.2f deg of shaft)\n", 100 * s.flow_irregularity,
                 s.flow_period_rad / units::degree);
  r += "\nPorts (edges about the outer centre; lands seal the extreme chambers)\n";
  r += strprintf("  outlet / inlet                 %.2f..%.2f deg / %.2f..%.2f deg, %.2f / %.2f mm2\n",
                 p.outlet_open_rad / units::degree, p.outlet_close_rad / units::degree, p.inlet_open_rad / units::degree,
                 p.inlet_close_rad / units::degree, p.outlet_area_m2 / units::mm2, p.inlet_area_m2 / units::mm2);
  r += strprintf("  lands l_sup / l_inf            %10.4f / %.4f mm   films b_sup / b_inf %.3f / %.3f mm\n",
                 p.land_length_at_largest_m / units::mm, p.land_length_at_smallest_m / units::mm,
                 p.film_width_at_largest_m / units::mm, p.film_width_at_smallest_m / units::mm);
  r += strprintf("  theoretical flow, real ports   %10.4f L/min, irregularity %.4f %%\n",
                 v.theoretical_flow_real_ports_m3_s / units::litre_per_min, 100 * v.irregularity_real_ports);
  const double displacement = a.summary.displacement_m3_per_rev;
  const double trapped = analysis.flow().trapped_volume_per_rev_m3;
  if (trapped > 0.01 * displacement) {
    r += strprintf("  WARNING: sealed chambers change volume by %.3g cm3 per revolution (%.1f %% of the displacement):\n"
                   "           trapped volume - expect pressure peaks and cavitation; narrow the lands or move the edges\n",
                   trapped / units::cm3, 100 * trapped / displacement);
  }
  const double dp_bar = (design.operating.outlet_pressure_Pa - design.operating.inlet_pressure_Pa) / units::bar;
  r += strprintf("\nLeakage and volumetric efficiency at dP = %.4g bar, jp = %.4g um, jc = %.4g um, mu = %.4g mPa*s\n",
                 dp_bar, g.profile_clearance_m / units::um, g.axial_clearance_m / units::um,
                 design.operating.viscosity_Pa_s / units::mPa_s);
  r += "                                     paper model    refined model\n";
  auto row = [&](const char* label, double paper, double refined, const char* unit) {
    r += strprintf("  %-32s %12.4f   %12.4f  %s\n", label, paper, refined, unit);
  };
  const double lpm = units::litre_per_min;
  row("inter-profile leakage", v.paper.inter_profile_m3_s / lpm, v.refined.inter_profile_m3_s / lpm, "L/min");
  row("inter-face leakage", v.paper.inter_face_m3_s / lpm, v.refined.inter_face_m3_s / lpm, "L/min");
  row("real flow Q_r", v.paper.real_flow_m3_s / lpm, v.refined.real_flow_m3_s / lpm, "L/min");
  row("volumetric efficiency", 100 * v.paper.volumetric_efficiency, 100 * v.refined.volumetric_efficiency, "%");
  row("  inter-profile share", 100 * v.paper.inter_profile_share, 100 * v.refined.inter_profile_share, "%");
  row("  inter-face share", 100 * v.paper.inter_face_share, 100 * v.refined.inter_face_share, "%");
  r += strprintf("  (%s model headlined; %.3g leak paths per angle, mean equivalent radius %.4g mm; refined faces drag "
                 "%.4g L/min across each land, cancelling)\n",
                 to_string(design.leakage.model), v.mean_leak_paths, v.mean_equivalent_radius_m / units::mm,
                 v.refined.couette_at_smallest_m3_s / lpm);
  if (v.paper.real_flow_m3_s <= 0 || v.refined.real_flow_m3_s <= 0) {
    r += "  WARNING: the leakage exceeds the theoretical flow (negative Q_r): this pump delivers nothing at this point;\n"
         "           its volumetric efficiency is reported as 0.\n";
  }
  const MechanicalResult& m = analysis.mechanical();
  r += "\nTorques and mechanical efficiency (torques oppose the rotation; means over the revolution)\n";
  r += strprintf("  pressure torque inner / outer   %9.3f / %.3f N.mm, at the shaft %.3f N.mm (ideal dP*D/2pi %.3f)\n",
                 m.mean_inner_pressure_torque_Nm * 1e3, m.mean_outer_pressure_torque_Nm * 1e3,
                 m.mean_shaft_pressure_torque_Nm * 1e3, m.ideal_shaft_pressure_torque_Nm * 1e3);
  r += strprintf("  equivalent rings inner / outer  %9.3f / %.3f mm (faces %.1f / %.1f mm2, gradient length %.3f mm)\n",
                 m.viscous.ring_radius_inner_m / units::mm, m.viscous.ring_radius_outer_m / units::mm,
                 m.viscous.face_area_inner_m2 / units::mm2, m.viscous.face_area_outer_m2 / units::mm2,
                 m.viscous.gradient_length_m / units::mm);
  r += "                                     paper model    refined model\n";
  row("viscous torque inner (faces)", m.viscous.paper_torque_inner_Nm * 1e3, m.viscous.refined_torque_inner_Nm * 1e3, "N.mm");
  row("viscous torque outer (faces)", m.viscous.paper_torque_outer_Nm * 1e3, m.viscous.refined_torque_outer_faces_Nm * 1e3, "N.mm");
  row("outside-diameter film", 0.0, m.viscous.refined_torque_outer_diameter_Nm * 1e3, "N.mm");
  row("viscous power W_vt", m.viscous.paper_power_W, m.viscous.refined_power_W, "W");
  row("hydromechanical efficiency", 100 * m.hydromechanical_efficiency_paper_viscous,
      100 * m.hydromechanical_efficiency_refined_viscous, "%");
  {
    // Share of the paper model's face shear that comes from its pressure term ΔP·jc/(2L) (it grows
    // with jc and does not depend on μ; the refined model leaves it out: it cancels between the lands).
    const double couette = 2 * (m.viscous.face_area_inner_m2 * design.operating.viscosity_Pa_s * design.operating.speed_rad_s *
                                m.viscous.ring_radius_inner_m / g.axial_clearance_m);
    const double pressure_share = m.viscous.paper_force_inner_N > 0 ? 1 - couette / m.viscous.paper_force_inner_N : 0.0;
    r += strprintf("  (paper model: %.0f %% of its face shear is the pressure term dP*jc/(2L); refined: exact Couette\n"
                   "   integrals over both faces of each rotor, the ports not subtracted, plus the outside-diameter film)\n",
                   100 * pressure_share);
  }
  r += strprintf("  pressure power W_pt %.2f W, hydraulic power W_hyd = Q_r*dP %.2f W, shaft power %.2f W\n", m.pressure_power_W,
                 m.hydraulic_power_W, m.shaft_power_W);
  r += strprintf("  mechanical efficiency, paper definition   %7.3f %%  W_hyd/(W_hyd + W_vt + W_pt): counts the pressure\n"
                 "                                                      torque as a loss, so it stays below 50 %%\n",
                 100 * m.paper_mechanical_efficiency);
  r += strprintf("  hydromechanical efficiency (energy)       %7.3f %%  W_pt/(W_pt + W_vt): the pressure torque is the\n"
                 "                                                      useful load, only dissipation is lost\n",
                 100 * m.hydromechanical_efficiency_refined_viscous);
  r += strprintf("  total efficiency eta_vol * eta_hm         %7.3f %%  = %.3f %% (eta_vol, %s leakage) x %.3f %% (eta_hm,\n"
                 "                                                      refined viscous) = Q_r*dP / shaft power\n",
                 100 * m.total_efficiency, 100 * std::max(0.0, v.headline_breakdown().volumetric_efficiency),
                 to_string(design.leakage.model), 100 * m.hydromechanical_efficiency_refined_viscous);
  return r;
}

}  // namespace gerotor

namespace gerotor {

std::string torque_table_text(const TorqueTable& t) {
  std::string r = strprintf("Pressure forces and torques per chamber at shaft angle %.3f deg (torques oppose the rotation;\n"
                            "projected areas of the walls, Eqs. 16-18)\n",
                            t.shaft_angle_rad / units::degree);
  r += "  chamber  port             p [bar]  A_yz,int  A_xz,int [mm2]  F_int x, y [N]     F_ext x, y [N]     M_int [N.mm]  M_ext [N.mm]\n";
  for (const ChamberTorque& c : t.chambers) {
    const char* port = c.port == PortSide::inlet    ? "inlet"
                       : c.port == PortSide::outlet ? "outlet"
                       : c.assumed_side == PortSide::outlet ? "sealed (outlet)*"
                                                            : "sealed (inlet)*";
    r += strprintf("  %5d    %-16s %8.3f  %8.3f %8.3f      %8.3f %8.3f  %8.3f %8.3f   %11.3f  %11.3f\n", c.chamber + 1, port,
                   c.pressure_Pa / units::bar, c.inner.area_yz_m2 / units::mm2, c.inner.area_xz_m2 / units::mm2,
                   c.inner.force_N.x, c.inner.force_N.y, c.outer.force_N.x, c.outer.force_N.y, c.inner_torque_Nm * 1e3,
                   c.outer_torque_Nm * 1e3);
  }
  r += strprintf("  sum                                                         %8.3f %8.3f  %8.3f %8.3f   %11.3f  %11.3f\n",
                 t.inner_force_N.x, t.inner_force_N.y, t.outer_force_N.x, t.outer_force_N.y, t.inner_sum_Nm * 1e3,
                 t.outer_sum_Nm * 1e3);
  r += "  * sealed: the chamber keeps the pressure of the port it last left (a model assumption)\n";
  r += strprintf("  shaft pressure torque inner + (Z-1)/Z outer: %.3f N.mm\n", t.shaft_pressure_torque_Nm * 1e3);
  return r;
}

std::string torque_table_json(const TorqueTable& t) {
  nlohmann::ordered_json root;
  root["format"] = "gerotor-studio-torques";
  root["version"] = 1;
  root["shaft_angle_deg"] = t.shaft_angle_rad / units::degree;
  root["sign_convention"] = "torques about each rotor's own centre, positive when opposing the rotation";
  nlohmann::ordered_json chambers = nlohmann::ordered_json::array();
  for (const ChamberTorque& c : t.chambers) {
    chambers.push_back({{"chamber", c.chamber + 1},
                        {"port", c.port == PortSide::inlet ? "inlet" : (c.port == PortSide::outlet ? "outlet" : "sealed")},
                        {"pressure_from", (c.port == PortSide::none ? c.assumed_side : c.port) == PortSide::outlet ? "outlet" : "inlet"},
                        {"pressure_bar", c.pressure_Pa / units::bar},
                        {"inner_area_yz_mm2", c.inner.area_yz_m2 / units::mm2},
                        {"inner_area_xz_mm2", c.inner.area_xz_m2 / units::mm2},
                        {"inner_force_x_N", c.inner.force_N.x},
                        {"inner_force_y_N", c.inner.force_N.y},
                        {"outer_force_x_N", c.outer.force_N.x},
                        {"outer_force_y_N", c.outer.force_N.y},
                        {"inner_torque_Nmm", c.inner_torque_Nm * 1e3},
                        {"outer_torque_Nmm", c.outer_torque_Nm * 1e3}});
  }
  root["chambers"] = chambers;
  root["inner_torque_sum_Nmm"] = t.inner_sum_Nm * 1e3;
  root["outer_torque_sum_Nmm"] = t.outer_sum_Nm * 1e3;
  root["shaft_pressure_torque_Nmm"] = t.shaft_pressure_torque_Nm * 1e3;
  root["inner_force_N"] = {t.inner_force_N.x, t.inner_force_N.y};
  root["outer_force_N"] = {t.outer_force_N.x, t.outer_force_N.y};
  return root.dump(2) + "\n";
}

std::string torque_table_csv(const TorqueTable& t) {
  const double torque_unit = display_unit(QuantityKind::torque).si_per_unit;  // N·mm
  std::string csv = strprintf("# shaft angle %.10g deg; torques about each rotor's own centre, positive when opposing the rotation\n",
                              t.shaft_angle_rad / units::degree);
  csv += "chamber,port,pressure_bar,inner_force_x_N,inner_force_y_N,inner_torque_Nmm,outer_force_x_N,outer_force_y_N,outer_torque_Nmm\n";
  for (const ChamberTorque& c : t.chambers) {
    const char* port = c.port == PortSide::inlet ? "inlet" : c.port == PortSide::outlet ? "outlet" : "sealed";
    csv += strprintf("%d,%s,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", c.chamber + 1, port, c.pressure_Pa / units::bar,
                     c.inner.force_N.x, c.inner.force_N.y, c.inner_torque_Nm / torque_unit, c.outer.force_N.x, c.outer.force_N.y,
                     c.outer_torque_Nm / torque_unit);
  }
  csv += strprintf("sum,,,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", t.inner_force_N.x, t.inner_force_N.y, t.inner_sum_Nm / torque_unit,
                   t.outer_force_N.x, t.outer_force_N.y, t.outer_sum_Nm / torque_unit);
  csv += strprintf("shaft (M_i + (Z-1)/Z*M_o),,,,,,,,%.10g\n", t.shaft_pressure_torque_Nm / torque_unit);
  return csv;
}

}  // namespace gerotor
