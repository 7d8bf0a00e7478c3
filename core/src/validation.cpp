// Validity rules (docs/geometry.md §Validity rules), each a named diagnostic with the values involved
// (lengths in mm).
#include "gerotor/validation.hpp"

#include "gerotor/face_film.hpp"
#include "gerotor/fluid.hpp"

#include "gerotor/contact.hpp"
#include "gerotor/parameters.hpp"
#include "gerotor/text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace gerotor {
namespace {

double in_mm(double metres) { return metres / units::mm; }

void add(Diagnostics& out, const char* rule_name, std::string message) {
  out.push_back(Diagnostic{rule_name, std::move(message)});
}

/// Inclusive bounds compared with a tolerance relative to the lengths involved (`scale`), so that a
/// value typed exactly at a bound (e.g. G = R2+2e-S in decimal millimetres) is not refused for the
/// rounding of its conversion to metres and of the bound's arithmetic (a few ulps; 1e-12 is ample).
inline constexpr double inclusive_bound_tolerance = 1e-12;
bool at_least(double value, double bound, double scale) { return value >= bound - inclusive_bound_tolerance * std::abs(scale); }
bool at_most(double value, double bound, double scale) { return value <= bound + inclusive_bound_tolerance * std::abs(scale); }

/// The clearances against R2 and the film minimum (they involve R2 only).
void check_clearances(const RotorGeometry& g, Diagnostics& out) {
  struct NamedSize {
    const char* name;
    double value;
  };
  const double R2 = g.lobe_centre_radius_m;
  const double clearance_limit = max_clearance_fraction_of_R2 * R2;
  const NamedSize clearances[] = {{"profile clearance jp", g.profile_clearance_m},
                                  {"axial clearance jc", g.axial_clearance_m},
                                  {"outer diameter clearance", g.outer_diameter_clearance_m}};
  for (const auto& clearance : clearances) {
    if (!(clearance.value >= 0 && at_most(clearance.value, clearance_limit, clearance_limit))) {
      add(out, rule::clearance_range,
          strprintf("%s = %g um must be between 0 and %.6g um (%g %% of R2)", clearance.name,
                      clearance.value / units::um, clearance_limit / units::um,
                      100 * max_clearance_fraction_of_R2));
    }
  }
  if (g.axial_clearance_m >= 0 && g.axial_clearance_m < min_film_clearance_m) {
    add(out, rule::clearance_range,
        strprintf("axial clearance jc = %g um: below %g um the rotor faces would run dry (no film, unbounded shear)",
                  g.axial_clearance_m / units::um, min_film_clearance_m / units::um));
  }
  if (g.outer_diameter_clearance_m > 0 && g.outer_diameter_clearance_m < min_film_clearance_m) {
    add(out, rule::clearance_range,
        strprintf("outer diameter clearance %g um must be 0 (not modelled) or at least %g um",
                  g.outer_diameter_clearance_m / units::um, min_film_clearance_m / units::um));
  }
}

}  // namespace

double minimum_convex_curvature_radius_m(const RotorGeometry& g) {
  const double Z = g.tooth_count;
  const double R2 = g.lobe_centre_radius_m;
  const double r2 = g.outer_pitch_radius_m();
  // ρ(c) = (a + b c)^{3/2} / (d + f c) with c = cos((Z−1)θ) ∈ [−1, 1].
  const double a = R2 * R2 + r2 * r2;
  const double b = 2 * R2 * r2;
  const double d = R2 * R2 + Z * r2 * r2;
  const double f = (Z + 1) * R2 * r2;
  auto rho = [&](double c) {
    const double denominator = d + f * c;
    if (denominator <= 0) return std::numeric_limits<double>::infinity();  // concave: no cusp there
    return std::pow(a + b * c, 1.5) / denominator;
  };
  double least = std::min(rho(-1.0), rho(1.0));
  // Interior stationary point: dρ/dc = 0 ⇔ 1.5·b·(d + f c) = f·(a + b c).
  if (b * f != 0) {
    const double c_star = (f * a - 1.5 * b * d) / (0.5 * b * f);
    if (c_star > -1 && c_star < 1) least = std::min(least, rho(c_star));
  }
  return least;
}

