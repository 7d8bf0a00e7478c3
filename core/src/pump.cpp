// The whole analysis of a design.
#include "gerotor/pump.hpp"

namespace gerotor {

Result<PumpAnalysis> analyze_pump(const RotorPair& rotors, const Design& design) {
  PumpAnalysis analysis;
  analysis.geometry = analyze_geometry(rotors, design.operating);
  auto flow = build_flow_geometry(rotors, design.ports, analysis.geometry.revolution);
  if (!flow) return flow.diagnostics();
  analysis.flow = std::move(flow).value();
  analysis.volumetric = evaluate_volumetric(analysis.flow, design.geometry, design.operating, design.leakage);
  analysis.faces = build_face_geometry(rotors, analysis.flow);
  analysis.mechanical = evaluate_mechanical(analysis.faces, design.geometry, design.operating, analysis.volumetric,
                                            analysis.geometry.summary.displacement_m3_per_rev);
  return analysis;
}

Result<PumpAnalysis> analyze_pump(const Design& design) {
  auto rotors = RotorPair::build(design);
  if (!rotors) return rotors.diagnostics();
  return analyze_pump(*rotors, design);
}

}  // namespace gerotor
