// Transitional, test-only: the old analyze_pump() for tests/test_study.cpp while that file is split in
// a parallel branch; the library's entry point is analyze() in gerotor/analyze.hpp. Delete this folder
// once the split files use analyze() (issue #12).
#pragma once
#include "gerotor/analyze.hpp"

namespace gerotor {

struct PumpAnalysis {
  GeometricAnalysis geometry;
  FlowGeometry flow;
  VolumetricResult volumetric;
  FaceGeometry faces;
  MechanicalResult mechanical;
};

inline Result<PumpAnalysis> analyze_pump(const Design& design) {
  auto analysis = analyze(design);
  if (!analysis) return analysis.diagnostics();
  return PumpAnalysis{analysis->geometry(), analysis->flow(), analysis->volumetric(), analysis->faces(), analysis->mechanical()};
}

}  // namespace gerotor
