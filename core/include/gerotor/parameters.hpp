// The parameter schema: one table of every parameter of a design, from which the design-file reader
// and writer, the studies (sweep, map, tolerance, optimise), the CLI help and the GUI's design panel
// are all generated. Adding a parameter is adding one row (core/src/parameters.cpp).
//
// Each row gives the parameter's name (as typed on the command line and in study files), where it
// lives in the design file, its quantity kind (and so its one display unit, units.hpp), its label,
// the widest range its editor accepts, whether it changes the geometry, what studies may do with it,
// and its SI accessors.
#pragma once

#include <string>
#include <vector>

#include "gerotor/design.hpp"
#include "gerotor/result.hpp"
#include "gerotor/units.hpp"

namespace gerotor {

enum class ValueType {
  real,
  integer,
  choice,  ///< one of `choices`, stored as its index (0, 1, …); written to files as its text
};

/// What studies may do with a parameter (bit flags).
enum StudyUse : unsigned {
  no_study = 0,
  sweepable = 1U << 0,     ///< an axis of `sweep` and `map`
  tolerancable = 1U << 1,  ///< a tolerance of `tolerance` (continuous quantities only)
  optimisable = 1U << 2,   ///< a variable of `optimize` (the optimiser varies the geometry)
};

struct DesignParameter {
  const char* name;         ///< e.g. "jp": the command line, study files, tolerances, the GUI's id
  const char* description;  ///< e.g. "inter-profile clearance": help text and messages
  const char* label;        ///< e.g. "profile clearance jp": the design panel's label
  const char* group;        ///< the design panel's section, e.g. "Clearances"
  /// The design-file object holding it ("geometry", "operating_point", "resolution", "ports",
  /// "leakage"); nullptr for a derived parameter that is not stored (dp).
  const char* section;
  /// The key in that object before its unit suffix: file key = stem + "_" + unit key, e.g.
  /// "profile_clearance" + "_um" (no suffix for a pure number or a choice).
  const char* file_stem;
  QuantityKind quantity;
  ValueType type;
  double minimum_si;        ///< the widest range an editor accepts (the validation rules judge values)
  double maximum_si;
  bool changes_geometry;    ///< false: studies evaluate it on one shared geometry
  unsigned study_uses;      ///< StudyUse flags
  double (*get)(const Design&);       ///< the SI value (a choice: its index)
  void (*set)(Design&, double);       ///< from an SI value (integers rounded, choices by index)
  /// A file must give the key when this holds (nullptr: never, the key is optional).
  bool (*required_in_file)(const Design&) = nullptr;
  /// The writer writes the key only when this holds (nullptr: always).
  bool (*written_to_file)(const Design&) = nullptr;
  std::vector<const char*> choices = {};  ///< file texts of a choice, e.g. {"circular_arc", "conjugate"}

  [[nodiscard]] bool can(StudyUse use) const { return (study_uses & use) != 0; }
  /// The display unit of its quantity kind.
  [[nodiscard]] const DisplayUnit& unit() const { return display_unit(quantity); }
  /// The unit's key ("mm", "um", "" for a pure number): command lines, file keys, CSV headers.
  [[nodiscard]] const char* unit_key() const { return unit().key; }
  /// "profile_clearance_um"; empty for a derived parameter.
  [[nodiscard]] std::string file_key() const;
  /// "geometry.profile_clearance_um"; empty for a derived parameter.
  [[nodiscard]] std::string file_path() const;
};

/// Every parameter, in design-file order within each section (the panel groups them by `group`).
const std::vector<DesignParameter>& design_parameters();
/// nullptr when `name` is not a parameter.
const DesignParameter* find_design_parameter(const std::string& name);
/// The parameters that can be used as `use` ("jp, jc, speed, …" for messages by the next function).
std::vector<const DesignParameter*> parameters_for(StudyUse use);
/// "jp, jc, speed, …": the names of the parameters that can be used as `use`.
std::string parameter_names_for(StudyUse use);
/// Help text: one line per parameter usable as `use`, "\n  NAME  description [unit]".
std::string parameter_help(StudyUse use);
/// The table as Markdown (docs/design-file.md holds it; a test keeps the two alike): one row per
/// parameter with its name, file key, unit, meaning, editor range and what studies may do with it.
std::string parameter_table_markdown();
/// The design-file sections in file order, each with its parameters.
const std::vector<std::string>& design_file_sections();

/// The units accepted on input for a quantity kind, its display unit first.
std::vector<UnitFactor> accepted_units(QuantityKind quantity);
/// SI per display unit of the parameter (1 for pure numbers).
inline double default_unit_factor(const DesignParameter& parameter) { return parameter.unit().si_per_unit; }

/// "NAME=BODYUNIT" split: the parameter, the unit (the longest accepted unit the text ends with, or
/// the display unit), its factor and the body between. Failures carry `rule_name` and name the
/// expected `syntax`. Only parameters usable as `use` are accepted; others are named in the message.
struct ParameterText {
  const DesignParameter* parameter = nullptr;
  std::string unit;
  double unit_factor = 1;
  std::string body;
};
Result<ParameterText> parse_parameter_text(const std::string& text, const char* rule_name, const char* syntax,
                                           StudyUse use);

/// Sets parameter `name` of the design to `value_si`. "dp" sets the outlet pressure to the inlet
/// pressure plus the value (apply it after "inlet_pressure"; see set_design_parameters). Integers are
/// rounded. Unknown names are ignored (callers check names with find_design_parameter first).
void set_design_parameter(Design& design, const std::string& name, double value_si);
/// Sets several parameters at once, "dp" last so it is relative to the final inlet pressure.
void set_design_parameters(Design& design, const std::vector<std::string>& names, const double* values_si);
/// The parameter's value in SI ("dp": outlet minus inlet pressure); 0 for an unknown name.
double design_parameter_value(const Design& design, const std::string& name);

}  // namespace gerotor
