// The face films as JSON, CSV and a readable report (engineering units, labelled; declared in
// results_io.hpp; docs/face-films.md).
#include <algorithm>
#include <array>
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

struct NamedFace {
  const char* rotor;
  const char* side;
  const FaceFilmSide* film;
};

std::array<NamedFace, 4> named_faces(const FaceFilmResult& r) {
  return {{{"inner", "port_plate", &r.inner_port_plate},
           {"inner", "cover", &r.inner_cover},
           {"outer", "port_plate", &r.outer_port_plate},
           {"outer", "cover", &r.outer_cover}}};
}

const char* bore_text(BoreCondition bore) {
  switch (bore) {
    case BoreCondition::inlet: return "inlet";
    case BoreCondition::drain: return "drain";
    case BoreCondition::sealed: return "sealed";
  }
  return "inlet";
}

std::vector<std::string> model_notes(const Analysis& analysis) {
  const Design& d = analysis.design();
  const FaceFilmSettings& s = d.face_films;
  std::string bore = s.bore == BoreCondition::inlet   ? "the bore is vented to the inlet"
                     : s.bore == BoreCondition::drain ? strprintf("the bore drains at %.4g bar", s.drain_pressure_Pa / units::bar)
                                                      : "the bore is sealed: a floating cavity shared by the inner rotor's two faces";
  return {
      "2-D Reynolds equation on each rotor face (P1 finite elements), a uniform gap on each face (jc, less the axial offset "
      "on the port plate, more on the cover), isoviscous, no cavitation",
      "quasi-static: solved at the angles listed over one period 2*pi/(Z-1) and averaged",
      "edges: the chambers at their pressure side along the profiles, through the tip gap's lubrication pressure profile at the "
      "transition contacts; the ports are openings in the port-plate faces; " + bore +
          "; the gap round the outer rotor floats (no net flow into it)",
      "leakages are the pressure-driven flows; the sliding's Couette transfer between the pressure sides is reported beside "
      "them (the instantaneous flux of h*U/2 through the outlet side's edge in the rotor's frame, averaged)",
      "not yet the headline: the volumetric efficiency still uses the leakage model of the design's leakage section",
  };
}

std::vector<Quantity> film_quantities(const Analysis& analysis, const FaceFilmResult& r) {
  const VolumetricResult& v = analysis.volumetric();
  const double q_th = v.theoretical_flow_real_ports_m3_s;
  double pressure_shear = 0;
  for (const NamedFace& f : named_faces(r)) pressure_shear += f.film->pressure_shear_torque_Nm;
  return {
      {"total_leakage_L_min", r.total_leakage_m3_s / lpm, "L/min", "leakage from the outlet side through the four face films"},
      {"leakage_share", q_th > 0 ? r.total_leakage_m3_s / q_th : 0.0, "1", "that leakage over the theoretical flow (real ports)"},
      {"couette_from_outlet_L_min", r.total_couette_from_outlet_m3_s / lpm, "L/min",
       "the sliding's Couette transfer from the outlet side through the four films (beside the leakage; positive adds to it)"},
      {"paper_inter_face_L_min", v.paper.inter_face_m3_s / lpm, "L/min", "the paper's Eq. 5 (four Poiseuille films, b and l on one line)"},
      {"refined_inter_face_L_min", v.refined.inter_face_m3_s / lpm, "L/min", "the refined model's face films over the lands"},
      {"ratio_to_paper", v.paper.inter_face_m3_s > 0 ? r.total_leakage_m3_s / v.paper.inter_face_m3_s : 0.0, "1",
       "2-D films over the paper's Eq. 5"},
      {"couette_drag_torque_Nmm", -r.total_couette_torque_Nm / units::N_mm, "N.mm",
       "Couette drag of the four films on their rotors (ports subtracted), each about its own centre"},
      {"pressure_shear_torque_Nmm", -pressure_shear / units::N_mm, "N.mm", "the Poiseuille shear's drag (positive opposes the rotation)"},
      {"bore_pressure_bar", r.bore_pressure_Pa / units::bar, "bar", "bore pressure (the floating cavity's when sealed)"},
      {"outer_gap_pressure_bar", r.outer_gap_pressure_Pa / units::bar, "bar", "pressure of the gap round the outer rotor"},
      {"nodes_per_face", static_cast<double>(r.nodes_per_face), "1", "mesh nodes of each face"},
      {"angles_solved", static_cast<double>(r.angles_solved), "1", "shaft angles solved over one period"},
  };
}

