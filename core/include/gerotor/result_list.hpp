// The headline results of one analysis as a list to show (the desktop application's results panel):
// name, value in its display unit, unit and the decimals it is shown with.
#pragma once

#include <string>
#include <vector>

#include "gerotor/analyze.hpp"

namespace gerotor {

struct ResultItem {
  std::string name;  ///< UTF-8, e.g. "volumetric efficiency η_vol"
  double value;      ///< in `unit`
  const char* unit;  ///< UTF-8, e.g. "cm³/rev", "%"
  int decimals;      ///< fixed decimals to show
};

/// Displacement, dead and largest chamber volume, theoretical flow, irregularity, both leakages and the
/// real flow of the headline model, η_vol, mean pressure torque, η_hm, η_total, shaft power and the
/// trapped volume, in this order.
std::vector<ResultItem> result_list(const Analysis& analysis);

}  // namespace gerotor
