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
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <TopoDS_Shape.hxx>

#include "gerotor/analyze.hpp"
#include "gerotor/result.hpp"
#include "gerotor/rotor_pair.hpp"

namespace gerotor::cad {

namespace rule {
/// OpenCASCADE failed: an exception (Standard_Failure, out of memory), a face, solid or transfer not done.
inline constexpr const char* cad = "cad";
/// The STL chordal deviation is outside the range allowed for the size of the parts.
inline constexpr const char* stl_chordal_deviation = "stl_chordal_deviation";
/// The STL mesh would have more triangles than stl_triangle_cap.
inline constexpr const char* stl_triangle_count = "stl_triangle_count";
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

/// Builds both rotor solids at a shaft angle (the rotors of an Analysis: analysis.rotors()). `points_per_tooth` interpolation points of the inner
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
/// The port plate takes the analysis' ports, the housing its rotors' outside diameter and clearance.
Result<HousingParts> build_housing_parts(const Analysis& analysis);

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

/// STL meshing limits. The chordal deviation is bounded relative to the size of the parts (their
/// largest extent in x or y: the outer rotor's outside diameter, or the housing's). OCCT's meshing
/// time and memory grow with size / deviation, not with the triangles it makes (measured, 40 mm
/// pump, inner and outer rotor: 0.1 GB and 2 s at 1e-3 mm, 0.24 GB and 4 s at 4e-4 mm, 1.2 GB and
/// 36 s at 1e-4 mm, 3.9 GB and 170 s at 4e-5 mm, for 9 k to 45 k triangles), so the deviation is at
/// least 1e-5 of the size; above 1e-2 the mesh no longer looks like the part. The default is 0.01 mm
/// up to parts of 100 mm and 1e-4 of the size above, so a large pump meshes like a 100 mm one.
inline constexpr double stl_min_relative_chordal = 1e-5;
inline constexpr double stl_max_relative_chordal = 1e-2;
inline constexpr double stl_default_chordal_mm = 0.01;
inline constexpr double stl_default_relative_chordal = 1e-4;
/// Most triangles an STL export makes: 10 million, a 500 MB file (50 bytes a triangle). Within the
/// deviation range the rotors, plate and housing stay far below it (tens of thousands); the cap
/// guards against parts with many more edges.
inline constexpr double stl_triangle_cap = 10e6;

/// What an STL export of these shapes will be: the allowed deviations, the one used, and the triangle
/// count estimated before meshing — each edge cut into segments where an arc of its curvature radius r
/// needs about angle / min(0.5, 2·acos(1 − d/2/r)) (a chord's rule at d/2: BRepMesh cuts edges finer
/// than asked; 0.5 rad is its angular deflection), each face triangulated with about as many
/// triangles as its boundary has segments. Within 1.3 % of OCCT's mesh for the shipped examples.
struct StlMeshPlan {
  double part_size_mm = 0;
  double min_chordal_mm = 0, max_chordal_mm = 0, default_chordal_mm = 0;
  double chordal_mm = 0;           ///< the deviation asked for, or the default
  double estimated_triangles = 0;
  double triangle_cap = 0;
  double finest_fitting_chordal_mm = 0;  ///< smallest allowed deviation whose estimate is within the cap (0: none)
};
/// Plans the mesh at `chordal_mm` (nullopt: the default for the size). Fails with
/// rule::stl_chordal_deviation (outside the range, with the range in mm), rule::stl_triangle_count
/// (over the cap: the estimate, the cap and the finest deviation that fits) or rule::cad.
Result<StlMeshPlan> plan_stl_mesh(const std::vector<TopoDS_Shape>& shapes, std::optional<double> chordal_mm,
                                  double triangle_cap = stl_triangle_cap);
/// The triangles of a meshed shape (its faces' triangulations): what the plan's estimate is about.
std::size_t triangle_count(const TopoDS_Shape& shape);

/// Meshes the shapes with the given chordal deviation (mm) and writes one binary STL (millimetres).
/// Refuses (CadError with the plan's rule) a deviation plan_stl_mesh() refuses; throws CadError or
/// FileError (also when the file written is not complete).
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
