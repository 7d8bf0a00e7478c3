// CAD exports read back: STEP volumes (two ways, as STACK.md advises), bounding boxes, the fitted
// B-spline's deviation, STL volume from its triangles, no interpenetration of the placed rotors; the
// STL deviation range and triangle estimate; failed writes that leave the old file.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>

#include <BRepAlgoAPI_Common.hxx>
#include <BRepBndLib.hxx>
#include <Bnd_Box.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <IGESControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <STEPControl_Reader.hxx>
#include <TopoDS_Iterator.hxx>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "gerotor_cad/part_set.hpp"
#include "gerotor_cad/rotor_solids.hpp"
#include "gerotor/file_io.hpp"
#include "gerotor/validation.hpp"
#include "test_designs.hpp"

namespace gerotor {
namespace {

constexpr double pi = std::numbers::pi;

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("gerotor-cad-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

/// Analytic solid volumes (mm³): width × face area.
std::pair<double, double> analytic_volumes_mm3(const Design& d, const RotorPair& rotors) {
  const double rb = 0.5 * d.geometry.bore_diameter_m, Ro = 0.5 * d.geometry.outer_diameter_m, H = d.geometry.width_m;
  return {H * (rotors.inner().enclosed_area_m2() - pi * rb * rb) * 1e9, H * (pi * Ro * Ro - rotors.outer().enclosed_area_m2()) * 1e9};
}

TEST(Cad, SplineFollowsTheAnalyticProfileAndSolidsHaveTheAnalyticVolumes) {
  for (const auto& name : testing::example_file_names()) {
    const Design d = testing::example_design(name);
    const auto rotors = RotorPair::build(d).value();
    const auto solids = cad::build_rotor_solids(rotors, 0.3).value();
    EXPECT_LT(solids.inner_spline_deviation_mm, 1e-3) << name << ": within 1 um";
    const auto [inner, outer] = analytic_volumes_mm3(d, rotors);
    EXPECT_NEAR(cad::volume_of(solids.inner, 0.002).triangulation_mm3 / inner, 1.0, 1e-3) << name;
    EXPECT_NEAR(cad::volume_of(solids.outer, 0.002).triangulation_mm3 / outer, 1.0, 1e-3) << name;
    // The outer rotor is made of true arcs (and, for the conjugate kind, B-spline roots): OCCT's exact
    // integration agrees too.
    if (d.geometry.outer_kind == OuterRotorKind::circular_arc) {
      EXPECT_NEAR(cad::volume_of(solids.outer, 0.002).exact_integration_mm3 / outer, 1.0, 1e-6) << name;
    }
  }
}

TEST(Cad, StepAndStlReadBackWithTheSameGeometry) {
  const Design d = testing::example_design("aerospace-fuel-pump.json");
  const auto rotors = RotorPair::build(d).value();
  const auto solids = cad::build_rotor_solids(rotors, 0.0).value();
  const auto step = scratch("rotors.step"), stl = scratch("rotors.stl");
  cad::write_step(step, {solids.inner, solids.outer});
  cad::write_stl(stl, {solids.inner, solids.outer}, 0.005);
  const auto [inner, outer] = analytic_volumes_mm3(d, rotors);

  STEPControl_Reader reader;
  ASSERT_EQ(reader.ReadFile(step.string().c_str()), IFSelect_RetDone);
  reader.TransferRoots();
  const TopoDS_Shape shape = reader.OneShape();
  EXPECT_NEAR(cad::volume_of(shape, 0.002).triangulation_mm3 / (inner + outer), 1.0, 1e-3);
  Bnd_Box box;
  BRepBndLib::Add(shape, box);
  double x0, y0, z0, x1, y1, z1;
  box.Get(x0, y0, z0, x1, y1, z1);
  const double Ro = 0.5 * d.geometry.outer_diameter_m * 1e3, e = d.geometry.eccentricity_m * 1e3;
  EXPECT_NEAR(x1, e + Ro, 0.05);  // the outer rotor's outside circle, about (e, 0)
  EXPECT_NEAR(x0, e - Ro, 0.05);
  EXPECT_NEAR(z1 - z0, d.geometry.width_m * 1e3, 0.05);
  // Face areas: the planar faces (normal ±z) of the read-back rotors, two per rotor, against the
  // analytic face areas (inner: inside the profile minus the bore; outer: inside the outside circle
  // minus the profile).
  double planar = 0;
  int planar_faces = 0;
  for (TopExp_Explorer faces(shape, TopAbs_FACE); faces.More(); faces.Next()) {
    const TopoDS_Face& face = TopoDS::Face(faces.Current());
    BRepAdaptor_Surface surface(face);
    if (surface.GetType() != GeomAbs_Plane || std::abs(surface.Plane().Axis().Direction().Z()) < 0.999) continue;
    GProp_GProps properties;
    BRepGProp::SurfaceProperties(face, properties, 1e-9);  // adaptive: the default is ~1 % off on B-spline edges
    planar += properties.Mass();
    ++planar_faces;
  }
  const double face_inner = (rotors.inner().enclosed_area_m2() - pi * std::pow(0.5 * d.geometry.bore_diameter_m, 2)) * 1e6;
  const double face_outer = (pi * std::pow(0.5 * d.geometry.outer_diameter_m, 2) - rotors.outer().enclosed_area_m2()) * 1e6;
  EXPECT_EQ(planar_faces, 4);
  EXPECT_NEAR(planar / (2 * (face_inner + face_outer)), 1.0, 1e-4);

  // Binary STL: 80-byte header, count, 50 bytes a triangle; volume from the triangles.
  std::ifstream in(stl, std::ios::binary);
  char header[80];
  in.read(header, 80);
  std::uint32_t count = 0;
  in.read(reinterpret_cast<char*>(&count), 4);
  ASSERT_GT(count, 1000U);
  double volume = 0;
  for (std::uint32_t t = 0; t < count; ++t) {
    float data[12];
    std::uint16_t attribute = 0;
    in.read(reinterpret_cast<char*>(data), sizeof data);
    in.read(reinterpret_cast<char*>(&attribute), 2);
    const double ax = data[3], ay = data[4], az = data[5], bx = data[6], by = data[7], bz = data[8], cx = data[9], cy = data[10], cz = data[11];
    volume += (ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)) / 6.0;
  }
  EXPECT_NEAR(volume / (inner + outer), 1.0, 2e-3);
  std::filesystem::remove_all(step.parent_path());
}

TEST(Cad, DxfHasTrueArcsSplinesAndClosedContours) {
  for (const auto& name : testing::example_file_names()) {
    const Design d = testing::example_design(name);
    const auto rotors = RotorPair::build(d).value();
    const std::string dxf = cad::profiles_dxf(rotors, 0.25);
    // Re-read: group code / value pairs; collect entities.
    std::istringstream in(dxf);
    std::vector<std::pair<int, std::string>> pairs;
    for (std::string code, value; std::getline(in, code) && std::getline(in, value);) pairs.emplace_back(std::stoi(code), value);
    ASSERT_EQ(pairs.back().second, "EOF");
    struct Arc { double cx, cy, r, a0, a1; };
    std::vector<Arc> arcs;
    int circles = 0, splines = 0, closed_splines = 0;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      if (pairs[i].first != 0) continue;
      std::map<int, double> f;
      std::vector<std::pair<double, double>> poles;
      for (std::size_t j = i + 1; j < pairs.size() && pairs[j].first != 0; ++j) {
        const int code = pairs[j].first;
        if (code == 1 || code == 2 || code == 8 || code == 9) continue;  // text: version, section, layer, variable
        const double v = std::stod(pairs[j].second);
        if (pairs[j].first == 10) poles.emplace_back(v, 0.0);
        if (pairs[j].first == 20 && !poles.empty()) poles.back().second = v;
        f[pairs[j].first] = v;
      }
      if (pairs[i].second == "ARC") arcs.push_back({f[10], f[20], f[40], f[50] * pi / 180, f[51] * pi / 180});
      if (pairs[i].second == "CIRCLE") ++circles;
      if (pairs[i].second == "SPLINE") {
        ++splines;
        if ((static_cast<int>(f[70]) & 1) != 0) {
          ++closed_splines;
          EXPECT_NEAR(poles.front().first, poles.back().first, 1e-9);  // closed: first pole = last
          EXPECT_NEAR(poles.front().second, poles.back().second, 1e-9);
        }
      }
    }
    const int Z = d.geometry.tooth_count;
    const bool arcs_kind = d.geometry.outer_kind == OuterRotorKind::circular_arc;
    EXPECT_EQ(circles, 2) << name;                                     // bore, outside diameter
    EXPECT_EQ(closed_splines, 1) << name;                              // the inner profile
    EXPECT_EQ(static_cast<int>(arcs.size()), arcs_kind ? 2 * Z : Z) << name;  // lobes (+ root circles)
    EXPECT_EQ(splines, arcs_kind ? 1 : 1 + Z) << name;                 // + conjugate roots
    if (arcs_kind) {
      // Closed outer contour: every arc end point is another arc's end point.
      std::vector<std::pair<double, double>> ends;
      for (const auto& a : arcs) {
        ends.emplace_back(a.cx + a.r * std::cos(a.a0), a.cy + a.r * std::sin(a.a0));
        ends.emplace_back(a.cx + a.r * std::cos(a.a1), a.cy + a.r * std::sin(a.a1));
      }
      for (std::size_t i = 0; i < ends.size(); ++i) {
        int matches = 0;
        for (std::size_t j = 0; j < ends.size(); ++j) {
          if (i != j && std::hypot(ends[i].first - ends[j].first, ends[i].second - ends[j].second) < 1e-6) ++matches;
        }
        EXPECT_EQ(matches, 1) << name << " end " << i;
      }
    }
  }
}

TEST(Cad, PortPlateAndHousingHaveTheirVolumes) {
  const Design d = testing::example_design("aerospace-fuel-pump.json");
  const auto analysis = analyze(d).value();
  const PortGeometry& ports = analysis.ports();
  const auto parts = cad::build_housing_parts(analysis).value();
  const double R = parts.housing_outside_radius_mm, t = parts.plate_thickness_mm;
  const double plate = t * (pi * R * R - (ports.inlet_area_m2 + ports.outlet_area_m2) * 1e6);
  EXPECT_NEAR(cad::volume_of(parts.port_plate, 0.002).triangulation_mm3 / plate, 1.0, 2e-3);
  const double r_in = (0.5 * d.geometry.outer_diameter_m + d.geometry.outer_diameter_clearance_m) * 1e3;
  const double housing = d.geometry.width_m * 1e3 * pi * (R * R - r_in * r_in);
  EXPECT_NEAR(cad::volume_of(parts.housing, 0.002).exact_integration_mm3 / housing, 1.0, 1e-9);
}

TEST(Cad, PartShapesComeInTheOneOrderWhateverTheList) {
  const auto analysis = analyze(testing::example_design("aerospace-fuel-pump.json")).value();
  const auto solids = cad::build_rotor_solids(analysis.rotors(), 0.0).value();
  const auto housing = cad::build_housing_parts(analysis).value();
  const auto same = [](const std::vector<TopoDS_Shape>& got, const std::vector<TopoDS_Shape>& want) {
    if (got.size() != want.size()) return false;
    for (std::size_t i = 0; i < got.size(); ++i) {
      if (!got[i].IsSame(want[i])) return false;
    }
    return true;
  };
  EXPECT_TRUE(same(cad::part_shapes(PartSet::all(), solids, &housing), {solids.inner, solids.outer, housing.port_plate, housing.housing}));
  EXPECT_TRUE(same(cad::part_shapes(parse_part_set("housing,inner").value(), solids, &housing), {solids.inner, housing.housing}));
  EXPECT_TRUE(same(cad::part_shapes(parse_part_set("ports").value(), solids, &housing), {housing.port_plate}));
  // Both rotors need no housing parts.
  EXPECT_TRUE(same(cad::part_shapes(parse_part_set(default_part_list).value(), solids, nullptr), {solids.inner, solids.outer}));
  EXPECT_THROW(cad::part_shapes(parse_part_set("housing").value(), solids, nullptr), std::logic_error);
}

TEST(Cad, IgesReadsBackAndSvgUsesTrueCurves) {
  const Design d = testing::example_design("aerospace-fuel-pump.json");
  const auto rotors = RotorPair::build(d).value();
  const auto solids = cad::build_rotor_solids(rotors, 0.2).value();
  const auto iges = scratch("rotors.igs");
  cad::write_iges(iges, {solids.inner, solids.outer});
  IGESControl_Reader reader;
  ASSERT_EQ(reader.ReadFile(iges.string().c_str()), IFSelect_RetDone);
  reader.TransferRoots();
  const auto [inner, outer] = analytic_volumes_mm3(d, rotors);
  double volume = 0;
  for (int i = 1; i <= reader.NbShapes(); ++i) volume += cad::volume_of(reader.Shape(i), 0.002).triangulation_mm3;
  EXPECT_NEAR(volume / (inner + outer), 1.0, 2e-3);
  std::filesystem::remove_all(iges.parent_path());
  // SVG: the outer profile is 2Z arcs (lobes and root circle), the inner profile Bézier pieces only.
  const std::string svg = cad::profiles_svg(rotors, 0.2);
  std::size_t arcs = 0, beziers = 0, lines = 0;
  for (char c : svg) {
    arcs += c == 'A' ? 1 : 0;
    beziers += c == 'C' ? 1 : 0;
    lines += c == 'L' ? 1 : 0;
  }
  EXPECT_EQ(arcs, 2U * 9U + 4U);  // + two circles (bore, outside) of two half-arcs each
  EXPECT_GT(beziers, 100U);
  EXPECT_EQ(lines, 0U);
}

TEST(Cad, KeywayRemovesItsArea) {
  Design d = testing::example_design("aerospace-fuel-pump.json");
  d.geometry.keyway_width_m = 3e-3;
  d.geometry.keyway_depth_m = 1.5e-3;
  ASSERT_TRUE(validate(d).empty()) << format_diagnostics(validate(d));
  const auto rotors = RotorPair::build(d).value();
  const auto solids = cad::build_rotor_solids(rotors, 0.0).value();
  // Removed beyond the bore: the box w·(r_b + depth) minus its part inside the bore circle.
  const double w = 3.0, depth = 1.5, r = 0.5 * d.geometry.bore_diameter_m * 1e3, H = d.geometry.width_m * 1e3;
  const double inside_bore = 0.5 * w * std::sqrt(r * r - 0.25 * w * w) + r * r * std::asin(0.5 * w / r);
  const double removed = H * (w * (r + depth) - inside_bore);
  EXPECT_NEAR(cad::volume_of(solids.inner, 0.002).triangulation_mm3, analytic_volumes_mm3(d, rotors).first - removed, 1e-3 * removed + 1.0);
  d.geometry.keyway_depth_m = 5e-3;  // through the teeth
  EXPECT_FALSE(validate(d).empty());
}

TEST(Cad, PlacedRotorsDoNotInterpenetrate) {
  const Design d = testing::example_design("aerospace-fuel-pump.json");
  const auto rotors = RotorPair::build(d).value();
  for (double angle : {0.0, 0.41}) {
    const auto solids = cad::build_rotor_solids(rotors, angle).value();
    BRepAlgoAPI_Common common(solids.inner, solids.outer);
    ASSERT_TRUE(common.IsDone());
    const double overlap = cad::volume_of(common.Shape(), 0.002).triangulation_mm3;
    EXPECT_LT(std::abs(overlap), 1e-3 * analytic_volumes_mm3(d, rotors).first) << "at " << angle;
  }
}


/// Every length of a design scaled (R2 of metres for ×200).
Design scaled(Design d, double factor) {
  RotorGeometry& g = d.geometry;
  for (double* length : {&g.lobe_centre_radius_m, &g.eccentricity_m, &g.lobe_radius_m, &g.root_radius_m, &g.width_m,
                         &g.bore_diameter_m, &g.outer_diameter_m, &g.profile_clearance_m, &g.axial_clearance_m,
                         &g.outer_diameter_clearance_m, &g.keyway_width_m, &g.keyway_depth_m}) {
    *length *= factor;
  }
  return d;
}

/// Triangles of a binary STL file, from its header (and checked against its size).
std::uint32_t stl_triangles(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char header[80];
  in.read(header, 80);
  std::uint32_t count = 0;
  in.read(reinterpret_cast<char*>(&count), 4);
  EXPECT_EQ(std::filesystem::file_size(path), 84U + 50U * count) << path;
  return count;
}

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Files in a directory whose name ends with the temporary suffix.
std::vector<std::string> temporaries_in(const std::filesystem::path& dir) {
  std::vector<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 7 && name.ends_with(".saving")) found.push_back(name);
  }
  return found;
}

