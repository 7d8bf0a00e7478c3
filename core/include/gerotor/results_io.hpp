// Machine-readable and human-readable results of an analysis. Key names carry their units; the schema
// is documented in docs/results-schema.md.
#pragma once

#include <string>

#include "gerotor/analysis.hpp"
#include "gerotor/design.hpp"

namespace gerotor {

inline constexpr const char* analysis_format = "gerotor-studio-analysis";
inline constexpr int analysis_format_version = 1;

/// Summary and per-angle table as JSON (format "gerotor-studio-analysis", version 1).
std::string analysis_to_json(const Design& design, const GeometricAnalysis& analysis);
/// Per-angle table: shaft_angle_deg, chamber_1_volume_mm3 … chamber_Z_volume_mm3, total_volume_mm3,
/// ideal_flow_L_min.
std::string revolution_to_csv(const GeometricAnalysis& analysis);
/// Summary as rows "quantity,value,unit".
std::string summary_to_csv(const Design& design, const GeometricAnalysis& analysis);
/// The readable report of `gerotor analyze`.
std::string analysis_report_text(const Design& design, const GeometricAnalysis& analysis);

}  // namespace gerotor
