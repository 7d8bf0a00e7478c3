// OpenCASCADE solids of the rotors, STEP/STL export, and volume checks.
#include "gerotor_cad/rotor_solids.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepGProp.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <GCE2d_MakeSegment.hxx>
#include <GProp_GProps.hxx>
#include <GeomAPI_Interpolate.hxx>
#include <GeomAPI_ProjectPointOnCurve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_Circle.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <Poly_Triangulation.hxx>
#include <STEPControl_Writer.hxx>
#include <StlAPI_Writer.hxx>
#include <Standard_Failure.hxx>
#include <TColgp_HArray1OfPnt.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Face.hxx>
#include <gp_Ax2.hxx>
#include <gp_Circ.hxx>
#include <gp_Trsf.hxx>

namespace gerotor::cad {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double mm = 1000.0;  // metres → millimetres

gp_Pnt to_point(Vec2 p) { return gp_Pnt(p.x * mm, p.y * mm, 0.0); }

void silence_occt() {
  static const bool done = [] {
    Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
    return true;
  }();
  (void)done;
}

Handle(Geom_BSplineCurve) interpolate(const std::vector<Vec2>& points, bool periodic) {
  Handle(TColgp_HArray1OfPnt) poles = new TColgp_HArray1OfPnt(1, static_cast<int>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) poles->SetValue(static_cast<int>(i) + 1, to_point(points[i]));
  GeomAPI_Interpolate interpolation(poles, periodic ? Standard_True : Standard_False, 1e-9);
  interpolation.Perform();
  if (!interpolation.IsDone()) throw std::runtime_error("B-spline interpolation failed");
  return interpolation.Curve();
}

TopoDS_Wire circle_wire(Vec2 centre, double radius) {
  const gp_Circ circle(gp_Ax2(to_point(centre), gp::DZ()), radius * mm);
  return BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(circle).Edge()).Wire();
}

TopoDS_Shape prism(const TopoDS_Face& face, double width_m) {
  BRepPrimAPI_MakePrism maker(face, gp_Vec(0, 0, width_m * mm));
  if (!maker.IsDone()) throw std::runtime_error("prism failed");
  return maker.Shape();
}

TopoDS_Shape placed(const TopoDS_Shape& shape, double angle, Vec2 offset) {
  gp_Trsf rotation, translation;
  rotation.SetRotation(gp_Ax1(gp::Origin(), gp::DZ()), angle);
  translation.SetTranslation(gp_Vec(offset.x * mm, offset.y * mm, 0));
  return BRepBuilderAPI_Transform(shape, translation * rotation, Standard_True).Shape();
}

}  // namespace

