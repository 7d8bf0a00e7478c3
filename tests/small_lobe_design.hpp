// Issue 11 ("Hangs"): valid designs whose lobe radius S is small against R2, so that the root circle
// G is hundreds of lobe radii long. Their cost must not follow such ratios, and their accuracy must
// stay that of the examples.
#pragma once

#include <algorithm>

#include "test_designs.hpp"

namespace gerotor::testing {

/// The aerospace example (Z = 9, R2 = 15 mm) with S = s·R2, kept valid: the root circle's range
/// R2 + 2e − S ≤ G ≤ R2 + S needs e ≤ S, so e = min(1.2 mm, 2S/3), and G sits at 5/6 of that range.
/// s = 0.003 gives S = 0.045 mm, e = 0.03 mm, G = 15.04 mm (bench/bench_geometry.cpp's design).
inline Design small_lobe_design(double s_over_R2) {
  Design d = example_design("aerospace-fuel-pump.json");
  RotorGeometry& g = d.geometry;
  g.lobe_radius_m = s_over_R2 * g.lobe_centre_radius_m;
  g.eccentricity_m = std::min(g.eccentricity_m, 2.0 / 3.0 * g.lobe_radius_m);
  const double low = g.lobe_centre_radius_m + 2 * g.eccentricity_m - g.lobe_radius_m;
  const double high = g.lobe_centre_radius_m + g.lobe_radius_m;
  g.root_radius_m = low + 5.0 / 6.0 * (high - low);
  d.name = "aerospace with S/R2 = " + std::to_string(s_over_R2);
  return d;
}

}  // namespace gerotor::testing
