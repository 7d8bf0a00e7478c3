// Contact mechanics (core/src/contact.cpp, docs/contact-mechanics.md): Hertz line contact against its
// closed form, the flank curvature against finite differences, the sliding velocity against rigid-body
// kinematics (zero at the pitch point), the outer rotor's equilibrium and the power balance at every
// angle, load sharing against its compatibility condition, the symmetry of a symmetric design, the
// bearing loads against the torque table, the literature's lobe-radius trend, finite results on every
// test design, the settings' rules and the design file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gerotor/analyze.hpp"
#include "gerotor/contact.hpp"
#include "gerotor/design_io.hpp"
#include "gerotor/geometric_analysis.hpp"
#include "gerotor/optimize.hpp"
#include "gerotor/parameters.hpp"
#include "gerotor/study.hpp"
#include "gerotor/validation.hpp"
#include "study_test_support.hpp"
#include "test_designs.hpp"

namespace gerotor {
namespace {

using testing::example_design;
using testing::example_file_names;

constexpr double pi = std::numbers::pi;

Vec2 perpendicular(Vec2 v) { return {-v.y, v.x}; }  // ẑ × v

Analysis analysed(const Design& d) {
  auto a = analyze(d);
  if (!a) throw std::runtime_error(format_diagnostics(a.diagnostics()));
  return std::move(a).value();
}

// ---------------------------------------------------------------------------------------------------
// Hertz line contact

// Shigley's form of the same Hertz solution, with diameters d₁, d₂ and the material terms kept apart:
// b = sqrt((2F/(πl))·((1 − ν₁²)/E₁ + (1 − ν₂²)/E₂)/(1/d₁ + 1/d₂)), p_max = 2F/(πbl)
// (Budynas & Nisbett, Shigley's Mechanical Engineering Design, §3-19, cylindrical contact).
TEST(Hertz, TwoCylindersMatchTheClosedForm) {
  struct Case {
    MaterialProperties first, second;
    double force_N, length_m, d1_m, d2_m;
  };
  const MaterialProperties steel{210e9, 0.3}, peek{3.6e9, 0.4}, aluminium{68.9e9, 0.33};
  for (const Case& c : {Case{steel, steel, 1000, 10e-3, 20e-3, 30e-3}, Case{steel, peek, 50, 6e-3, 8e-3, 50e-3},
                        Case{aluminium, steel, 5000, 25e-3, 12e-3, 12e-3}}) {
    const double material = (1 - c.first.poisson_ratio * c.first.poisson_ratio) / c.first.youngs_modulus_Pa +
                            (1 - c.second.poisson_ratio * c.second.poisson_ratio) / c.second.youngs_modulus_Pa;
    const double b = std::sqrt(2 * c.force_N / (pi * c.length_m) * material / (1 / c.d1_m + 1 / c.d2_m));
    const double p_max = 2 * c.force_N / (pi * b * c.length_m);
    const double radius = 1 / (2 / c.d1_m + 2 / c.d2_m);
    const HertzLineContact h = hertz_line_contact(c.force_N, c.length_m, radius, contact_modulus_Pa(c.first, c.second));
    EXPECT_NEAR(h.half_width_m, b, 1e-13 * b);
    EXPECT_NEAR(h.peak_pressure_Pa, p_max, 1e-12 * p_max);
    // The semi-elliptical pressure carries the load: ∫p dx·L = (π/2)·p0·b·L = F.
    EXPECT_NEAR(0.5 * pi * h.peak_pressure_Pa * h.half_width_m * c.length_m, c.force_N, 1e-12 * c.force_N);
  }
  EXPECT_EQ(hertz_line_contact(0, 1e-2, 1e-3, 1e11).peak_pressure_Pa, 0.0);
}

// A cylinder on a plane is the limit R₂ → ∞: the equivalent radius tends to R₁ and p0 to
// sqrt(P·E*/(π·R₁)), the error falling like R₁/R₂.
TEST(Hertz, CylinderOnAPlaneIsTheLimitOfAnEverLargerSecondCylinder) {
  const double F = 200, L = 8e-3, R1 = 5e-3, modulus = 115e9;
  const double plane = std::sqrt(F / L * modulus / (pi * R1));
  double previous_error = std::numeric_limits<double>::infinity();
  for (double ratio : {1e1, 1e2, 1e3, 1e4, 1e6}) {
    const double R2 = ratio * R1;
    const double p0 = hertz_line_contact(F, L, 1 / (1 / R1 + 1 / R2), modulus).peak_pressure_Pa;
    const double error = std::abs(p0 / plane - 1);
    EXPECT_LT(error, previous_error);
    EXPECT_NEAR(error, 0.5 / ratio, 0.5 / ratio * 0.1) << "first order in R1/R2: p0 ∝ sqrt(1 + R1/R2)";
    previous_error = error;
  }
}

TEST(Hertz, ComplianceIsMonotoneAndItsInverseReturnsTheForce) {
  const double L = 10e-3, R = 2e-3, modulus = 115e9, depth = 4e-3;
  double previous = 0;
  for (double F = 1e-3; F < 1e7; F *= 3.7) {
    const double w = line_contact_approach_m(F, L, R, modulus, depth);
    EXPECT_GT(w, previous) << F;
    previous = w;
    EXPECT_NEAR(line_contact_force_N(w, L, R, modulus, depth), F, 1e-11 * F) << F;
    EXPECT_NEAR(line_contact_force_N(w, L, R, modulus, depth, 0.3 * F), F, 1e-11 * F) << "from another start";
  }
  EXPECT_EQ(line_contact_force_N(0, L, R, modulus, depth), 0.0);
  EXPECT_EQ(line_contact_force_N(-1e-6, L, R, modulus, depth), 0.0);
  // Johnson's result for a steel pair: about 0.66 µm for 20 N/mm over b ≈ 26 µm with d = 4 mm.
  const double w = line_contact_approach_m(200, L, 3e-3, modulus, depth);
  const double b = hertz_line_contact(200, L, 3e-3, modulus).half_width_m;
  EXPECT_NEAR(w, 200 / L / (pi * modulus) * (2 * std::log(4 * depth / b) - 1), 1e-20);
}

// ---------------------------------------------------------------------------------------------------
// Lobe contact geometry and kinematics

/// The signed curvature of the inner profile at θ from central finite differences of its points.
double finite_difference_curvature(const InnerProfile& inner, double theta, double h) {
  const Vec2 a = inner.point(theta - h), b = inner.point(theta), c = inner.point(theta + h);
  const Vec2 d1 = (1 / (2 * h)) * (c - a), d2 = (1 / (h * h)) * (c - 2 * b + a);
  return cross(d1, d2) / std::pow(norm(d1), 3);
}

TEST(LobeContact, PointsAndFlankCurvatureMatchTheRotorPairAndFiniteDifferences) {
  for (const Design& d : testing::all_test_designs()) {
    const RotorPair rotors = RotorPair::build(d).value();
    const int Z = d.geometry.tooth_count;
    const double R2 = d.geometry.lobe_centre_radius_m, S = d.geometry.lobe_radius_m;
    for (double phi_deg : {0.0, 7.3, 33.0, 101.5, 250.0}) {
      const double phi = phi_deg * units::degree;
      const MeshState state = rotors.mesh_state(phi);
      for (int k = 0; k < Z; ++k) {
        const LobeContact c = lobe_contact(d.geometry, lobe_position_rad(Z, k, phi));
        const Vec2 q = state.contact_points[static_cast<std::size_t>(k)];
        EXPECT_LT(norm(c.point_m - q), 1e-12 * R2) << d.name << " lobe " << k;
        // The normal runs from the contact to the lobe centre, which is S away.
        const Vec2 centre = rotors.outer_to_fixed(polar(R2, 2 * pi * k / Z), phi);
        EXPECT_LT(norm(centre - (c.point_m + S * c.normal)), 1e-12 * R2);
        // Its line passes through the pitch point (law of gearing).
        EXPECT_LT(std::abs(cross(c.normal, rotors.pitch_point() - c.point_m)), 1e-12 * R2);
        // Central differences converge to the exact curvature at second order (the error falls 4× when
        // the step halves); Richardson's combination of two steps is fourth order.
        const double theta = rotors.contact_parameter_rad(k, phi);
        const double h = 4e-4;
        const double coarse = finite_difference_curvature(rotors.inner(), theta, h);
        const double fine = finite_difference_curvature(rotors.inner(), theta, h / 2);
        const double fd = (4 * fine - coarse) / 3;
        const double exact = c.flank_curvature_per_m;
        EXPECT_NEAR(exact, fd, 1e-7 * (std::abs(fd) + 1 / R2)) << d.name << " θ = " << theta;
        if (std::abs(coarse - exact) > 1e-6 * std::abs(exact)) {  // well above the differences' rounding
          EXPECT_NEAR(std::abs(coarse - exact) / std::abs(fine - exact), 4.0, 1.0) << d.name << " θ = " << theta;
        }
        EXPECT_NEAR(c.flank_curvature_per_m, rotors.inner().curvature(theta), 1e-9 / R2);
        EXPECT_NEAR(1 / c.equivalent_radius_m, 1 / S + fd, 1e-7 * (1 / S + std::abs(fd)));
        EXPECT_GT(c.equivalent_radius_m, 0);
      }
    }
  }
}

TEST(LobeContact, SlidingVelocityIsTheRigidBodyVelocityDifferenceAlongTheTangent) {
  for (const Design& d : testing::all_test_designs()) {
    const int Z = d.geometry.tooth_count;
    const double omega = 1.0, omega_ext = (Z - 1.0) / Z;
    const Vec2 outer_centre{d.geometry.eccentricity_m, 0};
    for (double alpha = 0.05; alpha < 2 * pi; alpha += 0.37) {
      const LobeContact c = lobe_contact(d.geometry, alpha);
      const Vec2 q = c.point_m;
      const Vec2 relative = omega_ext * perpendicular(q - outer_centre) - omega * perpendicular(q);  // outer − inner
      const double scale = omega * d.geometry.lobe_centre_radius_m;
      EXPECT_NEAR(dot(relative, c.normal), 0, 1e-13 * scale) << "no velocity along the normal: the profiles stay in touch";
      EXPECT_NEAR(dot(relative, perpendicular(c.normal)), c.sliding_velocity_per_shaft_speed_m, 1e-13 * scale);
    }
  }
}

/// The aerospace example with S = 4.6 mm > R2 − Z·e = 4.2 mm: its contacts pass through the pitch point.
Design pitch_crossing_design() {
  Design d = example_design("aerospace-fuel-pump.json");
  d.geometry.lobe_radius_m = 4.6 * units::mm;
  return d;
}

TEST(LobeContact, SlidingVanishesAtThePitchPointAndChangesSignThere) {
  const Design d = pitch_crossing_design();
  ASSERT_TRUE(validate(d).empty()) << format_diagnostics(validate(d));
  const RotorGeometry& g = d.geometry;
  const Vec2 pitch{-(g.tooth_count - 1) * g.eccentricity_m, 0};
  const Vec2 outer_centre{g.eccentricity_m, 0};
  // Along the lobe positions, v_s changes sign where m = S; find it by bisection on v_s alone.
  double low = pi, high = pi + 0.9;  // m rises from R2 − r2 < S at α = π
  ASSERT_LT(lobe_contact(g, low).sliding_velocity_per_shaft_speed_m * lobe_contact(g, high).sliding_velocity_per_shaft_speed_m, 0);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (low + high);
    const bool same = lobe_contact(g, mid).sliding_velocity_per_shaft_speed_m * lobe_contact(g, low).sliding_velocity_per_shaft_speed_m > 0;
    (same ? low : high) = mid;
  }
  const double crossing = 0.5 * (low + high);
  const LobeContact at = lobe_contact(g, crossing);
  // There the contact is the pitch point, where the rigid-body velocities of the two rotors agree.
  EXPECT_LT(norm(at.point_m - pitch), 1e-9 * g.lobe_centre_radius_m);
  const double omega = 1, omega_ext = (g.tooth_count - 1.0) / g.tooth_count;
  EXPECT_LT(norm(omega_ext * perpendicular(pitch - outer_centre) - omega * perpendicular(pitch)), 1e-15);
  EXPECT_NEAR(at.specific_sliding_inner, 0, 1e-9);
  // On either side the sign differs, and the magnitude is ω/Z·|Q − I|.
  for (double da : {-0.05, 0.05}) {
    const LobeContact c = lobe_contact(g, crossing + da);
    EXPECT_NEAR(std::abs(c.sliding_velocity_per_shaft_speed_m), norm(c.point_m - pitch) / g.tooth_count, 1e-15);
  }
  EXPECT_LT(lobe_contact(g, low - 0.05).sliding_velocity_per_shaft_speed_m * lobe_contact(g, high + 0.05).sliding_velocity_per_shaft_speed_m, 0);
  // The example itself (S < R2 − Z·e) never reaches the pitch point: its sliding keeps one sign.
  const RotorGeometry& example = example_design("aerospace-fuel-pump.json").geometry;
  for (double alpha = 0; alpha < 2 * pi; alpha += 0.01) EXPECT_LT(lobe_contact(example, alpha).sliding_velocity_per_shaft_speed_m, 0);
}

// ---------------------------------------------------------------------------------------------------
// Equilibrium and energy over a revolution

/// The designs the revolution checks run on: the examples, a few random valid ones, each also with
/// jp = 0 (every driving contact in mesh) and with more friction.
std::vector<Design> revolution_designs() {
  std::vector<Design> designs;
  for (const auto& name : example_file_names()) designs.push_back(example_design(name));
  for (std::uint64_t seed = 1; seed <= 4; ++seed) designs.push_back(testing::random_valid_design(seed));
  designs.push_back(pitch_crossing_design());
  const std::size_t base = designs.size();
  for (std::size_t i = 0; i < base; ++i) {
    Design zero_gap = designs[i];
    zero_gap.name += ", jp = 0";
    zero_gap.geometry.profile_clearance_m = 0;
    designs.push_back(zero_gap);
    Design rough = designs[i];
    rough.name += ", mu = 0.2";
    rough.contact.friction_coefficient = 0.2;
    designs.push_back(rough);
  }
  return designs;
}

TEST(ContactForces, OuterRotorIsInEquilibriumAndFrictionPowerBalancesAtEveryAngle) {
  for (const Design& d : revolution_designs()) {
    const Analysis a = analysed(d);
    const RotorPair& rotors = a.rotors();
    const ContactResult& r = a.contact();
    const int Z = d.geometry.tooth_count;
    const auto z = static_cast<std::size_t>(Z);
    const double R2 = d.geometry.lobe_centre_radius_m;
    const double omega = d.operating.speed_rad_s, omega_ext = omega * (Z - 1.0) / Z;
    const MechanicalResult& m = a.mechanical();
    const double drag = m.viscous.refined_torque_outer_faces_Nm + m.viscous.refined_torque_outer_diameter_Nm;
    double largest = drag;
    for (double t : m.outer_pressure_torque_Nm_per_angle) largest = std::max(largest, std::abs(t + drag));
    ASSERT_EQ(r.angles.size(), m.outer_pressure_torque_Nm_per_angle.size());
    for (std::size_t j = 0; j < r.angles.size(); ++j) {
      const double phi = r.angles[j].shaft_angle_rad;
      const MeshState state = rotors.mesh_state(phi);
      double moment_outer = 0, moment_inner = 0, friction_power = 0;
      for (std::size_t k = 0; k < z; ++k) {
        const double normal = r.lobe_normal_force_N[j * z + k], friction = r.lobe_friction_force_N[j * z + k];
        EXPECT_GE(normal, 0.0);
        // The force's directions from the rotors' own geometry: to the lobe centre, and across.
        const Vec2 q = state.contact_points[k];
        const Vec2 centre = rotors.outer_to_fixed(polar(R2, 2 * pi * static_cast<double>(k) / Z), phi);
        const Vec2 u = (1 / norm(centre - q)) * (centre - q);
        const Vec2 force = normal * u + friction * perpendicular(u);  // on the outer rotor
        moment_outer += cross(q - rotors.outer_centre(), force);
        moment_inner += cross(q, -1.0 * force);
        const Vec2 sliding = omega_ext * perpendicular(q - rotors.outer_centre()) - omega * perpendicular(q);
        EXPECT_LE(dot(friction * perpendicular(u), sliding), 1e-12 * (normal + 1)) << "friction opposes the sliding";
        friction_power -= dot(friction * perpendicular(u), sliding);
        if (normal == 0) {
          EXPECT_EQ(friction, 0.0);
        }
      }
      const double load = m.outer_pressure_torque_Nm_per_angle[j] + drag;
      EXPECT_NEAR(moment_outer, load, 1e-12 * largest) << d.name << " at " << phi / units::degree << " deg";
      EXPECT_NEAR(r.angles[j].load_torque_Nm, load, 1e-12 * largest);
      // What the inner rotor gives minus what the outer receives is the friction's heat.
      EXPECT_NEAR(-omega * moment_inner - omega_ext * moment_outer, friction_power, 1e-9 * omega * largest) << d.name;
      EXPECT_NEAR(r.angles[j].friction_power_W, friction_power, 1e-9 * omega * largest + 1e-12);
    }
  }
}

TEST(ContactForces, WithoutFrictionThePowerBalanceIsTheHeadlineOne) {
  for (const auto& name : example_file_names()) {
    Design d = example_design(name);
    d.contact.friction_coefficient = 0;
    const Analysis a = analysed(d);
    EXPECT_EQ(a.contact().summary.mean_friction_power_W, 0.0);
    EXPECT_NEAR(a.contact().summary.total_efficiency_with_friction, a.mechanical().total_efficiency, 1e-9) << name;
    d.contact.friction_coefficient = 0.1;
    const Analysis rough = analysed(d);
    EXPECT_GT(rough.contact().summary.mean_friction_power_W, 0.0);
    EXPECT_LT(rough.contact().summary.total_efficiency_with_friction, rough.mechanical().total_efficiency);
    EXPECT_EQ(rough.mechanical().total_efficiency, a.mechanical().total_efficiency) << "the headline does not change";
  }
}

// ---------------------------------------------------------------------------------------------------
// Single contact and load sharing

TEST(LoadSharing, IsTheSingleContactExactlyWhereOnlyOneGapCloses) {
  for (const auto& name : example_file_names()) {
    Design d = example_design(name);
    const ContactResult shared = analysed(d).contact();
    d.contact.load_model = ContactLoadModel::single_contact;
    const ContactResult single = analysed(d).contact();
    std::size_t alone = 0;
    for (std::size_t j = 0; j < shared.angles.size(); ++j) {
      EXPECT_EQ(single.angles[j].contacts_loaded, 1);
      if (shared.angles[j].contacts_loaded != 1) continue;
      ++alone;
      EXPECT_EQ(shared.angles[j].normal_force_N, single.angles[j].normal_force_N);
      EXPECT_EQ(shared.angles[j].loaded_lobe, single.angles[j].loaded_lobe);
      EXPECT_EQ(shared.angles[j].single_contact_force_N, single.angles[j].normal_force_N);
    }
    EXPECT_GT(alone, shared.angles.size() * 9 / 10) << name << ": with jp of tens of um one gap closes at almost every angle";
  }
}

/// The single contact's lobe: the one whose gap closes first, the largest side·h_k.
std::size_t first_closing_lobe(const ContactGeometry& tables, std::size_t j, std::size_t z, int side) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < z; ++k) {
    if (side * tables.lobe(j, k, z).normal_arm_m > side * tables.lobe(j, best, z).normal_arm_m) best = k;
  }
  return best;
}

