// The whole analysis of a design: geometry over a revolution, ports, flows, leakages, η_vol.
#pragma once

#include "gerotor/analysis.hpp"
#include "gerotor/design.hpp"
#include "gerotor/flow.hpp"
#include "gerotor/result.hpp"
#include "gerotor/rotor_pair.hpp"
#include "gerotor/torque.hpp"

namespace gerotor {

struct PumpAnalysis {
  GeometricAnalysis geometry;
  FlowGeometry flow;
  VolumetricResult volumetric;
  FaceGeometry faces;
  MechanicalResult mechanical;
};

/// Validates, builds the rotors and ports, and analyses. Fails with the diagnostics of any rule.
Result<PumpAnalysis> analyze_pump(const Design& design);
Result<PumpAnalysis> analyze_pump(const RotorPair& rotors, const Design& design);

}  // namespace gerotor