TEST(Cad, TriangleEstimateIsWithinAFactorTwoOfTheMesh) {
  // Independent check: mesh each example's parts (fresh solids at each deviation: a mesh stays on the
  // shape) and count the triangles OCCT made.
  for (const auto& name : testing::example_file_names()) {
    const Design d = testing::example_design(name);
    const auto analysis = analyze(d).value();
    for (double chordal : {0.01, 0.003, 0.001}) {
      const auto solids = cad::build_rotor_solids(analysis.rotors(), 0.3).value();
      const auto parts = cad::build_housing_parts(analysis).value();
      const std::vector<TopoDS_Shape> shapes = {solids.inner, solids.outer, parts.port_plate, parts.housing};
      const auto plan = cad::plan_stl_mesh(shapes, chordal);
      ASSERT_TRUE(plan) << name << ": " << format_diagnostics(plan.diagnostics());
      const auto stl = scratch("estimate.stl");
      cad::write_stl(stl, shapes, chordal);
      const double real = stl_triangles(stl);
      std::printf("%s at %g mm: estimated %.0f triangles, meshed %.0f (ratio %.3f)\n", name.c_str(), chordal,
                  plan->estimated_triangles, real, plan->estimated_triangles / real);
      EXPECT_GT(plan->estimated_triangles, 0.5 * real) << name << " at " << chordal;
      EXPECT_LT(plan->estimated_triangles, 2.0 * real) << name << " at " << chordal;
    }
  }
  std::filesystem::remove_all(scratch("").parent_path());
}