// Statically indeterminate: the loaded contacts share one lag δ of the outer rotor, each closing its
// gap by δ·x_k and pressed by the approach w_k = δ·x_k − jp of its Hertz compliance; a contact left out
// has δ·x_k ≤ jp. Checked from the reported forces with the public compliance, not with the solver.
TEST(LoadSharing, TheLoadedContactsShareOneLagAndTheOpenGapsStayOpen) {
  for (double jp_um : {0.0, 0.5, 2.0}) {
    Design d = example_design("aerospace-fuel-pump.json");
    d.geometry.profile_clearance_m = jp_um * units::um;
    const Analysis a = analysed(d);
    const ContactResult& r = a.contact();
    const ContactGeometry& tables = a.contact_geometry();
    const auto z = static_cast<std::size_t>(d.geometry.tooth_count);
    const double modulus = r.summary.contact_modulus_Pa, H = d.geometry.width_m, S = d.geometry.lobe_radius_m;
    const double jp = d.geometry.profile_clearance_m;
    std::size_t shared_angles = 0;
    for (std::size_t j = 0; j < r.angles.size(); ++j) {
      const int side = r.angles[j].side;
      double lag = -1;
      for (std::size_t k = 0; k < z; ++k) {
        const double f = r.lobe_normal_force_N[j * z + k];
        if (f <= 0) continue;
        const LobeContact& c = tables.lobe(j, k, z);
        const double closing = side * c.normal_arm_m;
        ASSERT_GT(closing, 0) << "only gaps on the loaded side close";
        const double this_lag = (line_contact_approach_m(f, H, c.equivalent_radius_m, modulus, S) + jp) / closing;
        if (lag < 0) lag = this_lag;
        EXPECT_NEAR(this_lag, lag, 1e-8 * lag) << "jp = " << jp_um << " um at angle " << j;
      }
      if (r.angles[j].contacts_loaded >= 2) ++shared_angles;
      for (std::size_t k = 0; k < z; ++k) {
        if (r.lobe_normal_force_N[j * z + k] > 0) continue;
        EXPECT_LE(lag * side * tables.lobe(j, k, z).normal_arm_m - jp, 1e-9 * (jp + lag * S)) << "an open gap stays open";
      }
      // Sharing can only relieve the contact that closed first (its peak pressure with it; another
      // contact, nearer a convex tip, may still reach a higher one with less force).
      const std::size_t first = first_closing_lobe(tables, j, z, side);
      EXPECT_LE(r.lobe_normal_force_N[j * z + first], r.angles[j].single_contact_force_N * (1 + 1e-12));
    }
    if (jp_um == 0) {
      EXPECT_EQ(shared_angles, r.angles.size()) << "with no gap every driving contact touches";
    }
    EXPECT_EQ(r.summary.shared_fraction, static_cast<double>(shared_angles) / static_cast<double>(r.angles.size()));
    EXPECT_GT(shared_angles, 0U) << "jp = " << jp_um;
  }
}

