// OpenCASCADE solids of the rotors, STEP/STL export, and volume checks.
#include "gerotor_cad/rotor_solids.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <new>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <sys/stat.h>

#include "gerotor/file_io.hpp"
#include "gerotor/text.hpp"

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepGProp.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <BRepAdaptor_Curve.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBndLib.hxx>
#include <BRepLProp_CLProps.hxx>
#include <Bnd_Box.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <GC_MakeSegment.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <GCE2d_MakeSegment.hxx>
#include <GProp_GProps.hxx>
#include <GeomAPI_Interpolate.hxx>
#include <GeomAPI_ProjectPointOnCurve.hxx>
#include <GeomConvert_BSplineCurveToBezierCurve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BezierCurve.hxx>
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
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Edge.hxx>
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

[[noreturn]] void fail(std::string message) { throw CadError(Diagnostic{rule::cad, std::move(message)}); }

/// Runs an OpenCASCADE step: its exceptions become a CadError (rule::cad) saying what was being done;
/// CadError and FileError pass through.
template <class F>
auto guarded(const char* what, F&& step) -> decltype(step()) {
  try {
    return step();
  } catch (const CadError&) {
    throw;
  } catch (const FileError&) {
    throw;
  } catch (const Standard_Failure& failure) {
    fail(std::string(what) + ": OpenCASCADE: " + failure.GetMessageString() + " (" + failure.DynamicType()->Name() + ")");
  } catch (const std::bad_alloc&) {
    fail(std::string(what) + ": out of memory");
  } catch (const std::exception& error) {
    fail(std::string(what) + ": " + error.what());
  }
}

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
  if (!interpolation.IsDone()) fail("B-spline interpolation failed");
  return interpolation.Curve();
}

TopoDS_Wire circle_wire(Vec2 centre, double radius) {
  const gp_Circ circle(gp_Ax2(to_point(centre), gp::DZ()), radius * mm);
  return BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(circle).Edge()).Wire();
}

TopoDS_Shape prism(const TopoDS_Face& face, double width_m) {
  BRepPrimAPI_MakePrism maker(face, gp_Vec(0, 0, width_m * mm));
  if (!maker.IsDone()) fail("prism failed");
  return maker.Shape();
}

TopoDS_Shape placed(const TopoDS_Shape& shape, double angle, Vec2 offset) {
  gp_Trsf rotation, translation;
  rotation.SetRotation(gp_Ax1(gp::Origin(), gp::DZ()), angle);
  translation.SetTranslation(gp_Vec(offset.x * mm, offset.y * mm, 0));
  return BRepBuilderAPI_Transform(shape, translation * rotation, Standard_True).Shape();
}

TopoDS_Shape cut(const TopoDS_Shape& shape, const TopoDS_Shape& tool, const char* what) {
  BRepAlgoAPI_Cut maker(shape, tool);
  if (!maker.IsDone()) fail(std::string("could not cut ") + what);
  return maker.Shape();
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
    if (!inner_face.IsDone()) return Result<RotorSolids>::failure(rule::cad, "could not make the inner rotor's face");
    TopoDS_Shape inner_solid = prism(inner_face.Face(), g.width_m);
    if (g.keyway_width_m > 0 && g.keyway_depth_m > 0) {
      // Keyway on the +x side of the bore: a box from the centre out to bore + depth, cut through.
      const double r_b = 0.5 * g.bore_diameter_m;
      const gp_Pnt corner(0, -0.5 * g.keyway_width_m * mm, -1.0);
      const TopoDS_Shape box = BRepPrimAPI_MakeBox(corner, (r_b + g.keyway_depth_m) * mm, g.keyway_width_m * mm, g.width_m * mm + 2.0).Shape();
      inner_solid = cut(inner_solid, box, "the keyway");
    }
    solids.inner = placed(inner_solid, shaft_angle_rad, {0, 0});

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
    if (!profile.IsDone()) return Result<RotorSolids>::failure(rule::cad, "could not close the outer rotor's profile");
    BRepBuilderAPI_MakeFace outer_face(circle_wire({0, 0}, 0.5 * g.outer_diameter_m), Standard_True);
    outer_face.Add(TopoDS::Wire(profile.Wire().Reversed()));
    if (!outer_face.IsDone()) return Result<RotorSolids>::failure(rule::cad, "could not make the outer rotor's face");
    solids.outer = placed(prism(outer_face.Face(), g.width_m), rotors.outer_angle_rad(shaft_angle_rad), rotors.outer_centre());
    return solids;
  } catch (const CadError& error) {
    return Result<RotorSolids>(Diagnostics{error.diagnostic()});
  } catch (const Standard_Failure& failure) {
    return Result<RotorSolids>::failure(rule::cad, std::string("OpenCASCADE: ") + failure.GetMessageString());
  } catch (const std::bad_alloc&) {
    return Result<RotorSolids>::failure(rule::cad, "out of memory while building the rotor solids");
  } catch (const std::exception& error) {
    return Result<RotorSolids>::failure(rule::cad, error.what());
  }
}