TEST(Cad, TinyChordalDeviationIsRefusedWithTheRangeForThePart) {
  const Design d = testing::example_design("aerospace-fuel-pump.json");
  const auto rotors = RotorPair::build(d).value();
  const auto solids = cad::build_rotor_solids(rotors, 0.0).value();
  const auto plan = cad::plan_stl_mesh({solids.inner, solids.outer}, 1e-9);
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.diagnostics().front().rule, cad::rule::stl_chordal_deviation);
  // The outer rotor is 40 mm across: 1e-5 and 1e-2 of it.
  EXPECT_NE(plan.diagnostics().front().message.find("outside 0.0004 to 0.4 mm"), std::string::npos) << plan.diagnostics().front().message;
  // The writer refuses it too (no abort, no file), and a coarse one above the range.
  const auto stl = scratch("tiny.stl");
  for (double chordal : {1e-9, 1.0}) {
    try {
      cad::write_stl(stl, {solids.inner, solids.outer}, chordal);
      ADD_FAILURE() << "written at " << chordal;
    } catch (const cad::CadError& error) {
      EXPECT_EQ(error.diagnostic().rule, cad::rule::stl_chordal_deviation);
    }
    EXPECT_FALSE(std::filesystem::exists(stl));
  }
  // The default is 0.01 mm for the shipped examples.
  for (const auto& name : testing::example_file_names()) {
    const auto pair = RotorPair::build(testing::example_design(name)).value();
    const auto built = cad::build_rotor_solids(pair, 0.0).value();
    EXPECT_EQ(cad::plan_stl_mesh({built.inner, built.outer}, std::nullopt).value().chordal_mm, 0.01) << name;
  }
  std::filesystem::remove_all(stl.parent_path());
}