// ---------------------------------------------------------------------------------------------------
// Symmetry

// A design with symmetric ports (here the example's minimal lands) is its own mirror image in the line
// of centres with the sense of rotation and the two ports exchanged. What holds for the same pump:
//  - exactly, for the geometry: the lobe positions at −φ are those at φ mirrored (h_k → −h_k; R',
//    |v_s| equal), and everything repeats every 2π/(Z−1) with the lobes renumbered;
//  - where every chamber at φ and at −φ is open to a port: the outlet-side chambers at −φ are the
//    mirrors of the inlet-side ones at φ, so the outer rotor's pressure torque is even, M(−φ) = M(φ),
//    and the inner rotor's pressure force mirrors as (F_x, F_y) → (−F_x, F_y). A sealed chamber keeps
//    the pressure of the port it last left, which is not mirror-symmetric (a chamber just past its
//    smallest volume still holds the outlet's pressure), so at those angles the relations do not hold;
//  - the contact force is NOT even: the driving contact at −φ is the mirror of the lobe that would
//    close on the back flank at φ, so F(−φ) = M(φ)/(−min_k h_k(φ)) while F(φ) = M(φ)/max_k h_k(φ)
//    (without friction).
TEST(Symmetry, MirroredAnglesAndThePeriodOfASymmetricDesign) {
  Design d = example_design("aerospace-fuel-pump.json");
  d.contact.friction_coefficient = 0;
  d.contact.load_model = ContactLoadModel::single_contact;
  const Analysis a = analysed(d);
  const ContactResult& r = a.contact();
  const ContactGeometry& tables = a.contact_geometry();
  const PortTable& ports = a.port_table();
  const std::size_t n = r.angles.size();
  const int Z = d.geometry.tooth_count;
  const auto z = static_cast<std::size_t>(Z);
  const double R2 = d.geometry.lobe_centre_radius_m;
  double scale = 0, force_scale = 0;
  for (const ContactAngle& c : r.angles) {
    scale = std::max(scale, std::abs(c.load_torque_Nm));
    force_scale = std::max(force_scale, norm(c.inner_pressure_force_N));
  }
  auto all_open = [&](std::size_t j) {
    for (int k = 0; k < Z; ++k) {
      if (ports.connection[ports.index(j, k)] == PortSide::none) return false;
    }
    return true;
  };
  ASSERT_EQ(n % (z - 1), 0U);
  const std::size_t period = n / (z - 1);
  std::size_t mirrored_angles = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t mirror = (n - j) % n;  // −φ_j
    const ContactAngle &here = r.angles[j], &there = r.angles[mirror];
    // The geometry, mirrored.
    std::vector<double> arms_here, arms_there, radii_here, radii_there;
    for (std::size_t k = 0; k < z; ++k) {
      arms_here.push_back(-tables.lobe(j, k, z).normal_arm_m);
      arms_there.push_back(tables.lobe(mirror, k, z).normal_arm_m);
      radii_here.push_back(tables.lobe(j, k, z).equivalent_radius_m);
      radii_there.push_back(tables.lobe(mirror, k, z).equivalent_radius_m);
    }
    for (auto* v : {&arms_here, &arms_there, &radii_here, &radii_there}) std::sort(v->begin(), v->end());
    for (std::size_t k = 0; k < z; ++k) {
      EXPECT_NEAR(arms_there[k], arms_here[k], 1e-12 * R2);
      EXPECT_NEAR(radii_there[k], radii_here[k], 1e-12 * R2);
    }
    // The period 2π/(Z−1).
    const ContactAngle& later = r.angles[(j + period) % n];
    EXPECT_NEAR(later.load_torque_Nm, here.load_torque_Nm, 1e-12 * scale) << j;
    EXPECT_LT(norm(later.inner_pressure_force_N - here.inner_pressure_force_N), 1e-12 * force_scale) << j;
    EXPECT_NEAR(later.normal_force_N, here.normal_force_N, 1e-12 * here.normal_force_N) << j;
    EXPECT_NEAR(later.peak_pressure_Pa, here.peak_pressure_Pa, 1e-12 * here.peak_pressure_Pa) << j;
    // Pressure-dependent mirror relations where no chamber is sealed.
    ASSERT_GT(here.load_torque_Nm, 0);
    EXPECT_NEAR(here.normal_force_N, here.load_torque_Nm / -arms_here.front(), 1e-12 * here.normal_force_N) << j;
    if (!all_open(j) || !all_open(mirror)) continue;
    ++mirrored_angles;
    EXPECT_NEAR(there.load_torque_Nm, here.load_torque_Nm, 1e-9 * scale) << j;
    EXPECT_NEAR(there.inner_pressure_force_N.x, -here.inner_pressure_force_N.x, 1e-9 * force_scale) << j;
    EXPECT_NEAR(there.inner_pressure_force_N.y, here.inner_pressure_force_N.y, 1e-9 * force_scale) << j;
    // The driving contact at −φ is the mirror of the back-flank lobe at φ, whose arm is −min_k h_k(φ).
    EXPECT_NEAR(there.normal_force_N, here.load_torque_Nm / arms_here.back(), 1e-9 * there.normal_force_N) << j;
  }
  EXPECT_GT(mirrored_angles, n / 2) << "most angles have every chamber open to a port";
}