Result<HousingParts> build_housing_parts(const Analysis& analysis) {
  silence_occt();
  try {
    const RotorPair& rotors = analysis.rotors();
    const PortGeometry& ports = analysis.ports();
    const RotorGeometry& g = rotors.geometry();
    HousingParts parts;
    const double R_o = 0.5 * g.outer_diameter_m;
    const double wall = 0.15 * R_o;  // housing wall: 15 % of the outer rotor's radius
    parts.plate_thickness_mm = 0.5 * g.width_m * mm;
    parts.housing_outside_radius_mm = (R_o + g.outer_diameter_clearance_m + wall) * mm;
    const Vec2 c = rotors.outer_centre();
    // Plate: a cylinder about the outer centre, then each kidney cut through it.
    const gp_Ax2 plate_axis(gp_Pnt(c.x * mm, c.y * mm, -parts.plate_thickness_mm), gp::DZ());
    TopoDS_Shape plate = BRepPrimAPI_MakeCylinder(plate_axis, parts.housing_outside_radius_mm, parts.plate_thickness_mm).Shape();
    auto kidney = [&](double open, double close) {
      // Outer arc about the outer centre, edge rays, inner arc about the inner centre: true curves.
      const Vec2 outer_open = c + polar(ports.outer_radius_m, open), outer_close = c + polar(ports.outer_radius_m, close);
      const Vec2 outer_mid = c + polar(ports.outer_radius_m, 0.5 * (open + close));
      const Vec2 inner_open = ray_exit_from_circle(c, open, ports.inner_radius_m);
      const Vec2 inner_close = ray_exit_from_circle(c, close, ports.inner_radius_m);
      double a = std::atan2(inner_close.y, inner_close.x), b = std::atan2(inner_open.y, inner_open.x);
      while (b > a) b -= 2 * pi;
      const Vec2 inner_mid = polar(ports.inner_radius_m, 0.5 * (a + b));
      BRepBuilderAPI_MakeWire wire;
      wire.Add(BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(to_point(outer_open), to_point(outer_mid), to_point(outer_close)).Value()).Edge());
      wire.Add(BRepBuilderAPI_MakeEdge(GC_MakeSegment(to_point(outer_close), to_point(inner_close)).Value()).Edge());
      wire.Add(BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(to_point(inner_close), to_point(inner_mid), to_point(inner_open)).Value()).Edge());
      wire.Add(BRepBuilderAPI_MakeEdge(GC_MakeSegment(to_point(inner_open), to_point(outer_open)).Value()).Edge());
      BRepBuilderAPI_MakeFace face(wire.Wire(), Standard_True);
      if (!face.IsDone()) fail("could not make a port's face");
      gp_Trsf down;
      down.SetTranslation(gp_Vec(0, 0, -parts.plate_thickness_mm - 1.0));
      const TopoDS_Shape cutter = BRepBuilderAPI_Transform(prism(face.Face(), (parts.plate_thickness_mm + 2.0) / mm), down, Standard_True).Shape();
      return cutter;
    };
    plate = cut(plate, kidney(ports.outlet_open_rad, ports.outlet_close_rad), "the outlet port");
    plate = cut(plate, kidney(ports.inlet_open_rad, ports.inlet_close_rad), "the inlet port");
    parts.port_plate = plate;
    // Housing ring.
    BRepBuilderAPI_MakeFace ring(circle_wire(c, parts.housing_outside_radius_mm / mm), Standard_True);
    ring.Add(TopoDS::Wire(circle_wire(c, R_o + g.outer_diameter_clearance_m).Reversed()));
    if (!ring.IsDone()) fail("could not make the housing's face");
    parts.housing = prism(ring.Face(), g.width_m);
    return parts;
  } catch (const CadError& error) {
    return Result<HousingParts>(Diagnostics{error.diagnostic()});
  } catch (const Standard_Failure& failure) {
    return Result<HousingParts>::failure(rule::cad, std::string("OpenCASCADE: ") + failure.GetMessageString());
  } catch (const std::bad_alloc&) {
    return Result<HousingParts>::failure(rule::cad, "out of memory while building the port plate and housing");
  } catch (const std::exception& error) {
    return Result<HousingParts>::failure(rule::cad, error.what());
  }
}