Diagnostics validate_geometry(const RotorGeometry& g) {
  Diagnostics out;
  const double values[] = {g.lobe_centre_radius_m, g.eccentricity_m, g.lobe_radius_m, g.root_radius_m,
                           g.width_m, g.bore_diameter_m, g.outer_diameter_m, g.profile_clearance_m,
                           g.axial_clearance_m, g.outer_diameter_clearance_m, g.keyway_width_m, g.keyway_depth_m};
  if (!std::all_of(std::begin(values), std::end(values), [](double v) { return std::isfinite(v); })) {
    add(out, rule::finite_numbers, "every geometric value must be a finite number (found NaN or infinity)");
    return out;
  }
  if (g.tooth_count < 3 || g.tooth_count > max_tooth_count) {
    add(out, rule::tooth_count,
        strprintf("tooth count Z = %d must be between 3 and %d (the inner rotor has Z-1 teeth)",
                    g.tooth_count, max_tooth_count));
    return out;
  }
  struct NamedSize {
    const char* name;
    double value;
  };
  // A rule is evaluated whenever the sizes it involves are positive, so that one bad value never hides
  // an independent rule (e.g. a negative width does not hide an overlap of the lobe arcs).
  auto positive = [&out](const char* name, double value) {
    if (value > 0) return true;
    add(out, rule::positive_size, strprintf("%s = %g mm must be positive", name, in_mm(value)));
    return false;
  };
  const bool R2_ok = positive("lobe centre radius R2", g.lobe_centre_radius_m);
  const bool e_ok = positive("eccentricity e", g.eccentricity_m);
  const bool S_ok = positive("lobe radius S", g.lobe_radius_m);
  const bool H_ok = positive("width H", g.width_m);
  const bool bore_ok = positive("bore diameter", g.bore_diameter_m);
  const bool OD_ok = positive("outer diameter", g.outer_diameter_m);
  const bool arc_outer = g.outer_kind == OuterRotorKind::circular_arc;
  const bool G_ok = !arc_outer || positive("root radius G", g.root_radius_m);
  if (R2_ok) {
    const double R2 = g.lobe_centre_radius_m;
    if (!(R2 >= min_lobe_centre_radius_m && R2 <= max_lobe_centre_radius_m)) {
      add(out, rule::size_range, strprintf("lobe centre radius R2 = %g mm must be between %g mm and %g mm", in_mm(R2),
                                           in_mm(min_lobe_centre_radius_m), in_mm(max_lobe_centre_radius_m)));
    }
    const NamedSize relative[] = {{"eccentricity e", e_ok ? g.eccentricity_m : 0.0},
                                  {"lobe radius S", S_ok ? g.lobe_radius_m : 0.0},
                                  {"width H", H_ok ? g.width_m : 0.0},
                                  {"bore diameter", bore_ok ? g.bore_diameter_m : 0.0}};
    for (const auto& size : relative) {
      if (size.value > 0 && !at_least(size.value, min_fraction_of_R2 * R2, R2)) {
        add(out, rule::size_range, strprintf("%s = %g mm must be at least %g mm (%g x R2)", size.name, in_mm(size.value),
                                             in_mm(min_fraction_of_R2 * R2), min_fraction_of_R2));
      }
    }
    if (OD_ok && !at_most(g.outer_diameter_m, max_outer_diameter_over_R2 * R2, g.outer_diameter_m)) {
      add(out, rule::size_range, strprintf("outer diameter %g mm must not exceed %g mm (%g x R2)", in_mm(g.outer_diameter_m),
                                           in_mm(max_outer_diameter_over_R2 * R2), max_outer_diameter_over_R2));
    }
  }
  if (H_ok && !(g.width_m <= max_width_m)) {
    add(out, rule::size_range, strprintf("width H = %g mm must not exceed %g mm", in_mm(g.width_m), in_mm(max_width_m)));
  }
  if (!(R2_ok && e_ok && S_ok)) {
    // Every remaining rule involves R2, e and S; only the clearances and the outer wall can still be judged.
    if (R2_ok) check_clearances(g, out);
    return out;
  }

  const int Z = g.tooth_count;
  const double R2 = g.lobe_centre_radius_m;
  const double e = g.eccentricity_m;
  const double S = g.lobe_radius_m;
  const double r2 = g.outer_pitch_radius_m();

  const bool path_ok = R2 > Z * e;
  if (!path_ok) {
    add(out, rule::arc_centre_path_loop,
        strprintf("the arc-centre path loops: need R2 > Z*e, but R2 = %g mm and Z*e = %d*%g = %g mm",
                    in_mm(R2), Z, in_mm(e), in_mm(r2)));
  } else {
    const double rho_min = minimum_convex_curvature_radius_m(g);
    if (!(S < rho_min)) {
      add(out, rule::inner_undercut,
          strprintf("the inner rotor would have a cusp (undercut): need S < rho_min, the least radius of "
                      "curvature of the arc-centre path, but S = %g mm and rho_min = %.6g mm",
                      in_mm(S), in_mm(rho_min)));
    }
  }
  const double arc_limit = R2 * std::sin(std::numbers::pi / Z);
  if (!(S < arc_limit)) {
    add(out, rule::outer_arcs_overlap,
        strprintf("adjacent outer lobe arcs overlap: need S < R2*sin(pi/Z) = %.6g mm, but S = %g mm",
                    in_mm(arc_limit), in_mm(S)));
  }
  const double inner_root_radius = R2 - e - S;
  const double deepest_inner_tip_radius = R2 + 2 * e - S;  // farthest reach of the inner tips from the outer centre
  if (g.outer_kind == OuterRotorKind::circular_arc) {
    const double g_low = deepest_inner_tip_radius;
    const double g_high = R2 + S;
    if (G_ok && !(at_least(g.root_radius_m, g_low, R2 + S) && at_most(g.root_radius_m, g_high, R2 + S))) {
      add(out, rule::root_circle_range,
          strprintf("root circle G = %g mm must satisfy R2+2e-S = %.6g mm <= G <= R2+S = %.6g mm "
                      "(clear the inner tips and still cut the lobe arcs)",
                      in_mm(g.root_radius_m), in_mm(g_low), in_mm(g_high)));
    }
  }
  if (bore_ok && !(0.5 * g.bore_diameter_m < inner_root_radius)) {
    add(out, rule::bore_inside_inner_root,
        strprintf("shaft bore diameter %g mm must be smaller than the inner root diameter 2*(R2-e-S) = %.6g mm",
                    in_mm(g.bore_diameter_m), in_mm(2 * inner_root_radius)));
  }
  const double outer_profile_radius =
      g.outer_kind == OuterRotorKind::circular_arc ? g.root_radius_m : deepest_inner_tip_radius;
  if (OD_ok && G_ok && !(0.5 * g.outer_diameter_m > outer_profile_radius)) {
    add(out, rule::outer_rotor_wall,
        strprintf("outer diameter %g mm must exceed the outer rotor's root diameter %.6g mm",
                    in_mm(g.outer_diameter_m), in_mm(2 * outer_profile_radius)));
  }
  check_clearances(g, out);
  if (bore_ok && (g.keyway_width_m != 0 || g.keyway_depth_m != 0)) {
    const double room = 0.5 * (inner_root_radius - 0.5 * g.bore_diameter_m);
    if (!(g.keyway_width_m > 0 && g.keyway_width_m < g.bore_diameter_m && g.keyway_depth_m > 0 && g.keyway_depth_m < room)) {
      add(out, rule::keyway,
          strprintf("keyway %g mm wide, %g mm deep: the width must be positive and below the bore diameter %g mm, the "
                    "depth positive and below half the wall under the teeth, %.4g mm",
                    in_mm(g.keyway_width_m), in_mm(g.keyway_depth_m), in_mm(g.bore_diameter_m), in_mm(room)));
    }
  }
  return out;
}

