// Ports: clipping against closed forms, the wedge fast path against Clipper, sum rules, mirror
// symmetry, connections that follow the chambers' rates, and the port rules.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gerotor/geometric_analysis.hpp"
#include <nlohmann/json.hpp>

#include "gerotor/analyze.hpp"
#include "gerotor/polygon.hpp"
#include "gerotor/port_overlap.hpp"
#include "gerotor/results_io.hpp"
#include "gerotor/validation.hpp"
#include "gerotor/ports.hpp"
#include "small_lobe_design.hpp"
#include "test_designs.hpp"

namespace gerotor {
namespace {

constexpr double pi = std::numbers::pi;

std::vector<Vec2> annular_sector(double r_inner, double r_outer, double a, double b, int n) {
  std::vector<Vec2> polygon;
  for (int i = 0; i <= n; ++i) polygon.push_back(polar(r_outer, a + (b - a) * i / n));
  for (int i = n; i >= 0; --i) polygon.push_back(polar(r_inner, a + (b - a) * i / n));
  return polygon;
}

bool has_rule(const Diagnostics& diagnostics, const char* name) {
  for (const auto& d : diagnostics) {
    if (d.rule == name) return true;
  }
  return false;
}

TEST(Clipping, AnnularSectorsIntersectAsTheClosedFormSays) {
  // Same centre: the intersection is the sector over the common angles, ½(ro² − ri²)·Δθ.
  const double ri = 0.01, ro = 0.02;
  const auto a = annular_sector(ri, ro, 0.0, 1.0, 4000), b = annular_sector(0.005, 0.03, 0.5, 2.0, 4000);
  EXPECT_NEAR(intersection_area_m2(a, b) / (0.5 * (ro * ro - ri * ri) * 0.5), 1.0, 1e-6);
  // Disjoint angles: nothing.
  EXPECT_EQ(intersection_area_m2(a, annular_sector(ri, ro, 3.0, 4.0, 100)), 0.0);
  // Nested: the smaller one.
  const auto inner = annular_sector(0.012, 0.018, 0.2, 0.4, 500);
  EXPECT_NEAR(intersection_area_m2(a, inner) / signed_area(inner), 1.0, 1e-7);  // Clipper's 1 nm grid
}

TEST(Ports, DefaultPortsAreMirrorImagesAndTheLandsAreMeasured) {
  for (const auto& d : testing::all_test_designs()) {
    const auto rotors = RotorPair::build(d).value();
    const auto ports = build_ports(rotors, d.ports).value();
    EXPECT_NEAR(ports.inlet_area_m2 / ports.outlet_area_m2, 1.0, 1e-9) << testing::label(d);
    EXPECT_NEAR(ports.outlet_open_rad + ports.inlet_close_rad, 2 * pi, 1e-12);
    EXPECT_NEAR(ports.outlet_close_rad + ports.inlet_open_rad, 2 * pi, 1e-12);
    // Edge-based land lengths against the generic least distance between the two polygons.
    EXPECT_NEAR(ports.land_length_at_largest_m, least_distance_m(ports.inlet, ports.outlet, rotors.outer_centre().x, +1), 1e-7);
    EXPECT_NEAR(ports.land_length_at_smallest_m, least_distance_m(ports.inlet, ports.outlet, rotors.outer_centre().x, -1), 1e-7);
    EXPECT_GT(ports.land_length_at_smallest_m, 0.0);
    EXPECT_NEAR(ports.film_width_at_largest_m - ports.film_width_at_smallest_m, 2 * d.geometry.eccentricity_m, 1e-15);
  }
}

TEST(Ports, TableOverlapsAgreeWithClipperOnEveryChamberAndAngle) {
  for (const auto& name : testing::example_file_names()) {
    const Design d = testing::example_design(name);
    const auto rotors = RotorPair::build(d).value();
    const auto ports = build_ports(rotors, d.ports).value();
    const auto table = port_table(rotors, ports).value();
    const double largest = rotors.chamber_area(0, -pi / (d.geometry.tooth_count - 1));
    for (std::size_t j = 0; j < table.angle_count(); j += 3) {
      for (int k = 0; k < rotors.tooth_count(); ++k) {
        const auto polygon = rotors.chamber_polygon(k, table.shaft_angle_rad[j]);
        const std::size_t i = table.index(j, k);
        // Polygon vs exact area where a chamber is wholly inside: the polygon's own error (≈3e-4).
        ASSERT_NEAR(table.inlet_overlap_m2[i], intersection_area_m2(polygon, ports.inlet), 5e-4 * largest) << name << " " << j << " " << k;
        ASSERT_NEAR(table.outlet_overlap_m2[i], intersection_area_m2(polygon, ports.outlet), 5e-4 * largest) << name << " " << j << " " << k;
      }
    }
  }
}

TEST(Ports, TheRevolutionStepMakesTheFlowPeriodAWholeNumberOfSteps) {
  // revolution_step_rad: the largest step ≤ the requested one with Z−1 dividing the step count; the
  // requested step itself, to the bit, when it already does.
  for (int Z = 3; Z <= 25; ++Z) {
    for (const double requested_deg : {0.25, 0.5, 1.0, 2.0, 2.5, 3.0, 10.0}) {
      const double requested = requested_deg * units::degree;
      const double step = revolution_step_rad(requested, Z);
      const long long n = std::llround(2 * pi / step), n_requested = std::llround(2 * pi / requested);
      EXPECT_NEAR(2 * pi / step, static_cast<double>(n), 1e-9 * static_cast<double>(n));
      EXPECT_EQ(n % (Z - 1), 0) << Z << " " << requested_deg;
      EXPECT_GE(n, n_requested);
      EXPECT_LT(n, n_requested + (Z - 1)) << "not the least such count";
      if (n_requested % (Z - 1) == 0) {
        EXPECT_EQ(step, requested) << "a whole step must stay as given";
      }
    }
  }
  EXPECT_EQ(std::llround(2 * pi / revolution_step_rad(1.0 * units::degree, 8)), 364);
  // A step that validation accepts (360/step within 1e-9 of a whole number) but that is not exactly a
  // fraction of the turn: the table takes the exact fraction, and the analysis works (it once failed
  // with an internal error here, found in review).
  Design d = testing::example_design("aerospace-fuel-pump.json");
  d.resolution.angular_step_rad = 0.3333333333 * units::degree;  // 1080.000000108 steps
  ASSERT_TRUE(validate(d).empty());
  const auto analysis = analyze(d);
  ASSERT_TRUE(analysis.ok()) << format_diagnostics(analysis.diagnostics());
  EXPECT_EQ(analysis->rotors().resolution().angular_step_rad, 2 * pi / 1080);
  EXPECT_EQ(analysis->geometry().revolution.angle_count(), 1080u);
}

TEST(Ports, AShortenedStepGivesEveryChamberItsExactOverlapAtEveryAngle) {
  // Z = 8 at 1°: 360 steps are not a whole number per flow period (360/7), the table has 364. Each
  // cell must be the exact overlap of that chamber at that angle, computed on its own (contacts
  // evaluated directly, not from the grid), and each chamber must repeat chamber 0 one period on.
  Design d = testing::family_design(8, OuterRotorKind::circular_arc);
  d.resolution.angular_step_rad = 1.0 * units::degree;
  const auto rotors = RotorPair::build(d).value();
  ASSERT_EQ(rotors.revolution_angle_count(), 364u);
  const auto ports = build_ports(rotors, d.ports).value();
  const auto table = port_table(rotors, ports).value();
  ASSERT_EQ(table.angle_count(), 364u);
  const ExactPortOverlap exact(rotors);
  const std::array<PortRegion, 2> regions = port_regions(ports);
  const double largest = rotors.chamber_area(0, -pi / 7);
  double worst = 0;
  for (std::size_t j = 0; j < table.angle_count(); ++j) {
    for (int k = 0; k < 8; ++k) {
      double areas[2];
      exact.overlaps_m2(k, table.shaft_angle_rad[j], regions.data(), areas, 2);
      worst = std::max({worst, std::abs(areas[0] - table.inlet_overlap_m2[table.index(j, k)]),
                        std::abs(areas[1] - table.outlet_overlap_m2[table.index(j, k)])});
      // The connection is the threshold applied to the chamber's own overlaps.
      const double threshold = connection_threshold_m2(rotors);
      const PortSide own = areas[0] > threshold ? PortSide::inlet : (areas[1] > threshold ? PortSide::outlet : PortSide::none);
      EXPECT_EQ(table.connection[table.index(j, k)], own) << j << " " << k;
      // And against Clipper on the chamber's polygon (its own error, ≈3e-4 of the largest chamber),
      // which checks the classification of uncut chambers independently.
      if (j % 4 == 0) {
        const auto polygon = rotors.chamber_polygon(k, table.shaft_angle_rad[j]);
        EXPECT_NEAR(table.inlet_overlap_m2[table.index(j, k)], intersection_area_m2(polygon, ports.inlet), 5e-4 * largest);
        EXPECT_NEAR(table.outlet_overlap_m2[table.index(j, k)], intersection_area_m2(polygon, ports.outlet), 5e-4 * largest);
      }
    }
  }
  EXPECT_LT(worst, 1e-12 * largest);
  // The results say which step they used and which was asked for.
  const auto json = nlohmann::json::parse(analysis_to_json(analyze(d).value()));
  EXPECT_NEAR(json["revolution"]["angular_step_deg"].get<double>(), 360.0 / 364, 1e-12);
  EXPECT_EQ(json["revolution"]["requested_angular_step_deg"].get<double>(), 1.0);
  EXPECT_EQ(json["revolution"]["shaft_angle_deg"].size(), 364u);
  // So does the text report (the CLI's), and only where the step was shortened.
  const std::string report = analysis_report_text(analyze(d).value());
  EXPECT_NE(report.find("table step                     0.989011 deg, 364 steps (asked 1 deg"), std::string::npos) << report;
  EXPECT_NE(report.find("of the flow period 360/7 deg"), std::string::npos) << report;
  EXPECT_EQ(analysis_report_text(analyze(testing::example_design("aerospace-fuel-pump.json")).value()).find("table step"),
            std::string::npos);
}

TEST(Ports, SmallLobeRadiusTableAgreesWithClipperAndFollowsTheRates) {
  // Issue 11: S/R2 = 0.003, where the chamber polygons are thin slivers ~0.1 mm thick and 2 mm long.
  // The wedge fast path against Clipper on every third angle, and connections that follow the rates.
  const Design d = testing::small_lobe_design(0.003);
  const auto rotors = RotorPair::build(d).value();
  const auto ports = build_ports(rotors, d.ports).value();
  const auto table = port_table(rotors, ports).value();
  const double largest = rotors.chamber_area(0, -pi / (d.geometry.tooth_count - 1));
  int outlet_cells = 0, inlet_cells = 0;
  for (std::size_t j = 0; j < table.angle_count(); j += 3) {
    for (int k = 0; k < rotors.tooth_count(); ++k) {
      const auto polygon = rotors.chamber_polygon(k, table.shaft_angle_rad[j]);
      const std::size_t i = table.index(j, k);
      // Polygon vs exact area where a chamber is wholly inside: the polygon's own error (≈1e-3 here).
      ASSERT_NEAR(table.inlet_overlap_m2[i], intersection_area_m2(polygon, ports.inlet), 3e-3 * largest) << j << " " << k;
      ASSERT_NEAR(table.outlet_overlap_m2[i], intersection_area_m2(polygon, ports.outlet), 3e-3 * largest) << j << " " << k;
      const double rate = rotors.chamber_area_rate(k, table.shaft_angle_rad[j]);
      if (table.connection[i] == PortSide::outlet) {
        ++outlet_cells;
        ASSERT_LT(rate, 1e-6 * largest) << j << " " << k;
      }
      if (table.connection[i] == PortSide::inlet) {
        ++inlet_cells;
        ASSERT_GT(rate, -1e-6 * largest) << j << " " << k;
      }
    }
  }
  EXPECT_GT(outlet_cells, 0);
  EXPECT_EQ(outlet_cells, inlet_cells);  // mirror-image ports
}

TEST(Ports, SumRulesHold) {
  const Design d = testing::example_design("automotive-lube-pump.json");
  const auto rotors = RotorPair::build(d).value();
  const auto ports = build_ports(rotors, d.ports).value();
  const auto table = port_table(rotors, ports).value();
  std::vector<double> areas;
  for (std::size_t j = 0; j < table.angle_count(); ++j) {
    rotors.chamber_areas(table.shaft_angle_rad[j], areas);
    double inlet = 0, outlet = 0, chambers = 0;
    for (int k = 0; k < rotors.tooth_count(); ++k) {
      const std::size_t i = table.index(j, k);
      const double area = areas[static_cast<std::size_t>(k)];
      EXPECT_LE(table.inlet_overlap_m2[i] + table.outlet_overlap_m2[i], area * (1 + 1e-3));
      inlet += table.inlet_overlap_m2[i];
      outlet += table.outlet_overlap_m2[i];
      chambers += area;
    }
    EXPECT_LE(inlet, ports.inlet_area_m2);
    EXPECT_LE(outlet, ports.outlet_area_m2);
    // All chamber area is over a port except what lies over the two lands (at most two chambers' worth).
    EXPECT_GT(inlet + outlet, chambers - 2.5 * chambers / rotors.tooth_count());
  }
}

TEST(Ports, OverlapsAreMirrorSymmetric) {
  // Reflecting in the line of centres and reversing time swaps inlet and outlet: chamber 0 whose gap
  // centre is at γ matches chamber 0 with its gap centre at −γ.
  const Design d = testing::example_design("aerospace-fuel-pump.json");
  const auto rotors = RotorPair::build(d).value();
  const auto ports = build_ports(rotors, d.ports).value();
  const int Z = d.geometry.tooth_count;
  for (double psi : {0.05, 0.4, 0.9, 1.6, 2.3, 3.0}) {
    const double gamma = (Z - 1) * psi / Z + pi / Z;
    const double mirrored = Z / (Z - 1.0) * (-gamma - pi / Z);
    const double outlet = intersection_area_m2(rotors.chamber_polygon(0, psi), ports.outlet);
    const double inlet = intersection_area_m2(rotors.chamber_polygon(0, mirrored), ports.inlet);
    EXPECT_NEAR(outlet, inlet, 1e-5 * rotors.chamber_area(0, psi) + 1e-12) << psi;
  }
}

TEST(Ports, ShrinkingChambersFeedTheOutletAndGrowingOnesDrawFromTheInlet) {
  for (const auto& d : testing::all_test_designs()) {
    const auto rotors = RotorPair::build(d).value();
    const auto table = port_table(rotors, build_ports(rotors, d.ports).value()).value();
    const double tolerance = 1e-3 * d.geometry.lobe_centre_radius_m * d.geometry.lobe_centre_radius_m;
    for (std::size_t j = 0; j < table.angle_count(); j += 2) {
      for (int k = 0; k < rotors.tooth_count(); ++k) {
        const double rate = rotors.chamber_area_rate(k, table.shaft_angle_rad[j]);
        const PortSide side = table.connection[table.index(j, k)];
        if (side == PortSide::outlet) {
          ASSERT_LT(rate, tolerance) << testing::label(d);
        }
        if (side == PortSide::inlet) {
          ASSERT_GT(rate, -tolerance) << testing::label(d);
        }
      }
    }
  }
}

TEST(Ports, NarrowLandsCrossConnectAndWideLandsSeal) {
  Design d = testing::example_design("aerospace-fuel-pump.json");
  const auto rotors = RotorPair::build(d).value();
  PortSettings narrow = d.ports;
  narrow.extra_land_rad = -8 * units::degree;
  const auto crossed = port_table(rotors, build_ports(rotors, narrow).value());
  ASSERT_FALSE(crossed.ok());
  EXPECT_TRUE(has_rule(crossed.diagnostics(), rule::port_cross_connection));
  EXPECT_NE(crossed.diagnostics().front().message.find("open to both ports"), std::string::npos);

  PortSettings wide = d.ports;
  wide.extra_land_rad = 10 * units::degree;
  const auto table = port_table(rotors, build_ports(rotors, wide).value()).value();
  int sealed = 0;
  for (std::size_t i = 0; i < table.connection.size(); ++i) {
    if (table.connection[i] != PortSide::none) continue;
    ++sealed;
    EXPECT_NE(table.pressure_side[i], PortSide::none);
  }
  EXPECT_GT(sealed, 0);
}

TEST(Ports, BadSettingsAreNamed) {
  const Design d = testing::example_design("aerospace-fuel-pump.json");
  const auto rotors = RotorPair::build(d).value();
  PortSettings s = d.ports;
  s.outlet_open_advance_rad = 30 * units::degree;  // eats the land at 0°
  s.inlet_close_delay_rad = 30 * units::degree;
  EXPECT_TRUE(has_rule(build_ports(rotors, s).diagnostics(), rule::ports_overlap));
  s = d.ports;
  s.extra_land_rad = 170 * units::degree;
  EXPECT_TRUE(has_rule(build_ports(rotors, s).diagnostics(), rule::port_geometry));
  s = d.ports;
  s.inner_radius_m = rotors.outer().root_radius_m() - 0.5 * d.geometry.eccentricity_m;  // band narrower than e
  EXPECT_TRUE(has_rule(build_ports(rotors, s).diagnostics(), rule::port_geometry));
  s = d.ports;
  s.extra_land_rad = std::nan("");
  EXPECT_TRUE(has_rule(build_ports(rotors, s).diagnostics(), rule::port_geometry));
  // Radii that would put the edge rays' inner ends off the circle (a NaN before) or inside the bore.
  for (double inner_mm : {0.3, 4.0}) {
    s = d.ports;
    s.inner_radius_m = inner_mm * units::mm;
    const auto built = build_ports(rotors, s);
    ASSERT_FALSE(built.ok()) << inner_mm;
    EXPECT_NE(built.diagnostics().front().message.find("bore radius"), std::string::npos);
  }
  s = d.ports;
  s.outer_radius_m = 1.0;
  EXPECT_TRUE(has_rule(build_ports(rotors, s).diagnostics(), rule::port_geometry));
  s = d.ports;
  s.inner_radius_m = -1e-3;
  EXPECT_NE(build_ports(rotors, s).diagnostics().front().message.find("must not be negative"), std::string::npos);
}

}  // namespace
}  // namespace gerotor