void write_iges(const std::filesystem::path& path, const std::vector<TopoDS_Shape>& shapes) {
  silence_occt();
  // Written to memory by OCCT's stream writer, then atomically to the file.
  const std::string text = guarded("IGES export", [&] {
    IGESControl_Controller::Init();
    IGESControl_Writer writer("MM", 1);  // BRep mode
    for (const auto& shape : shapes) {
      if (!writer.AddShape(shape)) fail("IGES export: a shape could not be transferred");
    }
    writer.ComputeModel();
    std::ostringstream stream;
    if (!writer.Write(stream) || !stream) fail("IGES export: OpenCASCADE could not write the model");
    return std::move(stream).str();
  });
  write_file_atomically(path, text);
}

namespace {

std::string dxf_arc(const char* layer, Vec2 centre, double radius, double from_rad, double to_rad) {
  // DXF arcs run counterclockwise from the start to the end angle (degrees).
  return strprintf("0\nARC\n8\n%s\n10\n%.9f\n20\n%.9f\n30\n0.0\n40\n%.9f\n50\n%.9f\n51\n%.9f\n", layer, centre.x * mm,
                   centre.y * mm, radius * mm, from_rad * 180 / pi, to_rad * 180 / pi);
}

std::string dxf_circle(const char* layer, Vec2 centre, double radius) {
  return strprintf("0\nCIRCLE\n8\n%s\n10\n%.9f\n20\n%.9f\n30\n0.0\n40\n%.9f\n", layer, centre.x * mm, centre.y * mm,
                   radius * mm);
}

std::string dxf_spline(const char* layer, const Handle(Geom_BSplineCurve) & curve) {
  Handle(Geom_BSplineCurve) spline = Handle(Geom_BSplineCurve)::DownCast(curve->Copy());
  const bool periodic = spline->IsPeriodic();
  if (periodic) {
    // DXF wants a clamped knot vector: SetNotPeriodic leaves the ends unclamped, Segment clamps them.
    spline->SetNotPeriodic();
    spline->Segment(spline->FirstParameter(), spline->LastParameter());
  }
  const int degree = spline->Degree();
  std::vector<double> flat;
  for (int i = 1; i <= spline->NbKnots(); ++i) {
    for (int m = 0; m < spline->Multiplicity(i); ++m) flat.push_back(spline->Knot(i));
  }
  std::string text = strprintf("0\nSPLINE\n8\n%s\n70\n%d\n71\n%d\n72\n%zu\n73\n%d\n", layer, 8 | (periodic ? 1 : 0), degree,
                               flat.size(), spline->NbPoles());
  for (double k : flat) text += strprintf("40\n%.12g\n", k);
  for (int i = 1; i <= spline->NbPoles(); ++i) {
    const gp_Pnt p = spline->Pole(i);
    text += strprintf("10\n%.9f\n20\n%.9f\n30\n0.0\n", p.X(), p.Y());
  }
  return text;
}

}  // namespace

