// Chamber identities (docs/geometry.md §Identities the tests check): constant sum, rate formula against differentiated areas (exact and
// polygon), integrated rate against area differences, polygon convergence, closed-form displacement,
// independence of G, and the positions of the extreme volumes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gerotor/geometric_analysis.hpp"
#include "gerotor/polygon.hpp"
#include "gerotor/rotor_pair.hpp"
#include "small_lobe_design.hpp"
#include "test_designs.hpp"

namespace gerotor {
namespace {

constexpr double pi = std::numbers::pi;


double area_scale(const Design& d) { return d.geometry.lobe_centre_radius_m * d.geometry.lobe_centre_radius_m; }

TEST(ContactGrid, SamplesAreTheProfilesAndADescentGivesThemInTurn) {
  // The walk the tables use (no division per sample) against at(n), from above a period down past
  // zero and through several teeth, bit for bit: the same sample turned by the same tooth.
  for (const auto& d : testing::all_test_designs()) {
    const auto rotors = RotorPair::build(d).value();
    const ContactGrid& grid = rotors.contact_grid();
    ASSERT_TRUE(grid.periodic());
    // Its samples (half a tooth from the profile, the rest by its mirror symmetry) against the
    // profile's own, over two teeth.
    const int Z = rotors.tooth_count();
    const double delta = 2 * std::numbers::pi / (static_cast<double>(grid.angle_count()) * Z), scale = d.geometry.lobe_centre_radius_m;
    for (long long n = 0; n < 2 * static_cast<long long>(grid.angle_count()) * Z / (Z - 1); ++n) {
      const InnerProfile::ContactSample sampled = grid.at(n, rotors.inner()), direct = rotors.inner().contact_sample(static_cast<double>(n) * delta);
      ASSERT_LT(norm(sampled.point - direct.point), 1e-14 * scale) << testing::label(d) << " n = " << n;
      ASSERT_NEAR(sampled.primitive, direct.primitive, 1e-14 * scale * scale) << testing::label(d) << " n = " << n;
      ASSERT_NEAR(sampled.lobe_angle, direct.lobe_angle, 1e-13) << testing::label(d) << " n = " << n;
      ASSERT_NEAR(sampled.sin_lobe_angle, direct.sin_lobe_angle, 1e-13) << testing::label(d) << " n = " << n;
    }
    const auto start = static_cast<long long>(grid.angle_count()) + 7;
    ContactGrid::Descent descent(grid, rotors.inner(), start);
    for (long long n = start; n > start - 3 * static_cast<long long>(grid.angle_count()); --n) {
      const InnerProfile::ContactSample walked = descent.next(), direct = grid.at(n, rotors.inner());
      ASSERT_EQ(walked.point.x, direct.point.x) << testing::label(d) << " n = " << n;
      ASSERT_EQ(walked.point.y, direct.point.y) << testing::label(d) << " n = " << n;
      ASSERT_EQ(walked.primitive, direct.primitive) << testing::label(d) << " n = " << n;
    }
  }
}

TEST(Chambers, SumOfAreasIsConstantAndEqualsOuterMinusInner) {
  for (const auto& d : testing::all_test_designs()) {
    const auto rotors = RotorPair::build(d).value();
    const double expected = rotors.outer().enclosed_area_m2() - rotors.inner().enclosed_area_m2();
    std::vector<double> areas;
    for (int step = 0; step < 360; ++step) {
      rotors.chamber_areas(2 * pi * step / 360, areas);
      double sum = 0;
      for (double a : areas) {
        EXPECT_GE(a, 0.0) << testing::label(d);
        sum += a;
      }
      ASSERT_NEAR(sum, expected, 1e-12 * expected) << testing::label(d) << " step " << step;
    }
  }
}

TEST(Chambers, RateFormulaMatchesDifferentiatedExactAreas) {
  for (const auto& d : testing::all_test_designs()) {
    const auto rotors = RotorPair::build(d).value();
    for (double phi : {0.0, 0.41, 1.7, 3.3, 5.9}) {
      const MeshState state = rotors.mesh_state(phi);
      const double h = 1e-5;
      for (int k = 0; k < rotors.tooth_count(); ++k) {
        const double derivative = (rotors.chamber_area(k, phi + h) - rotors.chamber_area(k, phi - h)) / (2 * h);
        EXPECT_NEAR(state.chamber_area_rate_m2_per_rad[static_cast<std::size_t>(k)], derivative, 1e-9 * area_scale(d))
            << testing::label(d) << " chamber " << k << " at " << phi;
      }
    }
  }
}

TEST(Chambers, RateFormulaMatchesDifferentiatedPolygons) {
  // Polygons (an independent construction) differentiated with a wide step: agreement within the
  // polygon's discretisation error; both outer kinds, the extremes of Z.
  std::vector<Design> designs = {testing::example_design("aerospace-fuel-pump.json"),
                                 testing::example_design("conjugate-coolant-pump.json"),
                                 testing::family_design(4, OuterRotorKind::circular_arc),
                                 testing::family_design(12, OuterRotorKind::conjugate)};
  for (Design& d : designs) {
    d.resolution.profile_samples_per_tooth = 1024;
    const auto rotors = RotorPair::build(d).value();
    const double phi = 0.9, h = 2e-3;
    const auto before = rotors.chamber_polygons(phi - h), after = rotors.chamber_polygons(phi + h);
    const MeshState state = rotors.mesh_state(phi);
    for (int k = 0; k < rotors.tooth_count(); ++k) {
      const auto index = static_cast<std::size_t>(k);
      const double derivative = (signed_area(after[index]) - signed_area(before[index])) / (2 * h);
      EXPECT_NEAR(state.chamber_area_rate_m2_per_rad[index], derivative, 2e-4 * area_scale(d)) << testing::label(d) << " chamber " << k;
    }
  }
}

TEST(Chambers, IntegratedRateMatchesAreaDifference) {
  for (const auto& d : testing::all_test_designs()) {
    const auto rotors = RotorPair::build(d).value();
    const double a = 0.2, b = 2.9;
    const int n = 2000;  // Simpson
    for (int k = 0; k < rotors.tooth_count(); k += 2) {
      double integral = 0;
      for (int i = 0; i <= n; ++i) {
        const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        integral += w * rotors.chamber_area_rate(k, a + (b - a) * i / n);
      }
      integral *= (b - a) / (3.0 * n);
      EXPECT_NEAR(integral, rotors.chamber_area(k, b) - rotors.chamber_area(k, a), 1e-10 * area_scale(d)) << testing::label(d);
    }
  }
}

TEST(Chambers, PolygonAreasConvergeToExactAreasAtSecondOrder) {
  Design d = testing::example_design("aerospace-fuel-pump.json");
  const double phi = 0.3;
  std::vector<double> errors;
  for (int samples : {24, 48, 96, 192, 384}) {
    d.resolution.profile_samples_per_tooth = samples;
    const auto rotors = RotorPair::build(d).value();
    const auto polygons = rotors.chamber_polygons(phi);
    double worst = 0;
    for (int k = 0; k < rotors.tooth_count(); ++k) {
      worst = std::max(worst, std::abs(signed_area(polygons[static_cast<std::size_t>(k)]) - rotors.chamber_area(k, phi)));
    }
    errors.push_back(worst);
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    EXPECT_GT(order, 1.7) << "refinement " << i;
    EXPECT_LT(order, 2.3) << "refinement " << i;
  }
}

TEST(Chambers, PolygonSizeDoesNotGrowAsTheLobeRadiusShrinks) {
  // Issue 11: the root circle was sampled at the lobe arcs' chord length, G/S times their angular
  // density, so a chamber polygon had ~5600 vertices at S/R2 = 0.003 (and every port overlap and
  // drawing paid for them). The lobe arcs have samples_per_tooth/4 segments per radian (≤ π·samples/4
  // each), the root circle now at most the inner profile's angular density (≤ samples), the inner
  // boundary comes from the cached grid (≤ samples): fewer than 4·samples vertices.
  for (double s_over_R2 : {0.2667, 0.03, 0.01, 0.003, 0.002}) {
    const Design d = testing::small_lobe_design(s_over_R2);
    const auto rotors = RotorPair::build(d).value();
    const auto samples = static_cast<std::size_t>(d.resolution.profile_samples_per_tooth);
    EXPECT_LE(rotors.outer().root_piece().size(), samples + 1) << testing::label(d);
    for (double phi : {0.0, 0.3, 1.1, 2.0, 3.14159}) {
      for (const auto& polygon : rotors.chamber_polygons(phi)) {
        EXPECT_LE(polygon.size(), 4 * samples) << testing::label(d) << " at " << phi;
      }
    }
  }
}

TEST(Chambers, SmallLobeRadiusKeepsTheAccuracyOfTheExamples) {
  // S/R2 = 0.003: displacement against the closed form to the examples' tolerance, the same extreme
  // volumes at a finer angular step, and polygon areas that converge to the exact ones at second
  // order from the default resolution on (the root circle now at the angular density of the inner
  // profile it faces; their chord errors have opposite signs and nearly cancel on these thin
  // chambers, so below the default the error is not yet in its asymptotic regime), and at the
  // default no larger than the aerospace example's own (worst chamber, relative to its area).
  Design d = testing::small_lobe_design(0.003);
  const auto coarse = analyze_geometry(d).value().summary;
  EXPECT_NEAR(coarse.displacement_m3_per_rev / coarse.displacement_closed_form_m3_per_rev, 1.0, 1e-9);
  d.resolution.angular_step_rad = 0.25 * units::degree;
  const auto fine = analyze_geometry(d).value().summary;
  EXPECT_NEAR(fine.minimum.volume_m3 / coarse.minimum.volume_m3, 1.0, 1e-12);
  EXPECT_NEAR(fine.maximum.volume_m3 / coarse.maximum.volume_m3, 1.0, 1e-12);
  EXPECT_NEAR(fine.displacement_m3_per_rev / fine.displacement_closed_form_m3_per_rev, 1.0, 1e-9);

  const double phi = 0.3;
  auto worst_relative_error = [&](const Design& design) {
    const auto rotors = RotorPair::build(design).value();
    const auto polygons = rotors.chamber_polygons(phi);
    double worst = 0;
    for (int k = 0; k < rotors.tooth_count(); ++k) {
      const double exact = rotors.chamber_area(k, phi);
      worst = std::max(worst, std::abs(signed_area(polygons[static_cast<std::size_t>(k)]) - exact) / exact);
    }
    return worst;
  };
  std::vector<double> errors;
  for (int samples : {96, 192, 384, 768}) {
    d.resolution.profile_samples_per_tooth = samples;
    errors.push_back(worst_relative_error(d));
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    EXPECT_GT(order, 1.7) << "refinement " << i;
    EXPECT_LT(order, 2.3) << "refinement " << i << ": " << errors[i - 1] << " then " << errors[i];
  }
  const double example_error = worst_relative_error(testing::example_design("aerospace-fuel-pump.json"));
  EXPECT_LT(errors[0], example_error) << "relative polygon error at the default 96 samples per tooth";
}

TEST(Chambers, PolygonsAreCounterclockwiseAndCloseOnTheContacts) {
  for (const auto& d : testing::all_test_designs()) {
    const auto rotors = RotorPair::build(d).value();
    const auto polygons = rotors.chamber_polygons(1.1);
    const MeshState state = rotors.mesh_state(1.1);
    ASSERT_EQ(polygons.size(), static_cast<std::size_t>(d.geometry.tooth_count));
    for (std::size_t k = 0; k < polygons.size(); ++k) {
      EXPECT_GT(signed_area(polygons[k]), 0.0) << testing::label(d);
      EXPECT_LT(norm(polygons[k].front() - state.contact_points[k]), 1e-12);
    }
  }
}

TEST(Displacement, MatchesClosedFormForEveryDesign) {
  for (const auto& d : testing::all_test_designs()) {
    const auto analysis = analyze_geometry(d).value();
    const double closed = analysis.summary.displacement_closed_form_m3_per_rev;
    EXPECT_NEAR(analysis.summary.displacement_m3_per_rev / closed, 1.0, 1e-9) << testing::label(d);
  }
}

TEST(Displacement, IsIndependentOfTheRootCircleAndOfTheOuterKind) {
  Design d = testing::example_design("aerospace-fuel-pump.json");
  const double reference = analyze_geometry(d).value().summary.displacement_m3_per_rev;
  const double low = d.geometry.lobe_centre_radius_m + 2 * d.geometry.eccentricity_m - d.geometry.lobe_radius_m;
  const double high = d.geometry.lobe_centre_radius_m + d.geometry.lobe_radius_m;
  for (double fraction : {0.0, 0.3, 0.7, 1.0}) {
    d.geometry.root_radius_m = low + fraction * (high - low);
    const auto analysis = analyze_geometry(d).value();
    EXPECT_NEAR(analysis.summary.displacement_m3_per_rev / reference, 1.0, 1e-11) << "G fraction " << fraction;
  }
  d.geometry.outer_kind = OuterRotorKind::conjugate;
  EXPECT_NEAR(analyze_geometry(d).value().summary.displacement_m3_per_rev / reference, 1.0, 1e-11);
}

TEST(Displacement, DeadVolumeShrinksWithTheRootCircleAndIsLeastForTheConjugate) {
  Design d = testing::example_design("aerospace-fuel-pump.json");
  const double low = d.geometry.lobe_centre_radius_m + 2 * d.geometry.eccentricity_m - d.geometry.lobe_radius_m;
  double previous = 0;
  for (double fraction : {1.0, 0.6, 0.3, 0.0}) {
    d.geometry.root_radius_m = low + fraction * 0.5 * d.geometry.lobe_radius_m;
    const double dead = analyze_geometry(d).value().summary.minimum.volume_m3;
    if (previous > 0) {
      EXPECT_LT(dead, previous);
    }
    previous = dead;
  }
  d.geometry.outer_kind = OuterRotorKind::conjugate;
  const double conjugate_dead = analyze_geometry(d).value().summary.minimum.volume_m3;
  EXPECT_GE(conjugate_dead, 0.0);
  EXPECT_LT(conjugate_dead, previous);
}

TEST(Extremes, SmallestChamberOnThePitchSideLargestOpposite) {
  for (const auto& d : testing::all_test_designs()) {
    const auto analysis = analyze_geometry(d).value();
    EXPECT_NEAR(analysis.summary.minimum.gap_centre_angle_rad, pi, 1e-9) << testing::label(d);
    const double max_position = analysis.summary.maximum.gap_centre_angle_rad;
    EXPECT_NEAR(std::min(max_position, 2 * pi - max_position), 0.0, 1e-9) << testing::label(d);
  }
}

}  // namespace
}  // namespace gerotor