TEST(Cad, TriangleCapRefusesAndNamesTheFinestDeviationThatFits) {
  const Design d = testing::example_design("conjugate-coolant-pump.json");
  const auto rotors = RotorPair::build(d).value();
  const auto solids = cad::build_rotor_solids(rotors, 0.0).value();
  const std::vector<TopoDS_Shape> shapes = {solids.inner, solids.outer};
  const double cap = 5000;
  const auto refused = cad::plan_stl_mesh(shapes, 5e-4, cap);
  ASSERT_FALSE(refused);
  const std::string message = refused.diagnostics().front().message;
  EXPECT_EQ(refused.diagnostics().front().rule, cad::rule::stl_triangle_count);
  EXPECT_NE(message.find("over the cap of 5e+03"), std::string::npos) << message;
  const auto at = message.find("at least ");
  ASSERT_NE(at, std::string::npos) << message;
  const double fitting = std::stod(message.substr(at + 9));
  // That deviation is accepted, a finer one is not, and its real mesh is about the cap.
  const auto plan = cad::plan_stl_mesh(shapes, fitting, cap);
  ASSERT_TRUE(plan) << format_diagnostics(plan.diagnostics());
  EXPECT_LE(plan->estimated_triangles, cap);
  EXPECT_FALSE(cad::plan_stl_mesh(shapes, 0.9 * fitting, cap));
  const auto stl = scratch("cap.stl");
  cad::write_stl(stl, shapes, fitting);
  EXPECT_LT(stl_triangles(stl), 2 * cap);
  EXPECT_GT(stl_triangles(stl), 0.5 * cap);
  std::filesystem::remove_all(stl.parent_path());
}

