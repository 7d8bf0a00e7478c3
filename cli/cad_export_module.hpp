// The interface between `gerotor export` and its CAD module. The CAD part of the export (solids,
// housing parts, STEP/IGES/STL writers, DXF/SVG profiles, the summary) is a shared MODULE,
// gerotor_cad_export, that the export handler loads with dlopen, so that only this command loads
// OpenCASCADE and TBB and every other command starts without them.
//
// Both sides are built by the same compiler in the same build, so the request holds C++ types (the
// core's Design, RotorPair, Analysis and PartSet, std::string). The interface is versioned: the
// request's first member is the caller's cad_export_interface_version, and the entry returns the
// module's. The module does nothing when they differ, and the caller reports the mismatch. Change the
// version with any change to these structs or to what the entry does with them.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

#include "gerotor/analyze.hpp"
#include "gerotor/design.hpp"
#include "gerotor/part_set.hpp"
#include "gerotor/rotor_pair.hpp"

namespace gerotor::cli {

inline constexpr int cad_export_interface_version = 1;
/// The module's one exported function (extern "C", see gerotor_cad_export_entry below).
inline constexpr const char* cad_export_entry_name = "gerotor_cad_export_entry";
/// Names the module file to load instead of looking for it (see run_cad_export).
inline constexpr const char* cad_module_environment_variable = "GEROTOR_CAD_MODULE";

/// What the export handler has checked and built: the outputs to write and what they are made from.
struct CadExportRequest {
  int interface_version = cad_export_interface_version;  ///< first, so that it can be read whatever follows
  const Design* design = nullptr;
  const RotorPair* rotors = nullptr;
  /// The analysis (its ports) for the port plate and the housing; set when parts.needs_housing_parts().
  const Analysis* analysis = nullptr;
  PartSet parts;
  std::string parts_text;                ///< --parts as given, for the summary
  std::string step, iges, stl, dxf, svg;  ///< the files to write; empty: not asked for
  double angle_deg = 0;                  ///< shaft angle, reduced to [0, 360)
  std::optional<double> chordal_mm;      ///< --chordal when given; otherwise the default for the parts' size
};

/// What the export did: on exit_ok the summary for standard output, otherwise the error lines.
struct CadExportReply {
  int exit_code = 0;
  std::string out;
  std::string err;
};

/// The CLI's side: loads the module (it stays loaded until the process ends) and runs the export in
/// it, then writes its error lines to err and its summary to out. The module is looked for as the file
/// named by $GEROTOR_CAD_MODULE when that is set and not empty, otherwise next to the running
/// executable and then in the directory the build put it in. A module that cannot be loaded, lacks the
/// entry or has another interface version is an error message and exit_io_error.
int run_cad_export(const CadExportRequest& request, std::ostream& out, std::ostream& err);

}  // namespace gerotor::cli

/// The module's side: when request->interface_version is the module's, runs the export and fills the
/// reply (every exception becomes error lines and exit_io_error); otherwise touches nothing. Returns
/// the module's cad_export_interface_version either way.
extern "C" int gerotor_cad_export_entry(const gerotor::cli::CadExportRequest* request, gerotor::cli::CadExportReply* reply);
