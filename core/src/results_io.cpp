// Analysis results as JSON, CSV and a readable text report (engineering units, labelled).
#include "gerotor/results_io.hpp"

#include <vector>

#include <nlohmann/json.hpp>

#include "gerotor/text.hpp"

namespace gerotor {
namespace {

/// One summary quantity: key (with unit suffix), value in that unit, unit label, description.
struct Quantity {
  const char* key;
  double value;
  const char* unit;
  const char* description;
};

std::vector<Quantity> summary_quantities(const Design& design, const GeometricAnalysis& a) {
  const GeometricFigures& f = a.figures;
  const GeometricSummary& s = a.summary;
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
  };
}

}  // namespace

std::string analysis_to_json(const Design& design, const GeometricAnalysis& a) {
  nlohmann::ordered_json root;
  root["format"] = analysis_format;
  root["version"] = analysis_format_version;
  root["design_name"] = design.name;
  root["valid"] = true;
  root["outer_rotor"] = to_string(design.geometry.outer_kind);
  root["tooth_count"] = design.geometry.tooth_count;
  nlohmann::ordered_json summary = nlohmann::ordered_json::object();
  for (const Quantity& q : summary_quantities(design, a)) summary[q.key] = q.value;
  root["summary"] = summary;
  const RevolutionTable& t = a.revolution;
  nlohmann::ordered_json revolution;
  revolution["angular_step_deg"] = design.resolution.angular_step_rad / units::degree;
  std::vector<double> angles;
  std::vector<std::vector<double>> volumes;
  std::vector<double> flows;
  for (std::size_t j = 0; j < t.angle_count(); ++j) {
    angles.push_back(t.shaft_angle_rad[j] / units::degree);
    std::vector<double> row;
    for (int k = 0; k < t.chamber_count; ++k) row.push_back(t.volume(j, k) / units::mm3);
    volumes.push_back(std::move(row));
    flows.push_back(t.ideal_flow_m3_s[j] / units::litre_per_min);
  }
  revolution["shaft_angle_deg"] = angles;
  revolution["chamber_volume_mm3"] = volumes;
  revolution["ideal_flow_L_min"] = flows;
  root["revolution"] = revolution;
  return root.dump(2) + "\n";
}

std::string revolution_to_csv(const GeometricAnalysis& a) {
  const RevolutionTable& t = a.revolution;
  std::string csv = "shaft_angle_deg";
  for (int k = 0; k < t.chamber_count; ++k) csv += strprintf(",chamber_%d_volume_mm3", k + 1);
  csv += ",total_volume_mm3,ideal_flow_L_min\n";
  for (std::size_t j = 0; j < t.angle_count(); ++j) {
    csv += strprintf("%.10g", t.shaft_angle_rad[j] / units::degree);
    double total = 0;
    for (int k = 0; k < t.chamber_count; ++k) {
      csv += strprintf(",%.10g", t.volume(j, k) / units::mm3);
      total += t.volume(j, k);
    }
    csv += strprintf(",%.10g,%.10g\n", total / units::mm3, t.ideal_flow_m3_s[j] / units::litre_per_min);
  }
  return csv;
}

std::string summary_to_csv(const Design& design, const GeometricAnalysis& a) {
  std::string csv = "quantity,value,unit\n";
  for (const Quantity& q : summary_quantities(design, a)) csv += strprintf("%s,%.12g,%s\n", q.key, q.value, q.unit);
  return csv;
}

std::string analysis_report_text(const Design& design, const GeometricAnalysis& a) {
  const RotorGeometry& g = design.geometry;
  const OperatingPoint& o = design.operating;
  const GeometricFigures& f = a.figures;
  const GeometricSummary& s = a.summary;
  std::string r;
  r += strprintf("Gerotor Studio analysis: %s\n", design.name.empty() ? "(unnamed design)" : design.name.c_str());
  r += "Design is VALID (all rules of SPEC section 3 pass).\n\n";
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
  return r;
}

}  // namespace gerotor
