// Designs for the tests: the shipped examples, a family of valid designs over Z = 4 … 12 for both
// outer-rotor kinds, built from rules so that each is comfortably inside the valid region, and seeded
// random valid designs drawn with the project's own generator.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "gerotor/design.hpp"
#include "gerotor/design_io.hpp"
#include "gerotor/random.hpp"
#include "gerotor/validation.hpp"

namespace gerotor::testing {

inline Design example_design(const std::string& file_name) {
  return read_design_file(std::string(GEROTOR_EXAMPLES_DIR) + "/" + file_name).value();
}

inline std::vector<std::string> example_file_names() {
  return {"aerospace-fuel-pump.json", "automotive-lube-pump.json", "conjugate-coolant-pump.json"};
}

/// A valid design with Z teeth: R2 = 20 mm, e = R2/(1.7 Z), S at 60 % of its limits, G mid-range.
inline Design family_design(int Z, OuterRotorKind kind) {
  Design d;
  d.name = "family Z=" + std::to_string(Z);
  RotorGeometry& g = d.geometry;
  g.tooth_count = Z;
  g.lobe_centre_radius_m = 20 * units::mm;
  g.eccentricity_m = g.lobe_centre_radius_m / (1.7 * Z);
  g.lobe_radius_m = 1;  // placeholder for the curvature limit (it does not depend on S)
  const double rho_min = minimum_convex_curvature_radius_m(g);
  g.lobe_radius_m = 0.6 * std::min(rho_min, g.lobe_centre_radius_m * std::sin(std::numbers::pi / Z));
  g.lobe_radius_m = std::max(g.lobe_radius_m, 1.2 * g.eccentricity_m);
  g.outer_kind = kind;
  const double g_low = g.lobe_centre_radius_m + 2 * g.eccentricity_m - g.lobe_radius_m;
  const double g_high = g.lobe_centre_radius_m + g.lobe_radius_m;
  g.root_radius_m = kind == OuterRotorKind::circular_arc ? 0.5 * (g_low + g_high) : 0.0;
  g.width_m = 10 * units::mm;
  g.bore_diameter_m = g.lobe_centre_radius_m - g.eccentricity_m - g.lobe_radius_m;
  g.outer_diameter_m = 2 * (g_high + 4 * units::mm);
  g.profile_clearance_m = 20 * units::um;
  g.axial_clearance_m = 20 * units::um;
  return d;
}

inline std::vector<Design> family_designs() {
  std::vector<Design> designs;
  for (int Z = 4; Z <= 12; ++Z) {
    designs.push_back(family_design(Z, OuterRotorKind::circular_arc));
    designs.push_back(family_design(Z, OuterRotorKind::conjugate));
  }
  return designs;
}

/// Examples plus the family: every design the identity tests run on.
inline std::vector<Design> all_test_designs() {
  std::vector<Design> designs;
  for (const auto& name : example_file_names()) designs.push_back(example_design(name));
  for (auto& d : family_designs()) designs.push_back(std::move(d));
  return designs;
}

/// A valid design drawn from `seed` by the project's generator (gerotor::Random: the same design on
/// every machine and standard library): Z, R2, e, S, G, H, bore, od, both clearances and the operating
/// point spread over the valid region by the rules of family_design; drawn again from the seed's next
/// stream until `validate` accepts it (a seed whose first 1000 streams are all invalid is an error).
inline Design random_valid_design(std::uint64_t seed) {
  for (std::uint64_t stream = 0; stream < 1000; ++stream) {
    Random random(seed, stream);
    Design d;
    d.name = "random design, seed " + std::to_string(seed);
    RotorGeometry& g = d.geometry;
    g.tooth_count = 4 + static_cast<int>(random.below(9));
    g.lobe_centre_radius_m = random.uniform(8, 40) * units::mm;
    g.eccentricity_m = g.lobe_centre_radius_m / (g.tooth_count * random.uniform(1.3, 2.6));
    g.lobe_radius_m = 1;  // placeholder for the curvature limit (it does not depend on S)
    const double rho_min = minimum_convex_curvature_radius_m(g);
    g.lobe_radius_m = random.uniform(0.3, 0.8) * std::min(rho_min, g.lobe_centre_radius_m * std::sin(std::numbers::pi / g.tooth_count));
    g.lobe_radius_m = std::max(g.lobe_radius_m, random.uniform(1.1, 1.5) * g.eccentricity_m);
    g.outer_kind = random.uniform() < 0.3 ? OuterRotorKind::conjugate : OuterRotorKind::circular_arc;
    const double g_low = g.lobe_centre_radius_m + 2 * g.eccentricity_m - g.lobe_radius_m;
    const double g_high = g.lobe_centre_radius_m + g.lobe_radius_m;
    g.root_radius_m = g.outer_kind == OuterRotorKind::circular_arc ? g_low + random.uniform(0.2, 0.8) * (g_high - g_low) : 0.0;
    g.width_m = random.uniform(0.2, 1.0) * g.lobe_centre_radius_m;
    g.bore_diameter_m = random.uniform(0.3, 0.9) * 2 * (g.lobe_centre_radius_m - g.eccentricity_m - g.lobe_radius_m);
    g.outer_diameter_m = 2 * (g_high + random.uniform(2, 6) * units::mm);
    g.profile_clearance_m = random.uniform(5, 40) * units::um;
    g.axial_clearance_m = random.uniform(5, 40) * units::um;
    d.operating.speed_rad_s = random.uniform(500, 6000) * units::rpm;
    d.operating.outlet_pressure_Pa = d.operating.inlet_pressure_Pa + random.uniform(1, 15) * units::bar;
    d.operating.viscosity_Pa_s = random.uniform(0.5, 30) * units::mPa_s;
    if (validate(d).empty()) return d;
  }
  throw std::runtime_error("random_valid_design: no valid design in 1000 streams of seed " + std::to_string(seed));
}

inline std::string label(const Design& d) {
  return d.name + " (" + to_string(d.geometry.outer_kind) + ")";
}

}  // namespace gerotor::testing
