// The design and operating parameters that studies (sweeps, maps, tolerances, optimisation) can vary,
// with their engineering units, and setters/getters in SI. One registry for every study.
#pragma once

#include <string>
#include <vector>

#include "gerotor/design.hpp"
#include "gerotor/result.hpp"

namespace gerotor {

struct DesignParameter {
  const char* name;         ///< as typed on the command line and in design files, e.g. "jp"
  const char* description;  ///< e.g. "inter-profile clearance"
  const char* default_unit; ///< e.g. "um" ("" for a pure number)
  bool changes_geometry;    ///< false: studies can evaluate it on one shared geometry
};
/// Every parameter a study can vary.
const std::vector<DesignParameter>& design_parameters();
/// nullptr when `name` is not a parameter.
const DesignParameter* find_design_parameter(const std::string& name);
/// "jp, jc, speed, …": for messages.
std::string design_parameter_names();
/// The same without Z (what a tolerance may name).
std::string tolerable_parameter_names();

struct UnitFactor {
  const char* unit;
  double factor;  ///< SI per unit
};
/// The units accepted for a parameter whose default unit is `default_unit` (that one among them).
std::vector<UnitFactor> units_like(const std::string& default_unit);
/// SI per default unit of the parameter (1 for pure numbers).
double default_unit_factor(const DesignParameter& parameter);

/// "NAME=BODYUNIT" split: the parameter, the unit (the longest accepted unit the text ends with, or
/// the default unit), its factor and the body between. Failures carry `rule_name` and name the
/// expected `syntax`.
struct ParameterText {
  const DesignParameter* parameter = nullptr;
  std::string unit;
  double unit_factor = 1;
  std::string body;
};
Result<ParameterText> parse_parameter_text(const std::string& text, const char* rule_name, const char* syntax);

/// Sets parameter `name` of the design to `value_si`. "dp" sets the outlet pressure to the inlet
/// pressure plus the value (apply it after "inlet_pressure"; see set_design_parameters). Z is rounded.
/// Unknown names are ignored (callers check names with find_design_parameter first).
void set_design_parameter(Design& design, const std::string& name, double value_si);
/// Sets several parameters at once, "dp" last so it is relative to the final inlet pressure.
void set_design_parameters(Design& design, const std::vector<std::string>& names, const double* values_si);
/// The parameter's value in SI ("dp": outlet minus inlet pressure).
double design_parameter_value(const Design& design, const std::string& name);

}  // namespace gerotor