// ---------------------------------------------------------------------------------------------------
// Bearing loads

TEST(BearingLoads, PressureForceIsTheTorqueTablesAndTheShaftCarriesItLessTheContactForce) {
  for (const auto& name : example_file_names()) {
    const Analysis a = analysed(example_design(name));
    const ContactResult& r = a.contact();
    for (std::size_t j = 0; j < r.angles.size(); j += 23) {
      const ContactAngle& c = r.angles[j];
      const TorqueTable table = torque_table(a, c.shaft_angle_rad);
      const double scale = norm(table.inner_force_N);
      EXPECT_LT(norm(c.inner_pressure_force_N - table.inner_force_N), 1e-9 * scale) << name << " at " << j;
      EXPECT_LT(norm(table.outer_force_N + table.inner_force_N), 1e-9 * scale) << "equal and opposite on the two rotors";
      EXPECT_LT(norm(c.shaft_load_N - (c.inner_pressure_force_N - c.contact_force_N)), 1e-12 * scale);
    }
    EXPECT_GT(r.summary.max_shaft_load_N, 0.0);
    EXPECT_LE(r.summary.mean_shaft_load_N, r.summary.max_shaft_load_N);
  }
}

// ---------------------------------------------------------------------------------------------------
// Torque reversal

TEST(TorqueReversal, AnglesWhereTheLoadChangesSignAndTheMargin) {
  // The examples run on their driving flanks throughout: no reversal, margin between 0 and 1.
  for (const auto& name : example_file_names()) {
    const Analysis example = analysed(example_design(name));
    const ContactSummary& s = example.contact().summary;
    EXPECT_EQ(s.reversals, 0) << name;
    EXPECT_GT(s.reversal_margin, 0) << name;
    EXPECT_LE(s.reversal_margin, 1) << name;
  }
  // With the film drag gone (thin oil, wide faces) and the outlet's pressure torque on the outer rotor
  // swinging through zero, the contact force changes side: found where M changes sign.
  Design d = example_design("aerospace-fuel-pump.json");
  d.operating.viscosity_Pa_s = 1e-6;
  d.geometry.outer_diameter_clearance_m = 0;
  const Analysis a = analysed(d);
  const ContactResult& r = a.contact();
  int sign_changes = 0;
  for (std::size_t j = 0; j < r.angles.size(); ++j) {
    const std::size_t next = (j + 1) % r.angles.size();
    if ((r.angles[j].load_torque_Nm >= 0) != (r.angles[next].load_torque_Nm >= 0)) ++sign_changes;
    EXPECT_EQ(r.angles[j].side, r.angles[j].load_torque_Nm > 0 ? 1 : -1);
  }
  EXPECT_EQ(r.summary.reversals, sign_changes);
  ASSERT_GT(sign_changes, 0) << "the example's pressure torque on the outer rotor dips below zero between its peaks";
  EXPECT_EQ(sign_changes % 2, 0) << "a periodic torque crosses zero an even number of times";
  EXPECT_LT(r.summary.reversal_margin, 0);
  ASSERT_EQ(r.summary.reversal_shaft_angles_rad.size(), static_cast<std::size_t>(sign_changes));
  for (double angle : r.summary.reversal_shaft_angles_rad) {
    // Between two table angles of opposite sign, where the linear interpolant of M vanishes.
    const double step = 2 * pi / static_cast<double>(r.angles.size());
    const auto j = static_cast<std::size_t>(std::floor(angle / step)) % r.angles.size();
    const double m0 = r.angles[j].load_torque_Nm, m1 = r.angles[(j + 1) % r.angles.size()].load_torque_Nm;
    EXPECT_LE(m0 * m1, 0) << angle;
    EXPECT_NEAR(m0 + (m1 - m0) * (angle / step - std::floor(angle / step)), 0, 1e-9 * (std::abs(m0) + std::abs(m1)));
  }
  // Where M < 0 the back flanks carry it: the loaded lobe's arm is negative.
  for (std::size_t j = 0; j < r.angles.size(); ++j) {
    if (r.angles[j].side >= 0) continue;
    const auto z = static_cast<std::size_t>(d.geometry.tooth_count);
    EXPECT_LT(a.contact_geometry().lobe(j, static_cast<std::size_t>(r.angles[j].loaded_lobe), z).normal_arm_m, 0);
  }
}