namespace {

std::string profiles_dxf_unguarded(const RotorPair& rotors, double phi, int points_per_tooth) {
  const RotorGeometry& g = rotors.geometry();
  const int Z = g.tooth_count;
  std::string body;
  // Inner rotor: the fitted periodic B-spline, placed at φ; its bore.
  const InnerProfile& inner = rotors.inner();
  const int count = points_per_tooth * (Z - 1);
  const std::vector<double> theta = inner.sampling_parameters(0, 2 * pi, count);
  std::vector<Vec2> points;
  for (int i = 0; i < count; ++i) points.push_back(rotors.inner_to_fixed(inner.point(theta[static_cast<std::size_t>(i)]), phi));
  body += dxf_spline("INNER_ROTOR", interpolate(points, true));
  body += dxf_circle("INNER_ROTOR", {0, 0}, 0.5 * g.bore_diameter_m);
  // Outer rotor: lobe arcs, root arcs or splines, outside circle.
  const OuterProfile& outer = rotors.outer();
  const double t_j = outer.junction_angle_rad();
  const double phi_ext = rotors.outer_angle_rad(phi);
  const Vec2 c = rotors.outer_centre();
  for (int k = 0; k < Z; ++k) {
    const double gamma = 2 * pi * k / Z + phi_ext;
    const Vec2 lobe_centre = c + polar(g.lobe_centre_radius_m, gamma);
    // The retained lobe arc is t ∈ [t_J, 2π − t_J] around the tip (t = π); counterclockwise about the
    // lobe centre it runs from t_J to 2π − t_J.
    body += dxf_arc("OUTER_ROTOR", lobe_centre, g.lobe_radius_m, gamma + t_j, gamma + 2 * pi - t_j);
    if (g.outer_kind == OuterRotorKind::circular_arc) {
      const Vec2 junction = rotors.outer().lobe_point(0, t_j);
      const double beta = std::atan2(junction.y, junction.x);
      body += dxf_arc("OUTER_ROTOR", c, g.root_radius_m, gamma + beta, gamma + 2 * pi / Z - beta);
    } else {
      std::vector<Vec2> root;
      for (const Vec2 q : outer.root_piece()) root.push_back(rotors.outer_to_fixed(rotate(q, 2 * pi * k / Z), phi));
      root.front() = rotors.outer_to_fixed(outer.lobe_point(k, t_j), phi);
      root.back() = rotors.outer_to_fixed(outer.lobe_point(k + 1, 2 * pi - t_j), phi);
      body += dxf_spline("OUTER_ROTOR", interpolate(root, false));
    }
  }
  body += dxf_circle("OUTER_ROTOR", c, 0.5 * g.outer_diameter_m);
  return "0\nSECTION\n2\nHEADER\n9\n$ACADVER\n1\nAC1015\n9\n$INSUNITS\n70\n4\n0\nENDSEC\n0\nSECTION\n2\nENTITIES\n" + body +
         "0\nENDSEC\n0\nEOF\n";
}

}  // namespace

std::string profiles_dxf(const RotorPair& rotors, double phi, int points_per_tooth) {
  silence_occt();
  return guarded("DXF profiles", [&] { return profiles_dxf_unguarded(rotors, phi, points_per_tooth); });
}

