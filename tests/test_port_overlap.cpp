// Exact chamber–port overlaps (port_overlap.hpp): identities of the Green-theorem pieces, additivity
// over adjacent ports, and agreement with the independent method (Clipper on fine polygons), which
// converges to the exact value as the polygons are refined.
#include "gerotor/port_overlap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "gerotor/ports.hpp"
#include "gerotor/rotor_pair.hpp"
#include "test_designs.hpp"

namespace gerotor {
namespace {

using testing::all_test_designs;
using testing::example_design;
using testing::example_file_names;
constexpr double pi = std::numbers::pi;

RotorPair build(const Design& design) {
  auto rotors = RotorPair::build(design);
  EXPECT_TRUE(rotors.ok()) << design.name;
  return std::move(rotors).value();
}

double largest_chamber_area(const RotorPair& rotors) { return rotors.chamber_area(0, -pi / (rotors.tooth_count() - 1)); }

/// The port region of build_ports' inlet or outlet.
PortRegion region(const PortGeometry& ports, bool outlet) {
  return outlet ? PortRegion{ports.outlet_open_rad, ports.outlet_close_rad, ports.inner_radius_m, ports.outer_radius_m}
                : PortRegion{ports.inlet_open_rad, ports.inlet_close_rad, ports.inner_radius_m, ports.outer_radius_m};
}

/// A fine polygon of the port region (0.02° chords; the circles' sagitta is below 1e-9 of a
/// chamber's size), for the Clipper check.
std::vector<Vec2> fine_port_polygon(Vec2 c, const PortRegion& port) {
  std::vector<Vec2> polygon;
  const int n = std::max(8, static_cast<int>((port.close_rad - port.open_rad) / (0.02 * units::degree)));
  for (int i = 0; i <= n; ++i) {
    polygon.push_back(c + polar(port.outer_radius_m, port.open_rad + (port.close_rad - port.open_rad) * i / n));
  }
  const Vec2 a = ray_exit_from_circle(c, port.close_rad, port.inner_radius_m);
  const Vec2 b = ray_exit_from_circle(c, port.open_rad, port.inner_radius_m);
  const double start = std::atan2(a.y, a.x);
  double end = std::atan2(b.y, b.x);
  while (end > start) end -= 2 * pi;
  for (int i = 0; i <= n; ++i) polygon.push_back(polar(port.inner_radius_m, start + (end - start) * i / n));
  return polygon;
}

TEST(ExactPortOverlap, GreenAboutTheOuterCentreGivesTheChamberArea) {
  for (const Design& design : all_test_designs()) {
    const RotorPair rotors = build(design);
    const ExactPortOverlap exact(rotors);
    const double scale = largest_chamber_area(rotors);
    for (double phi = 0; phi < 2 * pi; phi += 0.37) {
      for (int k = 0; k < rotors.tooth_count(); ++k) {
        EXPECT_NEAR(exact.chamber_area_by_pieces_m2(k, phi), rotors.chamber_area(k, phi), 1e-12 * scale)
            << design.name << " chamber " << k << " at " << phi;
      }
    }
  }
}

TEST(ExactPortOverlap, APortRoundTheWholeTurnHoldsTheWholeChamber) {
  for (const Design& design : all_test_designs()) {
    const RotorPair rotors = build(design);
    const ExactPortOverlap exact(rotors);
    const double scale = largest_chamber_area(rotors);
    for (const double edge : {0.0, 1.0, 2.5}) {
      const PortRegion everything{edge, edge + 2 * pi, 0.0, 1.0};
      for (int k = 0; k < rotors.tooth_count(); ++k) {
        EXPECT_NEAR(exact.overlap_m2(k, 0.3, everything), rotors.chamber_area(k, 0.3), 1e-12 * scale) << design.name;
      }
    }
  }
}

// Splitting a port at any angle splits every overlap: the pieces between the crossings are
// accounted once, whatever edge falls where (also with radial bounds that cut the chambers).
TEST(ExactPortOverlap, AdjacentPortsAddUp) {
  std::mt19937_64 random(20261219);
  std::uniform_real_distribution<double> angle(0, 2 * pi), fraction(0.05, 0.95);
  for (const Design& design : all_test_designs()) {
    const RotorPair rotors = build(design);
    const ExactPortOverlap exact(rotors);
    const double scale = largest_chamber_area(rotors);
    const double r_inner = rotors.inner().root_radius_m(), r_outer = rotors.outer().root_radius_m();
    const double tip = rotors.inner().tip_radius_m();
    for (int trial = 0; trial < 12; ++trial) {
      const double open = angle(random), span = 0.2 + 2.8 * fraction(random), middle = open + span * fraction(random);
      const bool cut_radially = trial % 2 == 1;
      const double inner = cut_radially ? r_inner + 0.5 * (tip - r_inner) : r_inner;
      const double outer = cut_radially ? r_outer - 0.3 * (r_outer - tip) : r_outer;
      const PortRegion whole{open, open + span, inner, outer}, first{open, middle, inner, outer},
          second{middle, open + span, inner, outer};
      const double phi = angle(random);
      for (int k = 0; k < rotors.tooth_count(); ++k) {
        const double sum = exact.overlap_m2(k, phi, first) + exact.overlap_m2(k, phi, second);
        EXPECT_NEAR(sum, exact.overlap_m2(k, phi, whole), 1e-12 * scale) << design.name << " trial " << trial;
      }
    }
  }
}

// The polar path (a chamber as the region between two curves polar about c) and the crossings path
// (every boundary piece cut by every edge) are two ways to the same overlap: they agree to rounding
// on every design, chamber and angle, for ports anywhere; the shipped examples take the polar path.
TEST(ExactPortOverlap, ThePolarPathAgreesWithTheCrossingsPath) {
  std::mt19937_64 random(20261220);
  std::uniform_real_distribution<double> angle(0, 2 * pi), fraction(0, 1);
  int polar_designs = 0;
  for (const Design& design : all_test_designs()) {
    const RotorPair rotors = build(design);
    const ExactPortOverlap fastest(rotors), crossings(rotors, ExactPortOverlap::Method::crossings);
    EXPECT_FALSE(crossings.polar_path());
    polar_designs += fastest.polar_path() ? 1 : 0;
    const double scale = largest_chamber_area(rotors);
    const double r_inner = rotors.inner().root_radius_m(), r_outer = rotors.outer().root_radius_m();
    double worst = 0;
    for (int trial = 0; trial < 40; ++trial) {
      const double open = angle(random), span = 0.05 + (pi - 0.05) * fraction(random);
      const PortRegion port{open, open + span, r_inner, r_outer};
      const double phi = angle(random);
      for (int k = 0; k < rotors.tooth_count(); ++k) {
        const double a = fastest.overlap_m2(k, phi, port), b = crossings.overlap_m2(k, phi, port);
        worst = std::max(worst, std::abs(a - b) / scale);
        EXPECT_NEAR(a, b, 1e-12 * scale) << design.name << " chamber " << k << " at " << phi << " port " << open << "+" << span;
      }
    }
    std::printf("%s: polar path %s, largest |polar - crossings| / A_max = %.3g\n", design.name.c_str(),
                fastest.polar_path() ? "in use" : "not applicable", worst);
  }
  for (const std::string& file : example_file_names()) {
    EXPECT_TRUE(ExactPortOverlap(build(example_design(file))).polar_path()) << file;
  }
  EXPECT_GT(polar_designs, 0);
}

struct ClipperAgreement {
  double at_coarse = 0, at_fine = 0, extrapolated = 0;  ///< largest |exact − Clipper| / A_max
};

/// Clipper's overlaps of chamber polygons with `coarse` and 4× as many samples per tooth against the
/// exact ones, over both ports, all chambers and angles every 11°; and the Richardson extrapolation
/// of the two (the polygon error falls as the square of the chord: (16·fine − coarse)/15).
ClipperAgreement clipper_agreement(const Design& design, int coarse, bool cut_radially) {
  const RotorPair rotors = build(design);
  auto ports = build_ports(rotors, design.ports);
  EXPECT_TRUE(ports.ok());
  const ExactPortOverlap exact(rotors);
  Design fine_design = design, coarse_design = design;
  coarse_design.resolution.profile_samples_per_tooth = coarse;
  fine_design.resolution.profile_samples_per_tooth = 4 * coarse;
  const RotorPair coarse_rotors = build(coarse_design), fine_rotors = build(fine_design);
  ClipperAgreement agreement;
  for (const bool outlet : {false, true}) {
    PortRegion port = region(*ports, outlet);
    if (cut_radially) {
      port.inner_radius_m = 0.5 * (rotors.inner().root_radius_m() + rotors.inner().tip_radius_m());
      port.outer_radius_m = rotors.outer().root_radius_m() - 0.25 * (rotors.outer().root_radius_m() - rotors.inner().tip_radius_m());
    }
    const auto polygon = fine_port_polygon(rotors.outer_centre(), port);
    for (double phi = 0; phi < 2 * pi; phi += 11 * units::degree) {
      for (int k = 0; k < rotors.tooth_count(); ++k) {
        const double value = exact.overlap_m2(k, phi, port);
        const double at_coarse = intersection_area_m2(coarse_rotors.chamber_polygon(k, phi), polygon);
        const double at_fine = intersection_area_m2(fine_rotors.chamber_polygon(k, phi), polygon);
        agreement.at_coarse = std::max(agreement.at_coarse, std::abs(value - at_coarse));
        agreement.at_fine = std::max(agreement.at_fine, std::abs(value - at_fine));
        agreement.extrapolated = std::max(agreement.extrapolated, std::abs(value - (16 * at_fine - at_coarse) / 15));
      }
    }
  }
  const double scale = largest_chamber_area(rotors);
  agreement.at_coarse /= scale, agreement.at_fine /= scale, agreement.extrapolated /= scale;
  return agreement;
}

// The polygons' error is the sampling of the curves: it falls as the square of the chord, and the
// extrapolated polygon overlaps meet the exact ones at Clipper's own 1 nm grid.
TEST(ExactPortOverlap, ClipperOnFinePolygonsConvergesToTheExactOverlap) {
  for (const std::string& file : example_file_names()) {
    for (const bool cut_radially : {false, true}) {
      const ClipperAgreement a = clipper_agreement(example_design(file), 192, cut_radially);
      std::printf("%s%s: |exact - Clipper| / A_max = %.3g at 192 samples/tooth, %.3g at 768, %.3g extrapolated\n",
                  file.c_str(), cut_radially ? " (radial bounds cut)" : "", a.at_coarse, a.at_fine, a.extrapolated);
      EXPECT_LT(a.at_fine, 1e-5) << file;
      EXPECT_LT(a.at_fine, a.at_coarse / 10) << file;  // 4× finer chords: ~16× closer
      EXPECT_LT(a.extrapolated, 3e-7) << file;  // limited by Clipper's 1 nm grid at the cut points (see below)
    }
  }
}

/// Chamber k at φ as a polygon of the true curves, `per_radian` points per radian of each lobe arc,
/// root circle and inner-profile parameter (the conjugate root: its own polyline, which the exact
/// overlaps integrate as it is). Built here from the profiles, not by RotorPair::chamber_polygon.
std::vector<Vec2> dense_chamber_polygon(const RotorPair& rotors, int k, double phi, double per_radian) {
  const InnerProfile& inner = rotors.inner();
  const OuterProfile& outer = rotors.outer();
  const double theta_a = rotors.contact_parameter_rad(k, phi), theta_b = rotors.contact_parameter_rad(k + 1, phi);
  const double t_a = inner.contact_sample(theta_a).lobe_angle, t_b = inner.contact_sample(theta_b).lobe_angle;
  const double t_j = outer.junction_angle_rad();
  std::vector<Vec2> polygon;
  auto stretch = [&](double from, double to, auto&& point_at) {  // `from` included, `to` not
    const int n = std::max(2, static_cast<int>(std::ceil(std::abs(to - from) * per_radian)));
    for (int i = 0; i < n; ++i) polygon.push_back(point_at(from + (to - from) * i / n));
  };
  stretch(t_a, t_j, [&](double t) { return rotors.outer_to_fixed(outer.lobe_point(k, t), phi); });
  if (outer.kind() == OuterRotorKind::circular_arc) {
    const Vec2 junction = outer.lobe_point(0, t_j);
    const double beta_j = std::atan2(junction.y, junction.x), gap = 2 * pi * k / rotors.tooth_count();
    stretch(gap + beta_j, gap + 2 * pi / rotors.tooth_count() - beta_j,
            [&](double beta) { return rotors.outer_to_fixed(polar(outer.root_radius_m(), beta), phi); });
  } else {
    const std::vector<Vec2>& root = outer.root_piece();
    for (std::size_t i = 0; i + 1 < root.size(); ++i) {
      polygon.push_back(rotors.outer_to_fixed(rotate(root[i], 2 * pi * k / rotors.tooth_count()), phi));
    }
  }
  stretch(2 * pi - t_j, t_b, [&](double t) { return rotors.outer_to_fixed(outer.lobe_point(k + 1, t), phi); });
  stretch(theta_b, theta_a, [&](double theta) { return rotors.inner_to_fixed(inner.point(theta), phi); });
  return polygon;
}

/// The port as a polygon with `per_radian` chords per radian of its circles (inscribed).
std::vector<Vec2> port_polygon(Vec2 c, const PortRegion& port, double per_radian) {
  std::vector<Vec2> polygon;
  const int n = std::max(8, static_cast<int>((port.close_rad - port.open_rad) * per_radian));
  for (int i = 0; i <= n; ++i) polygon.push_back(c + polar(port.outer_radius_m, port.open_rad + (port.close_rad - port.open_rad) * i / n));
  const Vec2 a = ray_exit_from_circle(c, port.close_rad, port.inner_radius_m);
  const Vec2 b = ray_exit_from_circle(c, port.open_rad, port.inner_radius_m);
  const double start = std::atan2(a.y, a.x);
  double end = std::atan2(b.y, b.x);
  while (end > start) end -= 2 * pi;
  const int m = std::max(8, static_cast<int>((start - end) * per_radian));
  for (int i = 0; i <= m; ++i) polygon.push_back(polar(port.inner_radius_m, start + (end - start) * i / m));
  return polygon;
}

// The evidence: where an edge cuts a chamber, Clipper (on a 1e-12 m grid: the default 1 nm
// rounds the cut points by up to 0.5 nm along a port edge ~5 mm long, ~1e-8 of a chamber) on polygons of the
// true curves (chamber and port alike, 10⁴ and 2·10⁴ points per radian; their error is the chords'
// sag, ∝ h², which the Richardson extrapolation (4·fine − coarse)/3 removes) meets the exact overlap
// within 1e-9 of the largest chamber, on every example, both ports, with and without radial bounds
// that cut.
TEST(ExactPortOverlap, ClipperOnVeryFinePolygonsMeetsTheExactOverlapTo1e9) {
  for (const std::string& file : example_file_names()) {
    const RotorPair rotors = build(example_design(file));
    auto ports = build_ports(rotors, example_design(file).ports);
    ASSERT_TRUE(ports.ok());
    const ExactPortOverlap exact(rotors);
    const double scale = largest_chamber_area(rotors);
    double worst = 0, worst_fine = 0;
    int cut_cells = 0;
    for (const bool cut_radially : {false, true}) {
      for (const bool outlet : {false, true}) {
        PortRegion port = region(*ports, outlet);
        if (cut_radially) {
          port.inner_radius_m = 0.5 * (rotors.inner().root_radius_m() + rotors.inner().tip_radius_m());
          port.outer_radius_m = rotors.outer().root_radius_m() - 0.25 * (rotors.outer().root_radius_m() - rotors.inner().tip_radius_m());
        }
        const auto coarse_port = port_polygon(rotors.outer_centre(), port, 1e4), fine_port = port_polygon(rotors.outer_centre(), port, 2e4);
        int here = 0;
        for (double phi = 0.05; phi < 2 * pi && here < 2; phi += 7 * units::degree) {
          for (int k = 0; k < rotors.tooth_count() && here < 2; ++k) {
            const double value = exact.overlap_m2(k, phi, port), area = rotors.chamber_area(k, phi);
            if (!(value > 1e-3 * area && value < (1 - 1e-3) * area)) continue;  // a cut cell
            const double coarse = intersection_area_m2(dense_chamber_polygon(rotors, k, phi, 1e4), coarse_port, 1e-12);
            const double fine = intersection_area_m2(dense_chamber_polygon(rotors, k, phi, 2e4), fine_port, 1e-12);
            worst_fine = std::max(worst_fine, std::abs(value - fine) / scale);
            worst = std::max(worst, std::abs(value - (4 * fine - coarse) / 3) / scale);
            ++here, ++cut_cells;
          }
        }
      }
    }
    std::printf("%s: %d cut cells, largest |exact - Clipper| / A_max = %.3g at 2e4 points per radian, %.3g extrapolated\n",
                file.c_str(), cut_cells, worst_fine, worst);
    EXPECT_EQ(cut_cells, 8) << file;
    EXPECT_LT(worst, 1e-9) << file;
  }
}

}  // namespace
}  // namespace gerotor
