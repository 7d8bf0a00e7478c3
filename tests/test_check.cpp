// The entry points: check() reports every rule — the port rules included, without the full analysis —
// and analyze() fails with exactly the same diagnostics; on the examples both succeed. The Analysis
// owns its rotors and is shared between copies.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "gerotor/analyze.hpp"
#include "gerotor/validation.hpp"
#include "test_designs.hpp"

namespace gerotor {
namespace {

bool has_rule(const Diagnostics& diagnostics, const std::string& name) {
  for (const auto& d : diagnostics) {
    if (d.rule == name) return true;
  }
  return false;
}

TEST(Check, ExamplesAreValidForCheckAndAnalyze) {
  for (const auto& name : testing::example_file_names()) {
    const Design d = testing::example_design(name);
    EXPECT_TRUE(check(d).empty()) << name << ": " << format_diagnostics(check(d));
    EXPECT_TRUE(analyze(d).ok()) << name;
  }
}

struct BrokenDesign {
  const char* what;
  std::function<void(Design&)> break_it;
  const char* rule;
};

TEST(Check, EveryPortRuleFailureIsReportedByCheckAndTheSameByAnalyze) {
  const Design base = testing::example_design("aerospace-fuel-pump.json");
  const double e = base.geometry.eccentricity_m;
  const double outer_root = base.geometry.root_radius_m;  // circular-arc outer rotor: its root circle G
  const std::vector<BrokenDesign> cases = {
      {"ports overlap (advance and delay eat the land at 0 deg)",
       [](Design& d) { d.ports.outlet_open_advance_rad = d.ports.inlet_close_delay_rad = 30 * units::degree; },
       rule::ports_overlap},
      {"a land wider than the port", [](Design& d) { d.ports.extra_land_rad = 170 * units::degree; }, rule::port_geometry},
      {"a radial band narrower than e", [&](Design& d) { d.ports.inner_radius_m = outer_root - 0.5 * e; }, rule::port_geometry},
      {"a non-finite port setting", [](Design& d) { d.ports.extra_land_rad = std::nan(""); }, rule::port_geometry},
      {"the inner radius inside the bore", [](Design& d) { d.ports.inner_radius_m = 4.0 * units::mm; }, rule::port_geometry},
      {"the inner radius below e", [](Design& d) { d.ports.inner_radius_m = 0.3 * units::mm; }, rule::port_geometry},
      {"the outer radius beyond the outer rotor", [](Design& d) { d.ports.outer_radius_m = 1.0; }, rule::port_geometry},
      {"a negative radius", [](Design& d) { d.ports.inner_radius_m = -1e-3; }, rule::port_geometry},
      {"narrow lands: a chamber open to both ports", [](Design& d) { d.ports.extra_land_rad = -8 * units::degree; },
       rule::port_cross_connection},
      // A design rule and a port rule: validate() reports first, as before.
      {"overlapping lobe arcs", [](Design& d) { d.geometry.lobe_radius_m = 6 * units::mm; }, rule::outer_arcs_overlap},
  };
  for (const auto& c : cases) {
    Design d = base;
    c.break_it(d);
    const Diagnostics checked = check(d);
    EXPECT_TRUE(has_rule(checked, c.rule)) << c.what << ": " << format_diagnostics(checked);
    const auto analysed = analyze(d);
    ASSERT_FALSE(analysed.ok()) << c.what;
    ASSERT_EQ(analysed.diagnostics().size(), checked.size()) << c.what;
    for (std::size_t i = 0; i < checked.size(); ++i) {
      EXPECT_EQ(analysed.diagnostics()[i].rule, checked[i].rule) << c.what;
      EXPECT_EQ(analysed.diagnostics()[i].message, checked[i].message) << c.what;
    }
  }
}

TEST(Check, EveryDesignRuleOfValidateIsInCheck) {
  Design d = testing::example_design("automotive-lube-pump.json");
  d.geometry.width_m = -1;
  d.operating.speed_rad_s = 0;
  const Diagnostics expected = validate(d);
  const Diagnostics checked = check(d);
  ASSERT_EQ(checked.size(), expected.size());
  for (std::size_t i = 0; i < checked.size(); ++i) EXPECT_EQ(checked[i].message, expected[i].message);
}

TEST(Analysis, CopiesShareOneImmutableStateThatOwnsItsRotors) {
  const Design d = testing::example_design("automotive-lube-pump.json");
  std::shared_ptr<const RotorPair> rotors;
  double displacement = 0;
  Analysis copy = [&] {
    const Analysis analysis = analyze(d).value();
    rotors = analysis.shared_rotors();
    displacement = analysis.geometry().summary.displacement_m3_per_rev;
    return analysis;  // the original goes; the copy keeps everything alive
  }();
  EXPECT_EQ(&copy.rotors(), rotors.get());
  EXPECT_EQ(copy.design().geometry.tooth_count, d.geometry.tooth_count);
  EXPECT_EQ(copy.geometry().summary.displacement_m3_per_rev, displacement);
  EXPECT_EQ(&copy.ports(), &copy.flow().ports);
  // Used from two threads at once (the GUI's CAD and export workers do so).
  double in_thread[2] = {0, 0};
  std::thread a([&] { in_thread[0] = torque_table(copy, 0.3).shaft_pressure_torque_Nm; });
  std::thread b([&] { in_thread[1] = torque_table(copy, 0.3).shaft_pressure_torque_Nm; });
  a.join();
  b.join();
  EXPECT_EQ(in_thread[0], in_thread[1]);
  EXPECT_EQ(in_thread[0], torque_table(copy.rotors(), copy.ports(), d.operating, 0.3).shaft_pressure_torque_Nm);
}

}  // namespace
}  // namespace gerotor
