// Flow and leakage models: the limits each must reach, their scaling laws, the refined tip-gap model
// against the CFD ground truth, and the volumetric balance with real ports.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "gerotor/flow.hpp"
#include "gerotor/analyze.hpp"
#include "test_designs.hpp"

namespace gerotor {
namespace {

constexpr double pi = std::numbers::pi;

TEST(VenaContracta, IsEq4) {
  const double q = vena_contracta_flow_m3_s(0.01, 20e-6, 0.61, 5.3e5, 800);
  EXPECT_NEAR(q, 0.01 * 0.61 * 20e-6 * std::sqrt(2 * 5.3e5 / 800), 1e-18);
  EXPECT_EQ(vena_contracta_flow_m3_s(0.01, 0, 0.61, 5.3e5, 800), 0.0);
  EXPECT_NEAR(vena_contracta_flow_m3_s(0.01, 40e-6, 0.61, 5.3e5, 800) / q, 2.0, 1e-12);
  EXPECT_NEAR(vena_contracta_flow_m3_s(0.01, 20e-6, 0.61, 4 * 5.3e5, 800) / q, 2.0, 1e-12);
}

TEST(TipGap, LubricationLimitAndInertialLimit) {
  // Re* → 0: q = √2·Δp·h0^{5/2}/(9π·μ·√R) (docs/flow-models.md §Leakage: the refined model).
  const double h0 = 10e-6, R = 6e-3, dp = 1e3, mu = 1.0, rho = 860;
  const double lubrication = std::sqrt(2.0) * dp * std::pow(h0, 2.5) / (9 * pi * mu * std::sqrt(R));
  EXPECT_NEAR(tip_gap_flow_per_width_m2_s(h0, R, dp, mu, rho, 0.9, 3.0) / lubrication, 1.0, 1e-6);
  // μ → 0: the inertial loss alone, q = h0·sqrt(2Δp/(Kρ)).
  const double inviscid = 200e-6 * std::sqrt(2 * 5e5 / (0.9 * 800));
  EXPECT_NEAR(tip_gap_flow_per_width_m2_s(200e-6, R, 5e5, 1e-9, 800, 0.9, 3.0) / inviscid, 1.0, 1e-3);
  EXPECT_EQ(tip_gap_flow_per_width_m2_s(0.0, R, 5e5, 1e-3, 800, 0.9, 3.0), 0.0);
  EXPECT_EQ(tip_gap_flow_per_width_m2_s(h0, R, 0.0, 1e-3, 800, 0.9, 3.0), 0.0);
  // Monotone in Δp and in h0; less flow through a flatter (larger-radius) gap.
  double previous = 0;
  for (double p : {1e3, 1e4, 1e5, 1e6}) {
    const double q = tip_gap_flow_per_width_m2_s(50e-6, R, p, 1e-3, 800, 0.9, 3.0);
    EXPECT_GT(q, previous);
    previous = q;
  }
  EXPECT_LT(tip_gap_flow_per_width_m2_s(50e-6, 10 * R, 1e5, 0.028, 860, 0.9, 3.0),
            tip_gap_flow_per_width_m2_s(50e-6, R, 1e5, 0.028, 860, 0.9, 3.0));
}

TEST(TipGap, RefinedModelFollowsTheCfdWithinFifteenPercentWhereThePaperDoesNot) {
  // tests/data/tip-gap-cfd-R6mm.csv: OpenFOAM, 2-D laminar, 20 cases over Re* from 6e-4 to 850.
  std::ifstream in(std::string(GEROTOR_EXAMPLES_DIR) + "/../tests/data/tip-gap-cfd-R6mm.csv");
  ASSERT_TRUE(in.good());
  std::string line;
  std::getline(in, line);
  int cases = 0;
  double worst_refined = 0, worst_paper = 0;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::vector<std::string> f;
    for (std::string cell; std::getline(row, cell, ',');) f.push_back(cell);
    ASSERT_EQ(f.size(), 11U);
    const double R = std::stod(f[0]) * 1e-3, h0 = std::stod(f[1]) * 1e-6, dp = std::stod(f[2]) * 1e5;
    const double rho = std::stod(f[4]), mu = std::stod(f[5]), q_cfd = std::stod(f[9]);
    const double refined = tip_gap_flow_per_width_m2_s(h0, R, dp, mu, rho, 0.9, 3.0);
    const double paper = vena_contracta_flow_m3_s(1.0, h0, 0.61, dp, rho);  // per unit width
    const double error = refined / q_cfd - 1;
    EXPECT_LT(std::abs(error), 0.15) << line;
    worst_refined = std::max(worst_refined, std::abs(error));
    worst_paper = std::max(worst_paper, std::abs(paper / q_cfd - 1));
    ++cases;
  }
  EXPECT_EQ(cases, 20);
  EXPECT_LT(worst_refined, 0.085);  // as fitted and documented: ±8.1 %
  EXPECT_GT(worst_paper, 10.0);     // the paper's Eq. 4 is off by more than 10× for oil
}

TEST(Poiseuille, ScalesWithTheCubeOfTheGap) {
  const double q = poiseuille_film_flow_m3_s(0.01, 20e-6, 5e5, 1e-3, 4e-3);
  EXPECT_NEAR(q, 0.01 * 8e-15 * 5e5 / (12 * 1e-3 * 4e-3), 1e-20);
  EXPECT_NEAR(poiseuille_film_flow_m3_s(0.01, 40e-6, 5e5, 1e-3, 4e-3) / q, 8.0, 1e-12);
  EXPECT_NEAR(poiseuille_film_flow_m3_s(0.01, 20e-6, 5e5, 2e-3, 4e-3) / q, 0.5, 1e-12);
}

class Volumetric : public ::testing::Test {
 protected:
  Design design = testing::example_design("aerospace-fuel-pump.json");
  RotorPair rotors = RotorPair::build(design).value();
  FlowGeometry flow = build_flow_geometry(rotors, design.ports, analyze_geometry(rotors, design.operating).revolution).value();
  VolumetricResult at(double jp, double jc, double dp_factor = 1, double mu_factor = 1) const {
    RotorGeometry g = design.geometry;
    g.profile_clearance_m = jp;
    g.axial_clearance_m = jc;
    OperatingPoint op = design.operating;
    op.outlet_pressure_Pa = op.inlet_pressure_Pa + dp_factor * (op.outlet_pressure_Pa - op.inlet_pressure_Pa);
    op.viscosity_Pa_s *= mu_factor;
    return evaluate_volumetric(flow, g, op, design.leakage);
  }
};

TEST_F(Volumetric, ZeroClearanceMeansNoLeakage) {
  const auto v = at(0, 0);
  for (const auto* b : {&v.paper, &v.refined}) {
    EXPECT_EQ(b->inter_profile_m3_s, 0.0);
    EXPECT_EQ(b->inter_face_m3_s, 0.0);
    EXPECT_DOUBLE_EQ(b->volumetric_efficiency, 1.0);
  }
}

TEST_F(Volumetric, LeakagesScaleAsTheModelsSay) {
  const auto base = at(20e-6, 20e-6);
  const auto double_jc = at(20e-6, 40e-6), double_jp = at(40e-6, 20e-6);
  const auto four_dp = at(20e-6, 20e-6, 4), double_mu = at(20e-6, 20e-6, 1, 2);
  EXPECT_NEAR(double_jc.paper.inter_face_m3_s / base.paper.inter_face_m3_s, 8.0, 1e-9);
  EXPECT_NEAR(double_jc.refined.inter_face_m3_s / base.refined.inter_face_m3_s, 8.0, 1e-9);
  EXPECT_NEAR(double_jp.paper.inter_profile_m3_s / base.paper.inter_profile_m3_s, 2.0, 1e-9);
  EXPECT_NEAR(four_dp.paper.inter_profile_m3_s / base.paper.inter_profile_m3_s, 2.0, 1e-9);
  EXPECT_NEAR(four_dp.paper.inter_face_m3_s / base.paper.inter_face_m3_s, 4.0, 1e-9);
  EXPECT_NEAR(double_mu.paper.inter_profile_m3_s / base.paper.inter_profile_m3_s, 1.0, 1e-12);  // inviscid
  EXPECT_NEAR(double_mu.paper.inter_face_m3_s / base.paper.inter_face_m3_s, 0.5, 1e-9);
  // The refined tip gap lies between the viscous (∝ jp^2.5, 1/μ) and inertial (∝ jp, μ-free) laws.
  const double jp_ratio = double_jp.refined.inter_profile_m3_s / base.refined.inter_profile_m3_s;
  EXPECT_GT(jp_ratio, 2.0);
  EXPECT_LT(jp_ratio, std::pow(2.0, 2.5));
  EXPECT_LT(double_mu.refined.inter_profile_m3_s, base.refined.inter_profile_m3_s);
  // Efficiency falls as either clearance grows.
  EXPECT_LT(double_jc.paper.volumetric_efficiency, base.paper.volumetric_efficiency);
  EXPECT_LT(double_jp.refined.volumetric_efficiency, base.refined.volumetric_efficiency);
}

TEST_F(Volumetric, BalanceWithRealPortsAndTwoLeakPaths) {
  const auto v = at(design.geometry.profile_clearance_m, design.geometry.axial_clearance_m);
  const double dn = analyze_geometry(rotors, design.operating).summary.mean_theoretical_flow_m3_s;
  EXPECT_NEAR(v.theoretical_flow_ideal_ports_m3_s / dn, 1.0, 2e-4);
  EXPECT_NEAR(v.theoretical_flow_real_ports_m3_s / dn, 1.0, 3e-4);  // minimal lands: the ideal timing
  EXPECT_DOUBLE_EQ(v.mean_leak_paths, 2.0);
  double mean_real = 0;
  for (double q : v.real_flow_m3_s_per_angle) mean_real += q;
  mean_real /= static_cast<double>(v.real_flow_m3_s_per_angle.size());
  EXPECT_NEAR(mean_real, v.paper.real_flow_m3_s, 1e-12);
  EXPECT_NEAR(v.paper.real_flow_m3_s, v.theoretical_flow_real_ports_m3_s - v.paper.inter_profile_m3_s - v.paper.inter_face_m3_s, 1e-15);
  EXPECT_NEAR(v.refined.couette_at_largest_m3_s + v.refined.couette_at_smallest_m3_s, 0.0, 1e-18);
}

TEST(VolumetricWide, WiderLandsTrapVolumeAndDeliverLessPerTurn) {
  Design d = testing::example_design("aerospace-fuel-pump.json");
  d.ports.extra_land_rad = 12 * units::degree;
  const auto v = analyze(d).value().volumetric();
  // Sealed 6° either side of each extreme, where the volume is flat (quadratic): a small loss.
  EXPECT_LT(v.theoretical_flow_real_ports_m3_s, (1 - 2e-3) * v.theoretical_flow_ideal_ports_m3_s);
  EXPECT_GT(v.theoretical_flow_real_ports_m3_s, 0.95 * v.theoretical_flow_ideal_ports_m3_s);
  // The trapped volume is what the real ports miss: ideal − real flow, per revolution.
  const auto pump = analyze(d).value();
  const double missed = (v.theoretical_flow_ideal_ports_m3_s - v.theoretical_flow_real_ports_m3_s) * 2 * pi / d.operating.speed_rad_s;
  EXPECT_GT(pump.flow().trapped_volume_per_rev_m3, missed);  // both squeezing and expansion count
  EXPECT_LT(pump.flow().trapped_volume_per_rev_m3, 3 * missed);
  // Minimal lands trap (almost) nothing.
  EXPECT_LT(analyze(testing::example_design("aerospace-fuel-pump.json")).value().flow().trapped_volume_per_rev_m3,
            1e-3 * pump.geometry().summary.displacement_m3_per_rev);
}

}  // namespace
}  // namespace gerotor
