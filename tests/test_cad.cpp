// CAD exports read back: STEP volumes (two ways, as STACK.md advises), bounding boxes, the fitted
// B-spline's deviation, STL volume from its triangles, no interpenetration of the placed rotors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <BRepAlgoAPI_Common.hxx>
#include <BRepBndLib.hxx>
#include <Bnd_Box.hxx>
#include <STEPControl_Reader.hxx>
#include <TopoDS_Iterator.hxx>

#include <unistd.h>

#include "gerotor_cad/rotor_solids.hpp"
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

}  // namespace
}  // namespace gerotor
