// The jp × jc clearance map the desktop application draws (like the paper's Fig. 16): its axes around
// the design's clearances, the metrics it offers, and its values as a grid to draw.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "gerotor/design.hpp"
#include "gerotor/sweep.hpp"

namespace gerotor {

/// Points along each axis of the clearance map.
inline constexpr std::size_t clearance_map_size = 41;

/// clearance_map_size values, evenly from 0.2 to 3 times the current clearance (in µm), or from 5 to
/// 105 µm when it is zero.
std::vector<double> clearance_map_axis_values(double current_um);
/// The two axes of the map of this design: jp (µm) first, then jc (µm).
std::vector<SweepAxis> clearance_map_axes(const Design& design);
/// The study metrics the map offers: those that vary with the clearances (StudyMetric::on_clearance_map),
/// in table order.
std::vector<std::string> clearance_map_metrics();
/// The metric's values over a two-axis sweep as a grid to draw: rows along the second axis, the first
/// axis fastest (the transpose of the sweep's order, whose last axis is fastest); NaN where a point is
/// not valid. `metric` indexes study_metrics(). Empty unless the sweep is whole and has two axes.
std::vector<double> map_grid(const SweepResult& map, std::size_t metric);
/// The colour bar's label: "eta_vol", "real_flow (L/min)" (no unit for a fraction or pure number).
std::string map_value_label(const StudyMetric& metric);

}  // namespace gerotor
