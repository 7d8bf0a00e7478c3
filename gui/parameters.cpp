// The parameter table of the design panel (see parameters.hpp). Units: mm, µm, bar, rpm, mPa·s, deg.
#include "parameters.hpp"

#include <cstring>

#include "gerotor/units.hpp"

namespace gerotor::gui {

namespace {

#define GEROTOR_FIELD(path) \
  [](const Design& d) { return static_cast<double>(d.path); }, [](Design& d, double v) { d.path = v; }
#define GEROTOR_INT_FIELD(path) \
  [](const Design& d) { return static_cast<double>(d.path); }, [](Design& d, double v) { d.path = static_cast<int>(v); }

std::vector<Parameter> make_parameters() {
  using units::mm;
  using units::um;
  const double deg = units::degree;
  std::vector<Parameter> p;
  p.push_back({"Z", "Rotors", "teeth Z (outer)", "", 1, 2, 40, 0, ParameterKind::integer, GEROTOR_INT_FIELD(geometry.tooth_count)});
  p.push_back({"R2", "Rotors", "lobe centre radius R2", "mm", mm, 0.01, 1000, 4, ParameterKind::real, GEROTOR_FIELD(geometry.lobe_centre_radius_m)});
  p.push_back({"e", "Rotors", "eccentricity e", "mm", mm, 0, 500, 4, ParameterKind::real, GEROTOR_FIELD(geometry.eccentricity_m)});
  p.push_back({"S", "Rotors", "lobe radius S", "mm", mm, 0, 500, 4, ParameterKind::real, GEROTOR_FIELD(geometry.lobe_radius_m)});
  p.push_back({"outer_kind", "Rotors", "outer rotor", "", 1, 0, 1, 0, ParameterKind::choice,
               [](const Design& d) { return d.geometry.outer_kind == OuterRotorKind::conjugate ? 1.0 : 0.0; },
               [](Design& d, double v) { d.geometry.outer_kind = v > 0.5 ? OuterRotorKind::conjugate : OuterRotorKind::circular_arc; },
               {"circular arc", "conjugate"}});
  p.push_back({"G", "Rotors", "root circle G", "mm", mm, 0, 1000, 4, ParameterKind::real, GEROTOR_FIELD(geometry.root_radius_m)});
  p.push_back({"H", "Rotors", "width H", "mm", mm, 0, 1000, 4, ParameterKind::real, GEROTOR_FIELD(geometry.width_m)});
  p.push_back({"bore", "Rotors", "bore diameter", "mm", mm, 0, 1000, 4, ParameterKind::real, GEROTOR_FIELD(geometry.bore_diameter_m)});
  p.push_back({"od", "Rotors", "outer diameter", "mm", mm, 0, 5000, 4, ParameterKind::real, GEROTOR_FIELD(geometry.outer_diameter_m)});
  p.push_back({"keyway_width", "Rotors", "keyway width", "mm", mm, 0, 500, 4, ParameterKind::real, GEROTOR_FIELD(geometry.keyway_width_m)});
  p.push_back({"keyway_depth", "Rotors", "keyway depth", "mm", mm, 0, 500, 4, ParameterKind::real, GEROTOR_FIELD(geometry.keyway_depth_m)});
  p.push_back({"jp", "Clearances", "profile clearance jp", "µm", um, 0, 10000, 2, ParameterKind::real, GEROTOR_FIELD(geometry.profile_clearance_m)});
  p.push_back({"jc", "Clearances", "axial clearance jc", "µm", um, 0, 10000, 2, ParameterKind::real, GEROTOR_FIELD(geometry.axial_clearance_m)});
  p.push_back({"od_clearance", "Clearances", "OD clearance", "µm", um, 0, 10000, 2, ParameterKind::real,
               GEROTOR_FIELD(geometry.outer_diameter_clearance_m)});
  p.push_back({"inlet_pressure", "Operating point", "inlet pressure", "bar", units::bar, -1e4, 1e4, 3, ParameterKind::real,
               GEROTOR_FIELD(operating.inlet_pressure_Pa)});
  p.push_back({"outlet_pressure", "Operating point", "outlet pressure", "bar", units::bar, -1e4, 1e4, 3, ParameterKind::real,
               GEROTOR_FIELD(operating.outlet_pressure_Pa)});
  p.push_back({"speed", "Operating point", "shaft speed", "rpm", units::rpm, -1e6, 1e6, 1, ParameterKind::real, GEROTOR_FIELD(operating.speed_rad_s)});
  p.push_back({"viscosity", "Operating point", "viscosity μ", "mPa·s", units::mPa_s, 0, 1e6, 4, ParameterKind::real,
               GEROTOR_FIELD(operating.viscosity_Pa_s)});
  p.push_back({"density", "Operating point", "density ρ", "kg/m³", 1, 0, 1e5, 2, ParameterKind::real, GEROTOR_FIELD(operating.density_kg_m3)});
  p.push_back({"extra_land", "Ports", "extra land", "deg", deg, -90, 90, 3, ParameterKind::real, GEROTOR_FIELD(ports.extra_land_rad)});
  p.push_back({"outlet_open_advance", "Ports", "outlet open advance", "deg", deg, -90, 90, 3, ParameterKind::real,
               GEROTOR_FIELD(ports.outlet_open_advance_rad)});
  p.push_back({"outlet_close_delay", "Ports", "outlet close delay", "deg", deg, -90, 90, 3, ParameterKind::real,
               GEROTOR_FIELD(ports.outlet_close_delay_rad)});
  p.push_back({"inlet_open_advance", "Ports", "inlet open advance", "deg", deg, -90, 90, 3, ParameterKind::real,
               GEROTOR_FIELD(ports.inlet_open_advance_rad)});
  p.push_back({"inlet_close_delay", "Ports", "inlet close delay", "deg", deg, -90, 90, 3, ParameterKind::real,
               GEROTOR_FIELD(ports.inlet_close_delay_rad)});
  p.push_back({"port_inner_radius", "Ports", "port inner radius (0: root)", "mm", mm, 0, 1000, 4, ParameterKind::real,
               GEROTOR_FIELD(ports.inner_radius_m)});
  p.push_back({"port_outer_radius", "Ports", "port outer radius (0: root)", "mm", mm, 0, 1000, 4, ParameterKind::real,
               GEROTOR_FIELD(ports.outer_radius_m)});
  p.push_back({"leakage_model", "Leakage", "headline model", "", 1, 0, 1, 0, ParameterKind::choice,
               [](const Design& d) { return d.leakage.model == LeakageModel::refined ? 1.0 : 0.0; },
               [](Design& d, double v) { d.leakage.model = v > 0.5 ? LeakageModel::refined : LeakageModel::paper; },
               {"paper", "refined"}});
  p.push_back({"cc", "Leakage", "contraction coeff. Cc", "", 1, 0, 10, 4, ParameterKind::real, GEROTOR_FIELD(leakage.contraction_coefficient)});
  p.push_back({"tip_k", "Leakage", "tip inertial loss K", "", 1, 0, 100, 4, ParameterKind::real, GEROTOR_FIELD(leakage.tip_inertial_loss)});
  p.push_back({"tip_re", "Leakage", "tip transition Re c", "", 1, 0, 10000, 3, ParameterKind::real,
               GEROTOR_FIELD(leakage.tip_transition_reynolds)});
  p.push_back({"angular_step", "Resolution", "angular step", "deg", deg, 0.001, 90, 4, ParameterKind::real,
               GEROTOR_FIELD(resolution.angular_step_rad)});
  p.push_back({"samples_per_tooth", "Resolution", "profile samples/tooth", "", 1, 1, 100000, 0, ParameterKind::integer,
               GEROTOR_INT_FIELD(resolution.profile_samples_per_tooth)});
  p.push_back({"envelope_positions", "Resolution", "envelope positions", "", 1, 1, 100000, 0, ParameterKind::integer,
               GEROTOR_INT_FIELD(resolution.envelope_positions)});
  p.push_back({"envelope_samples", "Resolution", "envelope samples/tooth", "", 1, 1, 100000, 0, ParameterKind::integer,
               GEROTOR_INT_FIELD(resolution.envelope_samples_per_tooth)});
  return p;
}

#undef GEROTOR_FIELD
#undef GEROTOR_INT_FIELD

}  // namespace

const std::vector<Parameter>& parameters() {
  static const std::vector<Parameter> table = make_parameters();
  return table;
}

int parameter_index(const char* key) {
  const auto& table = parameters();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (std::strcmp(table[i].key, key) == 0) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace gerotor::gui