namespace {

/// SVG path commands of a B-spline as exact Bézier pieces (cubic and lower degrees raised to cubic
/// are written as C; higher degrees are not produced by the interpolation).
std::string svg_bezier_path(const Handle(Geom_BSplineCurve) & curve, bool move_first) {
  GeomConvert_BSplineCurveToBezierCurve converter(curve);
  std::string d;
  for (int i = 1; i <= converter.NbArcs(); ++i) {
    Handle(Geom_BezierCurve) piece = converter.Arc(i);
    if (piece->Degree() < 3) piece->Increase(3);
    if (i == 1 && move_first) d += strprintf("M%.6f,%.6f ", piece->Pole(1).X(), piece->Pole(1).Y());
    d += strprintf("C%.6f,%.6f %.6f,%.6f %.6f,%.6f ", piece->Pole(2).X(), piece->Pole(2).Y(), piece->Pole(3).X(),
                   piece->Pole(3).Y(), piece->Pole(4).X(), piece->Pole(4).Y());
  }
  return d;
}

std::string svg_circle(Vec2 c, double r) {
  return strprintf("M%.6f,%.6f A%.6f,%.6f 0 1 0 %.6f,%.6f A%.6f,%.6f 0 1 0 %.6f,%.6f Z ", (c.x + r) * mm, c.y * mm, r * mm, r * mm,
                   (c.x - r) * mm, c.y * mm, r * mm, r * mm, (c.x + r) * mm, c.y * mm);
}

std::string profiles_svg_unguarded(const RotorPair& rotors, double phi, int points_per_tooth) {
  const RotorGeometry& g = rotors.geometry();
  const int Z = g.tooth_count;
  const InnerProfile& inner = rotors.inner();
  const int count = points_per_tooth * (Z - 1);
  const std::vector<double> theta = inner.sampling_parameters(0, 2 * pi, count);
  std::vector<Vec2> points;
  for (int i = 0; i < count; ++i) points.push_back(rotors.inner_to_fixed(inner.point(theta[static_cast<std::size_t>(i)]), phi));
  const std::string inner_path = svg_bezier_path(interpolate(points, true), true) + "Z " + svg_circle({0, 0}, 0.5 * g.bore_diameter_m);
  // Outer profile, counterclockwise: lobe arc (clockwise about its centre), root arc or spline.
  const OuterProfile& outer = rotors.outer();
  const double t_j = outer.junction_angle_rad();
  std::string outer_path;
  for (int k = 0; k < Z; ++k) {
    const Vec2 start = rotors.outer_to_fixed(outer.lobe_point(k, 2 * pi - t_j), phi);
    const Vec2 end = rotors.outer_to_fixed(outer.lobe_point(k, t_j), phi);
    if (k == 0) outer_path += strprintf("M%.6f,%.6f ", start.x * mm, start.y * mm);
    // In y-up coordinates the lobe arc turns clockwise: sweep flag 0; it spans more than half a turn
    // when 2π − 2·t_J > π.
    const int large = (2 * pi - 2 * t_j) > pi ? 1 : 0;
    outer_path += strprintf("A%.6f,%.6f 0 %d 0 %.6f,%.6f ", g.lobe_radius_m * mm, g.lobe_radius_m * mm, large, end.x * mm, end.y * mm);
    const Vec2 next = rotors.outer_to_fixed(outer.lobe_point(k + 1, 2 * pi - t_j), phi);
    if (g.outer_kind == OuterRotorKind::circular_arc) {
      outer_path += strprintf("A%.6f,%.6f 0 0 1 %.6f,%.6f ", g.root_radius_m * mm, g.root_radius_m * mm, next.x * mm, next.y * mm);
    } else {
      std::vector<Vec2> root;
      for (const Vec2 q : outer.root_piece()) root.push_back(rotors.outer_to_fixed(rotate(q, 2 * pi * k / Z), phi));
      root.front() = end;
      root.back() = next;
      outer_path += svg_bezier_path(interpolate(root, false), false);
    }
  }
  outer_path += "Z " + svg_circle(rotors.outer_centre(), 0.5 * g.outer_diameter_m);
  const double R = (0.5 * g.outer_diameter_m + g.eccentricity_m) * mm * 1.05;
  std::string svg = strprintf("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.3fmm\" height=\"%.3fmm\" viewBox=\"%.4f %.4f %.4f %.4f\">\n",
                              2 * R, 2 * R, -R, -R, 2 * R, 2 * R);
  svg += "<g transform=\"scale(1,-1)\" stroke=\"#222\" stroke-width=\"0.05\" fill-rule=\"evenodd\">\n";
  svg += "<path id=\"outer-rotor\" fill=\"#c9d3de\" d=\"" + outer_path + "\"/>\n";
  svg += "<path id=\"inner-rotor\" fill=\"#e9c46a\" d=\"" + inner_path + "\"/>\n";
  svg += "</g>\n</svg>\n";
  return svg;
}

}  // namespace

std::string profiles_svg(const RotorPair& rotors, double phi, int points_per_tooth) {
  silence_occt();
  return guarded("SVG profiles", [&] { return profiles_svg_unguarded(rotors, phi, points_per_tooth); });
}

namespace {

/// Size of a file written through a path (−1 if it cannot be read).
long long size_of_file(const std::filesystem::path& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 ? static_cast<long long>(info.st_size) : -1;
}

/// True when the file ends with `tail` (a STEP file's END-ISO-10303-21; line): a writer that was
/// cut short (a full disk, a file size limit) never writes it.
bool file_ends_with(const std::filesystem::path& path, std::string_view tail) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamoff size = in.tellg();
  const std::streamoff want = static_cast<std::streamoff>(tail.size()) + 2;  // room for a line end
  if (size < want) return false;
  in.seekg(size - want);
  std::string end(static_cast<std::size_t>(want), '\0');
  in.read(end.data(), want);
  return in && end.find(tail) != std::string::npos;
}

