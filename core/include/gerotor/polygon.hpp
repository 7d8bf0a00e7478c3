// Small polygon utilities on closed polylines (first point not repeated).
#pragma once

#include <vector>

#include "gerotor/vec2.hpp"

namespace gerotor {

/// Signed area by the shoelace formula: positive for counterclockwise polygons.
inline double signed_area(const std::vector<Vec2>& polygon) {
  double twice_area = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) twice_area += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  return 0.5 * twice_area;
}

/// Area centroid; the first vertex for a degenerate polygon.
inline Vec2 centroid(const std::vector<Vec2>& polygon) {
  double twice_area = 0;
  Vec2 sum{};
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    const double w = cross(a, b);
    twice_area += w;
    sum = sum + w * (a + b);
  }
  return twice_area != 0 ? (1.0 / (3.0 * twice_area)) * sum : (polygon.empty() ? Vec2{} : polygon.front());
}

}  // namespace gerotor