/// The outer rotor's journal: its summary quantities (empty when it is not modelled).
std::vector<Quantity> journal_quantities(const Analysis& analysis) {
  const auto& journal = analysis.journal_bearing();
  if (!journal) return {};
  const JournalBearingCycle& j = *journal;
  double mean_load = 0, max_load = 0, petroff = 0;
  for (const ContactAngle& a : analysis.contact().angles) {
    mean_load += norm(a.shaft_load_N) / static_cast<double>(analysis.contact().angles.size());
    max_load = std::max(max_load, norm(a.shaft_load_N));
  }
  if (!j.per_angle.empty()) petroff = j.per_angle.front().petroff_torque_Nm;
  return {
      {"journal_mean_load_N", mean_load, "N", "the housing's reaction on the outer rotor, mean magnitude"},
      {"journal_max_load_N", max_load, "N", "its largest magnitude"},
      {"journal_mean_eccentricity_ratio", j.mean_eccentricity_ratio, "1", "eps = e/c, mean"},
      {"journal_max_eccentricity_ratio", j.max_eccentricity_ratio, "1", "eps, largest"},
      {"journal_min_film_um", j.smallest_min_film_m / units::um, "um", "least film thickness c(1 - eps)"},
      {"journal_min_film_parameter", j.smallest_film_parameter, "1", "least Lambda = h_min/sigma (3: full film, 1: boundary)"},
      {"journal_friction_torque_Nmm", j.mean_friction_torque_Nm / units::N_mm, "N.mm", "friction torque on the outer rotor, mean"},
      {"journal_petroff_torque_Nmm", petroff / units::N_mm, "N.mm", "the concentric (Petroff) torque the refined torque model uses"},
      {"journal_friction_power_W", j.mean_friction_power_W, "W", "friction power, mean"},
      {"journal_side_leakage_L_min", j.mean_side_leakage_m3_s / lpm, "L/min", "the film's side flow out of its ends, mean"},
      {"journal_full_film_angles", static_cast<double>(j.full_film_angles), "1", "angles in full-film lubrication"},
      {"journal_mixed_angles", static_cast<double>(j.mixed_angles), "1", "angles in mixed lubrication"},
      {"journal_boundary_angles", static_cast<double>(j.boundary_angles), "1", "angles in boundary lubrication"},
  };
}

/// The face films or, when they failed, a logic error (the faces call this after checking).
const FaceFilmResult& films_of(const Analysis& analysis) { return analysis.face_films().value(); }

}  // namespace

std::string face_films_to_json(const Analysis& analysis) {
  const Design& d = analysis.design();
  const FaceFilmResult& r = films_of(analysis);
  nlohmann::ordered_json root;
  root["format"] = face_film_format;
  root["version"] = face_film_format_version;
  root["design_name"] = d.name;
  root["settings"] = {{"bore_vented_to", bore_text(d.face_films.bore)},
                      {"drain_pressure_bar", d.face_films.drain_pressure_Pa / units::bar},
                      {"mesh_columns", d.face_films.columns},
                      {"mesh_layers", d.face_films.layers},
                      {"edge_refinement", d.face_films.edge_refinement},
                      {"angles_per_period", d.face_films.angles_per_period},
                      {"axial_offset_um", d.face_films.axial_offset_m / units::um},
                      {"journal_roughness_um", d.face_films.journal_roughness_m / units::um},
                      {"journal_boundary_friction", d.face_films.journal_boundary_friction}};
  root["model"] = model_notes(analysis);
  nlohmann::ordered_json faces = nlohmann::ordered_json::array();
  for (const NamedFace& f : named_faces(r)) {
    faces.push_back({{"rotor", f.rotor},
                     {"side", f.side},
                     {"from_outlet_L_min", f.film->from_outlet_m3_s / lpm},
                     {"to_inlet_L_min", f.film->to_inlet_m3_s / lpm},
                     {"to_bore_L_min", f.film->to_bore_m3_s / lpm},
                     {"to_outer_gap_L_min", f.film->to_outer_gap_m3_s / lpm},
                     {"couette_from_outlet_L_min", f.film->couette_from_outlet_m3_s / lpm},
                     {"film_area_mm2", f.film->film_area_m2 / (units::mm * units::mm)},
                     {"couette_torque_Nmm", f.film->couette_torque_Nm / units::N_mm},
                     {"pressure_shear_torque_Nmm", f.film->pressure_shear_torque_Nm / units::N_mm},
                     {"axial_force_N", f.film->axial_force_N},
                     {"centre_of_force_x_mm", f.film->centre_of_force_m.x / units::mm},
                     {"centre_of_force_y_mm", f.film->centre_of_force_m.y / units::mm}});
  }
  root["faces"] = faces;
  nlohmann::ordered_json summary = nlohmann::ordered_json::object();
  for (const Quantity& q : film_quantities(analysis, r)) summary[q.key] = q.value;
  root["summary"] = summary;
  nlohmann::ordered_json journal = nlohmann::ordered_json::object();
  if (const auto& j = analysis.journal_bearing(); j) {
    journal["model"] = "short journal bearing (Ocvirk), half-Sommerfeld, quasi-static at every angle; mixed/boundary friction by the film parameter";
    for (const Quantity& q : journal_quantities(analysis)) journal[q.key] = q.value;
  } else {
    journal["not_modelled"] = j.diagnostics().front().message;
  }
  root["journal"] = journal;
  return root.dump(2) + "\n";
}

