// Torques: projected areas against the exact wall torque and quadrature, virtual work (instantaneous
// and mean), the equivalent ring against the exact Couette torque on an annulus, and the efficiencies.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "gerotor/random.hpp"
#include "gerotor/analyze.hpp"
#include "gerotor/results_io.hpp"
#include "gerotor/torque.hpp"
#include "test_designs.hpp"

namespace gerotor {
namespace {

constexpr double pi = std::numbers::pi;

/// Torque about c of pressure p on a polyline wall (width H), by summing r × dF over its segments,
/// with the fluid on the right (side = +1) or left (−1) of the direction of travel.
double quadrature_torque(const std::vector<Vec2>& wall, Vec2 c, double p, double H, double side) {
  double torque = 0;
  for (std::size_t i = 0; i + 1 < wall.size(); ++i) {
    const Vec2 d = wall[i + 1] - wall[i];
    const Vec2 force = side * p * H * Vec2{-d.y, d.x};  // pressure pushes from the fluid into the wall
    torque += cross(0.5 * (wall[i] + wall[i + 1]) - c, force);
  }
  return torque;
}

TEST(PressureTorque, ProjectedAreasEqualTheExactWallTorqueAndQuadratureChamberByChamber) {
  for (auto d : {testing::example_design("aerospace-fuel-pump.json"), testing::example_design("conjugate-coolant-pump.json"),
                 testing::family_design(4, OuterRotorKind::circular_arc), testing::family_design(12, OuterRotorKind::circular_arc)}) {
    d.resolution.profile_samples_per_tooth = 1024;
    const auto rotors = RotorPair::build(d).value();
    const int Z = d.geometry.tooth_count;
    const double H = d.geometry.width_m, p = 4.2e5;
    for (double phi : {0.0, 0.37, 1.9}) {
      const MeshState state = rotors.mesh_state(phi);
      for (int k = 0; k < Z; ++k) {
        const Vec2 a = state.contact_points[static_cast<std::size_t>(k)], b = state.contact_points[static_cast<std::size_t>((k + 1) % Z)];
        const auto inner = projected_pressure_force(a, b, rotors.inner_centre(), p, H, +1);
        const auto outer = projected_pressure_force(a, b, rotors.outer_centre(), p, H, -1);
        // Closed form p·H·(ρ_B² − ρ_A²)/2 (docs/torque-models.md §Pressure forces and torques), with the
        // wall's sense.
        EXPECT_NEAR(inner.torque_ccw_Nm, p * H * (norm_squared(b) - norm_squared(a)) / 2, 1e-12);
        const Vec2 o = rotors.outer_centre();
        EXPECT_NEAR(outer.torque_ccw_Nm, -p * H * (norm_squared(b - o) - norm_squared(a - o)) / 2, 1e-12);
        // Quadrature along the real walls of the chamber polygon: outer boundary first (contact k to
        // contact k+1), then the inner boundary back.
        const auto polygon = rotors.chamber_polygon(k, phi);
        std::size_t split = 0;
        for (std::size_t i = 0; i < polygon.size(); ++i) {
          if (norm(polygon[i] - b) < 1e-12) split = i;
        }
        ASSERT_GT(split, 0U);
        std::vector<Vec2> outer_wall(polygon.begin(), polygon.begin() + static_cast<std::ptrdiff_t>(split) + 1);
        std::vector<Vec2> inner_wall(polygon.begin() + static_cast<std::ptrdiff_t>(split), polygon.end());
        inner_wall.push_back(polygon.front());
        std::reverse(inner_wall.begin(), inner_wall.end());  // from contact k to contact k+1
        const double scale = p * H * d.geometry.lobe_centre_radius_m * d.geometry.lobe_centre_radius_m;
        EXPECT_NEAR(inner.torque_ccw_Nm, quadrature_torque(inner_wall, rotors.inner_centre(), p, H, +1), 1e-9 * scale);
        EXPECT_NEAR(outer.torque_ccw_Nm, quadrature_torque(outer_wall, rotors.outer_centre(), p, H, -1), 1e-9 * scale);
      }
    }
  }
}

TEST(PressureTorque, VirtualWorkHoldsAtEveryAngleForAnyPressures) {
  // Shaft torque inner + (Z−1)/Z·outer = Σ p_k·(−dV_k/dφ), whatever the chamber pressures.
  const Design d = testing::example_design("automotive-lube-pump.json");
  const auto rotors = RotorPair::build(d).value();
  const int Z = d.geometry.tooth_count;
  const double H = d.geometry.width_m;
  Random random(7);
  auto pressure = [](Random& r) { return r.uniform(1e5, 2e6); };
  for (int step = 0; step < 40; ++step) {
    const double phi = 0.157 * step;
    const MeshState state = rotors.mesh_state(phi);
    double shaft = 0, work = 0;
    for (int k = 0; k < Z; ++k) {
      const double p = pressure(random);
      const Vec2 a = state.contact_points[static_cast<std::size_t>(k)], b = state.contact_points[static_cast<std::size_t>((k + 1) % Z)];
      shaft += -projected_pressure_force(a, b, rotors.inner_centre(), p, H, +1).torque_ccw_Nm -
               (Z - 1.0) / Z * projected_pressure_force(a, b, rotors.outer_centre(), p, H, -1).torque_ccw_Nm;
      work += p * H * -state.chamber_area_rate_m2_per_rad[static_cast<std::size_t>(k)];
    }
    EXPECT_NEAR(shaft, work, 1e-12 * std::abs(work) + 1e-15) << phi;
  }
}

TEST(PressureTorque, MeanShaftTorqueWithIdealPortsIsDeltaPTimesDisplacementOverTwoPi) {
  for (const auto& name : testing::example_file_names()) {
    const Design d = testing::example_design(name);
    const auto rotors = RotorPair::build(d).value();
    const int Z = d.geometry.tooth_count;
    const double H = d.geometry.width_m, dp = d.operating.outlet_pressure_Pa - d.operating.inlet_pressure_Pa;
    double mean = 0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
      const MeshState state = rotors.mesh_state(2 * pi * (i + 0.5) / n);
      for (int k = 0; k < Z; ++k) {
        const double rate = state.chamber_area_rate_m2_per_rad[static_cast<std::size_t>(k)];
        const double p = rate < 0 ? d.operating.outlet_pressure_Pa : d.operating.inlet_pressure_Pa;  // ideal ports
        mean += p * H * -rate / n;
      }
    }
    const auto analysis = analyze(d).value();
    EXPECT_NEAR(mean / (dp * analysis.geometry().summary.displacement_m3_per_rev / (2 * pi)), 1.0, 1e-6) << name;
    // The analysis' own mean with the real (minimal-land) ports agrees within the port threshold.
    EXPECT_NEAR(analysis.mechanical().mean_shaft_pressure_torque_Nm / analysis.mechanical().ideal_shaft_pressure_torque_Nm, 1.0, 5e-4);
  }
}

TEST(PressureTorque, TableAtAnAngleAgreesWithTheRevolutionIncludingSealedChambers) {
  // The table decides ports and sealed pressures by itself (clipping, walking back); the revolution
  // uses the port table. They must agree, also with asymmetric timing that seals chambers.
  std::vector<Design> designs;
  for (const auto& name : testing::example_file_names()) designs.push_back(testing::example_design(name));
  Design late = testing::example_design("automotive-lube-pump.json");
  late.ports.outlet_open_advance_rad = -30 * units::degree;  // the outlet opens 30° late
  late.ports.extra_land_rad = 6 * units::degree;
  designs.push_back(late);
  for (const auto& d : designs) {
    const auto rotors = RotorPair::build(d).value();
    const auto pump = analyze(d).value();
    int sealed_seen = 0;
    for (std::size_t j = 0; j < pump.flow().port_table.angle_count(); j += 7) {
      const double phi = pump.flow().port_table.shaft_angle_rad[j];
      const TorqueTable table = torque_table(rotors, pump.flow().ports, d.operating, phi);
      for (const auto& c : table.chambers) sealed_seen += c.port == PortSide::none ? 1 : 0;
      EXPECT_NEAR(table.shaft_pressure_torque_Nm, pump.mechanical().shaft_pressure_torque_Nm_per_angle[j],
                  1e-9 * std::abs(pump.mechanical().ideal_shaft_pressure_torque_Nm))
          << d.name << " at " << phi / units::degree << " deg";
      // Each rotor's own torque per angle (shown by the GUI's torque plot) agrees with the table too.
      EXPECT_NEAR(table.inner_sum_Nm, pump.mechanical().inner_pressure_torque_Nm_per_angle[j],
                  1e-9 * std::abs(pump.mechanical().ideal_shaft_pressure_torque_Nm));
      EXPECT_NEAR(table.outer_sum_Nm, pump.mechanical().outer_pressure_torque_Nm_per_angle[j],
                  1e-9 * std::abs(pump.mechanical().ideal_shaft_pressure_torque_Nm));
    }
    double inner_sum = 0;
    for (double t : pump.mechanical().inner_pressure_torque_Nm_per_angle) inner_sum += t;
    EXPECT_NEAR(inner_sum / static_cast<double>(pump.mechanical().inner_pressure_torque_Nm_per_angle.size()),
                pump.mechanical().mean_inner_pressure_torque_Nm, 1e-12);
    if (&d == &designs.back()) {
      EXPECT_GT(sealed_seen, 0);
    }
  }
}

TEST(PressureSide, TheTorqueTableAndThePortTableApplyTheOneRuleAlike) {
  // The torque table clips chambers at its own angle and walks back in time; the port table follows
  // each chamber through the revolution's cells. Both call pressure_side() with the same connection
  // threshold: at every angle of the table, every chamber's connection and pressure side agree.
  std::vector<Design> designs;
  for (const auto& name : testing::example_file_names()) designs.push_back(testing::example_design(name));
  Design late = testing::example_design("automotive-lube-pump.json");
  late.ports.outlet_open_advance_rad = -30 * units::degree;  // sealed chambers after the inlet closes
  late.ports.extra_land_rad = 6 * units::degree;
  designs.push_back(late);
  Design wide = testing::example_design("aerospace-fuel-pump.json");
  wide.ports.extra_land_rad = 10 * units::degree;  // sealed on both lands
  designs.push_back(wide);
  for (const auto& d : designs) {
    const auto analysis = analyze(d).value();
    const PortTable& ports = analysis.port_table();
    const double threshold = connection_threshold_m2(analysis.rotors());
    EXPECT_EQ(threshold, connection_threshold_fraction * analysis.rotors().chamber_area(0, -pi / (d.geometry.tooth_count - 1)));
    int sealed_outlet = 0, sealed_inlet = 0;
    for (std::size_t j = 0; j < ports.angle_count(); j += 3) {
      const TorqueTable table = torque_table(analysis, ports.shaft_angle_rad[j]);
      for (const auto& c : table.chambers) {
        const std::size_t i = ports.index(j, c.chamber);
        const PortSide side = c.port != PortSide::none ? c.port : c.assumed_side;
        ASSERT_EQ(c.port, ports.connection[i]) << d.name << " chamber " << c.chamber + 1 << " at " << j;
        ASSERT_EQ(side, ports.pressure_side[i]) << d.name << " chamber " << c.chamber + 1 << " at " << j;
        // The connection is the named threshold on the overlaps.
        EXPECT_EQ(ports.connection[i] == PortSide::inlet, ports.inlet_overlap_m2[i] > threshold);
        EXPECT_EQ(ports.connection[i] == PortSide::outlet, ports.outlet_overlap_m2[i] > threshold);
        if (c.port == PortSide::none) (side == PortSide::outlet ? sealed_outlet : sealed_inlet) += 1;
      }
    }
    if (&d == &designs.back()) {
      EXPECT_GT(sealed_outlet, 0);
      EXPECT_GT(sealed_inlet, 0);
    }
  }
}

TEST(PressureSide, TheRuleTakesTheLastOpenPortOrElseTheInlet) {
  const std::vector<PortSide> history = {PortSide::none, PortSide::none, PortSide::outlet, PortSide::inlet};
  EXPECT_EQ(pressure_side([&](std::size_t s) { return history[s]; }, history.size() - 1), PortSide::outlet);
  EXPECT_EQ(pressure_side([](std::size_t) { return PortSide::inlet; }, 10), PortSide::inlet);
  EXPECT_EQ(pressure_side([](std::size_t) { return PortSide::none; }, 10), PortSide::inlet);  // never open
  std::size_t asked = 0;
  pressure_side([&](std::size_t s) { asked = s; return PortSide::none; }, 7);
  EXPECT_EQ(asked, 7U);  // the whole cycle, no more
}

TEST(ViscousTorque, FacePolarMomentMatchesAnIndependentGridIntegral) {
  // ∫ r² dA over the inner rotor's face (inside the profile, outside the bore) on a fine polar grid
  // with a point-in-polygon test: a check independent of both the quadrature and the polygon formula.
  const Design d = testing::example_design("aerospace-fuel-pump.json");
  const auto rotors = RotorPair::build(d).value();
  const auto outline = rotors.inner().polyline(512);
  auto inside = [&](Vec2 p) {  // crossing number
    bool in = false;
    for (std::size_t i = 0, k = outline.size() - 1; i < outline.size(); k = i++) {
      const Vec2 a = outline[i], b = outline[k];
      if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
    }
    return in;
  };
  const double r_bore = 0.5 * d.geometry.bore_diameter_m, r_tip = rotors.inner().tip_radius_m();
  const int nr = 600, nt = 1440;
  double J = 0;
  for (int i = 0; i < nr; ++i) {
    const double r = r_bore + (r_tip - r_bore) * (i + 0.5) / nr, dr = (r_tip - r_bore) / nr;
    for (int k = 0; k < nt; ++k) {
      if (inside(polar(r, 2 * pi * (k + 0.5) / nt))) J += r * r * r * dr * (2 * pi / nt);
    }
  }
  const auto pump = analyze(d).value();
  EXPECT_NEAR(pump.faces().polar_moment_inner_m4 / J, 1.0, 2e-3);
  // And the refined inner viscous torque is the Couette shear on both faces: 2·μ·ω·J/jc.
  EXPECT_NEAR(pump.mechanical().viscous.refined_torque_inner_Nm / (2 * d.operating.viscosity_Pa_s * d.operating.speed_rad_s * J / d.geometry.axial_clearance_m),
              1.0, 2e-3);
}

TEST(Efficiency, APumpThatDeliversNothingReportsZeroEfficienciesNotNegativeOnes) {
  Design d = testing::example_design("automotive-lube-pump.json");
  d.operating.speed_rad_s = 100 * units::rpm;
  d.operating.viscosity_Pa_s = 1e-3;
  const auto pump = analyze(d).value();
  EXPECT_LT(pump.volumetric().paper.real_flow_m3_s, 0.0);  // the leakage exceeds the delivery
  EXPECT_EQ(pump.volumetric().paper.volumetric_efficiency, 0.0);
  EXPECT_EQ(pump.mechanical().total_efficiency, 0.0);
  EXPECT_EQ(pump.mechanical().paper_mechanical_efficiency, 0.0);
  EXPECT_NE(analysis_report_text(pump).find("delivers nothing"), std::string::npos);
}

TEST(ViscousTorque, EquivalentRingIsExactForTheCouetteTorqueOnAnAnnulus) {
  // The ring of half the area gives μω·r_er²·A/jc; the exact Couette torque is μω/jc·π(r_o⁴ − r_i⁴)/2.
  const double r_i = 0.005, r_o = 0.02, area = pi * (r_o * r_o - r_i * r_i);
  for (double r_er : {equivalent_ring_radius_from_inside_m(r_i, area), equivalent_ring_radius_from_outside_m(r_o, area)}) {
    EXPECT_NEAR(r_er * r_er * area, pi * (std::pow(r_o, 4) - std::pow(r_i, 4)) / 2, 1e-18);
  }
  // Polar moment of a polygonal annulus sector against its closed form.
  std::vector<Vec2> ring;
  const int n = 20000;
  for (int i = 0; i < n; ++i) ring.push_back(polar(r_o, 2 * pi * i / n));
  EXPECT_NEAR(polar_moment_m4(ring, {0, 0}) / (pi * std::pow(r_o, 4) / 2), 1.0, 1e-7);
}

TEST(ViscousTorque, ExactPolarMomentsMatchDensePolygons) {
  for (auto d : testing::all_test_designs()) {
    d.resolution.profile_samples_per_tooth = 4096;  // dense root-circle polyline for the reference
    const auto rotors = RotorPair::build(d).value();
    // Chord polygons converge at second order: Richardson from two resolutions.
    const double coarse = polar_moment_m4(rotors.inner().polyline(1024), {0, 0});
    const double fine = polar_moment_m4(rotors.inner().polyline(2048), {0, 0});
    const double inner = fine + (fine - coarse) / 3;
    const double outer = polar_moment_m4(rotors.outer().polyline(4096), {0, 0});
    EXPECT_NEAR(rotors.inner().polar_moment_m4() / inner, 1.0, 1e-9) << testing::label(d);
    // The conjugate root polyline is the same in both; the arcs' chords converge at second order.
    EXPECT_NEAR(rotors.outer().polar_moment_m4() / outer, 1.0, 1e-7) << testing::label(d);
  }
}

TEST(ViscousTorque, RealFacesLieBetweenTheirBoundingAnnuli) {  // the faces' J between their annuli
  for (const auto& d : testing::all_test_designs()) {
    auto design = d;
    const auto analysis = analyze(design).value();
    const auto& f = analysis.faces();
    const double r_b = 0.5 * d.geometry.bore_diameter_m;
    const double tip = d.geometry.lobe_centre_radius_m + d.geometry.eccentricity_m - d.geometry.lobe_radius_m;
    const double root = d.geometry.lobe_centre_radius_m - d.geometry.eccentricity_m - d.geometry.lobe_radius_m;
    EXPECT_GT(f.polar_moment_inner_m4, pi * (std::pow(root, 4) - std::pow(r_b, 4)) / 2) << testing::label(d);
    EXPECT_LT(f.polar_moment_inner_m4, pi * (std::pow(tip, 4) - std::pow(r_b, 4)) / 2) << testing::label(d);
    EXPECT_GT(f.ring_radius_inner_m, r_b);
    EXPECT_LT(f.ring_radius_outer_m, f.outside_radius_m);
  }
}

TEST(Efficiency, DefinitionsAndIdentities) {
  for (const auto& name : testing::example_file_names()) {
    const Design d = testing::example_design(name);
    const auto a = analyze(d).value();
    const auto& m = a.mechanical();
    const double dp = d.operating.outlet_pressure_Pa - d.operating.inlet_pressure_Pa;
    const double q_r = a.volumetric().headline_breakdown().real_flow_m3_s;
    EXPECT_LT(m.paper_mechanical_efficiency, 0.5) << "the paper counts W_pt ≈ ΔP·Q_th as a loss";
    EXPECT_NEAR(m.paper_mechanical_efficiency, m.hydraulic_power_W / (m.hydraulic_power_W + m.viscous.paper_power_W + m.pressure_power_W), 1e-15);
    EXPECT_NEAR(m.pressure_power_W, dp * a.volumetric().theoretical_flow_real_ports_m3_s, 1e-9 * m.pressure_power_W);
    EXPECT_NEAR(m.total_efficiency, q_r * dp / m.shaft_power_W, 1e-9);
    EXPECT_GT(m.hydromechanical_efficiency_refined_viscous, 0.0);
    EXPECT_LE(m.hydromechanical_efficiency_refined_viscous, 1.0);
  }
}

TEST(Efficiency, ViscousTorquesScaleAndZeroPressureRiseGivesZeroNotNaN) {
  Design d = testing::example_design("aerospace-fuel-pump.json");
  const auto base = analyze(d).value().mechanical();
  d.operating.viscosity_Pa_s *= 2;
  d.geometry.axial_clearance_m *= 2;
  const auto same = analyze(d).value().mechanical();  // μ/jc unchanged: refined faces unchanged
  EXPECT_NEAR(same.viscous.refined_torque_inner_Nm / base.viscous.refined_torque_inner_Nm, 1.0, 1e-12);
  d = testing::example_design("aerospace-fuel-pump.json");
  d.geometry.outer_diameter_clearance_m *= 2;
  EXPECT_NEAR(analyze(d).value().mechanical().viscous.refined_torque_outer_diameter_Nm / base.viscous.refined_torque_outer_diameter_Nm, 0.5, 1e-12);
  d = testing::example_design("aerospace-fuel-pump.json");
  d.operating.outlet_pressure_Pa = d.operating.inlet_pressure_Pa;
  const auto idle = analyze(d).value().mechanical();
  EXPECT_EQ(idle.paper_mechanical_efficiency, 0.0);
  EXPECT_EQ(idle.hydromechanical_efficiency_refined_viscous, 0.0);
  EXPECT_TRUE(std::isfinite(idle.total_efficiency));
}

TEST(TorqueCli, TableHasEveryChamberAndTheSums) {
  std::ostringstream out, err;
  ASSERT_EQ(cli::run({"gerotor", "analyze", "--torques", "--angle", "12"}, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("shaft angle 12.000 deg"), std::string::npos);
  EXPECT_NE(out.str().find("  sum "), std::string::npos);
  std::ostringstream json_out;
  ASSERT_EQ(cli::run({"gerotor", "analyze", "--torques", "--json"}, json_out, err), 0);
  const auto json = nlohmann::json::parse(json_out.str());
  EXPECT_EQ(json["chambers"].size(), 9U);
  double sum = 0;
  for (const auto& c : json["chambers"]) sum += c["inner_torque_Nmm"].get<double>();
  EXPECT_NEAR(sum, json["inner_torque_sum_Nmm"].get<double>(), 1e-9);
}

}  // namespace
}  // namespace gerotor
