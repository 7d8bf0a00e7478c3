// The parameter schema (parameters.hpp): the one table of a design's parameters.
#include "gerotor/parameters.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "gerotor/contact.hpp"
#include "gerotor/fluid.hpp"
#include "gerotor/text.hpp"

namespace gerotor {
namespace {

constexpr double mm = units::mm, um = units::um, deg = units::degree, bar = units::bar;

/// A whole number from an SI value (rounded; non-finite or absurd values give 0, which the rules reject).
int to_integer(double value) { return std::isfinite(value) && std::abs(value) < 1e9 ? static_cast<int>(std::lround(value)) : 0; }

bool circular_arc(const Design& d) { return d.geometry.outer_kind == OuterRotorKind::circular_arc; }
bool root_radius_written(const Design& d) { return circular_arc(d) || d.geometry.root_radius_m != 0; }
bool has_keyway(const Design& d) { return d.geometry.keyway_width_m != 0 || d.geometry.keyway_depth_m != 0; }
bool always(const Design&) { return true; }
// The contact section is written only when it differs from the defaults (so that files without it
// stay as they are), and then whole; a custom material's E and ν are written (and required) with it.
bool contact_written(const Design& d) { return !(d.contact == ContactSettings{}); }
// The face-film section likewise (docs/face-films.md).
bool face_films_written(const Design& d) { return !(d.face_films == FaceFilmSettings{}); }
// The chamber-dynamics section likewise (docs/chamber-dynamics.md); a custom fluid's properties are
// written (and required) with it.
bool dynamics_written(const Design& d) { return !(d.dynamics == DynamicsSettings{}); }
bool custom_fluid(const Design& d) { return d.dynamics.fluid == FluidKind::custom; }
bool custom_fluid_written(const Design& d) { return dynamics_written(d) && custom_fluid(d); }
RotorMaterial material_from_index(double v) {
  const auto last = static_cast<double>(RotorMaterial::custom);
  return static_cast<RotorMaterial>(std::lround(std::clamp(std::isfinite(v) ? v : 0.0, 0.0, last)));
}

/// The three rows of one rotor's material (its choice, and E and ν for a custom one), for the inner or
/// the outer rotor: the template arguments name its fields of ContactSettings.
template <RotorMaterial ContactSettings::*material_field, double ContactSettings::*modulus_field,
          double ContactSettings::*poisson_field>
struct RotorMaterialRows {
  static bool custom(const Design& d) { return d.contact.*material_field == RotorMaterial::custom; }
  static bool custom_written(const Design& d) { return contact_written(d) && custom(d); }
  struct Names {
    const char *material, *modulus, *poisson;   // parameter names, e.g. "inner_material", "inner_E", "inner_nu"
    const char *material_stem, *modulus_stem, *poisson_stem;
    const char *material_description, *modulus_description, *poisson_description;
    const char *material_label, *modulus_label, *poisson_label;
  };
  static void add(std::vector<DesignParameter>& t, const Names& n) {
    t.push_back({.name = n.material, .description = n.material_description, .label = n.material_label, .group = "Contact",
                 .section = "contact", .file_stem = n.material_stem, .quantity = QuantityKind::choice, .type = ValueType::choice,
                 .minimum_si = 0, .maximum_si = static_cast<double>(RotorMaterial::custom), .changes_geometry = false,
                 .study_uses = no_study, .get = [](const Design& d) { return static_cast<double>(d.contact.*material_field); },
                 .set = [](Design& d, double v) { d.contact.*material_field = material_from_index(v); }, .written_to_file = contact_written,
                 .choices = rotor_material_names()});
    t.push_back({.name = n.modulus, .description = n.modulus_description, .label = n.modulus_label, .group = "Contact",
                 .section = "contact", .file_stem = n.modulus_stem, .quantity = QuantityKind::stress, .type = ValueType::real,
                 .minimum_si = 0, .maximum_si = 1e13, .changes_geometry = false, .study_uses = sweepable | tolerancable,
                 .get = [](const Design& d) { return d.contact.*modulus_field; }, .set = [](Design& d, double v) { d.contact.*modulus_field = v; },
                 .required_in_file = custom, .written_to_file = custom_written});
    t.push_back({.name = n.poisson, .description = n.poisson_description, .label = n.poisson_label, .group = "Contact",
                 .section = "contact", .file_stem = n.poisson_stem, .quantity = QuantityKind::coefficient, .type = ValueType::real,
                 .minimum_si = -1, .maximum_si = 0.5, .changes_geometry = false, .study_uses = sweepable | tolerancable,
                 .get = [](const Design& d) { return d.contact.*poisson_field; }, .set = [](Design& d, double v) { d.contact.*poisson_field = v; },
                 .required_in_file = custom, .written_to_file = custom_written});
  }
};
using InnerMaterialRows = RotorMaterialRows<&ContactSettings::inner_material, &ContactSettings::inner_youngs_modulus_Pa,
                                            &ContactSettings::inner_poisson_ratio>;
using OuterMaterialRows = RotorMaterialRows<&ContactSettings::outer_material, &ContactSettings::outer_youngs_modulus_Pa,
                                            &ContactSettings::outer_poisson_ratio>;

constexpr unsigned sweep_tolerance = sweepable | tolerancable;
constexpr unsigned every_study = sweepable | tolerancable | optimisable;

// Field accessors of a row, as captureless lambdas (function pointers).
#define GEROTOR_REAL(field) \
  .get = [](const Design& d) { return static_cast<double>(d.field); }, .set = [](Design& d, double v) { d.field = v; }
#define GEROTOR_INTEGER(field) \
  .get = [](const Design& d) { return static_cast<double>(d.field); }, .set = [](Design& d, double v) { d.field = to_integer(v); }

std::vector<DesignParameter> make_table() {
  std::vector<DesignParameter> t;
  // geometry
  t.push_back({.name = "Z", .description = "tooth count Z of the outer rotor (the inner rotor has Z-1)", .label = "teeth Z (outer)",
               .group = "Rotors", .section = "geometry", .file_stem = "tooth_count", .quantity = QuantityKind::count,
               .type = ValueType::integer, .minimum_si = 2, .maximum_si = 40, .changes_geometry = true,
               .study_uses = sweepable | optimisable, GEROTOR_INTEGER(geometry.tooth_count), .required_in_file = always});
  t.push_back({.name = "R2", .description = "R2, radius of the circle of the outer lobe-arc centres", .label = "lobe centre radius R2", .group = "Rotors",
               .section = "geometry", .file_stem = "lobe_centre_radius", .quantity = QuantityKind::length, .type = ValueType::real,
               .minimum_si = 0.01 * mm, .maximum_si = 1000 * mm, .changes_geometry = true, .study_uses = every_study,
               GEROTOR_REAL(geometry.lobe_centre_radius_m), .required_in_file = always});
  t.push_back({.name = "e", .description = "e, distance between the rotor centres", .label = "eccentricity e", .group = "Rotors", .section = "geometry",
               .file_stem = "eccentricity", .quantity = QuantityKind::length, .type = ValueType::real, .minimum_si = 0,
               .maximum_si = 500 * mm, .changes_geometry = true, .study_uses = every_study, GEROTOR_REAL(geometry.eccentricity_m),
               .required_in_file = always});
  t.push_back({.name = "S", .description = "S, outer lobe-arc radius = generating circle", .label = "lobe radius S", .group = "Rotors", .section = "geometry",
               .file_stem = "lobe_radius", .quantity = QuantityKind::length, .type = ValueType::real, .minimum_si = 0,
               .maximum_si = 500 * mm, .changes_geometry = true, .study_uses = every_study, GEROTOR_REAL(geometry.lobe_radius_m),
               .required_in_file = always});
  t.push_back({.name = "outer_kind", .description = "outer rotor: circular arcs or the conjugate envelope", .label = "outer rotor",
               .group = "Rotors", .section = "geometry", .file_stem = "outer_rotor", .quantity = QuantityKind::choice,
               .type = ValueType::choice, .minimum_si = 0, .maximum_si = 1, .changes_geometry = true, .study_uses = no_study,
               .get = [](const Design& d) { return d.geometry.outer_kind == OuterRotorKind::conjugate ? 1.0 : 0.0; },
               .set = [](Design& d, double v) { d.geometry.outer_kind = v > 0.5 ? OuterRotorKind::conjugate : OuterRotorKind::circular_arc; },
               .required_in_file = always, .choices = {"circular_arc", "conjugate"}});
  t.push_back({.name = "G", .description = "G, outer root circle (circular-arc outer rotor; kept, unused, for a conjugate one)", .label = "root circle G",
               .group = "Rotors", .section = "geometry", .file_stem = "root_radius", .quantity = QuantityKind::length,
               .type = ValueType::real, .minimum_si = 0, .maximum_si = 1000 * mm, .changes_geometry = true,
               .study_uses = every_study, GEROTOR_REAL(geometry.root_radius_m), .required_in_file = circular_arc,
               .written_to_file = root_radius_written});
  t.push_back({.name = "H", .description = "H, axial width of both rotors", .label = "width H", .group = "Rotors", .section = "geometry",
               .file_stem = "width", .quantity = QuantityKind::length, .type = ValueType::real, .minimum_si = 0,
               .maximum_si = 1000 * mm, .changes_geometry = true, .study_uses = sweep_tolerance, GEROTOR_REAL(geometry.width_m),
               .required_in_file = always});
  t.push_back({.name = "bore", .description = "shaft bore of the inner rotor", .label = "bore diameter", .group = "Rotors", .section = "geometry",
               .file_stem = "bore_diameter", .quantity = QuantityKind::length, .type = ValueType::real, .minimum_si = 0,
               .maximum_si = 1000 * mm, .changes_geometry = true, .study_uses = every_study,
               GEROTOR_REAL(geometry.bore_diameter_m), .required_in_file = always});
  t.push_back({.name = "od", .description = "outside diameter of the outer rotor", .label = "outer diameter", .group = "Rotors", .section = "geometry",
               .file_stem = "outer_diameter", .quantity = QuantityKind::length, .type = ValueType::real, .minimum_si = 0,
               .maximum_si = 5000 * mm, .changes_geometry = true, .study_uses = every_study,
               GEROTOR_REAL(geometry.outer_diameter_m), .required_in_file = always});
  t.push_back({.name = "jp", .description = "jp, inter-profile clearance", .label = "profile clearance jp", .group = "Clearances",
               .section = "geometry", .file_stem = "profile_clearance", .quantity = QuantityKind::clearance, .type = ValueType::real,
               .minimum_si = 0, .maximum_si = 10000 * um, .changes_geometry = false, .study_uses = sweep_tolerance,
               GEROTOR_REAL(geometry.profile_clearance_m), .required_in_file = always});
  t.push_back({.name = "jc", .description = "jc, axial clearance, rotor face to cover", .label = "axial clearance jc", .group = "Clearances",
               .section = "geometry", .file_stem = "axial_clearance", .quantity = QuantityKind::clearance, .type = ValueType::real,
               .minimum_si = 0, .maximum_si = 10000 * um, .changes_geometry = false, .study_uses = sweep_tolerance,
               GEROTOR_REAL(geometry.axial_clearance_m), .required_in_file = always});
  t.push_back({.name = "od_clearance", .description = "radial clearance of the outer rotor in its housing (0: no film)",
               .label = "OD clearance", .group = "Clearances", .section = "geometry", .file_stem = "outer_diameter_clearance",
               .quantity = QuantityKind::clearance, .type = ValueType::real, .minimum_si = 0, .maximum_si = 10000 * um,
               .changes_geometry = false, .study_uses = sweep_tolerance, GEROTOR_REAL(geometry.outer_diameter_clearance_m)});
  t.push_back({.name = "keyway_width", .description = "keyway in the inner rotor's bore, on its +x side (CAD only; 0: none; both sizes or neither)", .label = "keyway width",
               .group = "Rotors", .section = "geometry", .file_stem = "keyway_width", .quantity = QuantityKind::length,
               .type = ValueType::real, .minimum_si = 0, .maximum_si = 500 * mm, .changes_geometry = false,
               .study_uses = sweep_tolerance, GEROTOR_REAL(geometry.keyway_width_m), .written_to_file = has_keyway});
  t.push_back({.name = "keyway_depth", .description = "radial depth of the keyway beyond the bore", .label = "keyway depth",
               .group = "Rotors", .section = "geometry", .file_stem = "keyway_depth", .quantity = QuantityKind::length,
               .type = ValueType::real, .minimum_si = 0, .maximum_si = 500 * mm, .changes_geometry = false,
               .study_uses = sweep_tolerance, GEROTOR_REAL(geometry.keyway_depth_m), .written_to_file = has_keyway});
  // operating point
  t.push_back({.name = "inlet_pressure", .description = "inlet pressure (absolute)", .label = "inlet pressure", .group = "Operating point",
               .section = "operating_point", .file_stem = "inlet_pressure", .quantity = QuantityKind::pressure,
               .type = ValueType::real, .minimum_si = -1e4 * bar, .maximum_si = 1e4 * bar, .changes_geometry = false,
               .study_uses = sweep_tolerance, GEROTOR_REAL(operating.inlet_pressure_Pa), .required_in_file = always});
  t.push_back({.name = "outlet_pressure", .description = "outlet pressure (absolute, at least the inlet's)", .label = "outlet pressure", .group = "Operating point",
               .section = "operating_point", .file_stem = "outlet_pressure", .quantity = QuantityKind::pressure,
               .type = ValueType::real, .minimum_si = -1e4 * bar, .maximum_si = 1e4 * bar, .changes_geometry = false,
               .study_uses = sweep_tolerance, GEROTOR_REAL(operating.outlet_pressure_Pa), .required_in_file = always});
  t.push_back({.name = "dp", .description = "pressure rise over the inlet (sets the outlet pressure)", .label = "pressure rise",
               .group = "Operating point", .section = nullptr, .file_stem = nullptr, .quantity = QuantityKind::pressure,
               .type = ValueType::real, .minimum_si = -2e4 * bar, .maximum_si = 2e4 * bar, .changes_geometry = false,
               .study_uses = sweep_tolerance,
               .get = [](const Design& d) { return d.operating.outlet_pressure_Pa - d.operating.inlet_pressure_Pa; },
               .set = [](Design& d, double v) { d.operating.outlet_pressure_Pa = d.operating.inlet_pressure_Pa + v; }});
  t.push_back({.name = "speed", .description = "shaft (inner rotor) speed", .label = "shaft speed", .group = "Operating point",
               .section = "operating_point", .file_stem = "speed", .quantity = QuantityKind::speed, .type = ValueType::real,
               .minimum_si = -1e6 * units::rpm, .maximum_si = 1e6 * units::rpm, .changes_geometry = false,
               .study_uses = sweep_tolerance, GEROTOR_REAL(operating.speed_rad_s), .required_in_file = always});
  t.push_back({.name = "viscosity", .description = "dynamic viscosity", .label = "viscosity μ", .group = "Operating point",
               .section = "operating_point", .file_stem = "viscosity", .quantity = QuantityKind::viscosity, .type = ValueType::real,
               .minimum_si = 0, .maximum_si = 1e6 * units::mPa_s, .changes_geometry = false, .study_uses = sweep_tolerance,
               GEROTOR_REAL(operating.viscosity_Pa_s), .required_in_file = always});
  t.push_back({.name = "density", .description = "fluid density", .label = "density ρ", .group = "Operating point",
               .section = "operating_point", .file_stem = "density", .quantity = QuantityKind::density, .type = ValueType::real,
               .minimum_si = 0, .maximum_si = 1e5, .changes_geometry = false, .study_uses = sweep_tolerance,
               GEROTOR_REAL(operating.density_kg_m3), .required_in_file = always});
  // resolution: numerical settings, not design quantities (studies choose their own, docs/exploration.md)
  t.push_back({.name = "angular_step", .description = "shaft-angle step of the revolution table; divides 360 deg (default 1); shortened where needed so that a flow period 360/(Z-1) deg is a whole number of steps", .label = "angular step",
               .group = "Resolution", .section = "resolution", .file_stem = "angular_step", .quantity = QuantityKind::angle,
               .type = ValueType::real, .minimum_si = 0.001 * deg, .maximum_si = 90 * deg, .changes_geometry = true,
               .study_uses = no_study, GEROTOR_REAL(resolution.angular_step_rad)});
  t.push_back({.name = "samples_per_tooth", .description = "polyline samples per inner tooth for drawings and clipping (default 96)",
               .label = "profile samples/tooth", .group = "Resolution", .section = "resolution",
               .file_stem = "profile_samples_per_tooth", .quantity = QuantityKind::count, .type = ValueType::integer,
               .minimum_si = 1, .maximum_si = 100000, .changes_geometry = true, .study_uses = no_study,
               GEROTOR_INTEGER(resolution.profile_samples_per_tooth)});
  t.push_back({.name = "envelope_samples", .description = "conjugate root: segments per outer gap, by the law of gearing (default 512)",
               .label = "conjugate root segments", .group = "Resolution", .section = "resolution",
               .file_stem = "envelope_samples_per_tooth", .quantity = QuantityKind::count, .type = ValueType::integer,
               .minimum_si = 1, .maximum_si = 100000, .changes_geometry = true, .study_uses = no_study,
               GEROTOR_INTEGER(resolution.envelope_samples_per_tooth)});
  // ports
  t.push_back({.name = "extra_land", .description = "widens both sealing lands (0: minimal lands)", .label = "extra land",
               .group = "Ports", .section = "ports", .file_stem = "extra_land", .quantity = QuantityKind::angle,
               .type = ValueType::real, .minimum_si = -90 * deg, .maximum_si = 90 * deg, .changes_geometry = true,
               .study_uses = every_study, GEROTOR_REAL(ports.extra_land_rad)});
  t.push_back({.name = "outlet_open_advance", .description = "the outlet opens earlier by this angle", .label = "outlet open advance",
               .group = "Ports", .section = "ports", .file_stem = "outlet_open_advance", .quantity = QuantityKind::angle,
               .type = ValueType::real, .minimum_si = -90 * deg, .maximum_si = 90 * deg, .changes_geometry = true,
               .study_uses = every_study, GEROTOR_REAL(ports.outlet_open_advance_rad)});
  t.push_back({.name = "outlet_close_delay", .description = "the outlet closes later by this angle", .label = "outlet close delay",
               .group = "Ports", .section = "ports", .file_stem = "outlet_close_delay", .quantity = QuantityKind::angle,
               .type = ValueType::real, .minimum_si = -90 * deg, .maximum_si = 90 * deg, .changes_geometry = true,
               .study_uses = every_study, GEROTOR_REAL(ports.outlet_close_delay_rad)});
  t.push_back({.name = "inlet_open_advance", .description = "the inlet opens earlier by this angle", .label = "inlet open advance",
               .group = "Ports", .section = "ports", .file_stem = "inlet_open_advance", .quantity = QuantityKind::angle,
               .type = ValueType::real, .minimum_si = -90 * deg, .maximum_si = 90 * deg, .changes_geometry = true,
               .study_uses = every_study, GEROTOR_REAL(ports.inlet_open_advance_rad)});
  t.push_back({.name = "inlet_close_delay", .description = "the inlet closes later by this angle", .label = "inlet close delay",
               .group = "Ports", .section = "ports", .file_stem = "inlet_close_delay", .quantity = QuantityKind::angle,
               .type = ValueType::real, .minimum_si = -90 * deg, .maximum_si = 90 * deg, .changes_geometry = true,
               .study_uses = every_study, GEROTOR_REAL(ports.inlet_close_delay_rad)});
  t.push_back({.name = "port_inner_radius", .description = "port inner radial bound about the inner centre (0: inner root circle)",
               .label = "port inner radius (0: root)", .group = "Ports", .section = "ports", .file_stem = "inner_radius",
               .quantity = QuantityKind::length, .type = ValueType::real, .minimum_si = 0, .maximum_si = 1000 * mm,
               .changes_geometry = true, .study_uses = sweep_tolerance, GEROTOR_REAL(ports.inner_radius_m)});
  t.push_back({.name = "port_outer_radius", .description = "port outer radial bound about the outer centre (0: outer root circle)",
               .label = "port outer radius (0: root)", .group = "Ports", .section = "ports", .file_stem = "outer_radius",
               .quantity = QuantityKind::length, .type = ValueType::real, .minimum_si = 0, .maximum_si = 1000 * mm,
               .changes_geometry = true, .study_uses = sweep_tolerance, GEROTOR_REAL(ports.outer_radius_m)});
  // leakage
  t.push_back({.name = "leakage_model", .description = "leakage model of the headline flow and efficiency",
               .label = "headline model", .group = "Leakage", .section = "leakage", .file_stem = "model",
               .quantity = QuantityKind::choice, .type = ValueType::choice, .minimum_si = 0, .maximum_si = 1,
               .changes_geometry = false, .study_uses = no_study,
               .get = [](const Design& d) { return d.leakage.model == LeakageModel::refined ? 1.0 : 0.0; },
               .set = [](Design& d, double v) { d.leakage.model = v > 0.5 ? LeakageModel::refined : LeakageModel::paper; },
               .choices = {"paper", "refined"}});
  t.push_back({.name = "cc", .description = "contraction coefficient Cc of the paper's tip-gap model, Eq. 4 (default 0.61)", .label = "contraction coeff. Cc",
               .group = "Leakage", .section = "leakage", .file_stem = "contraction_coefficient", .quantity = QuantityKind::coefficient,
               .type = ValueType::real, .minimum_si = 0, .maximum_si = 10, .changes_geometry = false,
               .study_uses = sweep_tolerance, GEROTOR_REAL(leakage.contraction_coefficient)});
  t.push_back({.name = "tip_k", .description = "K, share of the tip gap's dynamic head lost (refined model; default 0.9)", .label = "tip inertial loss K",
               .group = "Leakage", .section = "leakage", .file_stem = "tip_inertial_loss", .quantity = QuantityKind::coefficient,
               .type = ValueType::real, .minimum_si = 0, .maximum_si = 100, .changes_geometry = false,
               .study_uses = sweep_tolerance, GEROTOR_REAL(leakage.tip_inertial_loss)});
  t.push_back({.name = "tip_re", .description = "c of the tip gap's inertial weight Re/(Re + c) (refined model; default 3)",
               .label = "tip transition Re c", .group = "Leakage", .section = "leakage", .file_stem = "tip_transition_reynolds",
               .quantity = QuantityKind::coefficient, .type = ValueType::real, .minimum_si = 0, .maximum_si = 10000,
               .changes_geometry = false, .study_uses = sweep_tolerance, GEROTOR_REAL(leakage.tip_transition_reynolds)});
  // contact (docs/contact-mechanics.md)
  InnerMaterialRows::add(t, {"inner_material", "inner_E", "inner_nu", "inner_material", "inner_youngs_modulus", "inner_poisson_ratio",
                             "material of the inner rotor (E and nu from the table; custom: given below)",
                             "Young's modulus of a custom inner-rotor material", "Poisson's ratio of a custom inner-rotor material",
                             "inner rotor material", "inner E (custom)", "inner nu (custom)"});
  OuterMaterialRows::add(t, {"outer_material", "outer_E", "outer_nu", "outer_material", "outer_youngs_modulus", "outer_poisson_ratio",
                             "material of the outer rotor (E and nu from the table; custom: given below)",
                             "Young's modulus of a custom outer-rotor material", "Poisson's ratio of a custom outer-rotor material",
                             "outer rotor material", "outer E (custom)", "outer nu (custom)"});
  t.push_back({.name = "friction", .description = "Coulomb friction coefficient at the lobe contacts (default 0.05)",
               .label = "contact friction mu", .group = "Contact", .section = "contact", .file_stem = "friction_coefficient",
               .quantity = QuantityKind::coefficient, .type = ValueType::real, .minimum_si = 0, .maximum_si = 10,
               .changes_geometry = false, .study_uses = sweep_tolerance, GEROTOR_REAL(contact.friction_coefficient),
               .written_to_file = contact_written});
  t.push_back({.name = "contact_model", .description = "contact load model of the headline contact results",
               .label = "contact load model", .group = "Contact", .section = "contact", .file_stem = "load_model",
               .quantity = QuantityKind::choice, .type = ValueType::choice, .minimum_si = 0, .maximum_si = 1,
               .changes_geometry = false, .study_uses = no_study,
               .get = [](const Design& d) { return d.contact.load_model == ContactLoadModel::single_contact ? 1.0 : 0.0; },
               .set = [](Design& d, double v) {
                 d.contact.load_model = v > 0.5 ? ContactLoadModel::single_contact : ContactLoadModel::load_sharing;
               },
               .written_to_file = contact_written, .choices = {"load_sharing", "single_contact"}});
  // face films (docs/face-films.md)
  t.push_back({.name = "bore_vent", .description = "where the shaft bore leads: the inlet, a drain at the drain pressure, or nowhere (sealed)",
               .label = "bore vented to", .group = "Face films", .section = "face_films", .file_stem = "bore_vented_to",
               .quantity = QuantityKind::choice, .type = ValueType::choice, .minimum_si = 0, .maximum_si = 2,
               .changes_geometry = false, .study_uses = no_study,
               .get = [](const Design& d) { return static_cast<double>(d.face_films.bore); },
               .set = [](Design& d, double v) {
                 d.face_films.bore = static_cast<BoreCondition>(std::lround(std::clamp(std::isfinite(v) ? v : 0.0, 0.0, 2.0)));
               },
               .written_to_file = face_films_written, .choices = {"inlet", "drain", "sealed"}});
  t.push_back({.name = "drain_pressure", .description = "pressure of the drain the bore leads to (absolute; bore_vent = drain)",
               .label = "drain pressure", .group = "Face films", .section = "face_films", .file_stem = "drain_pressure",
               .quantity = QuantityKind::pressure, .type = ValueType::real, .minimum_si = 0, .maximum_si = 10000 * bar,
               .changes_geometry = false, .study_uses = no_study, GEROTOR_REAL(face_films.drain_pressure_Pa),
               .written_to_file = face_films_written});
  t.push_back({.name = "film_offset", .description = "rotors' axial position in the end play, towards the port plate (port-side films jc - offset, cover films jc + offset)",
               .label = "axial offset to port plate", .group = "Face films", .section = "face_films", .file_stem = "axial_offset",
               .quantity = QuantityKind::clearance, .type = ValueType::real, .minimum_si = -1e-3, .maximum_si = 1e-3,
               .changes_geometry = false, .study_uses = no_study, GEROTOR_REAL(face_films.axial_offset_m),
               .written_to_file = face_films_written});
  t.push_back({.name = "journal_roughness", .description = "composite RMS roughness of the outer rotor and its housing bore (journal; default 0.4 um)",
               .label = "journal roughness", .group = "Face films", .section = "face_films", .file_stem = "journal_roughness",
               .quantity = QuantityKind::clearance, .type = ValueType::real, .minimum_si = 0, .maximum_si = 1e-4,
               .changes_geometry = false, .study_uses = no_study, GEROTOR_REAL(face_films.journal_roughness_m),
               .written_to_file = face_films_written});
  t.push_back({.name = "journal_friction", .description = "asperity friction coefficient of the journal in mixed and boundary lubrication (default 0.1)",
               .label = "journal boundary friction", .group = "Face films", .section = "face_films", .file_stem = "journal_boundary_friction",
               .quantity = QuantityKind::coefficient, .type = ValueType::real, .minimum_si = 0, .maximum_si = 10,
               .changes_geometry = false, .study_uses = no_study, GEROTOR_REAL(face_films.journal_boundary_friction),
               .written_to_file = face_films_written});
  t.push_back({.name = "film_columns", .description = "face-film mesh: nodes round each rotor face (default 360)",
               .label = "film mesh columns", .group = "Face films", .section = "face_films", .file_stem = "mesh_columns",
               .quantity = QuantityKind::count, .type = ValueType::integer, .minimum_si = 24, .maximum_si = 4096,
               .changes_geometry = false, .study_uses = no_study, GEROTOR_INTEGER(face_films.columns),
               .written_to_file = face_films_written});
  t.push_back({.name = "film_layers", .description = "face-film mesh: nodes across each rotor face (default 13)",
               .label = "film mesh layers", .group = "Face films", .section = "face_films", .file_stem = "mesh_layers",
               .quantity = QuantityKind::count, .type = ValueType::integer, .minimum_si = 3, .maximum_si = 257,
               .changes_geometry = false, .study_uses = no_study, GEROTOR_INTEGER(face_films.layers),
               .written_to_file = face_films_written});
  t.push_back({.name = "film_refinement", .description = "face-film mesh: middle cells' width over the edge cells' (default 8)",
               .label = "film edge refinement", .group = "Face films", .section = "face_films", .file_stem = "edge_refinement",
               .quantity = QuantityKind::coefficient, .type = ValueType::real, .minimum_si = 1, .maximum_si = 1000,
               .changes_geometry = false, .study_uses = no_study, GEROTOR_REAL(face_films.edge_refinement),
               .written_to_file = face_films_written});
  t.push_back({.name = "film_angles", .description = "face films: shaft angles solved over one period 2*pi/(Z-1) (default 6)",
               .label = "film angles per period", .group = "Face films", .section = "face_films", .file_stem = "angles_per_period",
               .quantity = QuantityKind::count, .type = ValueType::integer, .minimum_si = 1, .maximum_si = 360,
               .changes_geometry = false, .study_uses = no_study, GEROTOR_INTEGER(face_films.angles_per_period),
               .written_to_file = face_films_written});
  // chamber dynamics (docs/chamber-dynamics.md)
  t.push_back({.name = "fluid", .description = "the fluid of the chamber dynamics: a preset (compressibility, vapour pressure, air solubility) or custom",
               .label = "fluid", .group = "Dynamics", .section = "dynamics", .file_stem = "fluid", .quantity = QuantityKind::choice,
               .type = ValueType::choice, .minimum_si = 0, .maximum_si = static_cast<double>(FluidKind::custom),
               .changes_geometry = false, .study_uses = no_study,
               .get = [](const Design& d) { return static_cast<double>(d.dynamics.fluid); },
               .set = [](Design& d, double v) {
                 const auto last = static_cast<double>(FluidKind::custom);
                 d.dynamics.fluid = static_cast<FluidKind>(std::lround(std::clamp(std::isfinite(v) ? v : 0.0, 0.0, last)));
               },
               .written_to_file = dynamics_written,
               .choices = {fluid_kind_name(FluidKind::hydraulic_oil_vg32), fluid_kind_name(FluidKind::jet_fuel),
                           fluid_kind_name(FluidKind::hot_engine_oil), fluid_kind_name(FluidKind::water_glycol),
                           fluid_kind_name(FluidKind::custom)}});
  t.push_back({.name = "bulk_modulus", .description = "custom fluid: the liquid's isothermal tangent bulk modulus at 1 atm",
               .label = "bulk modulus (custom)", .group = "Dynamics", .section = "dynamics", .file_stem = "bulk_modulus",
               .quantity = QuantityKind::stress, .type = ValueType::real, .minimum_si = 0, .maximum_si = 1e12,
               .changes_geometry = false, .study_uses = no_study, GEROTOR_REAL(dynamics.bulk_modulus_Pa),
               .required_in_file = custom_fluid, .written_to_file = custom_fluid_written});
  t.push_back({.name = "bulk_modulus_slope", .description = "custom fluid: growth of the bulk modulus with pressure, dK/dp",
               .label = "dK/dp (custom)", .group = "Dynamics", .section = "dynamics", .file_stem = "bulk_modulus_pressure_slope",
               .quantity = QuantityKind::coefficient, .type = ValueType::real, .minimum_si = 0, .maximum_si = 20,
               .changes_geometry = false, .study_uses = no_study, GEROTOR_REAL(dynamics.bulk_modulus_pressure_slope),
               .required_in_file = custom_fluid, .written_to_file = custom_fluid_written});
  t.push_back({.name = "vapour_pressure", .description = "custom fluid: vapour pressure (absolute), the floor of a chamber's pressure",
               .label = "vapour pressure (custom)", .group = "Dynamics", .section = "dynamics", .file_stem = "vapour_pressure",
               .quantity = QuantityKind::pressure, .type = ValueType::real, .minimum_si = 0, .maximum_si = 100 * bar,
               .changes_geometry = false, .study_uses = no_study, GEROTOR_REAL(dynamics.vapour_pressure_Pa),
               .required_in_file = custom_fluid, .written_to_file = custom_fluid_written});
  t.push_back({.name = "air_solubility", .description = "custom fluid: air a saturated liquid holds, volume per volume (Ostwald coefficient)",
               .label = "air solubility (custom)", .group = "Dynamics", .section = "dynamics", .file_stem = "air_solubility",
               .quantity = QuantityKind::coefficient, .type = ValueType::real, .minimum_si = 0, .maximum_si = 1,
               .changes_geometry = false, .study_uses = no_study, GEROTOR_REAL(dynamics.air_solubility),
               .required_in_file = custom_fluid, .written_to_file = custom_fluid_written});
  t.push_back({.name = "free_air", .description = "undissolved (entrained) air as a volume fraction of the fluid at 1 atm (default 0)",
               .label = "free air fraction", .group = "Dynamics", .section = "dynamics", .file_stem = "free_air_fraction",
               .quantity = QuantityKind::coefficient, .type = ValueType::real, .minimum_si = 0, .maximum_si = 0.5,
               .changes_geometry = false, .study_uses = no_study, GEROTOR_REAL(dynamics.free_air_fraction),
               .written_to_file = dynamics_written});
  t.push_back({.name = "polytropic_index", .description = "polytropic index of the air's compression: 1 isothermal (default), 1.4 adiabatic",
               .label = "air polytropic index", .group = "Dynamics", .section = "dynamics", .file_stem = "polytropic_index",
               .quantity = QuantityKind::coefficient, .type = ValueType::real, .minimum_si = 1, .maximum_si = 1.4,
               .changes_geometry = false, .study_uses = no_study, GEROTOR_REAL(dynamics.polytropic_index),
               .written_to_file = dynamics_written});
  t.push_back({.name = "air_saturation_pressure", .description = "pressure at which the liquid was saturated with air (absolute; below it air comes out of solution; 0: none; default 1 atm)",
               .label = "air saturation pressure", .group = "Dynamics", .section = "dynamics", .file_stem = "air_saturation_pressure",
               .quantity = QuantityKind::pressure, .type = ValueType::real, .minimum_si = 0, .maximum_si = 1000 * bar,
               .changes_geometry = false, .study_uses = no_study, GEROTOR_REAL(dynamics.air_saturation_pressure_Pa),
               .written_to_file = dynamics_written});
  t.push_back({.name = "port_cd", .description = "discharge coefficient of the port openings, fully turbulent (default 0.7)",
               .label = "port discharge coefficient", .group = "Dynamics", .section = "dynamics", .file_stem = "discharge_coefficient",
               .quantity = QuantityKind::coefficient, .type = ValueType::real, .minimum_si = 0, .maximum_si = 1,
               .changes_geometry = false, .study_uses = no_study, GEROTOR_REAL(dynamics.discharge_coefficient),
               .written_to_file = dynamics_written});
  t.push_back({.name = "critical_flow_number", .description = "flow number at which a port jet turns turbulent (default 1000)",
               .label = "critical flow number", .group = "Dynamics", .section = "dynamics", .file_stem = "critical_flow_number",
               .quantity = QuantityKind::coefficient, .type = ValueType::real, .minimum_si = 1, .maximum_si = 1e5,
               .changes_geometry = false, .study_uses = no_study, GEROTOR_REAL(dynamics.critical_flow_number),
               .written_to_file = dynamics_written});
  t.push_back({.name = "dynamics_tolerance", .description = "chamber dynamics: pressure error allowed per chamber and step (default 0.002 bar)",
               .label = "pressure tolerance", .group = "Dynamics", .section = "dynamics", .file_stem = "pressure_tolerance",
               .quantity = QuantityKind::pressure, .type = ValueType::real, .minimum_si = 0, .maximum_si = 10 * bar,
               .changes_geometry = false, .study_uses = no_study, GEROTOR_REAL(dynamics.pressure_tolerance_Pa),
               .written_to_file = dynamics_written});
  t.push_back({.name = "periodic_tolerance", .description = "chamber dynamics: change of a chamber's state over a flow period that counts as periodic (default 0.02 bar)",
               .label = "periodic tolerance", .group = "Dynamics", .section = "dynamics", .file_stem = "periodic_tolerance",
               .quantity = QuantityKind::pressure, .type = ValueType::real, .minimum_si = 0, .maximum_si = 100 * bar,
               .changes_geometry = false, .study_uses = no_study, GEROTOR_REAL(dynamics.periodic_tolerance_Pa),
               .written_to_file = dynamics_written});
  t.push_back({.name = "max_periods", .description = "chamber dynamics: flow periods integrated at most before giving up (default 60)",
               .label = "max flow periods", .group = "Dynamics", .section = "dynamics", .file_stem = "max_periods",
               .quantity = QuantityKind::count, .type = ValueType::integer, .minimum_si = 2, .maximum_si = 1000,
               .changes_geometry = false, .study_uses = no_study, GEROTOR_INTEGER(dynamics.max_periods),
               .written_to_file = dynamics_written});
  return t;
}

#undef GEROTOR_REAL
#undef GEROTOR_INTEGER

}  // namespace

std::string DesignParameter::file_key() const {
  if (file_stem == nullptr) return {};
  const std::string key = unit_key();
  return key.empty() ? std::string(file_stem) : std::string(file_stem) + "_" + key;
}

std::string DesignParameter::file_path() const {
  return section == nullptr ? std::string() : std::string(section) + "." + file_key();
}

const std::vector<DesignParameter>& design_parameters() {
  static const std::vector<DesignParameter> table = make_table();
  return table;
}

const std::vector<std::string>& design_file_sections() {
  static const std::vector<std::string> sections = [] {
    std::vector<std::string> out;
    for (const auto& p : design_parameters()) {
      if (p.section != nullptr && std::find(out.begin(), out.end(), p.section) == out.end()) out.emplace_back(p.section);
    }
    return out;
  }();
  return sections;
}

const DesignParameter* find_design_parameter(const std::string& name) {
  const auto& all = design_parameters();
  const auto it = std::find_if(all.begin(), all.end(), [&](const DesignParameter& p) { return name == p.name; });
  return it == all.end() ? nullptr : &*it;
}

std::vector<const DesignParameter*> parameters_for(StudyUse use) {
  std::vector<const DesignParameter*> out;
  for (const auto& p : design_parameters()) {
    if (p.can(use)) out.push_back(&p);
  }
  return out;
}

std::string parameter_names_for(StudyUse use) {
  std::string names;
  for (const DesignParameter* p : parameters_for(use)) names += (names.empty() ? "" : ", ") + std::string(p->name);
  return names;
}

std::string parameter_help(StudyUse use) {
  std::string help;
  for (const DesignParameter* p : parameters_for(use)) {
    help += strprintf("\n  %-20s %s [%s]", p->name, p->description, *p->unit_key() ? p->unit_key() : "-");
  }
  return help;
}

std::string parameter_table_markdown() {
  std::string md = "| name | design-file key | unit | meaning | range | studies |\n|---|---|---|---|---|---|\n";
  for (const auto& p : design_parameters()) {
    std::string key = "(not stored: sets the outlet pressure)";
    if (p.section != nullptr) key = strprintf("`%s`", p.file_path().c_str());
    if (p.section != nullptr) {
      const bool for_custom = p.required_in_file == InnerMaterialRows::custom || p.required_in_file == OuterMaterialRows::custom;
      key += p.required_in_file == always ? ""
             : for_custom                 ? " (required for a custom material)"
             : p.required_in_file == custom_fluid ? " (required for a custom fluid)"
             : p.required_in_file != nullptr ? " (required for circular arcs)"
                                             : " (optional)";
    }
    std::string range;
    if (p.type == ValueType::choice) {
      for (const char* c : p.choices) range += (range.empty() ? "" : ", ") + std::string("`\"") + c + "\"`";
    } else {
      const double f = p.unit().si_per_unit;
      range = strprintf("%g … %g", p.minimum_si / f, p.maximum_si / f);
    }
    std::string uses;
    if (p.can(sweepable)) uses += "sweep";
    if (p.can(tolerancable)) uses += uses.empty() ? "tolerance" : ", tolerance";
    if (p.can(optimisable)) uses += uses.empty() ? "optimise" : ", optimise";
    md += strprintf("| `%s` | %s | %s | %s | %s | %s |\n", p.name, key.c_str(), p.unit().symbol, p.description, range.c_str(),
                    uses.empty() ? "-" : uses.c_str());
  }
  return md;
}

std::vector<UnitFactor> accepted_units(QuantityKind quantity) {
  switch (quantity) {
    case QuantityKind::length: return {{"mm", units::mm}, {"um", units::um}, {"m", 1.0}};
    case QuantityKind::clearance: return {{"um", units::um}, {"mm", units::mm}, {"m", 1.0}};
    case QuantityKind::pressure: return {{"bar", units::bar}, {"kPa", 1e3}, {"MPa", 1e6}, {"Pa", 1.0}};
    case QuantityKind::speed: return {{"rpm", units::rpm}, {"rad_s", 1.0}};
    case QuantityKind::viscosity: return {{"mPa_s", units::mPa_s}, {"cP", units::mPa_s}, {"Pa_s", 1.0}};
    case QuantityKind::angle: return {{"deg", units::degree}, {"rad", 1.0}};
    case QuantityKind::density: return {{"kg_m3", 1.0}};
    case QuantityKind::torque: return {{"Nmm", units::N_mm}, {"Nm", 1.0}};
    case QuantityKind::stress: return {{"MPa", units::MPa}, {"GPa", 1e9}, {"Pa", 1.0}};
    case QuantityKind::count:
    case QuantityKind::coefficient:
    case QuantityKind::choice: break;
  }
  return {{"", 1.0}};
}

Result<ParameterText> parse_parameter_text(const std::string& text, const char* rule_name, const char* syntax, StudyUse use) {
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0) {
    return Result<ParameterText>::failure(rule_name, std::string("expected ") + syntax + ", got '" + one_line_excerpt(text) + "'");
  }
  ParameterText out;
  const std::string name = text.substr(0, equals);
  out.parameter = find_design_parameter(name);
  if (out.parameter == nullptr || !out.parameter->can(use)) {
    const char* why = out.parameter == nullptr ? "unknown parameter" : "parameter";
    const char* role = use == sweepable ? "swept" : use == tolerancable ? "toleranced" : "optimised";
    return Result<ParameterText>::failure(
        rule_name, strprintf("%s '%s'%s (%s: %s)", why, one_line_excerpt(name).c_str(),
                             out.parameter == nullptr ? "" : strprintf(" cannot be %s", role).c_str(),
                             out.parameter == nullptr ? "known" : "these can", parameter_names_for(use).c_str()));
  }
  std::string body = text.substr(equals + 1);
  const auto accepted = accepted_units(out.parameter->quantity);
  const UnitFactor* unit = nullptr;
  for (const auto& u : accepted) {
    const std::string unit_name = u.unit;
    if (!unit_name.empty() && body.size() > unit_name.size() &&
        body.compare(body.size() - unit_name.size(), unit_name.size(), unit_name) == 0 &&
        (unit == nullptr || unit_name.size() > std::string(unit->unit).size())) {
      unit = &u;
    }
  }
  auto ends_in_letter = [](const std::string& t) {
    return !t.empty() && (std::isalpha(static_cast<unsigned char>(t.back())) || t.back() == '_');
  };
  if (unit != nullptr && ends_in_letter(body.substr(0, body.size() - std::string(unit->unit).size()))) unit = nullptr;
  if (unit != nullptr) {
    body.resize(body.size() - std::string(unit->unit).size());
  } else if (ends_in_letter(body)) {
    std::string names;
    for (const auto& u : accepted) names += (names.empty() ? "" : ", ") + std::string(*u.unit ? u.unit : "(none)");
    return Result<ParameterText>::failure(rule_name, "the unit of '" + one_line_excerpt(text) + "' does not fit " + name +
                                                         " (use " + names + ")");
  } else {
    unit = &accepted.front();  // the display unit
  }
  out.unit = unit->unit;
  out.unit_factor = unit->factor;
  out.body = body;
  return out;
}

void set_design_parameter(Design& design, const std::string& name, double value_si) {
  if (const DesignParameter* p = find_design_parameter(name)) p->set(design, value_si);
}

void set_design_parameters(Design& design, const std::vector<std::string>& names, const double* values_si) {
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if ((names[i] == "dp") == (pass == 1)) set_design_parameter(design, names[i], values_si[i]);
    }
  }
}

double design_parameter_value(const Design& design, const std::string& name) {
  const DesignParameter* p = find_design_parameter(name);
  return p == nullptr ? 0.0 : p->get(design);
}

}  // namespace gerotor
