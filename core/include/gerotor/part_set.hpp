// The parts of a CAD export (`gerotor export --parts`, the GUI's STEP/IGES/STL export): their names
// and the parsing of a comma-separated list of them. Plain flags, no OpenCASCADE: the solids are
// gerotor_cad's (gerotor_cad/part_set.hpp picks them by a PartSet).
#pragma once

#include <string_view>

#include "gerotor/result.hpp"

namespace gerotor {

namespace rule {
/// A part list names something that is not a part (see part_names).
inline constexpr const char* unknown_part = "unknown_part";
}  // namespace rule

/// Which parts to export; the shapes always come in this order, whatever the order of the list.
struct PartSet {
  bool inner = false;    ///< the inner rotor
  bool outer = false;    ///< the outer rotor
  bool ports = false;    ///< the port plate with both kidney ports
  bool housing = false;  ///< the ring around the outer rotor

  /// Every part (the GUI's export).
  static PartSet all() { return {true, true, true, true}; }
  /// The port plate or the housing: parts built from an analysis (cad::build_housing_parts).
  [[nodiscard]] bool needs_housing_parts() const { return ports || housing; }
  bool operator==(const PartSet&) const = default;
};

/// The part names as messages and help list them.
inline constexpr const char* part_names = "inner, outer, ports, housing";
/// The list `gerotor export --parts` takes by default: both rotors.
inline constexpr const char* default_part_list = "inner,outer";

/// Parses a comma-separated part list such as "inner,outer" or "housing,inner" (order and repeats do
/// not matter). Each item is a part name exactly: case-sensitive, no spaces. An item that is none
/// (also an empty one: "", "inner,", ",inner") fails with rule::unknown_part and the message
/// "unknown part 'ITEM' (parts: inner, outer, ports, housing)"; the first such item is reported.
Result<PartSet> parse_part_set(std::string_view text);

}  // namespace gerotor
