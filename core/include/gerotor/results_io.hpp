// Machine-readable and human-readable results of an analysis. Key names carry their units; the schema
// is documented in docs/results-schema.md.
#pragma once

#include <string>

#include "gerotor/analyze.hpp"

namespace gerotor {

inline constexpr const char* analysis_format = "gerotor-studio-analysis";
inline constexpr int analysis_format_version = 1;

/// Summary and per-angle table as JSON (format "gerotor-studio-analysis", version 1).
std::string analysis_to_json(const Analysis& analysis);
/// Per-angle table: shaft_angle_deg, chamber_k_volume_mm3, total_volume_mm3, ideal_flow_L_min,
/// theoretical_flow_L_min (real ports), real_flow_L_min (headline model), chamber_k_inlet_mm2,
/// chamber_k_outlet_mm2 (port overlaps).
std::string revolution_to_csv(const Analysis& analysis);
/// Summary as rows "quantity,value,unit".
std::string summary_to_csv(const Analysis& analysis);
/// The readable report of `gerotor analyze`.
std::string analysis_report_text(const Analysis& analysis);
/// The per-chamber torque table at one angle (like the paper's Table 1), as text and as JSON.
std::string torque_table_text(const TorqueTable& table);
std::string torque_table_json(const TorqueTable& table);
/// The torque table as CSV: one row per chamber (numbered from 1), then the sums; the same fields and
/// units as torque_table_json (forces N, torques N·mm opposing the rotation, pressure bar).
std::string torque_table_csv(const TorqueTable& table);

// The contact analysis (`gerotor analyze --contact`; docs/results-schema.md §Contact analysis).
inline constexpr const char* contact_format = "gerotor-studio-contact";
inline constexpr int contact_format_version = 1;
/// Summary, assumptions, materials, warnings and the per-angle table as JSON (format "gerotor-studio-contact").
std::string contact_to_json(const Analysis& analysis);
/// The per-angle table: shaft_angle_deg, load_torque_Nmm, …, lobe_k_normal_force_N.
std::string contact_revolution_to_csv(const Analysis& analysis);
/// The contact summary as rows "quantity,value,unit".
std::string contact_summary_to_csv(const Analysis& analysis);
/// The readable report of `gerotor analyze --contact`.
std::string contact_report_text(const Analysis& analysis);

// The face films (`gerotor analyze --face-films`; docs/results-schema.md §Face films). Each needs
// analysis.face_films() to have succeeded.
inline constexpr const char* face_film_format = "gerotor-studio-face-films";
inline constexpr int face_film_format_version = 1;
/// Settings, model notes, one entry per face and the summary as JSON (format "gerotor-studio-face-films").
std::string face_films_to_json(const Analysis& analysis);
/// One row per face: rotor, side, flows (L/min), film area, torques, axial force and its centre.
std::string face_films_to_csv(const Analysis& analysis);
/// The summary as rows "quantity,value,unit".
std::string face_film_summary_to_csv(const Analysis& analysis);
/// The readable report of `gerotor analyze --face-films`.
std::string face_films_report_text(const Analysis& analysis);

// The chamber dynamics (`gerotor analyze --dynamics`; docs/results-schema.md §Chamber dynamics). Each
// needs analysis.dynamics() to have succeeded.
inline constexpr const char* dynamics_format = "gerotor-studio-dynamics";
inline constexpr int dynamics_format_version = 1;
/// Fluid, settings, model notes, summary and the per-angle chamber pressures as JSON.
std::string dynamics_to_json(const Analysis& analysis);
/// The per-angle table: shaft_angle_deg, delivered and inlet flow (L/min), shaft torque (N.mm), each
/// chamber's pressure (bar), void fraction and port flows (L/min).
std::string dynamics_revolution_to_csv(const Analysis& analysis);
/// The summary as rows "quantity,value,unit".
std::string dynamics_summary_to_csv(const Analysis& analysis);
/// The readable report of `gerotor analyze --dynamics`.
std::string dynamics_report_text(const Analysis& analysis);

}  // namespace gerotor