// ---------------------------------------------------------------------------------------------------
// The literature's trend

// "The wear rate can be reduced by decreasing the curvature (or increasing the radius of curvature) of
// the lobes" (Beard, Yannitell & Pennock 1992; docs/references.md). At equal displacement (the width
// solved for it) a larger lobe radius S lowers the peak Hertz pressure while S is well inside the
// undercut limit ρ_min: there S bounds the equivalent radius R' = S·(1 − S/ρ_C). Near the limit the
// inner flank's own radius of curvature, ρ_C − S, shrinks to zero at its tips and the trend turns
// (docs/contact-mechanics.md §Lobe radius): the relevant radius is the generated lobe's, as Beard et al. say.
double peak_at_equal_displacement(const Design& base, double S_mm, double target_m3) {
  Design d = base;
  const RotorGeometry& g = base.geometry;
  d.geometry.lobe_radius_m = S_mm * units::mm;
  // G in the middle of its range R2 + 2e − S … R2 + S, which moves with S.
  d.geometry.root_radius_m = g.lobe_centre_radius_m + g.eccentricity_m;
  d.geometry.width_m *= target_m3 / closed_form_displacement_m3(d.geometry);  // D ∝ H
  EXPECT_TRUE(validate(d).empty()) << S_mm << ": " << format_diagnostics(validate(d));
  const Analysis a = analysed(d);
  EXPECT_NEAR(a.geometry().summary.displacement_m3_per_rev, target_m3, 1e-9 * target_m3);
  return a.contact().summary.max_peak_pressure_Pa;
}

