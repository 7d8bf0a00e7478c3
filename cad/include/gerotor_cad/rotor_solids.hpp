// Solids of both rotors from the core's exact geometry, and their STEP and STL export (OpenCASCADE).
// The outer rotor's lobes and root circle are true circular arcs; the inner rotor's profile (and a
// conjugate root) is a periodic B-spline interpolating the analytic curve, with its deviation measured
// between the interpolation points. The shapes are in millimetres (the unit STEP and STL carry).
//
// Every OpenCASCADE call is guarded: its exceptions (Standard_Failure, std::bad_alloc, …) become a
// Diagnostic with rule::cad — returned in a Result by the builders, thrown as a CadError by the
// functions that return a shape, a text or write a file. A file that cannot be written is a
// gerotor::FileError. Every file is written beside its target and renamed over it (gerotor/file_io.hpp).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <TopoDS_Shape.hxx>

#include "gerotor/ports.hpp"
#include "gerotor/result.hpp"
#include "gerotor/rotor_pair.hpp"

namespace gerotor::cad {

namespace rule {
/// OpenCASCADE failed: an exception (Standard_Failure, out of memory), a face, solid or transfer not done.
inline constexpr const char* cad = "cad";
}  // namespace rule

/// A CAD failure that is not the file system's, as a Diagnostic; what() is "rule: message".
class CadError : public std::runtime_error {
 public:
  explicit CadError(Diagnostic diagnostic)
      : std::runtime_error(diagnostic.rule + ": " + diagnostic.message), diagnostic_(std::move(diagnostic)) {}
  [[nodiscard]] const Diagnostic& diagnostic() const { return diagnostic_; }

 private:
  Diagnostic diagnostic_;
};

struct RotorSolids {
  TopoDS_Shape inner;                  ///< width H, bore, placed at the shaft angle (fixed frame, mm)
  TopoDS_Shape outer;                  ///< outside diameter, placed at the shaft angle
  double inner_spline_deviation_mm = 0; ///< largest distance of the fitted B-spline from the analytic profile
  int inner_spline_poles = 0;
};

/// Builds both rotor solids at a shaft angle. `points_per_tooth` interpolation points of the inner
/// profile (adaptive spacing); fails with rule "cad" if OpenCASCADE cannot make a face or solid.
Result<RotorSolids> build_rotor_solids(const RotorPair& rotors, double shaft_angle_rad, int points_per_tooth = 64);

/// The port plate under the rotors (z from −thickness to 0): a disc of the housing's outside radius,
/// about the outer centre, with both kidney ports cut through — true arcs and straight edges.
/// The housing: a ring around the outer rotor (its bore = outside diameter + radial clearance), as
/// tall as the rotors. Wall and plate thickness are taken from the rotor size (documented choices).
struct HousingParts {
  TopoDS_Shape port_plate;
  TopoDS_Shape housing;
  double plate_thickness_mm = 0;
  double housing_outside_radius_mm = 0;
};
Result<HousingParts> build_housing_parts(const RotorPair& rotors, const PortGeometry& ports);

/// Writes the shapes to one IGES file (millimetres). Throws CadError or FileError.
void write_iges(const std::filesystem::path& path, const std::vector<TopoDS_Shape>& shapes);

/// 2-D DXF (AC1015) of the rotors' profiles at the shaft angle, z = 0, millimetres: the lobe arcs and
/// the root circle as ARC entities, the inner profile and conjugate roots as closed/open SPLINE
/// entities (the fitted B-splines), the bore and the outside circle as CIRCLEs; one layer per part.
/// Every contour is closed (consecutive entities share their end points exactly). Throws CadError.
std::string profiles_dxf(const RotorPair& rotors, double shaft_angle_rad, int points_per_tooth = 64);

/// 2-D SVG (millimetres, y up) of the rotors' profiles with exact curves: lobe and root arcs as SVG
/// arcs, the fitted B-splines (cubic) as their exact Bézier pieces; bore and outside circle. Throws CadError.
std::string profiles_svg(const RotorPair& rotors, double shaft_angle_rad, int points_per_tooth = 64);

/// Writes the shapes to one STEP file (AP214, millimetres); OCCT's messages are kept off stdout.
/// Throws CadError or FileError (also when the file written is cut short, e.g. by a full disk).
void write_step(const std::filesystem::path& path, const std::vector<TopoDS_Shape>& shapes);

/// The triangles of a meshed shape (its faces' triangulations).
std::size_t triangle_count(const TopoDS_Shape& shape);

/// Meshes the shapes with the given chordal deviation (mm) and writes one binary STL (millimetres).
/// Throws CadError or FileError (also when the file written is not complete).
void write_stl(const std::filesystem::path& path, const std::vector<TopoDS_Shape>& shapes, double chordal_deviation_mm);

/// Volume of a shape two ways: OCCT's exact-surface integration and the sum over its triangulation
/// (meshed with the given chordal deviation) — STACK.md: the first can be off for B-spline prisms.
struct VolumeCheck {
  double exact_integration_mm3 = 0;
  double triangulation_mm3 = 0;
};
/// Throws CadError.
VolumeCheck volume_of(const TopoDS_Shape& shape, double chordal_deviation_mm);

}  // namespace gerotor::cad
