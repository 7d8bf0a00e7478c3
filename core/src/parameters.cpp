// The parameter registry shared by sweeps, maps, tolerance studies and the optimiser.
#include "gerotor/parameters.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "gerotor/units.hpp"

namespace gerotor {

const std::vector<DesignParameter>& design_parameters() {
  static const std::vector<DesignParameter> parameters = {
      {"jp", "inter-profile clearance", "um", false},   {"jc", "axial clearance", "um", false},
      {"speed", "shaft speed", "rpm", false},           {"inlet_pressure", "inlet pressure", "bar", false},
      {"outlet_pressure", "outlet pressure", "bar", false}, {"dp", "pressure rise over the inlet", "bar", false},
      {"viscosity", "dynamic viscosity", "mPa_s", false}, {"density", "fluid density", "kg_m3", false},
      {"cc", "contraction coefficient (paper model)", "", false}, {"Z", "tooth count", "", true},
      {"R2", "lobe centre radius", "mm", true},         {"e", "eccentricity", "mm", true},
      {"S", "lobe radius", "mm", true},                 {"G", "root circle radius", "mm", true},
      {"H", "rotor width", "mm", true},                 {"bore", "bore diameter", "mm", true},
      {"od", "outer diameter", "mm", true},             {"extra_land", "extra sealing land", "deg", true},
  };
  return parameters;
}

const DesignParameter* find_design_parameter(const std::string& name) {
  const auto& all = design_parameters();
  const auto it = std::find_if(all.begin(), all.end(), [&](const DesignParameter& p) { return name == p.name; });
  return it == all.end() ? nullptr : &*it;
}

std::string design_parameter_names() {
  std::string names;
  for (const auto& p : design_parameters()) names += (names.empty() ? "" : ", ") + std::string(p.name);
  return names;
}

std::string tolerable_parameter_names() {
  std::string names;
  for (const auto& p : design_parameters()) {
    if (std::string(p.name) != "Z") names += (names.empty() ? "" : ", ") + std::string(p.name);
  }
  return names;
}

std::vector<UnitFactor> units_like(const std::string& default_unit) {
  if (default_unit == "um" || default_unit == "mm") return {{"um", units::um}, {"mm", units::mm}, {"m", 1.0}};
  if (default_unit == "bar") return {{"bar", units::bar}, {"kPa", 1e3}, {"MPa", 1e6}, {"Pa", 1.0}};
  if (default_unit == "rpm") return {{"rpm", units::rpm}, {"rad_s", 1.0}};
  if (default_unit == "mPa_s") return {{"mPa_s", units::mPa_s}, {"cP", units::mPa_s}, {"Pa_s", 1.0}};
  if (default_unit == "deg") return {{"deg", units::degree}, {"rad", 1.0}};
  if (default_unit == "kg_m3") return {{"kg_m3", 1.0}};
  return {{"", 1.0}};
}

double default_unit_factor(const DesignParameter& parameter) {
  for (const auto& u : units_like(parameter.default_unit)) {
    if (std::string(u.unit) == parameter.default_unit) return u.factor;
  }
  return 1.0;
}

Result<ParameterText> parse_parameter_text(const std::string& text, const char* rule_name, const char* syntax) {
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0) {
    return Result<ParameterText>::failure(rule_name, std::string("expected ") + syntax + ", got '" + text + "'");
  }
  ParameterText out;
  const std::string name = text.substr(0, equals);
  out.parameter = find_design_parameter(name);
  if (out.parameter == nullptr) {
    return Result<ParameterText>::failure(rule_name, "unknown parameter '" + name + "' (known: " + design_parameter_names() + ")");
  }
  std::string body = text.substr(equals + 1);
  const auto accepted = units_like(out.parameter->default_unit);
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
    return Result<ParameterText>::failure(rule_name, "the unit of '" + text + "' does not fit " + name + " (use " + names + ")");
  } else {
    unit = &*std::find_if(accepted.begin(), accepted.end(),
                          [&](const UnitFactor& u) { return std::string(u.unit) == out.parameter->default_unit; });
  }
  out.unit = unit->unit;
  out.unit_factor = unit->factor;
  out.body = body;
  return out;
}

void set_design_parameter(Design& d, const std::string& name, double si) {
  RotorGeometry& g = d.geometry;
  OperatingPoint& o = d.operating;
  if (name == "jp") g.profile_clearance_m = si;
  else if (name == "jc") g.axial_clearance_m = si;
  else if (name == "speed") o.speed_rad_s = si;
  else if (name == "inlet_pressure") o.inlet_pressure_Pa = si;
  else if (name == "outlet_pressure") o.outlet_pressure_Pa = si;
  else if (name == "dp") o.outlet_pressure_Pa = o.inlet_pressure_Pa + si;
  else if (name == "viscosity") o.viscosity_Pa_s = si;
  else if (name == "density") o.density_kg_m3 = si;
  else if (name == "cc") d.leakage.contraction_coefficient = si;
  else if (name == "Z") g.tooth_count = std::isfinite(si) && std::abs(si) < 1e6 ? static_cast<int>(std::lround(si)) : 0;
  else if (name == "R2") g.lobe_centre_radius_m = si;
  else if (name == "e") g.eccentricity_m = si;
  else if (name == "S") g.lobe_radius_m = si;
  else if (name == "G") g.root_radius_m = si;
  else if (name == "H") g.width_m = si;
  else if (name == "bore") g.bore_diameter_m = si;
  else if (name == "od") g.outer_diameter_m = si;
  else if (name == "extra_land") d.ports.extra_land_rad = si;
}

void set_design_parameters(Design& design, const std::vector<std::string>& names, const double* values_si) {
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if ((names[i] == "dp") == (pass == 1)) set_design_parameter(design, names[i], values_si[i]);
    }
  }
}

double design_parameter_value(const Design& d, const std::string& name) {
  const RotorGeometry& g = d.geometry;
  const OperatingPoint& o = d.operating;
  if (name == "jp") return g.profile_clearance_m;
  if (name == "jc") return g.axial_clearance_m;
  if (name == "speed") return o.speed_rad_s;
  if (name == "inlet_pressure") return o.inlet_pressure_Pa;
  if (name == "outlet_pressure") return o.outlet_pressure_Pa;
  if (name == "dp") return o.outlet_pressure_Pa - o.inlet_pressure_Pa;
  if (name == "viscosity") return o.viscosity_Pa_s;
  if (name == "density") return o.density_kg_m3;
  if (name == "cc") return d.leakage.contraction_coefficient;
  if (name == "Z") return g.tooth_count;
  if (name == "R2") return g.lobe_centre_radius_m;
  if (name == "e") return g.eccentricity_m;
  if (name == "S") return g.lobe_radius_m;
  if (name == "G") return g.root_radius_m;
  if (name == "H") return g.width_m;
  if (name == "bore") return g.bore_diameter_m;
  if (name == "od") return g.outer_diameter_m;
  if (name == "extra_land") return d.ports.extra_land_rad;
  return 0;
}

}  // namespace gerotor