std::string face_films_to_csv(const Analysis& analysis) {
  const FaceFilmResult& r = films_of(analysis);
  std::string csv =
      "rotor,side,from_outlet_L_min,to_inlet_L_min,to_bore_L_min,to_outer_gap_L_min,couette_from_outlet_L_min,film_area_mm2,"
      "couette_torque_Nmm,pressure_shear_torque_Nmm,axial_force_N,centre_of_force_x_mm,centre_of_force_y_mm\n";
  for (const NamedFace& f : named_faces(r)) {
    csv += strprintf("%s,%s,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", f.rotor, f.side, f.film->from_outlet_m3_s / lpm,
                     f.film->to_inlet_m3_s / lpm, f.film->to_bore_m3_s / lpm, f.film->to_outer_gap_m3_s / lpm,
                     f.film->couette_from_outlet_m3_s / lpm,
                     f.film->film_area_m2 / (units::mm * units::mm), f.film->couette_torque_Nm / units::N_mm,
                     f.film->pressure_shear_torque_Nm / units::N_mm, f.film->axial_force_N, f.film->centre_of_force_m.x / units::mm,
                     f.film->centre_of_force_m.y / units::mm);
  }
  return csv;
}

std::string face_film_summary_to_csv(const Analysis& analysis) {
  std::vector<Quantity> rows = film_quantities(analysis, films_of(analysis));
  for (const Quantity& q : journal_quantities(analysis)) rows.push_back(q);
  return detail::quantities_to_csv(rows);
}