TEST(Trend, LargerLobeRadiusAtEqualDisplacementLowersThePeakHertzPressureInsideTheUndercutLimit) {
  Design base = example_design("aerospace-fuel-pump.json");
  const double target = closed_form_displacement_m3(base.geometry);
  base.geometry.eccentricity_m = 0.6 * units::mm;  // ρ_min = 6.5 mm: room for S
  double previous = std::numeric_limits<double>::infinity();
  for (double S_mm : {1.0, 1.5, 2.0, 2.5, 3.0, 3.5}) {  // S/ρ_min up to 0.54
    const double peak = peak_at_equal_displacement(base, S_mm, target);
    EXPECT_LT(peak, previous) << "S = " << S_mm << " mm";
    previous = peak;
  }
  // The example's own eccentricity (ρ_min = 4.84 mm): from S/ρ_min ≈ 0.6 on, the flank's tips take over.
  base.geometry.eccentricity_m = example_design("aerospace-fuel-pump.json").geometry.eccentricity_m;
  previous = 0;
  for (double S_mm : {3.0, 3.5, 4.0, 4.5}) {
    const double peak = peak_at_equal_displacement(base, S_mm, target);
    EXPECT_GT(peak, previous) << "S = " << S_mm << " mm";
    previous = peak;
  }
}

