// Revolution analysis: the ideal-porting flow averages D·n, its extremes agree with dense sampling,
// the sampled-extreme estimate converges at second order, and the golden summaries stay put.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <nlohmann/json.hpp>

#include "gerotor/random.hpp"
#include "gerotor/design_io.hpp"
#include "gerotor/geometric_analysis.hpp"
#include "gerotor/analyze.hpp"
#include "gerotor/process.hpp"
#include "gerotor/results_io.hpp"
#include "test_designs.hpp"

namespace gerotor {
namespace {

constexpr double pi = std::numbers::pi;

TEST(Flow, MeanIdealFlowEqualsDisplacementTimesSpeed) {
  for (const auto& d : testing::all_test_designs()) {
    const auto analysis = analyze_geometry(d).value();
    double mean = 0;
    for (double q : analysis.revolution.ideal_flow_m3_s) mean += q;
    mean /= static_cast<double>(analysis.revolution.ideal_flow_m3_s.size());
    // Trapezoidal mean of a periodic function with kinks at the port switches: O(Δφ²) error.
    EXPECT_NEAR(mean / analysis.summary.mean_theoretical_flow_m3_s, 1.0, 2e-4) << testing::label(d);
  }
}

TEST(Flow, MeanOverOnePeriodConvergesToDisplacementTimesSpeed) {
  const Design d = testing::example_design("aerospace-fuel-pump.json");
  const auto rotors = RotorPair::build(d).value();
  const double expected = analyze_geometry(rotors, d.operating).summary.mean_theoretical_flow_m3_s;
  const double period = 2 * pi / (d.geometry.tooth_count - 1);
  double previous_error = 0;
  for (int n : {64, 256, 1024, 4096}) {
    double sum = 0;
    for (int i = 0; i < n; ++i) sum += ideal_theoretical_flow_m3_s(rotors, d.operating.speed_rad_s, period * (i + 0.5) / n);
    const double error = std::abs(sum / n / expected - 1);
    if (previous_error > 1e-12) {
      EXPECT_LT(error, previous_error / 8) << n;  // second order: 16× per 4×
    }
    previous_error = error;
  }
  EXPECT_LT(previous_error, 1e-6);
}

TEST(Flow, RippleExtremesAgreeWithDenseSampling) {
  for (const auto& name : testing::example_file_names()) {
    const Design d = testing::example_design(name);
    const auto rotors = RotorPair::build(d).value();
    const auto summary = analyze_geometry(rotors, d.operating).summary;
    double q_max = 0, q_min = 1e300;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const double q = ideal_theoretical_flow_m3_s(rotors, d.operating.speed_rad_s, summary.flow_period_rad * i / n);
      q_max = std::max(q_max, q);
      q_min = std::min(q_min, q);
    }
    EXPECT_NEAR(summary.ideal_flow_max_m3_s / q_max, 1.0, 1e-7) << name;
    EXPECT_NEAR(summary.ideal_flow_min_m3_s / q_min, 1.0, 1e-5) << name;
    EXPECT_GE(summary.ideal_flow_max_m3_s, q_max * (1 - 1e-12));
    EXPECT_LE(summary.ideal_flow_min_m3_s, q_min * (1 + 1e-12));
    EXPECT_NEAR(summary.flow_irregularity, (summary.ideal_flow_max_m3_s - summary.ideal_flow_min_m3_s) / summary.mean_theoretical_flow_m3_s, 1e-15);
  }
}

TEST(Flow, FlowPatternRepeatsEveryInnerToothPitch) {
  const Design d = testing::example_design("automotive-lube-pump.json");
  const auto rotors = RotorPair::build(d).value();
  const double period = 2 * pi / (d.geometry.tooth_count - 1);
  for (double phi : {0.1, 0.5, 1.3}) {
    EXPECT_NEAR(ideal_theoretical_flow_m3_s(rotors, d.operating.speed_rad_s, phi),
                ideal_theoretical_flow_m3_s(rotors, d.operating.speed_rad_s, phi + period), 1e-15);
  }
}

TEST(Convergence, SampledExtremesConvergeAtSecondOrderWhileRefinedOnesAreExact) {
  // A largest volume read off samples at step Δφ misses the true one by O(Δφ²): sample chamber 0 on a
  // grid whose nearest point lies 0.3·Δφ from the refined maximum (the table's own grid hits the
  // extremes by symmetry: they fall on multiples of 22.5° for Z = 9). The analysis refines the
  // extremes by root finding on the rate formula and is exact at every step.
  Design d = testing::example_design("aerospace-fuel-pump.json");
  const auto rotors = RotorPair::build(d).value();
  const auto maximum = analyze_geometry(rotors, d.operating).summary.maximum;
  const double refined = maximum.volume_m3 / d.geometry.width_m;
  std::vector<double> errors;
  for (double step_deg : {8.0, 4.0, 2.0, 1.0, 0.5}) {
    const double step = step_deg * units::degree;
    double sampled = 0;
    for (int i = -3; i <= 3; ++i) {
      sampled = std::max(sampled, rotors.chamber_area(maximum.chamber, maximum.shaft_angle_rad + (i + 0.3) * step));
    }
    errors.push_back((refined - sampled) / refined);
    EXPECT_GE(errors.back(), -1e-14) << "a sample above the refined maximum";
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    EXPECT_NEAR(order, 2.0, 0.1) << "refinement " << i << ": " << errors[i - 1] << " -> " << errors[i];
  }
  for (double step_deg : {8.0, 2.0, 0.5}) {
    d.resolution.angular_step_rad = step_deg * units::degree;
    EXPECT_NEAR(analyze_geometry(d).value().summary.displacement_m3_per_rev / closed_form_displacement_m3(d.geometry), 1.0, 1e-10);
  }
}

TEST(Convergence, ConjugateDeadVolumeConvergesWithEnvelopeResolution) {
  Design d = testing::example_design("conjugate-coolant-pump.json");
  std::vector<double> dead;
  for (int level = 0; level < 3; ++level) {
    d.resolution.envelope_samples_per_tooth = 64 << (2 * level);
    dead.push_back(analyze_geometry(d).value().summary.minimum.volume_m3);
  }
  const double change_coarse = std::abs(dead[1] - dead[0]);
  const double change_fine = std::abs(dead[2] - dead[1]);
  EXPECT_LT(change_fine, change_coarse / 4) << dead[0] << " " << dead[1] << " " << dead[2];
  // At the default resolution the dead volume is within 2e-5 of the chamber's volume swing of the
  // finest value (about 1 % of the conjugate's tiny dead volume; the displacement stays exact).
  d.resolution = Resolution{};
  const auto analysis = analyze_geometry(d).value();
  const double swing = analysis.summary.maximum.volume_m3 - analysis.summary.minimum.volume_m3;
  EXPECT_NEAR(analysis.summary.minimum.volume_m3, dead[2], 2e-5 * swing) << dead[0] << " " << dead[1] << " " << dead[2];
}

TEST(RandomDesigns, ValidOnesGiveFiniteConsistentResultsInvalidOnesNameARule) {
  // 3000 seeded random parameter sets across and beyond the valid region, through the whole pipeline
  // (geometry, ports, flows, leakages, torques). Valid: every summary figure finite, no negative
  // chamber, D equal to the closed form, leakages ≥ 0, 0 ≤ η ≤ 1 with η_total ≤ η_vol, the paper's
  // η_mec below ½, the mean shaft torque ΔP·D/(2π). Invalid: at least one named rule.
  // The project's own generator (the standard distributions differ between standard libraries).
  Random random(42);
  int valid = 0, invalid = 0;
  for (int i = 0; i < 3000; ++i) {
    Design d;
    RotorGeometry& g = d.geometry;
    g.tooth_count = 3 + static_cast<int>(random.uniform() * 12);
    g.lobe_centre_radius_m = (2 + 60 * random.uniform()) * units::mm;
    g.eccentricity_m = g.lobe_centre_radius_m / g.tooth_count * (0.05 + 1.0 * random.uniform());
    g.lobe_radius_m = g.lobe_centre_radius_m * (0.02 + 0.5 * random.uniform());
    if (random.uniform() < 0.1) {  // small lobes (S/R2 down to 0.002), whose cost once grew as G/S
      g.lobe_radius_m = g.lobe_centre_radius_m * (0.002 + 0.01 * random.uniform());
      g.eccentricity_m = g.lobe_radius_m * (0.2 + 0.7 * random.uniform());
    }
    g.outer_kind = random.uniform() < 0.2 ? OuterRotorKind::conjugate : OuterRotorKind::circular_arc;
    g.root_radius_m = g.lobe_centre_radius_m + g.eccentricity_m * (4 * random.uniform() - 1);
    g.width_m = g.lobe_centre_radius_m * random.uniform();
    g.bore_diameter_m = g.lobe_centre_radius_m * random.uniform();
    g.outer_diameter_m = g.lobe_centre_radius_m * (1.5 + 2 * random.uniform());
    g.profile_clearance_m = 60e-6 * random.uniform();
    g.axial_clearance_m = 60e-6 * random.uniform() - 2e-6;  // sometimes zero or negative
    g.outer_diameter_clearance_m = 100e-6 * random.uniform();
    d.operating.speed_rad_s = (100 + 20000 * random.uniform()) * units::rpm;
    d.operating.outlet_pressure_Pa = d.operating.inlet_pressure_Pa + 20e5 * (random.uniform() - 0.05);
    d.operating.viscosity_Pa_s = std::pow(10.0, -3.5 + 3 * random.uniform());
    d.leakage.model = random.uniform() < 0.5 ? LeakageModel::paper : LeakageModel::refined;
    d.ports.extra_land_rad = (random.uniform() < 0.3 ? 10 * random.uniform() : 0.0) * units::degree;
    d.resolution.angular_step_rad = 2 * units::degree;
    d.resolution.envelope_samples_per_tooth = 128;
    // Saved and read back, every design (valid or not) is the same design: the same file text.
    const std::string saved = design_to_json(d);
    const auto reread = parse_design_json(saved);
    ASSERT_TRUE(reread.ok()) << format_diagnostics(reread.diagnostics());
    ASSERT_EQ(design_to_json(*reread), saved) << "design " << i;
    const auto result = analyze(d);
    if (!result) {
      ++invalid;
      ASSERT_FALSE(result.diagnostics().empty());
      for (const auto& diagnostic : result.diagnostics()) {
        ASSERT_FALSE(diagnostic.rule.empty());
        ASSERT_FALSE(diagnostic.message.empty());
        // One line, no NaN or infinity shown for a value (a rule never judged on a meaningless number).
        ASSERT_EQ(diagnostic.message.find('\n'), std::string::npos) << diagnostic.message;
        ASSERT_EQ(diagnostic.message.find("nan"), std::string::npos) << diagnostic.rule << ": " << diagnostic.message;
        ASSERT_EQ(diagnostic.message.find("inf "), std::string::npos) << diagnostic.rule << ": " << diagnostic.message;
      }
      continue;
    }
    ++valid;
    const auto json = nlohmann::json::parse(analysis_to_json(*result));
    for (const auto& [key, value] : json["summary"].items()) ASSERT_TRUE(std::isfinite(value.get<double>())) << key << " design " << i;
    for (const auto& row : json["revolution"]["chamber_volume_mm3"]) {
      for (const auto& v : row) ASSERT_GE(v.get<double>(), -1e-9 * result->geometry().summary.maximum.volume_m3 / units::mm3);
    }
    const auto& summary = result->geometry().summary;
    ASSERT_NEAR(summary.displacement_m3_per_rev / summary.displacement_closed_form_m3_per_rev, 1.0, 1e-9);
    const auto& v = result->volumetric();
    for (const auto* b : {&v.paper, &v.refined}) {
      ASSERT_GE(b->inter_profile_m3_s, 0.0);
      ASSERT_GE(b->inter_face_m3_s, 0.0);
      ASSERT_LE(b->volumetric_efficiency, 1.0 + 1e-12);
    }
    const auto& m = result->mechanical();
    ASSERT_GE(m.hydromechanical_efficiency_refined_viscous, 0.0);
    ASSERT_LE(m.hydromechanical_efficiency_refined_viscous, 1.0);
    ASSERT_LT(m.paper_mechanical_efficiency, 0.5 + 1e-12);
    ASSERT_LE(m.total_efficiency, std::max(0.0, v.headline_breakdown().volumetric_efficiency) + 1e-12);
    ASSERT_NEAR(m.mean_shaft_pressure_torque_Nm, m.ideal_shaft_pressure_torque_Nm,
                0.05 * std::abs(m.ideal_shaft_pressure_torque_Nm) + 1e-12)
        << "design " << i;
  }
  EXPECT_GT(valid, 300);
  EXPECT_GT(invalid, 300);
}

TEST(Process, KeepingFreedMemoryTakesEffectOnGlibc) {
  // It once compiled to nothing: its source tested __GLIBC__ before any C library header defined it.
  // (Under AddressSanitizer malloc is the sanitizer's, which refuses glibc's settings: false.)
#if defined(__SANITIZE_ADDRESS__)
  EXPECT_FALSE(keep_freed_memory_for_reuse()) << "the sanitizer's allocator takes no mallopt settings";
#elif defined(__GLIBC__)
  ASSERT_TRUE(keep_freed_memory_for_reuse());
  // A 1 MB table now comes from the heap, not from a fresh mapping (glibc's default: above 128 kB).
  const auto mapped_before = mallinfo2().hblks;
  std::vector<char> table(1 << 20, 1);
  EXPECT_EQ(mallinfo2().hblks, mapped_before);
  EXPECT_EQ(table[12345], 1);
#else
  GTEST_SKIP() << "the setting is glibc's";
#endif
}

TEST(RevolutionTable, EveryCellFromChamberZerosCycleEqualsItsOwnEvaluation) {
  // The table fills chamber k at φ_j from chamber 0 at phase j + k·N/(Z−1) (and the contact points
  // by a tooth's turn, one tooth less after a wrap of the cycle). Each cell against the chamber's own
  // area, rate and contact point at that angle: every test design, at 1°, at 0.8° (450 steps: the
  // table shortens it for Z − 1 = 4, 7, 8, 11, 12, 13, 14, …) and at 7.5° (48 steps).
  for (const double step_deg : {1.0, 0.8, 7.5}) {
    for (Design d : testing::all_test_designs()) {
      d.resolution.angular_step_rad = step_deg * units::degree;
      const auto rotors = RotorPair::build(d).value();
      const auto table = analyze_geometry(rotors, d.operating).revolution;
      const int Z = rotors.tooth_count();
      const double scale = rotors.chamber_area(0, 0) * d.geometry.width_m, length = d.geometry.lobe_centre_radius_m;
      double worst_volume = 0, worst_rate = 0, worst_point = 0;
      for (std::size_t j = 0; j < table.angle_count(); ++j) {
        const double phi = table.shaft_angle_rad[j];
        for (int k = 0; k < Z; ++k) {
          const std::size_t i = j * static_cast<std::size_t>(Z) + static_cast<std::size_t>(k);
          worst_volume = std::max(worst_volume, std::abs(table.chamber_volume_m3[i] - d.geometry.width_m * rotors.chamber_area(k, phi)));
          worst_rate = std::max(worst_rate, std::abs(table.chamber_area_rate_m2_per_rad[i] - rotors.chamber_area_rate(k, phi)));
          worst_point = std::max(worst_point, norm(table.contact_point_inner_frame_m[i] - rotors.inner().point(rotors.contact_parameter_rad(k, phi))));
        }
      }
      EXPECT_LT(worst_volume, 1e-12 * scale) << testing::label(d) << " at " << step_deg << " deg";
      EXPECT_LT(worst_rate, 1e-12 * length * length) << testing::label(d);
      EXPECT_LT(worst_point, 1e-12 * length) << testing::label(d);
    }
  }
}

TEST(RevolutionTable, HasOneRowPerStepAndZColumns) {
  Design d = testing::example_design("automotive-lube-pump.json");
  d.resolution.angular_step_rad = 2.5 * units::degree;
  const auto analysis = analyze_geometry(d).value();
  EXPECT_EQ(analysis.revolution.angle_count(), 144U);
  EXPECT_EQ(analysis.revolution.chamber_volume_m3.size(), 144U * 7U);
  EXPECT_DOUBLE_EQ(analysis.revolution.shaft_angle_rad[1], 2.5 * units::degree);
}

TEST(Golden, ExampleSummariesMatchTheStoredResults) {
  // tests/golden/<example>.summary.json holds the summary written when the models were checked; any
  // change in a figure beyond 1e-9 relative is a change in behaviour and must be explained.
  // GEROTOR_REGENERATE_GOLDEN=1 rewrites them (as the CLI golden files), after such an explanation.
  for (const auto& name : testing::example_file_names()) {
    const Design d = testing::example_design(name);
    const auto analysis = analyze(d).value();
    const auto current = nlohmann::json::parse(analysis_to_json(analysis))["summary"];
    const std::string path = std::string(GEROTOR_GOLDEN_DIR) + "/" + name.substr(0, name.size() - 5) + ".summary.json";
    if (std::getenv("GEROTOR_REGENERATE_GOLDEN") != nullptr) {
      std::ofstream(path) << nlohmann::ordered_json::parse(analysis_to_json(analysis))["summary"].dump(2) << "\n";  // file order
    }
    std::ifstream in(path);
    ASSERT_TRUE(in.good()) << "missing golden file for " << name;
    const auto golden = nlohmann::json::parse(in);
    ASSERT_EQ(golden.size(), current.size()) << name;
    const double volume_scale = golden["chamber_volume_max_mm3"].get<double>();
    for (const auto& [key, value] : golden.items()) {
      ASSERT_TRUE(current.contains(key)) << key;
      const double expected = value.get<double>(), actual = current[key].get<double>();
      // Volumes are differences of areas: judge them against the largest chamber volume.
      const bool is_volume = key.size() > 4 && key.compare(key.size() - 4, 4, "_mm3") == 0;
      const double scale = std::max({1.0, std::abs(expected), is_volume ? volume_scale : 0.0});
      EXPECT_NEAR(actual, expected, 1e-9 * scale) << name << " " << key;
    }
  }
}

}  // namespace
}  // namespace gerotor