TopoDS_Compound compound_of(const std::vector<TopoDS_Shape>& shapes) {
  TopoDS_Compound compound;
  BRep_Builder builder;
  builder.MakeCompound(compound);
  for (const auto& shape : shapes) builder.Add(compound, shape);
  return compound;
}

}  // namespace

void write_step(const std::filesystem::path& path, const std::vector<TopoDS_Shape>& shapes) {
  silence_occt();
  STEPControl_Writer writer;
  guarded("STEP export", [&] {
    for (const auto& shape : shapes) {
      if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone) fail("STEP export: a shape could not be transferred");
    }
  });
  // OCCT's STEP writer only takes a path: a temporary file beside the target, renamed over it.
  FileReplacement file(path);
  errno = 0;
  const IFSelect_ReturnStatus status = guarded("STEP export", [&] { return writer.Write(file.path().c_str()); });
  const int write_error = errno;  // what the failed write left, if anything: OCCT does not say
  if (status != IFSelect_RetDone || (!file.in_place() && !file_ends_with(file.path(), "END-ISO-10303-21;"))) {
    throw FileError("cannot write '" + path.string() + "': the STEP writer stopped before the end of the file" +
                    (write_error != 0 ? std::string(" (") + std::strerror(write_error) + ")" : std::string()));
  }
  file.commit();
}

namespace {

/// One edge of the shapes to mesh, as what its segment count depends on: how much its tangent turns
/// at each curvature radius, and how many face boundaries it is on.
struct EdgeTurning {
  std::vector<std::pair<double, double>> radius_and_turn;  ///< (curvature radius mm, tangent turn rad)
  bool straight = false;
  int face_uses = 0;
};

constexpr double occt_angular_deflection = 0.5;  // rad, passed to BRepMesh_IncrementalMesh below

/// Segments of an arc of radius r turning by `turn` at chordal deviation d: a chord of an arc of
/// radius r deviating by d spans 2·acos(1 − d/r), at most the angular deflection. BRepMesh cuts the
/// edges to about half the deviation asked (measured: with d itself every example's count is √2 too
/// low, for arcs and B-splines alike), so the estimate uses d/2.
double arc_segments(double r, double turn, double d) {
  const double step = std::min(occt_angular_deflection, 2 * std::acos(std::max(-1.0, 1 - 0.5 * d / r)));
  return turn / step;
}

std::vector<EdgeTurning> edge_turnings(const TopoDS_Shape& shape) {
  TopTools_IndexedMapOfShape edges;
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  std::vector<EdgeTurning> result(static_cast<std::size_t>(edges.Extent()));
  // Face uses: an edge on two faces' boundaries (or a seam twice on one) is meshed once but bounds
  // the triangles of each.
  for (TopExp_Explorer faces(shape, TopAbs_FACE); faces.More(); faces.Next()) {
    for (TopExp_Explorer face_edges(faces.Current(), TopAbs_EDGE); face_edges.More(); face_edges.Next()) {
      const int index = edges.FindIndex(face_edges.Current());
      if (index > 0) ++result[static_cast<std::size_t>(index - 1)].face_uses;
    }
  }
  for (int i = 1; i <= edges.Extent(); ++i) {
    EdgeTurning& edge = result[static_cast<std::size_t>(i - 1)];
    const TopoDS_Edge& e = TopoDS::Edge(edges(i));
    if (BRep_Tool::Degenerated(e)) {
      edge.face_uses = 0;
      continue;
    }
    BRepAdaptor_Curve curve(e);
    const double first = curve.FirstParameter(), last = curve.LastParameter();
    switch (curve.GetType()) {
      case GeomAbs_Line: edge.straight = true; break;
      case GeomAbs_Circle: edge.radius_and_turn.emplace_back(curve.Circle().Radius(), std::abs(last - first)); break;
      default: {
        // Curvature sampled over each knot span (or 256 pieces): turn = curvature × arc length.
        const int spans = curve.GetType() == GeomAbs_BSplineCurve ? std::max(1, curve.NbKnots() - 1) : 16;
        const int pieces = std::max(256, 16 * spans);
        BRepLProp_CLProps properties(curve, 2, 1e-12);
        for (int k = 0; k < pieces; ++k) {
          const double t = first + (last - first) * (k + 0.5) / pieces;
          properties.SetParameter(t);
          const double length = properties.D1().Magnitude() * (last - first) / pieces;
          const double curvature = properties.IsTangentDefined() ? properties.Curvature() : 0.0;
          if (curvature > 0 && length > 0) edge.radius_and_turn.emplace_back(1 / curvature, curvature * length);
        }
      }
    }
  }
  return result;
}

/// Triangles at chordal deviation d: each edge's segments (at least one) on each face it bounds — a
/// planar face with n boundary nodes and h holes has n + 2h − 2 triangles, a ruled side face two per
/// segment of its curved edges.
double estimate_triangles(const std::vector<EdgeTurning>& edges, double d) {
  double triangles = 0;
  for (const EdgeTurning& edge : edges) {
    if (edge.face_uses == 0) continue;
    double segments = 0;
    for (const auto& [radius, turn] : edge.radius_and_turn) segments += arc_segments(radius, turn, d);
    triangles += edge.face_uses * std::max(1.0, std::ceil(segments));
  }
  return triangles;
}

/// Rounds up to two significant digits (a deviation to print that still fits).
double round_up_2(double x) {
  const double scale = std::pow(10.0, std::floor(std::log10(x)) - 1);
  return std::ceil(x / scale * (1 - 1e-12)) * scale;
}

}  // namespace

