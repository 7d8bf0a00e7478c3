// Small SVG plots for sweeps and maps: a heat map over two axes and a line plot over one, with
// labelled axes and a colour bar; cells or points without a value (invalid designs) are shown as such.
#pragma once

#include <string>
#include <vector>

namespace gerotor {

/// Viridis colour map at t ∈ [0, 1] as "#rrggbb" (t outside is clamped; NaN gives the low end).
std::string viridis(double t);

struct PlotLabels {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::string value_label;  ///< the colour bar's (heat map) or the y axis' (line plot)
};

/// values[iy * x.size() + ix]; NaN marks an invalid point (drawn hatched grey, named in the legend).
std::string heat_map_svg(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& values,
                         const PlotLabels& labels);
/// values[i] over x[i]; NaN points are left out and marked on the axis.
std::string line_plot_svg(const std::vector<double>& x, const std::vector<double>& values, const PlotLabels& labels);

}  // namespace gerotor