TEST(Cad, HugeDesignAtTheDefaultDeviationMeshesWithinTheCap) {
  // The aerospace pump scaled by 200 (R2 = 3 m, 8 m across): the default deviation scales with it.
  const Design d = scaled(testing::example_design("aerospace-fuel-pump.json"), 200);
  ASSERT_TRUE(validate(d).empty()) << format_diagnostics(validate(d));
  const auto rotors = RotorPair::build(d).value();
  const auto solids = cad::build_rotor_solids(rotors, 0.0).value();
  const std::vector<TopoDS_Shape> shapes = {solids.inner, solids.outer};
  const auto plan = cad::plan_stl_mesh(shapes, std::nullopt);
  ASSERT_TRUE(plan) << format_diagnostics(plan.diagnostics());
  EXPECT_NEAR(plan->chordal_mm, 1e-4 * 8000, 1e-3);
  const auto stl = scratch("huge.stl");
  cad::write_stl(stl, shapes, plan->chordal_mm);
  const double real = stl_triangles(stl);
  std::printf("8 m pump at %g mm: estimated %.0f triangles, meshed %.0f\n", plan->chordal_mm, plan->estimated_triangles, real);
  EXPECT_LT(real, cad::stl_triangle_cap);
  EXPECT_GT(plan->estimated_triangles, 0.5 * real);
  EXPECT_LT(plan->estimated_triangles, 2.0 * real);
  // The same mesh as the 40 mm pump at the same relative deviation (0.004 mm), scaled.
  const auto small = RotorPair::build(testing::example_design("aerospace-fuel-pump.json")).value();
  const auto small_solids = cad::build_rotor_solids(small, 0.0).value();
  EXPECT_NEAR(cad::plan_stl_mesh({small_solids.inner, small_solids.outer}, 0.004).value().estimated_triangles /
                  plan->estimated_triangles, 1.0, 0.05);
  std::filesystem::remove_all(stl.parent_path());
}