Result<StlMeshPlan> plan_stl_mesh(const std::vector<TopoDS_Shape>& shapes, std::optional<double> chordal_mm,
                                  double triangle_cap) {
  silence_occt();
  try {
    const TopoDS_Compound compound = compound_of(shapes);
    StlMeshPlan plan;
    plan.triangle_cap = triangle_cap;
    Bnd_Box box;
    guarded("STL export: bounding box", [&] { BRepBndLib::AddOptimal(compound, box, Standard_False, Standard_False); });
    if (box.IsVoid()) return Result<StlMeshPlan>::failure(rule::cad, "STL export: no part to mesh");
    double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
    box.Get(x0, y0, z0, x1, y1, z1);
    plan.part_size_mm = std::max(x1 - x0, y1 - y0);
    plan.min_chordal_mm = stl_min_relative_chordal * plan.part_size_mm;
    plan.max_chordal_mm = stl_max_relative_chordal * plan.part_size_mm;
    plan.default_chordal_mm = std::clamp(std::max(stl_default_chordal_mm, stl_default_relative_chordal * plan.part_size_mm),
                                         plan.min_chordal_mm, plan.max_chordal_mm);
    plan.chordal_mm = chordal_mm.value_or(plan.default_chordal_mm);
    if (!(plan.chordal_mm >= plan.min_chordal_mm && plan.chordal_mm <= plan.max_chordal_mm)) {
      return Result<StlMeshPlan>::failure(
          rule::stl_chordal_deviation,
          strprintf("chordal deviation %g mm is outside %g to %g mm, the range for parts %g mm across (%g to %g of their size)",
                    plan.chordal_mm, plan.min_chordal_mm, plan.max_chordal_mm, plan.part_size_mm, stl_min_relative_chordal,
                    stl_max_relative_chordal));
    }
    const std::vector<EdgeTurning> edges = guarded("STL export: triangle estimate", [&] { return edge_turnings(compound); });
    plan.estimated_triangles = estimate_triangles(edges, plan.chordal_mm);
    // The finest allowed deviation within the cap (the estimate falls as the deviation grows).
    if (estimate_triangles(edges, plan.min_chordal_mm) <= triangle_cap) {
      plan.finest_fitting_chordal_mm = plan.min_chordal_mm;
    } else if (estimate_triangles(edges, plan.max_chordal_mm) <= triangle_cap) {
      double fine = plan.min_chordal_mm, coarse = plan.max_chordal_mm;
      for (int i = 0; i < 60; ++i) {
        const double middle = std::sqrt(fine * coarse);
        (estimate_triangles(edges, middle) <= triangle_cap ? coarse : fine) = middle;
      }
      plan.finest_fitting_chordal_mm = std::min(round_up_2(coarse), plan.max_chordal_mm);
    }
    if (plan.estimated_triangles > triangle_cap) {
      const std::string advice = plan.finest_fitting_chordal_mm > 0
                                     ? strprintf("a chordal deviation of at least %g mm fits", plan.finest_fitting_chordal_mm)
                                     : strprintf("no deviation up to %g mm fits", plan.max_chordal_mm);
      return Result<StlMeshPlan>::failure(
          rule::stl_triangle_count,
          strprintf("about %.3g triangles at chordal deviation %g mm for parts %g mm across, over the cap of %.3g; %s",
                    plan.estimated_triangles, plan.chordal_mm, plan.part_size_mm, triangle_cap, advice.c_str()));
    }
    return plan;
  } catch (const CadError& error) {
    return Result<StlMeshPlan>(Diagnostics{error.diagnostic()});
  }
}