Diagnostics validate_operating_point(const OperatingPoint& op) {
  Diagnostics out;
  const double values[] = {op.inlet_pressure_Pa, op.outlet_pressure_Pa, op.speed_rad_s, op.viscosity_Pa_s,
                           op.density_kg_m3};
  if (!std::all_of(std::begin(values), std::end(values), [](double v) { return std::isfinite(v); })) {
    add(out, rule::finite_numbers, "every operating value must be a finite number (found NaN or infinity)");
    return out;
  }
  if (!(op.inlet_pressure_Pa > 0)) {
    add(out, rule::operating_point,
        strprintf("inlet pressure %g bar must be positive (absolute)", op.inlet_pressure_Pa / units::bar));
  }
  if (!(op.outlet_pressure_Pa <= max_pressure_Pa)) {
    add(out, rule::operating_point, strprintf("outlet pressure %g bar must not exceed %g bar",
                                              op.outlet_pressure_Pa / units::bar, max_pressure_Pa / units::bar));
  }
  if (!(op.outlet_pressure_Pa >= op.inlet_pressure_Pa)) {
    add(out, rule::operating_point,
        strprintf("outlet pressure %g bar must not be below inlet pressure %g bar (a pump raises pressure)",
                    op.outlet_pressure_Pa / units::bar, op.inlet_pressure_Pa / units::bar));
  }
  if (!(op.speed_rad_s > 0 && op.speed_rad_s <= max_speed_rad_s)) {
    add(out, rule::operating_point, strprintf("speed %g rpm must be positive and at most %g rpm",
                                              op.speed_rad_s / units::rpm, max_speed_rad_s / units::rpm));
  }
  if (!(op.viscosity_Pa_s >= min_viscosity_Pa_s && op.viscosity_Pa_s <= max_viscosity_Pa_s)) {
    add(out, rule::operating_point,
        strprintf("viscosity %g mPa*s must be between %g and %g mPa*s", op.viscosity_Pa_s / units::mPa_s,
                  min_viscosity_Pa_s / units::mPa_s, max_viscosity_Pa_s / units::mPa_s));
  }
  if (!(op.density_kg_m3 >= min_density_kg_m3 && op.density_kg_m3 <= max_density_kg_m3)) {
    add(out, rule::operating_point, strprintf("density %g kg/m3 must be between %g and %g kg/m3", op.density_kg_m3,
                                              min_density_kg_m3, max_density_kg_m3));
  }
  return out;
}