// ---------------------------------------------------------------------------------------------------
// Every valid design: finite, consistent results

void expect_finite(const ContactResult& r, const std::string& what) {
  const ContactSummary& s = r.summary;
  for (double v : {s.contact_modulus_Pa, s.max_peak_pressure_Pa, s.mean_peak_pressure_Pa, s.max_normal_force_N, s.max_half_width_m,
                   s.max_half_width_over_radius, s.min_equivalent_radius_m, s.max_sliding_velocity_m_s, s.max_specific_sliding_outer,
                   s.max_wear_indicator_Pa_m_s, s.mean_friction_power_W, s.total_efficiency_with_friction, s.reversal_margin,
                   s.max_shaft_load_N, s.mean_shaft_load_direction_rad}) {
    EXPECT_TRUE(std::isfinite(v)) << what;
  }
  for (const ContactAngle& a : r.angles) {
    for (double v : {a.load_torque_Nm, a.normal_force_N, a.peak_pressure_Pa, a.half_width_m, a.equivalent_radius_m,
                     a.sliding_velocity_m_s, a.specific_sliding_inner, a.specific_sliding_outer, a.wear_indicator_Pa_m_s,
                     a.friction_power_W, a.shaft_load_N.x, a.shaft_load_N.y}) {
      EXPECT_TRUE(std::isfinite(v)) << what;
    }
    EXPECT_GE(a.peak_pressure_Pa, 0) << what;
    EXPECT_LE(std::abs(a.specific_sliding_outer), max_specific_sliding) << what;
  }
  EXPECT_GE(s.max_contacts_loaded, 1) << what;
}

TEST(ContactResults, AreFiniteForEveryTestDesignMaterialAndModel) {
  std::vector<Design> designs = testing::all_test_designs();
  for (std::uint64_t seed = 1; seed <= 30; ++seed) designs.push_back(testing::random_valid_design(seed));
  int index = 0;
  for (Design d : designs) {
    const auto material = static_cast<RotorMaterial>(index % 5);
    d.contact.inner_material = material;
    d.contact.outer_material = static_cast<RotorMaterial>((index + 2) % 5);
    d.contact.load_model = index % 2 == 0 ? ContactLoadModel::load_sharing : ContactLoadModel::single_contact;
    d.contact.friction_coefficient = 0.3 * (index % 3) / 2;
    if (index % 4 == 0) d.geometry.profile_clearance_m = 0;
    ++index;
    auto a = analyze(d);
    ASSERT_TRUE(a.ok()) << d.name << ": " << format_diagnostics(a.diagnostics());
    expect_finite(a->contact(), d.name);
  }
}

// ---------------------------------------------------------------------------------------------------
// Settings, their rules and the design file

TEST(ContactSettings, InvalidValuesNameTheRuleAndTheValues) {
  auto messages = [](const ContactSettings& s) {
    std::string text;
    for (const Diagnostic& d : validate_contact(s)) {
      EXPECT_EQ(d.rule, rule::contact_settings);
      text += d.message + "\n";
    }
    return text;
  };
  EXPECT_EQ(messages(ContactSettings{}), "");
  ContactSettings s;
  s.friction_coefficient = -0.1;
  EXPECT_NE(messages(s).find("friction coefficient mu = -0.1"), std::string::npos);
  s = ContactSettings{};
  s.inner_material = RotorMaterial::custom;
  s.inner_youngs_modulus_Pa = -2e9;
  s.inner_poisson_ratio = 0.5;
  const std::string custom = messages(s);
  EXPECT_NE(custom.find("inner rotor: custom Young's modulus E = -2000 MPa must be positive"), std::string::npos) << custom;
  EXPECT_NE(custom.find("inner rotor: custom Poisson's ratio nu = 0.5 must lie strictly between -1 and 0.5"), std::string::npos);
  s.inner_youngs_modulus_Pa = 200e9;
  s.inner_poisson_ratio = -1;
  EXPECT_NE(messages(s).find("nu = -1 must lie"), std::string::npos);
  s.inner_poisson_ratio = 0;  // a custom ν = 0 is a material (cork), valid
  EXPECT_EQ(messages(s), "");
  s = ContactSettings{};
  s.outer_youngs_modulus_Pa = 70e9;
  EXPECT_NE(messages(s).find("outer rotor: E = 70000 MPa and nu = 0 are given, but the material \"steel\""), std::string::npos);
  // The design's validation reports the rule with the others; nothing is analysed.
  Design d = example_design("automotive-lube-pump.json");
  d.contact.friction_coefficient = 2;
  const auto analysis = analyze(d);
  ASSERT_FALSE(analysis.ok());
  EXPECT_EQ(analysis.diagnostics().front().rule, rule::contact_settings);
}

/// The automotive example's file with a "contact" section (its text given without the trailing comma)
/// inserted after the leakage section.
std::string example_text_with_contact(const std::string& contact_section) {
  std::string text = design_to_json(example_design("automotive-lube-pump.json"));
  const auto leakage = text.find("  \"leakage\"");
  const auto after = text.find("\n  }", leakage) + 4;
  if (leakage == std::string::npos || after < 4) throw std::logic_error("test setup: no leakage section");
  return text.substr(0, after) + ",\n" + contact_section + text.substr(after);
}