/// Runs a writer in a child process whose files may not grow beyond `limit_bytes` (RLIMIT_FSIZE,
/// SIGXFSZ ignored: writes past it fail with EFBIG, as on a full disk). Returns the child's exit code:
/// 0 written, 1 FileError or CadError (its message printed), 2 anything else.
int write_with_file_size_limit(std::size_t limit_bytes, const std::function<void()>& write) {
  std::fflush(stdout);
  const pid_t child = ::fork();
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{static_cast<rlim_t>(limit_bytes), static_cast<rlim_t>(limit_bytes)};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    int code = 0;
    try {
      write();
    } catch (const FileError& error) {
      std::fprintf(stderr, "FileError: %s\n", error.what());
      code = 1;
    } catch (const cad::CadError& error) {
      std::fprintf(stderr, "CadError: %s\n", error.what());
      code = 1;
    } catch (...) {
      code = 2;
    }
    std::fflush(stderr);
    ::_exit(code);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

TEST(Cad, FailedWriteLeavesTheOldFileAndNoTemporary) {
  const Design d = testing::example_design("aerospace-fuel-pump.json");
  const auto rotors = RotorPair::build(d).value();
  const auto solids = cad::build_rotor_solids(rotors, 0.0).value();
  const std::vector<TopoDS_Shape> shapes = {solids.inner, solids.outer};
  const std::string old_text = "the previous export, which must survive a failed one\n";
  const std::map<std::string, std::function<void(const std::filesystem::path&)>> writers = {
      {"rotors.step", [&](const std::filesystem::path& p) { cad::write_step(p, shapes); }},
      {"rotors.igs", [&](const std::filesystem::path& p) { cad::write_iges(p, shapes); }},
      {"rotors.stl", [&](const std::filesystem::path& p) { cad::write_stl(p, shapes, 0.01); }},
  };
  for (const auto& [name, writer] : writers) {
    const auto target = scratch(name);
    { std::ofstream(target, std::ios::binary) << old_text; }
    // The files are ~100 kB or more: 16 kB is a disk that fills up during the write.
    EXPECT_EQ(write_with_file_size_limit(16384, [&] { writer(target); }), 1) << name << ": a clean failure";
    EXPECT_TRUE(file_text(target) == old_text) << name << ": the old file is not intact (" << file_text(target).size() << " bytes)";
    EXPECT_TRUE(temporaries_in(target.parent_path()).empty()) << name << ": " << temporaries_in(target.parent_path()).front();
    // Without the limit the same writer replaces the file.
    EXPECT_EQ(write_with_file_size_limit(1 << 30, [&] { writer(target); }), 0) << name;
    EXPECT_NE(file_text(target), old_text) << name;
    EXPECT_TRUE(temporaries_in(target.parent_path()).empty()) << name;
  }
  std::filesystem::remove_all(scratch("").parent_path());
}

}  // namespace
}  // namespace gerotor