Diagnostics validate_resolution(const Resolution& r) {
  Diagnostics out;
  const double step_deg = r.angular_step_rad / units::degree;
  const double steps = 360.0 / step_deg;
  if (!std::isfinite(step_deg) || !(step_deg >= 0.01 && step_deg <= 10.0) ||
      std::abs(steps - std::round(steps)) > 1e-9 * steps) {
    add(out, rule::resolution,
        strprintf("angular step %g deg must be between 0.01 and 10 deg and divide 360 deg exactly", step_deg));
  }
  if (r.profile_samples_per_tooth < 8 || r.profile_samples_per_tooth > 4096) {
    add(out, rule::resolution,
        strprintf("profile samples per tooth %d must be between 8 and 4096", r.profile_samples_per_tooth));
  }
  if (r.envelope_samples_per_tooth < 64 || r.envelope_samples_per_tooth > 20000) {
    add(out, rule::resolution,
        strprintf("envelope samples per tooth %d must be between 64 and 20000", r.envelope_samples_per_tooth));
  }
  return out;
}

Diagnostics validate_leakage(const LeakageSettings& l) {
  Diagnostics out;
  if (!(l.contraction_coefficient > 0 && l.contraction_coefficient <= 1)) {
    add(out, rule::leakage_settings,
        strprintf("contraction coefficient Cc = %g must be in (0, 1] (a jet is never wider than its gap)", l.contraction_coefficient));
  }
  if (!(l.tip_inertial_loss >= 0 && l.tip_inertial_loss <= 10)) {
    add(out, rule::leakage_settings, strprintf("tip inertial loss K = %g must be between 0 and 10", l.tip_inertial_loss));
  }
  if (!(l.tip_transition_reynolds >= 0 && l.tip_transition_reynolds <= 1000)) {
    add(out, rule::leakage_settings,
        strprintf("tip transition Reynolds number c = %g must be between 0 and 1000", l.tip_transition_reynolds));
  }
  return out;
}

