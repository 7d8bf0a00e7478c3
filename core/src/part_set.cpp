// The part list of a CAD export (see part_set.hpp).
#include "gerotor/part_set.hpp"

#include <algorithm>
#include <string>

namespace gerotor {

Result<PartSet> parse_part_set(std::string_view text) {
  PartSet parts;
  for (std::size_t from = 0; from <= text.size();) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    const std::string_view part = text.substr(from, comma - from);
    if (part == "inner") parts.inner = true;
    else if (part == "outer") parts.outer = true;
    else if (part == "ports") parts.ports = true;
    else if (part == "housing") parts.housing = true;
    else return Result<PartSet>::failure(rule::unknown_part, "unknown part '" + std::string(part) + "' (parts: " + part_names + ")");
    from = comma + 1;
  }
  return parts;
}

}  // namespace gerotor
