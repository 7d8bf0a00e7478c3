// The GUI's clearance map, as data (see clearance_map.hpp).
#include "gerotor/clearance_map.hpp"

#include <cstring>
#include <limits>

#include "gerotor/units.hpp"

namespace gerotor {

std::vector<double> clearance_map_axis_values(double current_um) {
  const double low = current_um > 0 ? 0.2 * current_um : 5.0;
  const double high = current_um > 0 ? 3.0 * current_um : 105.0;
  std::vector<double> values(clearance_map_size);
  const int n = static_cast<int>(clearance_map_size);
  for (int i = 0; i < n; ++i) values[static_cast<std::size_t>(i)] = low + (high - low) * i / (n - 1);
  return values;
}

std::vector<SweepAxis> clearance_map_axes(const Design& design) {
  return {SweepAxis{"jp", "um", units::um, clearance_map_axis_values(design.geometry.profile_clearance_m / units::um)},
          SweepAxis{"jc", "um", units::um, clearance_map_axis_values(design.geometry.axial_clearance_m / units::um)}};
}

std::vector<std::string> clearance_map_metrics() {
  std::vector<std::string> names;
  for (const StudyMetric& m : study_metrics()) {
    if (m.on_clearance_map) names.emplace_back(m.name);
  }
  return names;
}

std::vector<double> map_grid(const SweepResult& map, std::size_t metric) {
  if (map.axes.size() != 2) return {};
  const std::size_t nx = map.axes[0].values.size(), ny = map.axes[1].values.size();
  if (map.points.size() != nx * ny) return {};
  std::vector<double> values(nx * ny, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t ix = 0; ix < nx; ++ix) {
    for (std::size_t iy = 0; iy < ny; ++iy) {
      const SweepPoint& p = map.points[ix * ny + iy];
      if (p.valid() && metric < p.metrics.size()) values[iy * nx + ix] = p.metrics[metric];
    }
  }
  return values;
}

std::string map_value_label(const StudyMetric& metric) {
  const bool unitless = *metric.unit == '\0' || std::strcmp(metric.unit, "1") == 0;
  return unitless ? std::string(metric.name) : std::string(metric.name) + " (" + metric.unit + ")";
}

}  // namespace gerotor