Diagnostics validate_tolerances(const std::vector<Tolerance>& tolerances) {
  Diagnostics out;
  for (std::size_t i = 0; i < tolerances.size(); ++i) {
    const Tolerance& t = tolerances[i];
    const DesignParameter* parameter = find_design_parameter(t.parameter);
    if (parameter == nullptr || !parameter->can(tolerancable)) {
      add(out, rule::tolerances, strprintf("tolerances[%zu]: '%s' is not a parameter that can vary continuously (use one of: %s)",
                                           i, t.parameter.c_str(), parameter_names_for(tolerancable).c_str()));
      continue;
    }
    if (!std::isfinite(t.plus_minus_si) || t.plus_minus_si < 0) {
      add(out, rule::tolerances, strprintf("tolerance of %s: plus/minus %g %s must be finite and >= 0", t.parameter.c_str(),
                                           t.plus_minus_si / default_unit_factor(*parameter), parameter->unit_key()));
    }
    for (std::size_t j = 0; j < i; ++j) {
      const bool pressure_conflict = (t.parameter == "dp" && tolerances[j].parameter == "outlet_pressure") ||
                                     (t.parameter == "outlet_pressure" && tolerances[j].parameter == "dp");
      if (tolerances[j].parameter == t.parameter || pressure_conflict) {
        add(out, rule::tolerances, strprintf("tolerances[%zu] and tolerances[%zu] both set %s", j, i, t.parameter.c_str()));
      }
    }
  }
  return out;
}

Diagnostics validate(const Design& design) {
  Diagnostics out = validate_geometry(design.geometry);
  for (auto& d : validate_operating_point(design.operating)) out.push_back(std::move(d));
  Diagnostics resolution_problems = validate_resolution(design.resolution);
  for (auto& d : resolution_problems) out.push_back(std::move(d));
  for (auto& d : validate_leakage(design.leakage)) out.push_back(std::move(d));
  for (auto& d : validate_contact(design.contact)) out.push_back(std::move(d));
  for (auto& d : validate_face_film_settings(design.face_films)) out.push_back(std::move(d));
  const double jc = design.geometry.axial_clearance_m, offset = design.face_films.axial_offset_m;
  if (std::isfinite(jc) && std::isfinite(offset) && !(jc - std::abs(offset) >= min_film_clearance_m)) {
    add(out, rule::face_film_settings,
        strprintf("axial offset %g um in the end play of jc = %g um leaves a film of %g um on one side: at least %g um needed",
                  offset / units::um, jc / units::um, (jc - std::abs(offset)) / units::um, min_film_clearance_m / units::um));
  }
  for (auto& d : validate_dynamics_settings(design.dynamics)) out.push_back(std::move(d));
  for (auto& d : validate_tolerances(design.tolerances)) out.push_back(std::move(d));
  return out;
}

