// The core identities over every design: each shipped example (examples/*.json, found in the folder,
// so a new example is checked without editing this file) and seeded random valid designs from the
// project's own generator. The same identities are checked elsewhere for one design or a family;
// here each is one parameterised test per design (instance names: the example's file stem, or
// random_<seed>). docs/geometry.md §Identities the tests check.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <ostream>
#include <cstdint>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "gerotor/geometric_analysis.hpp"
#include "gerotor/design_io.hpp"
#include "gerotor/analyze.hpp"
#include "gerotor/random.hpp"
#include "gerotor/torque.hpp"
#include "test_designs.hpp"

namespace gerotor {
namespace {

constexpr double pi = std::numbers::pi;

struct DesignCase {
  std::string name;       ///< the instance's name
  std::string path;       ///< an example file, or empty for a random design
  std::uint64_t seed = 0; ///< of the random design
};
/// How gtest shows a case (in ctest's test names): by its name, not its bytes.
void PrintTo(const DesignCase& c, std::ostream* os) { *os << c.name; }

std::vector<std::filesystem::path> example_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(GEROTOR_EXAMPLES_DIR)) {
    if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<DesignCase> design_cases() {
  std::vector<DesignCase> cases;
  for (const auto& file : example_files()) cases.push_back({file.stem().string(), file.string(), 0});
  for (std::uint64_t seed : {1, 2, 3, 4, 5}) cases.push_back({"random_" + std::to_string(seed), "", seed});
  return cases;
}

std::string case_name(const ::testing::TestParamInfo<DesignCase>& info) {
  std::string name = info.param.name;
  for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

class DesignIdentities : public ::testing::TestWithParam<DesignCase> {
 protected:
  void SetUp() override {
    if (GetParam().path.empty()) {
      design = testing::random_valid_design(GetParam().seed);
    } else {
      const auto read = read_design_file(GetParam().path);
      ASSERT_TRUE(read.ok()) << format_diagnostics(read.diagnostics());
      design = *read;
    }
    auto built = RotorPair::build(design);
    ASSERT_TRUE(built.ok()) << format_diagnostics(built.diagnostics());
    rotors.emplace(std::move(*built));
  }
  /// Area scale for absolute tolerances on areas and area rates.
  [[nodiscard]] double area_scale() const { return design.geometry.lobe_centre_radius_m * design.geometry.lobe_centre_radius_m; }
  [[nodiscard]] int Z() const { return design.geometry.tooth_count; }

  Design design;
  std::optional<RotorPair> rotors;
};

TEST(DesignIdentitiesCases, EveryExampleFileIsAnExampleOfTheTestsAndReadsBack) {
  // The tests' own list (test_designs.hpp) names every file in examples/, so no example escapes the
  // tests that iterate over that list.
  std::vector<std::string> on_disk;
  for (const auto& file : example_files()) on_disk.push_back(file.filename().string());
  std::vector<std::string> listed = testing::example_file_names();
  std::sort(listed.begin(), listed.end());
  EXPECT_EQ(on_disk, listed);
  ASSERT_GE(on_disk.size(), 3u);
  // The random designs differ from each other and are drawn the same on every call.
  EXPECT_EQ(design_to_json(testing::random_valid_design(3)), design_to_json(testing::random_valid_design(3)));
  EXPECT_NE(design_to_json(testing::random_valid_design(3)), design_to_json(testing::random_valid_design(4)));
}

TEST_P(DesignIdentities, ChamberAreasSumToTheSameAreaAtEveryAngle) {
  // Σ_k A_k(φ) = area inside the outer profile − area inside the inner profile, for every φ; so the
  // rates sum to zero, and the revolution table's volumes sum to H times that area.
  const double expected = rotors->outer().enclosed_area_m2() - rotors->inner().enclosed_area_m2();
  ASSERT_GT(expected, 0.0);
  std::vector<double> areas;
  for (int step = 0; step < 720; ++step) {
    const double phi = 2 * pi * (step + 0.37) / 720;
    rotors->chamber_areas(phi, areas);
    ASSERT_EQ(areas.size(), static_cast<std::size_t>(Z()));
    double sum = 0;
    for (double a : areas) {
      ASSERT_GE(a, 0.0) << "at " << phi;
      sum += a;
    }
    ASSERT_NEAR(sum, expected, 1e-12 * expected) << "at " << phi;
  }
  const auto analysis = analyze_geometry(*rotors, design.operating);
  EXPECT_NEAR(analysis.figures.chamber_area_sum_m2, expected, 1e-12 * expected);
  const auto& table = analysis.revolution;
  ASSERT_EQ(table.chamber_count, Z());
  for (std::size_t j = 0; j < table.angle_count(); ++j) {
    double volume = 0, rate = 0;
    for (int k = 0; k < Z(); ++k) {
      volume += table.volume(j, k);
      rate += table.chamber_area_rate_m2_per_rad[j * static_cast<std::size_t>(Z()) + static_cast<std::size_t>(k)];
    }
    ASSERT_NEAR(volume, design.geometry.width_m * expected, 1e-12 * design.geometry.width_m * expected) << "row " << j;
    ASSERT_NEAR(rate, 0.0, 1e-12 * area_scale()) << "row " << j;
  }
}

TEST_P(DesignIdentities, DisplacementOfTheRevolutionIsItsClosedForm) {
  const auto analysis = analyze_geometry(*rotors, design.operating);
  const auto& s = analysis.summary;
  const double closed = closed_form_displacement_m3(design.geometry);
  ASSERT_GT(closed, 0.0);
  EXPECT_NEAR(s.displacement_m3_per_rev / closed, 1.0, 1e-9);
  EXPECT_NEAR(s.displacement_closed_form_m3_per_rev / closed, 1.0, 1e-15);
  // D = (Z − 1)·H·(A_max − A_min), and the extremes are chamber volumes where the rate vanishes and
  // that no neighbouring angle or row of the table exceeds.
  EXPECT_NEAR(s.displacement_m3_per_rev, (Z() - 1) * (s.maximum.volume_m3 - s.minimum.volume_m3), 1e-13 * closed);
  const double H = design.geometry.width_m, swing = s.maximum.volume_m3 - s.minimum.volume_m3;
  for (const ChamberExtreme* e : {&s.maximum, &s.minimum}) {
    EXPECT_NEAR(H * rotors->chamber_area(e->chamber, e->shaft_angle_rad), e->volume_m3, 1e-12 * swing);
    EXPECT_NEAR(rotors->chamber_area_rate(e->chamber, e->shaft_angle_rad), 0.0, 1e-9 * area_scale());
  }
  for (double delta : {-1e-3, 1e-3}) {
    EXPECT_LE(H * rotors->chamber_area(s.maximum.chamber, s.maximum.shaft_angle_rad + delta), s.maximum.volume_m3 + 1e-12 * swing);
    EXPECT_GE(H * rotors->chamber_area(s.minimum.chamber, s.minimum.shaft_angle_rad + delta), s.minimum.volume_m3 - 1e-12 * swing);
  }
  const auto [low, high] = std::minmax_element(analysis.revolution.chamber_volume_m3.begin(), analysis.revolution.chamber_volume_m3.end());
  EXPECT_GE(*low, s.minimum.volume_m3 - 1e-12 * swing);
  EXPECT_LE(*high, s.maximum.volume_m3 + 1e-12 * swing);
}

TEST_P(DesignIdentities, MeanIdealFlowIsDisplacementTimesSpeed) {
  const auto analysis = analyze_geometry(*rotors, design.operating);
  const auto& s = analysis.summary;
  const double omega = design.operating.speed_rad_s;
  const double dn = s.displacement_m3_per_rev * omega / (2 * pi);
  EXPECT_NEAR(s.mean_theoretical_flow_m3_s / dn, 1.0, 1e-12);
  // An independent mean: the midpoint rule over one flow period 2π/(Z−1) (second order).
  const double period = 2 * pi / (Z() - 1);
  EXPECT_NEAR(s.flow_period_rad, period, 1e-15);
  const int n = 4096;
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += ideal_theoretical_flow_m3_s(*rotors, omega, period * (i + 0.5) / n);
  EXPECT_NEAR(sum / n / dn, 1.0, 2e-6);
  // The table's ideal flow is ω·H·Σ max(0, −dA_k/dφ) of its own rates, at each of its angles, and
  // repeats after one period; the irregularity is (max − min)/mean.
  const auto& table = analysis.revolution;
  const double H = design.geometry.width_m;
  for (std::size_t j = 0; j < table.angle_count(); ++j) {
    double shrinking = 0;
    for (int k = 0; k < Z(); ++k) {
      shrinking += std::max(0.0, -table.chamber_area_rate_m2_per_rad[j * static_cast<std::size_t>(Z()) + static_cast<std::size_t>(k)]);
    }
    ASSERT_NEAR(table.ideal_flow_m3_s[j], omega * H * shrinking, 1e-12 * dn) << "row " << j;
    if (j % 20 == 0) {
      const double phi = table.shaft_angle_rad[j];
      ASSERT_NEAR(ideal_theoretical_flow_m3_s(*rotors, omega, phi), table.ideal_flow_m3_s[j], 1e-12 * dn) << "row " << j;
      ASSERT_NEAR(ideal_theoretical_flow_m3_s(*rotors, omega, phi + period), table.ideal_flow_m3_s[j], 1e-9 * dn) << "row " << j;
    }
  }
  EXPECT_GE(s.ideal_flow_max_m3_s, *std::max_element(table.ideal_flow_m3_s.begin(), table.ideal_flow_m3_s.end()) * (1 - 1e-12));
  EXPECT_LE(s.ideal_flow_min_m3_s, *std::min_element(table.ideal_flow_m3_s.begin(), table.ideal_flow_m3_s.end()) * (1 + 1e-12));
  EXPECT_NEAR(s.flow_irregularity, (s.ideal_flow_max_m3_s - s.ideal_flow_min_m3_s) / s.mean_theoretical_flow_m3_s, 1e-14);
}

TEST_P(DesignIdentities, PortTableFlowIsTheShrinkageOfTheChambersOpenToTheOutlet) {
  const auto analysed = analyze(design);
  ASSERT_TRUE(analysed.ok()) << format_diagnostics(analysed.diagnostics());
  const Analysis& pump = *analysed;
  const PortTable& table = pump.flow().port_table;
  const VolumetricResult& v = pump.volumetric();
  const double omega = design.operating.speed_rad_s, H = design.geometry.width_m;
  const double dn = pump.geometry().summary.mean_theoretical_flow_m3_s;
  ASSERT_EQ(table.shaft_angle_rad, pump.geometry().revolution.shaft_angle_rad);
  ASSERT_EQ(v.theoretical_flow_real_ports_m3_s_per_angle.size(), table.angle_count());
  double real_sum = 0, delivered_sum = 0;
  for (std::size_t j = 0; j < table.angle_count(); ++j) {
    const double phi = table.shaft_angle_rad[j];
    double to_outlet = 0, shrinking = 0;
    for (int k = 0; k < Z(); ++k) {
      const std::size_t i = table.index(j, k);
      const double rate = rotors->chamber_area_rate(k, phi);  // the rate formula, not the table's column
      shrinking += std::max(0.0, -rate);
      const PortSide side = table.connection[i];
      if (side == PortSide::outlet) to_outlet += -rate;
      // Open to one port at most, over that port, and the pressure side of an open chamber is its port.
      if (side == PortSide::outlet) {
        ASSERT_GT(table.outlet_overlap_m2[i], 0.0) << "row " << j << " chamber " << k;
        ASSERT_EQ(table.inlet_overlap_m2[i], 0.0) << "row " << j << " chamber " << k;
      }
      if (side == PortSide::inlet) {
        ASSERT_GT(table.inlet_overlap_m2[i], 0.0) << "row " << j << " chamber " << k;
        ASSERT_EQ(table.outlet_overlap_m2[i], 0.0) << "row " << j << " chamber " << k;
      }
      if (side != PortSide::none) {
        ASSERT_EQ(table.pressure_side[i], side) << "row " << j << " chamber " << k;
      }
      ASSERT_NE(table.pressure_side[i], PortSide::none) << "row " << j << " chamber " << k;
    }
    const double q = v.theoretical_flow_real_ports_m3_s_per_angle[j];
    ASSERT_NEAR(q, omega * H * to_outlet, 1e-9 * dn) << "row " << j;
    ASSERT_LE(q, omega * H * shrinking + 1e-9 * dn) << "real ports deliver no more than ideal ones, row " << j;
    real_sum += q;
    delivered_sum += v.real_flow_m3_s_per_angle[j];
  }
  const double n = static_cast<double>(table.angle_count());
  EXPECT_NEAR(v.theoretical_flow_real_ports_m3_s, real_sum / n, 1e-12 * dn);
  EXPECT_NEAR(v.headline_breakdown().real_flow_m3_s, delivered_sum / n, 1e-12 * dn);
  for (const LeakageBreakdown* b : {&v.paper, &v.refined}) {
    EXPECT_NEAR(b->real_flow_m3_s, v.theoretical_flow_real_ports_m3_s - b->inter_profile_m3_s - b->inter_face_m3_s, 1e-12 * dn);
    EXPECT_GE(b->inter_profile_m3_s, 0.0);
    EXPECT_GE(b->inter_face_m3_s, 0.0);
  }
  // The table's mean ideal flow is D·n to the trapezoidal rule's error at the kinks, and the minimal
  // lands of the default ports deliver it too.
  EXPECT_NEAR(v.theoretical_flow_ideal_ports_m3_s / dn, 1.0, 2e-4);
  EXPECT_NEAR(v.theoretical_flow_real_ports_m3_s / dn, 1.0, 3e-4);
}

TEST_P(DesignIdentities, PressureTorquesDoTheVirtualWorkOfAnyChamberPressures) {
  // Shaft torque inner + (Z−1)/Z·outer = Σ p_k·H·(−dA_k/dφ), whatever the pressures (the projected
  // areas telescope along the chain of contacts).
  const double H = design.geometry.width_m;
  Random random(GetParam().seed + 11);
  for (int step = 0; step < 24; ++step) {
    const double phi = 2 * pi * (step + 0.29) / 24;
    const MeshState state = rotors->mesh_state(phi);
    double shaft = 0, work = 0, scale = 0;
    for (int k = 0; k < Z(); ++k) {
      const double p = random.uniform(1e5, 2e6);
      const Vec2 a = state.contact_points[static_cast<std::size_t>(k)], b = state.contact_points[static_cast<std::size_t>((k + 1) % Z())];
      shaft += -projected_pressure_force(a, b, rotors->inner_centre(), p, H, +1).torque_ccw_Nm -
               (Z() - 1.0) / Z() * projected_pressure_force(a, b, rotors->outer_centre(), p, H, -1).torque_ccw_Nm;
      const double rate = state.chamber_area_rate_m2_per_rad[static_cast<std::size_t>(k)];
      work += p * H * -rate;
      scale += p * H * std::abs(rate);
    }
    ASSERT_NEAR(shaft, work, 1e-12 * scale) << "at " << phi;
  }
}

TEST_P(DesignIdentities, TorqueTablesAgreeWithTheRevolutionAndThePressureSides) {
  const auto analysed = analyze(design);
  ASSERT_TRUE(analysed.ok()) << format_diagnostics(analysed.diagnostics());
  const Analysis& pump = *analysed;
  const MechanicalResult& m = pump.mechanical();
  const OperatingPoint& op = design.operating;
  const double dp = op.outlet_pressure_Pa - op.inlet_pressure_Pa, H = design.geometry.width_m;
  const double D = pump.geometry().summary.displacement_m3_per_rev;
  EXPECT_NEAR(m.ideal_shaft_pressure_torque_Nm, dp * D / (2 * pi), 1e-12 * dp * D);
  const double scale = std::abs(m.ideal_shaft_pressure_torque_Nm);
  const PortTable& ports = pump.flow().port_table;
  double mean = 0;
  for (std::size_t j = 0; j < ports.angle_count(); ++j) {
    const double phi = ports.shaft_angle_rad[j];
    // Per angle: ΔP·H times the shrinkage of the chambers at outlet pressure (the inlet pressure's
    // part sums to zero with the rates).
    double outlet_side = 0;
    for (int k = 0; k < Z(); ++k) {
      if (ports.pressure_side[ports.index(j, k)] == PortSide::outlet) outlet_side += -rotors->chamber_area_rate(k, phi);
    }
    const double shaft = m.shaft_pressure_torque_Nm_per_angle[j];
    ASSERT_NEAR(shaft, dp * H * outlet_side, 1e-9 * scale) << "row " << j;
    ASSERT_NEAR(shaft, m.inner_pressure_torque_Nm_per_angle[j] + (Z() - 1.0) / Z() * m.outer_pressure_torque_Nm_per_angle[j], 1e-12 * scale);
    mean += shaft / static_cast<double>(ports.angle_count());
    if (j % 9 != 0) continue;
    // The per-chamber table at the same angle: its sums, its pressures (each chamber at the pressure
    // of its side) and its shaft torque, which is the virtual work of those pressures.
    const TorqueTable t = torque_table(*rotors, pump.flow().ports, op, phi);
    ASSERT_EQ(t.chambers.size(), static_cast<std::size_t>(Z()));
    double inner = 0, outer = 0, work = 0;
    for (const ChamberTorque& c : t.chambers) {
      const PortSide side = c.port != PortSide::none ? c.port : c.assumed_side;
      ASSERT_EQ(c.pressure_Pa, side == PortSide::outlet ? op.outlet_pressure_Pa : op.inlet_pressure_Pa) << "chamber " << c.chamber;
      inner += c.inner_torque_Nm;
      outer += c.outer_torque_Nm;
      work += c.pressure_Pa * H * -rotors->chamber_area_rate(c.chamber, phi);
    }
    ASSERT_NEAR(t.inner_sum_Nm, inner, 1e-12 * scale);
    ASSERT_NEAR(t.outer_sum_Nm, outer, 1e-12 * scale);
    ASSERT_NEAR(t.shaft_pressure_torque_Nm, t.inner_sum_Nm + (Z() - 1.0) / Z() * t.outer_sum_Nm, 1e-12 * scale);
    ASSERT_NEAR(t.shaft_pressure_torque_Nm, work, 1e-9 * scale) << "row " << j;
    ASSERT_NEAR(t.shaft_pressure_torque_Nm, shaft, 1e-9 * scale) << "row " << j;
  }
  EXPECT_NEAR(m.mean_shaft_pressure_torque_Nm, mean, 1e-12 * scale);
  EXPECT_NEAR(m.mean_shaft_pressure_torque_Nm / m.ideal_shaft_pressure_torque_Nm, 1.0, 5e-4) << "minimal lands: the ideal timing";
}

TEST_P(DesignIdentities, PowersAndEfficienciesFollowTheirDefinitions) {
  const auto analysed = analyze(design);
  ASSERT_TRUE(analysed.ok()) << format_diagnostics(analysed.diagnostics());
  const MechanicalResult& m = analysed->mechanical();
  const VolumetricResult& v = analysed->volumetric();
  const double omega = design.operating.speed_rad_s;
  const double dp = design.operating.outlet_pressure_Pa - design.operating.inlet_pressure_Pa;
  const double q_r = v.headline_breakdown().real_flow_m3_s;
  EXPECT_NEAR(m.pressure_power_W, omega * m.mean_shaft_pressure_torque_Nm, 1e-12 * m.pressure_power_W);
  EXPECT_NEAR(m.shaft_power_W, m.pressure_power_W + m.viscous.refined_power_W, 1e-12 * m.shaft_power_W);
  EXPECT_NEAR(m.hydraulic_power_W, q_r * dp, 1e-12 * std::abs(m.hydraulic_power_W));
  EXPECT_NEAR(m.paper_mechanical_efficiency, m.hydraulic_power_W / (m.hydraulic_power_W + m.viscous.paper_power_W + m.pressure_power_W), 1e-14);
  EXPECT_NEAR(m.hydromechanical_efficiency_refined_viscous, m.pressure_power_W / (m.pressure_power_W + m.viscous.refined_power_W), 1e-14);
  EXPECT_NEAR(m.total_efficiency, v.headline_breakdown().volumetric_efficiency * m.hydromechanical_efficiency_refined_viscous, 1e-14);
  ASSERT_GT(q_r, 0.0) << "the identity below needs a pump that delivers";
  EXPECT_NEAR(m.total_efficiency, q_r * dp / m.shaft_power_W, 1e-9);
  EXPECT_LT(m.paper_mechanical_efficiency, 0.5);
  EXPECT_GT(m.total_efficiency, 0.0);
  EXPECT_LE(m.total_efficiency, v.headline_breakdown().volumetric_efficiency);
}

INSTANTIATE_TEST_SUITE_P(Designs, DesignIdentities, ::testing::ValuesIn(design_cases()), case_name);

}  // namespace
}  // namespace gerotor
