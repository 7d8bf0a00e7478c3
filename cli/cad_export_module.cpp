// gerotor_cad_export: the CAD part of `gerotor export`, a module that the export handler loads with
// dlopen (cad_export_module.hpp). It builds the solids and, for the port plate and housing, the
// housing parts; plans the STL mesh before any file is written; writes STEP, IGES, STL, DXF and SVG;
// and returns the summary the command prints. Only the entry function is exported: the module's own
// copy of gerotor_core and gerotor_cad stays private to it (see cli/CMakeLists.txt).
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "cad_export_module.hpp"
#include "commands.hpp"
#include "gerotor/file_io.hpp"
#include "gerotor/text.hpp"
#include "gerotor_cad/part_set.hpp"
#include "gerotor_cad/rotor_solids.hpp"

namespace gerotor::cli {
namespace {

int cad_failure(const Diagnostics& diagnostics, CadExportReply& reply) {
  for (const Diagnostic& d : diagnostics) reply.err += "error: " + d.rule + ": " + d.message + '\n';
  return exit_io_error;
}

int export_parts(const CadExportRequest& r, CadExportReply& reply) {
  const double angle = r.angle_deg;
  auto solids = cad::build_rotor_solids(*r.rotors, angle * units::degree);
  if (!solids) return cad_failure(solids.diagnostics(), reply);
  std::optional<cad::HousingParts> housing;
  if (r.parts.needs_housing_parts()) {
    auto built = cad::build_housing_parts(*r.analysis);
    if (!built) return cad_failure(built.diagnostics(), reply);
    housing = std::move(built).value();
  }
  const std::vector<TopoDS_Shape> shapes = cad::part_shapes(r.parts, *solids, housing ? &*housing : nullptr);
  // The STL's deviation and triangle count are checked before any file is written.
  double chordal_mm = 0;
  if (!r.stl.empty()) {
    const auto plan = cad::plan_stl_mesh(shapes, r.chordal_mm);
    if (!plan) return cad_failure(plan.diagnostics(), reply);
    chordal_mm = plan->chordal_mm;
  }
  std::string text;
  if (!r.step.empty()) {
    cad::write_step(r.step, shapes);
    text += "Wrote " + r.step + " (STEP, mm: " + r.parts_text + ")\n";
  }
  if (!r.iges.empty()) {
    cad::write_iges(r.iges, shapes);
    text += "Wrote " + r.iges + " (IGES, mm: " + r.parts_text + ")\n";
  }
  if (!r.stl.empty()) {
    cad::write_stl(r.stl, shapes, chordal_mm);
    text += "Wrote " + r.stl + strprintf(" (binary STL, mm, chordal deviation %g mm: %s)\n", chordal_mm, r.parts_text.c_str());
  }
  if (!r.dxf.empty()) {
    write_file_atomically(r.dxf, cad::profiles_dxf(*r.rotors, angle * units::degree));
    text += "Wrote " + r.dxf + " (DXF AC1015, mm: the rotors' profiles with true arcs and B-splines)\n";
  }
  if (!r.svg.empty()) {
    write_file_atomically(r.svg, cad::profiles_svg(*r.rotors, angle * units::degree));
    text += "Wrote " + r.svg + " (SVG, mm: the rotors' profiles with true arcs and Bezier pieces)\n";
  }
  text += strprintf("Shaft angle %g deg; inner profile: periodic B-spline, %d poles, largest deviation from the analytic "
                    "curve %.3g um; outer rotor: true circular arcs%s\n",
                    angle, solids->inner_spline_poles, solids->inner_spline_deviation_mm * 1e3,
                    r.design->geometry.outer_kind == OuterRotorKind::conjugate ? " and B-spline roots" : "");
  reply.out = std::move(text);
  return exit_ok;
}

}  // namespace
}  // namespace gerotor::cli

extern "C" __attribute__((visibility("default"))) int gerotor_cad_export_entry(const gerotor::cli::CadExportRequest* request,
                                                                              gerotor::cli::CadExportReply* reply) {
  using namespace gerotor::cli;
  if (request == nullptr || reply == nullptr || request->interface_version != cad_export_interface_version) {
    return cad_export_interface_version;
  }
  // A failed write (CadError, FileError) prints as the command line prints any exception (commands.cpp).
  try {
    reply->exit_code = export_parts(*request, *reply);
  } catch (const std::exception& error) {
    reply->err += std::string("error: ") + error.what() + '\n';
    reply->exit_code = exit_io_error;
  } catch (...) {
    reply->err += "error: export: the CAD module failed with an unknown exception\n";
    reply->exit_code = exit_io_error;
  }
  return cad_export_interface_version;
}