std::string rule_condition(const std::string& name) {
  struct Condition {
    const char* rule;
    const char* text;
  };
  static constexpr Condition conditions[] = {
      {rule::finite_numbers, "no NaN or infinity"},
      {rule::tooth_count, "3 ≤ Z ≤ 40"},
      {rule::positive_size, "R2, e, S, H, bore, outside diameter (and G for circular arcs) > 0"},
      {rule::size_range, "0.1 mm ≤ R2 ≤ 10 m; e, S, H, bore ≥ 0.001·R2; H ≤ 10 m; outside diameter ≤ 100·R2"},
      {rule::arc_centre_path_loop, "R2 > Z·e"},
      {rule::inner_undercut, "S < ρ_min, the least radius of curvature of the arc-centre path"},
      {rule::outer_arcs_overlap, "S < R2·sin(π/Z)"},
      {rule::root_circle_range, "R2 + 2e − S ≤ G ≤ R2 + S (circular arcs)"},
      {rule::bore_inside_inner_root, "bore/2 < R2 − e − S"},
      {rule::outer_rotor_wall, "outside diameter/2 > G (circular arcs) or > R2 + 2e − S (conjugate)"},
      {rule::clearance_range, "0 ≤ jp, jc, OD clearance ≤ 0.02·R2; jc ≥ 0.5 µm; OD clearance 0 or ≥ 0.5 µm"},
      {rule::keyway, "width and depth both or neither; 0 < width < bore; 0 < depth < (R2 − e − S − bore/2)/2"},
      {rule::operating_point, "0 < P_in ≤ P_out ≤ 10 000 bar; 0 < n ≤ 10⁶ rpm; 10⁻⁶ ≤ μ ≤ 10³ Pa·s; 0.01 ≤ ρ ≤ 10⁵ kg/m³"},
      {rule::resolution, "angular step 0.01 … 10° dividing 360°; profile samples per tooth 8 … 4096; conjugate root segments 64 … 20 000"},
      {rule::leakage_settings, "0 < Cc ≤ 1; 0 ≤ K ≤ 10; 0 ≤ c ≤ 1000"},
      {rule::tolerances, "each names a continuous parameter once, with a finite t ≥ 0"},
      {rule::outer_profile, "the rotors do not interfere (raised while building them)"},
      {rule::contact_settings, "0 ≤ μ ≤ 1; a custom material needs 0 < E ≤ 10⁷ MPa and −1 < ν < 0.5; a table material takes no E or ν of its own"},
      {rule::dynamics_settings, "chamber dynamics: bulk modulus in (1, 1e6) MPa, dK/dp in [0, 20], vapour pressure in [0, 100] bar and below the inlet pressure, air solubility in [0, 1], free air in [0, 0.5), polytropic index in [1, 1.4], saturation pressure in [0, 1000] bar, Cd in (0, 1], critical flow number in [1, 1e5], pressure tolerance in (0, 10] bar, periodic tolerance between it and 100 bar, 2 … 1000 periods"},
      {rule::face_film_settings, "face-film mesh 24 … 4096 columns, 3 … 257 layers, 1 … 360 angles per period, edge refinement 1 … 1000; drain pressure ≥ 0; jc − |axial offset| ≥ 0.5 µm; journal roughness in (0, 100] µm, asperity friction in [0, 10]"},
  };
  for (const Condition& c : conditions) {
    if (name == c.rule) return c.text;
  }
  return {};
}

std::vector<std::string> rules_involving(const DesignParameter& parameter, const Design& base) {
  std::vector<std::string> base_rules;
  for (const Diagnostic& d : validate(base)) base_rules.push_back(d.rule);
  const double value = parameter.get(base);
  std::vector<double> probes = {0.0, -1.0, parameter.minimum_si, parameter.maximum_si};
  for (const double factor : {-1.0, 1e-3, 0.1, 0.5, 0.9, 0.99, 1.01, 1.1, 2.0, 10.0, 1e3}) probes.push_back(value * factor);
  if (parameter.type == ValueType::integer) {
    for (const double step : {-1.0, 1.0, -2.0, 2.0, 100.0}) probes.push_back(value + step);
  }
  std::vector<std::string> found;
  for (const double probe : probes) {
    Design d = base;
    parameter.set(d, probe);
    for (const Diagnostic& diagnostic : validate(d)) {
      const bool known = std::find(base_rules.begin(), base_rules.end(), diagnostic.rule) != base_rules.end() ||
                         std::find(found.begin(), found.end(), diagnostic.rule) != found.end();
      if (!known) found.push_back(diagnostic.rule);
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace gerotor
