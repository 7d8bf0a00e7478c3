// Solids of both rotors from the core's exact geometry, and their STEP and STL export (OpenCASCADE).
// The outer rotor's lobes and root circle are true circular arcs; the inner rotor's profile (and a
// conjugate root) is a periodic B-spline interpolating the analytic curve, with its deviation measured
// between the interpolation points. The shapes are in millimetres (the unit STEP and STL carry).
#pragma once

#include <filesystem>
#include <vector>

#include <TopoDS_Shape.hxx>

#include "gerotor/result.hpp"
#include "gerotor/rotor_pair.hpp"

namespace gerotor::cad {

struct RotorSolids {
  TopoDS_Shape inner;                  ///< width H, bore, placed at the shaft angle (fixed frame, mm)
  TopoDS_Shape outer;                  ///< outside diameter, placed at the shaft angle
  double inner_spline_deviation_mm = 0; ///< largest distance of the fitted B-spline from the analytic profile
  int inner_spline_poles = 0;
};

/// Builds both rotor solids at a shaft angle. `points_per_tooth` interpolation points of the inner
/// profile (adaptive spacing); fails with rule "cad" if OpenCASCADE cannot make a face or solid.
Result<RotorSolids> build_rotor_solids(const RotorPair& rotors, double shaft_angle_rad, int points_per_tooth = 64);

/// Writes the shapes to one STEP file (AP214, millimetres); OCCT's messages are kept off stdout.
/// Throws std::runtime_error on a write failure.
void write_step(const std::filesystem::path& path, const std::vector<TopoDS_Shape>& shapes);
/// Meshes the shapes with the given chordal deviation (mm) and writes one binary STL (millimetres).
void write_stl(const std::filesystem::path& path, const std::vector<TopoDS_Shape>& shapes, double chordal_deviation_mm);

/// Volume of a shape two ways: OCCT's exact-surface integration and the sum over its triangulation
/// (meshed with the given chordal deviation) — STACK.md: the first can be off for B-spline prisms.
struct VolumeCheck {
  double exact_integration_mm3 = 0;
  double triangulation_mm3 = 0;
};
VolumeCheck volume_of(const TopoDS_Shape& shape, double chordal_deviation_mm);

}  // namespace gerotor::cad
