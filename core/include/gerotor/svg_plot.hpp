// Small SVG plots for sweeps and maps: a heat map over two axes and a line plot over one, with
// labelled axes and a colour bar; cells or points without a value (invalid designs) are shown as such.
#pragma once

#include <string>
#include <utility>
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

/// Feasible-region map: cells with a value are coloured by it (viridis); cells without one (NaN) by
/// the rule in `rules` (same layout as values) they break, one colour per rule, named in a legend with
/// its cell count; the boundary between valid and invalid cells is drawn as a thick line.
std::string feasibility_map_svg(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& values,
                                const std::vector<std::string>& rules, const PlotLabels& labels);

struct HistogramPanel {
  std::string label;           ///< quantity and unit
  std::vector<double> values;  ///< finite samples
  double nominal = 0;          ///< marked by a red line
  double low_marker = 0, high_marker = 0;  ///< e.g. P5 and P95, dashed lines
};
/// Histograms side by side (three per row), each with its own axis.
std::string histograms_svg(const std::vector<HistogramPanel>& panels, const std::string& title, int bins = 30);

/// Scatter of background points (grey) and highlighted points (coloured, joined in x order), e.g. every
/// feasible design evaluated and the Pareto front; `marked` (indices into the highlighted) circled and numbered.
std::string scatter_svg(const std::vector<std::pair<double, double>>& background,
                        const std::vector<std::pair<double, double>>& highlighted, const std::vector<std::size_t>& marked,
                        const PlotLabels& labels);

}  // namespace gerotor