std::size_t triangle_count(const TopoDS_Shape& shape) {
  return guarded("triangle count", [&] {
    std::size_t count = 0;
    for (TopExp_Explorer faces(shape, TopAbs_FACE); faces.More(); faces.Next()) {
      TopLoc_Location location;
      const Handle(Poly_Triangulation) triangulation = BRep_Tool::Triangulation(TopoDS::Face(faces.Current()), location);
      if (!triangulation.IsNull()) count += static_cast<std::size_t>(triangulation->NbTriangles());
    }
    return count;
  });
}

namespace {

/// Meshes a shape to the deviation; for an export every face must get a triangulation.
void mesh(const TopoDS_Shape& shape, double chordal_deviation_mm, const char* what, bool every_face) {
  guarded(what, [&] {
    BRepMesh_IncrementalMesh mesher(shape, chordal_deviation_mm, Standard_False, occt_angular_deflection, Standard_True);
    if (!mesher.IsDone()) fail(std::string(what) + ": OpenCASCADE could not mesh the parts");
    if (!every_face) return;
    for (TopExp_Explorer faces(shape, TopAbs_FACE); faces.More(); faces.Next()) {
      TopLoc_Location location;
      if (BRep_Tool::Triangulation(TopoDS::Face(faces.Current()), location).IsNull()) {
        fail(strprintf("%s: OpenCASCADE left a face without triangles at chordal deviation %g mm", what, chordal_deviation_mm));
      }
    }
  });
}

}  // namespace

void write_stl(const std::filesystem::path& path, const std::vector<TopoDS_Shape>& shapes, double chordal_deviation_mm) {
  silence_occt();
  const auto plan = plan_stl_mesh(shapes, chordal_deviation_mm);
  if (!plan) throw CadError(plan.diagnostics().front());
  const TopoDS_Compound compound = compound_of(shapes);
  mesh(compound, chordal_deviation_mm, "STL export", true);
  const std::size_t triangles = triangle_count(compound);
  // OCCT's STL writer only takes a path: a temporary file beside the target, renamed over it. A
  // binary STL has 84 + 50 bytes a triangle; anything shorter was cut short.
  FileReplacement file(path);
  errno = 0;
  const bool written = guarded("STL export", [&] {
    StlAPI_Writer writer;
    writer.ASCIIMode() = Standard_False;
    return static_cast<bool>(writer.Write(compound, file.path().c_str()));
  });
  const int write_error = errno;
  if (!written || (!file.in_place() && size_of_file(file.path()) != 84 + 50 * static_cast<long long>(triangles))) {
    throw FileError("cannot write '" + path.string() + "': the STL writer stopped before the end of the file" +
                    (write_error != 0 ? std::string(" (") + std::strerror(write_error) + ")" : std::string()));
  }
  file.commit();
}

VolumeCheck volume_of(const TopoDS_Shape& shape, double chordal_deviation_mm) {
  silence_occt();
  VolumeCheck check;
  check.exact_integration_mm3 = guarded("volume", [&] {
    GProp_GProps properties;
    BRepGProp::VolumeProperties(shape, properties);  // ~1.5 % off on B-spline prisms (its adaptive variant is worse)
    return properties.Mass();
  });
  mesh(shape, chordal_deviation_mm, "volume", false);
  check.triangulation_mm3 = guarded("volume", [&] {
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
    return volume;
  });
  return check;
}

}  // namespace gerotor::cad