Result<RotorSolids> build_rotor_solids(const RotorPair& rotors, double shaft_angle_rad, int points_per_tooth) {
  silence_occt();
  try {
    RotorSolids solids;
    const RotorGeometry& g = rotors.geometry();
    const int Z = g.tooth_count;
    const InnerProfile& inner = rotors.inner();
    // Inner rotor: a periodic B-spline through adaptively spaced points of the analytic profile.
    const int count = points_per_tooth * (Z - 1);
    const std::vector<double> theta = inner.sampling_parameters(0, 2 * pi, count);
    std::vector<Vec2> points;
    for (int i = 0; i < count; ++i) points.push_back(inner.point(theta[static_cast<std::size_t>(i)]));
    const Handle(Geom_BSplineCurve) spline = interpolate(points, true);
    solids.inner_spline_poles = spline->NbPoles();
    // Deviation between the interpolation points, where it is largest.
    for (int i = 0; i < count; ++i) {
      const double mid = 0.5 * (theta[static_cast<std::size_t>(i)] + theta[static_cast<std::size_t>(i) + 1]);
      GeomAPI_ProjectPointOnCurve projection(to_point(inner.point(mid)), spline);
      if (projection.NbPoints() > 0) solids.inner_spline_deviation_mm = std::max(solids.inner_spline_deviation_mm, projection.LowerDistance());
    }
    BRepBuilderAPI_MakeFace inner_face(BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(spline).Edge()).Wire(), Standard_True);
    inner_face.Add(TopoDS::Wire(circle_wire({0, 0}, 0.5 * g.bore_diameter_m).Reversed()));
    if (!inner_face.IsDone()) return Result<RotorSolids>::failure("cad", "could not make the inner rotor's face");
    solids.inner = placed(prism(inner_face.Face(), g.width_m), shaft_angle_rad, {0, 0});

    // Outer rotor, in its own frame: lobe arcs (true circles) and root pieces (circle or B-spline).
    const OuterProfile& outer = rotors.outer();
    const double t_j = outer.junction_angle_rad();
    BRepBuilderAPI_MakeWire profile;
    for (int k = 0; k < Z; ++k) {
      const Vec2 start = outer.lobe_point(k, 2 * pi - t_j), tip = outer.lobe_point(k, pi), end = outer.lobe_point(k, t_j);
      profile.Add(BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(to_point(start), to_point(tip), to_point(end)).Value()).Edge());
      std::vector<Vec2> root;
      const double gamma = 2 * pi * k / Z;
      for (const Vec2 q : outer.root_piece()) root.push_back(rotate(q, gamma));
      root.front() = end;                                   // share the exact junction points
      root.back() = outer.lobe_point(k + 1, 2 * pi - t_j);
      if (g.outer_kind == OuterRotorKind::circular_arc) {
        const Vec2 middle = polar(g.root_radius_m, gamma + pi / Z);
        profile.Add(BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(to_point(root.front()), to_point(middle), to_point(root.back())).Value()).Edge());
      } else {
        profile.Add(BRepBuilderAPI_MakeEdge(interpolate(root, false)).Edge());
      }
    }
    if (!profile.IsDone()) return Result<RotorSolids>::failure("cad", "could not close the outer rotor's profile");
    BRepBuilderAPI_MakeFace outer_face(circle_wire({0, 0}, 0.5 * g.outer_diameter_m), Standard_True);
    outer_face.Add(TopoDS::Wire(profile.Wire().Reversed()));
    if (!outer_face.IsDone()) return Result<RotorSolids>::failure("cad", "could not make the outer rotor's face");
    solids.outer = placed(prism(outer_face.Face(), g.width_m), rotors.outer_angle_rad(shaft_angle_rad), rotors.outer_centre());
    return solids;
  } catch (const Standard_Failure& failure) {
    return Result<RotorSolids>::failure("cad", std::string("OpenCASCADE: ") + failure.GetMessageString());
  } catch (const std::exception& error) {
    return Result<RotorSolids>::failure("cad", error.what());
  }
}

void write_step(const std::filesystem::path& path, const std::vector<TopoDS_Shape>& shapes) {
  silence_occt();
  STEPControl_Writer writer;
  for (const auto& shape : shapes) {
    if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone) throw std::runtime_error("STEP transfer failed");
  }
  if (writer.Write(path.string().c_str()) != IFSelect_RetDone) throw std::runtime_error("cannot write '" + path.string() + "'");
}

void write_stl(const std::filesystem::path& path, const std::vector<TopoDS_Shape>& shapes, double chordal_deviation_mm) {
  silence_occt();
  TopoDS_Compound compound;
  BRep_Builder builder;
  builder.MakeCompound(compound);
  for (const auto& shape : shapes) builder.Add(compound, shape);
  BRepMesh_IncrementalMesh mesh(compound, chordal_deviation_mm, Standard_False, 0.5, Standard_True);
  StlAPI_Writer writer;
  writer.ASCIIMode() = Standard_False;
  if (!writer.Write(compound, path.string().c_str())) throw std::runtime_error("cannot write '" + path.string() + "'");
}

VolumeCheck volume_of(const TopoDS_Shape& shape, double chordal_deviation_mm) {
  VolumeCheck check;
  GProp_GProps properties;
  BRepGProp::VolumeProperties(shape, properties);
  check.exact_integration_mm3 = properties.Mass();
  BRepMesh_IncrementalMesh mesh(shape, chordal_deviation_mm, Standard_False, 0.5, Standard_True);
  double volume = 0;
  for (TopExp_Explorer explorer(shape, TopAbs_FACE); explorer.More(); explorer.Next()) {
    const TopoDS_Face& face = TopoDS::Face(explorer.Current());
    TopLoc_Location location;
    const Handle(Poly_Triangulation) triangulation = BRep_Tool::Triangulation(face, location);
    if (triangulation.IsNull()) continue;
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    for (int t = 1; t <= triangulation->NbTriangles(); ++t) {
      int a = 0, b = 0, c = 0;
      triangulation->Triangle(t).Get(a, b, c);
      if (reversed) std::swap(b, c);
      const gp_XYZ pa = triangulation->Node(a).Transformed(location.Transformation()).XYZ();
      const gp_XYZ pb = triangulation->Node(b).Transformed(location.Transformation()).XYZ();
      const gp_XYZ pc = triangulation->Node(c).Transformed(location.Transformation()).XYZ();
      volume += pa.Dot(pb.Crossed(pc)) / 6.0;
    }
  }
  check.triangulation_mm3 = volume;
  return check;
}

}  // namespace gerotor::cad
