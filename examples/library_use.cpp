// Using gerotor_core as a library: read a design file, check it against every rule, analyse it and
// print its displacement, flows and efficiencies. Built with the project (target gerotor_library_use);
// ctest runs it on examples/automotive-lube-pump.json and compares every number it prints with
// `gerotor analyze --json` (each line's key is the key of the JSON summary, docs/results-schema.md).
//
//   build/release/examples/gerotor_library_use examples/automotive-lube-pump.json
#include <cstdio>
#include <exception>

#include "gerotor/analyze.hpp"    // check(), analyze(), Analysis
#include "gerotor/design_io.hpp"  // read_design_file()
#include "gerotor/file_io.hpp"    // FileError
#include "gerotor/units.hpp"      // SI → engineering units

int main(int argc, char** argv) {
  const char* path = argc > 1 ? argv[1] : "examples/automotive-lube-pump.json";
  try {
    // 1. Read: a malformed file is a Result with diagnostics; an unreadable one throws FileError.
    const gerotor::Result<gerotor::Design> design = gerotor::read_design_file(path);
    if (!design) {
      std::fprintf(stderr, "%s: %s", path, gerotor::format_diagnostics(design.diagnostics()).c_str());
      return 2;
    }
    // 2. Check every rule (design, rotors, ports) without analysing: one diagnostic per broken rule.
    const gerotor::Diagnostics problems = gerotor::check(*design);
    if (!problems.empty()) {
      std::fprintf(stderr, "%s is invalid:\n%s", path, gerotor::format_diagnostics(problems).c_str());
      return 2;
    }
    std::printf("%s (%s): check: valid\n", design->name.c_str(), path);
    // 3. Analyse. The Analysis owns its rotors and results and is cheap to copy (shared, immutable).
    const gerotor::Result<gerotor::Analysis> result = gerotor::analyze(*design);
    if (!result) {  // cannot happen after check(); analyze() reports the same rules
      std::fprintf(stderr, "%s", gerotor::format_diagnostics(result.diagnostics()).c_str());
      return 2;
    }
    const gerotor::Analysis& analysis = *result;
    const gerotor::GeometricSummary& geometry = analysis.geometry().summary;
    const gerotor::VolumetricResult& volumetric = analysis.volumetric();
    const gerotor::MechanicalResult& mechanical = analysis.mechanical();
    using namespace gerotor::units;
    const struct {
      const char* key;
      double value;
      const char* unit;
    } lines[] = {
        {"displacement_cm3_per_rev", geometry.displacement_m3_per_rev / cm3, "cm3/rev"},
        {"theoretical_flow_L_min", geometry.mean_theoretical_flow_m3_s / litre_per_min, "L/min"},
        {"flow_irregularity", geometry.flow_irregularity, "1"},
        {"paper_real_flow_L_min", volumetric.paper.real_flow_m3_s / litre_per_min, "L/min"},
        {"refined_real_flow_L_min", volumetric.refined.real_flow_m3_s / litre_per_min, "L/min"},
        {"paper_volumetric_efficiency", volumetric.paper.volumetric_efficiency, "1"},
        {"refined_volumetric_efficiency", volumetric.refined.volumetric_efficiency, "1"},
        {"paper_mechanical_efficiency", mechanical.paper_mechanical_efficiency, "1"},
        {"hydromechanical_efficiency", mechanical.hydromechanical_efficiency_refined_viscous, "1"},
        {"total_efficiency", mechanical.total_efficiency, "1"},
        {"shaft_power_W", mechanical.shaft_power_W, "W"},
    };
    for (const auto& line : lines) std::printf("%s = %.17g %s\n", line.key, line.value, line.unit);
    return 0;
  } catch (const gerotor::FileError& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 1;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "internal error: %s\n", error.what());
    return 1;
  }
}