std::string face_films_report_text(const Analysis& analysis) {
  const Design& d = analysis.design();
  const FaceFilmResult& r = films_of(analysis);
  const FaceFilmSettings& s = d.face_films;
  const int Z = d.geometry.tooth_count;
  std::string t;
  t += strprintf("Gerotor Studio face films: %s\n", d.name.empty() ? "(unnamed design)" : d.name.c_str());
  t += strprintf("  %.4g bar -> %.4g bar at %.6g rpm; jc = %.4g um, mu = %.4g mPa.s; bore vented to: %s\n",
                 d.operating.inlet_pressure_Pa / units::bar, d.operating.outlet_pressure_Pa / units::bar,
                 d.operating.speed_rad_s / units::rpm, d.geometry.axial_clearance_m / units::um, d.operating.viscosity_Pa_s * 1e3,
                 bore_text(s.bore));
  if (s.axial_offset_m != 0) {
    t += strprintf("  rotors %.4g um towards the port plate: films of %.4g um on the port plate, %.4g um on the cover\n",
                   s.axial_offset_m / units::um, (d.geometry.axial_clearance_m - s.axial_offset_m) / units::um,
                   (d.geometry.axial_clearance_m + s.axial_offset_m) / units::um);
  }
  t += strprintf("  mesh %d x %d nodes per face (edge refinement %.3g), %d angles over one period of %.4g deg\n", s.columns, s.layers,
                 s.edge_refinement, s.angles_per_period, 360.0 / (Z - 1));
  t += "\nModel (docs/face-films.md)\n";
  for (const std::string& note : model_notes(analysis)) t += "  - " + note + "\n";
  t += "\nLeakage, L/min                from outlet    to inlet     to bore  to outer gap   Couette, beside\n";
  const char* labels[4] = {"inner rotor, port plate", "inner rotor, cover     ", "outer rotor, port plate", "outer rotor, cover     "};
  const auto faces = named_faces(r);
  for (std::size_t i = 0; i < 4; ++i) {
    const FaceFilmSide& f = *faces[i].film;
    t += strprintf("  %s  %11.5f %11.5f %11.5f %11.5f %11.5f\n", labels[i], f.from_outlet_m3_s / lpm, f.to_inlet_m3_s / lpm,
                   f.to_bore_m3_s / lpm, f.to_outer_gap_m3_s / lpm, f.couette_from_outlet_m3_s / lpm);
  }
  const VolumetricResult& v = analysis.volumetric();
  const double q_th = v.theoretical_flow_real_ports_m3_s;
  t += strprintf("  total                     %11.5f L/min = %.3f %% of the theoretical flow\n", r.total_leakage_m3_s / lpm,
                 q_th > 0 ? 100 * r.total_leakage_m3_s / q_th : 0.0);
  t += strprintf("  the sliding's Couette transfer from the outlet side %.5f L/min beside it (positive adds to the leakage)\n",
                 r.total_couette_from_outlet_m3_s / lpm);
  t += strprintf("  paper's Eq. 5             %11.5f L/min: the 2-D films carry %.2f times as much\n", v.paper.inter_face_m3_s / lpm,
                 v.paper.inter_face_m3_s > 0 ? r.total_leakage_m3_s / v.paper.inter_face_m3_s : 0.0);
  t += strprintf("  refined model (lands)     %11.5f L/min\n", v.refined.inter_face_m3_s / lpm);
  t += "\nShear and loads             film area    drag torque (Couette + pressure)   axial force at (x, y)\n";
  for (std::size_t i = 0; i < 4; ++i) {
    const FaceFilmSide& f = *faces[i].film;
    t += strprintf("  %s  %8.2f mm2 %10.4f + %8.4f N.mm           %9.2f N at (%.3f, %.3f) mm\n", labels[i],
                   f.film_area_m2 / (units::mm * units::mm), -f.couette_torque_Nm / units::N_mm, -f.pressure_shear_torque_Nm / units::N_mm,
                   f.axial_force_N, f.centre_of_force_m.x / units::mm, f.centre_of_force_m.y / units::mm);
  }
  const ViscousResult& vis = analysis.mechanical().viscous;
  t += strprintf("  Couette drag, four films  %10.4f N.mm (the refined torque model's exact face integrals, ports not subtracted: %.4f)\n",
                 -r.total_couette_torque_Nm / units::N_mm, (vis.refined_torque_inner_Nm + vis.refined_torque_outer_faces_Nm) / units::N_mm);
  t += strprintf("  bore pressure %.4g bar; gap round the outer rotor %.4g bar\n", r.bore_pressure_Pa / units::bar,
                 r.outer_gap_pressure_Pa / units::bar);
  t += "\nThe outer rotor's journal in its housing (short bearing, Ocvirk; quasi-static at every angle)\n";
  const auto& journal = analysis.journal_bearing();
  if (!journal) {
    t += "  not modelled: " + journal.diagnostics().front().message + "\n";
    return t;
  }
  const JournalBearingCycle& j = *journal;
  const auto q = journal_quantities(analysis);
  auto value = [&](const char* key) {
    for (const Quantity& x : q) {
      if (std::string(x.key) == key) return x.value;
    }
    return 0.0;
  };
  t += strprintf("  load (the housing's reaction)  mean %.4g N, largest %.4g N; c = %.4g um, L = %.4g mm, D = %.4g mm\n",
                 value("journal_mean_load_N"), value("journal_max_load_N"), d.geometry.outer_diameter_clearance_m / units::um,
                 d.geometry.width_m / units::mm, d.geometry.outer_diameter_m / units::mm);
  t += strprintf("  eccentricity ratio             mean %.4f, largest %.4f; least film %.4g um (Lambda %.3g)\n",
                 j.mean_eccentricity_ratio, j.max_eccentricity_ratio, j.smallest_min_film_m / units::um, j.smallest_film_parameter);
  t += strprintf("  regime                         full film at %zu angles, mixed at %zu, boundary at %zu (roughness %.3g um, "
                 "asperity friction %.3g)\n",
                 j.full_film_angles, j.mixed_angles, j.boundary_angles, d.face_films.journal_roughness_m / units::um,
                 d.face_films.journal_boundary_friction);
  t += strprintf("  friction torque, mean          %.4f N.mm (concentric Petroff: %.4f N.mm, the refined torque model's); %.4g W\n",
                 j.mean_friction_torque_Nm / units::N_mm, value("journal_petroff_torque_Nmm"), j.mean_friction_power_W);
  t += strprintf("  side leakage, mean             %.5f L/min (round through the gap, back to the faces' rims)\n",
                 j.mean_side_leakage_m3_s / lpm);
  const double length_over_diameter = d.geometry.width_m / d.geometry.outer_diameter_m;
  if (length_over_diameter > 0.5) {
    t += strprintf("  WARNING: L/D = %.3g is beyond the short-bearing theory's range (L/D <= 0.5): the journal's load capacity is "
                   "underestimated, its eccentricity and friction overestimated\n",
                   length_over_diameter);
  }
  std::size_t at_capacity = 0;
  for (const JournalBearingResult& angle : j.per_angle) at_capacity += angle.film_capacity_exceeded ? 1 : 0;
  if (at_capacity > 0) {
    t += strprintf("  WARNING: at %zu of %zu angles the film cannot carry the load (eps at its limit): boundary friction there\n",
                   at_capacity, j.per_angle.size());
  }
  return t;
}

}  // namespace gerotor
