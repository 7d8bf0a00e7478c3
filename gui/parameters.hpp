// The editable parameters of a design as the design panel shows them: the core's parameter schema
// (gerotor/parameters.hpp) — key, group, label, display unit, range, accessors — plus only what is
// purely visual here (panel order of the groups, decimals). Choices (outer rotor kind, leakage model)
// are parameters with the values 0, 1, ….
#pragma once

#include <functional>
#include <vector>

#include <QString>

#include "gerotor/design.hpp"

namespace gerotor::gui {

enum class ParameterKind { real, integer, choice };

struct Parameter {
  const char* key;        ///< stable id, e.g. "R2" (used by tests and the undo stack)
  const char* group;      ///< panel section
  const char* label;
  const char* unit;       ///< display unit ("" for none)
  double unit_factor;     ///< SI value = display value × unit_factor
  double minimum, maximum;  ///< spin-box range in display units (wide: the validator, not the widget, judges)
  int decimals;
  ParameterKind kind;
  std::function<double(const Design&)> get;   ///< SI value
  std::function<void(Design&, double)> set;   ///< from an SI value
  std::vector<QString> choices = {};          ///< for ParameterKind::choice, as shown
};

/// Every editable parameter, in panel order.
const std::vector<Parameter>& parameters();
/// Index of the parameter with this key, or -1.
int parameter_index(const char* key);

}  // namespace gerotor::gui
