// What imported CFD or test data can be compared with: the model quantities the comparison offers,
// their units, and each one's model curve over the shaft angle (data_import.hpp computes the errors).
#pragma once

#include <cstddef>
#include <vector>

#include "gerotor/analyze.hpp"

namespace gerotor {

/// The family of a model quantity: it decides the display unit (and the plot it is drawn on).
enum class QuantityFamily { chamber_volume, port_area, flow, torque };

/// A unit a data column may be given in.
struct QuantityUnit {
  const char* name;  ///< UTF-8, e.g. "L/min", "mm³"
  double factor;     ///< SI per unit
};

struct ComparisonQuantity {
  const char* label;                ///< e.g. "real flow over the angle"
  QuantityFamily family;
  bool is_map;                      ///< a value over (jp, jc) compared with the clearance map, not a curve
  std::vector<QuantityUnit> units;  ///< the first one is the default
};

/// The quantities the comparison offers, in the order shown: curves over the shaft angle, then the map value.
const std::vector<ComparisonQuantity>& comparison_quantities();

/// A model curve in SI: the shaft angle (rad) and the quantity's values.
struct ModelCurve {
  std::vector<double> angle_rad;
  std::vector<double> values;
};
/// The model curve of the curve quantity at this index of comparison_quantities() (throws
/// std::out_of_range beyond the table or for the map value).
ModelCurve model_curve(const Analysis& analysis, std::size_t quantity);

/// Factor from SI to the family's display unit (mm³, mm², L/min, and for torques units.hpp's N·mm) and that unit's name.
double display_factor(QuantityFamily family);
const char* display_unit(QuantityFamily family);

}  // namespace gerotor