TEST(ContactSettings, TheDesignFileReadsWritesAndRefuses) {
  // Defaults are not written: the examples stay as they are.
  EXPECT_EQ(design_to_json(example_design("aerospace-fuel-pump.json")).find("\"contact\""), std::string::npos);
  // A custom material round-trips exactly, its numbers as typed.
  const std::string custom = example_text_with_contact(
      "  \"contact\": {\n    \"inner_material\": \"custom\",\n    \"inner_youngs_modulus_MPa\": 195000.5,\n"
      "    \"inner_poisson_ratio\": 0.29,\n    \"outer_material\": \"sintered_steel\",\n    \"friction_coefficient\": 0.08,\n"
      "    \"load_model\": \"single_contact\"\n  }");
  const auto read = parse_design_json(custom);
  ASSERT_TRUE(read.ok()) << format_diagnostics(read.diagnostics());
  EXPECT_EQ(read->contact.inner_material, RotorMaterial::custom);
  EXPECT_EQ(read->contact.inner_youngs_modulus_Pa, 195000.5 * 1e6);
  EXPECT_EQ(read->contact.inner_poisson_ratio, 0.29);
  EXPECT_EQ(read->contact.outer_material, RotorMaterial::sintered_steel);
  EXPECT_EQ(read->contact.friction_coefficient, 0.08);
  EXPECT_EQ(read->contact.load_model, ContactLoadModel::single_contact);
  EXPECT_TRUE(validate(*read).empty());
  const std::string written = design_to_json(*read);
  EXPECT_NE(written.find("\"inner_youngs_modulus_MPa\": 195000.5"), std::string::npos) << written;
  EXPECT_EQ(design_to_json(parse_design_json(written).value()), written);
  EXPECT_TRUE(parse_design_json(written)->contact == read->contact);
  // An unknown material names the choices; a custom one without E is a missing key.
  const auto unknown = parse_design_json(example_text_with_contact("  \"contact\": {\n    \"outer_material\": \"brass\"\n  }"));
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.diagnostics().front().rule, "wrong_type");
  EXPECT_NE(unknown.diagnostics().front().message.find("'contact.outer_material' is \"brass\"; it must be \"steel\""), std::string::npos)
      << unknown.diagnostics().front().message;
  const auto missing = parse_design_json(example_text_with_contact("  \"contact\": {\n    \"inner_material\": \"custom\"\n  }"));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(format_diagnostics(missing.diagnostics()).find("missing key 'contact.inner_youngs_modulus_MPa'"), std::string::npos);
  const auto typo = parse_design_json(example_text_with_contact("  \"contact\": {\n    \"friction\": 0.1\n  }"));
  ASSERT_FALSE(typo.ok());
  EXPECT_EQ(typo.diagnostics().front().rule, "unknown_key");
}

TEST(ContactSettings, StudiesSweepTheFrictionOnOneGeometryAndReportTheContactMetrics) {
  const Design d = example_design("aerospace-fuel-pump.json");
  bool shared = false;
  const auto evaluations = evaluate_variants(d, {"friction"}, {0.0, 0.05, 0.2, -1.0}, StudyOptions{}, &shared).value();
  EXPECT_TRUE(shared) << "friction does not change the geometry";
  const double power[3] = {evaluations[0].metric("friction_power"), evaluations[1].metric("friction_power"),
                           evaluations[2].metric("friction_power")};
  EXPECT_EQ(power[0], 0.0);
  EXPECT_LT(power[1], power[2]);
  EXPECT_EQ(evaluations[1].metric("max_hertz_pressure"), analysed(d).contact().summary.max_peak_pressure_Pa / units::MPa);
  ASSERT_FALSE(evaluations[3].valid());
  EXPECT_EQ(evaluations[3].rules.front(), rule::contact_settings);
  // A geometry variant is analysed in full; its contact metrics follow the lobe radius.
  const auto geometry = evaluate_variants(d, {"S"}, {3.5e-3, 4.5e-3}, StudyOptions{}).value();
  ASSERT_TRUE(geometry[0].valid() && geometry[1].valid());
  EXPECT_NE(geometry[0].metric("max_wrpf"), geometry[1].metric("max_wrpf"));
}

// The optimiser's peak-pressure bound: a constraint like the outer diameter's. Every feasible member
// of the final population meets it; the run file keeps it (a file without it reads as no bound).
TEST(ContactSettings, TheOptimiserBoundsThePeakHertzPressure) {
  const Design base = example_design("aerospace-fuel-pump.json");
  OptimizationSettings s = testing::small_optimization(16, 4);
  const OptimizationRun free = run_optimization(base, s).value();
  double lowest = std::numeric_limits<double>::infinity(), highest = 0;
  for (const Candidate& c : free.population) {
    if (!c.metrics.empty()) {
      const double p = c.metrics[study_metric_index("max_hertz_pressure")];
      lowest = std::min(lowest, p);
      highest = std::max(highest, p);
    }
  }
  ASSERT_LT(lowest, highest);
  s.max_hertz_pressure_Pa = 0.5 * (lowest + highest) * units::MPa;
  const OptimizationRun bounded = run_optimization(base, s).value();
  std::size_t feasible = 0;
  for (const Candidate& c : bounded.population) {
    if (c.metrics.empty()) continue;
    const double p = c.metrics[study_metric_index("max_hertz_pressure")] * units::MPa;
    if (c.feasible()) {
      ++feasible;
      EXPECT_LE(p, s.max_hertz_pressure_Pa);
    } else if (c.feasibility == Feasibility::too_large && p > s.max_hertz_pressure_Pa) {
      EXPECT_GE(c.violation_amount, p / s.max_hertz_pressure_Pa - 1 - 1e-12);
    }
  }
  EXPECT_GT(feasible, 0U);
  const std::string file = optimization_run_to_json(bounded);
  EXPECT_EQ(optimization_run_from_json(file).value().settings.max_hertz_pressure_Pa, s.max_hertz_pressure_Pa);
  s.max_hertz_pressure_Pa = -1;
  const auto refused = run_optimization(base, s);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(format_diagnostics(refused.diagnostics()).find("largest Hertz pressure -1e-06 MPa must be positive"), std::string::npos)
      << format_diagnostics(refused.diagnostics());
}

}  // namespace
}  // namespace gerotor
