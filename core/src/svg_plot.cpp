// SVG heat maps and line plots.
#include "gerotor/svg_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "gerotor/text.hpp"

namespace gerotor {
namespace {


struct Range {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) low = std::min(low, v), high = std::max(high, v);
  }
  [[nodiscard]] bool empty() const { return !(low <= high); }
  [[nodiscard]] double span() const { return high > low ? high - low : 1.0; }
};

constexpr double left = 90, top = 50, plot_width = 520, plot_height = 400;
const char* font = "font-family=\"DejaVu Sans, sans-serif\"";

std::string frame(const PlotLabels& labels, double total_width) {
  std::string svg = strprintf("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\">\n", total_width,
                              top + plot_height + 70);
  svg += strprintf("<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n");
  svg += strprintf("<text x=\"%.1f\" y=\"28\" %s font-size=\"16\" font-weight=\"bold\">%s</text>\n", left, font,
                   xml_escape(labels.title).c_str());
  svg += strprintf("<text x=\"%.1f\" y=\"%.1f\" %s font-size=\"13\" text-anchor=\"middle\">%s</text>\n",
                   left + plot_width / 2, top + plot_height + 50, font, xml_escape(labels.x_label).c_str());
  svg += strprintf("<text x=\"20\" y=\"%.1f\" %s font-size=\"13\" text-anchor=\"middle\" transform=\"rotate(-90 20 %.1f)\">%s</text>\n",
                   top + plot_height / 2, font, top + plot_height / 2, xml_escape(labels.y_label).c_str());
  return svg;
}

std::string ticks(const Range& x, const Range& y) {
  std::string svg;
  for (int i = 0; i <= 5; ++i) {
    const double fx = i / 5.0;
    svg += strprintf("<text x=\"%.1f\" y=\"%.1f\" %s font-size=\"11\" text-anchor=\"middle\">%.4g</text>\n",
                     left + fx * plot_width, top + plot_height + 18, font, x.low + fx * x.span());
    svg += strprintf("<text x=\"%.1f\" y=\"%.1f\" %s font-size=\"11\" text-anchor=\"end\">%.4g</text>\n", left - 6,
                     top + plot_height - fx * plot_height + 4, font, y.low + fx * y.span());
  }
  svg += strprintf("<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" stroke=\"#222\"/>\n", left, top,
                   plot_width, plot_height);
  return svg;
}

}  // namespace

std::string viridis(double t) {
  static constexpr std::array<std::array<double, 3>, 6> stops = {
      {{68, 1, 84}, {65, 68, 135}, {42, 120, 142}, {34, 168, 132}, {122, 209, 81}, {253, 231, 37}}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  const double x = t * (stops.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(x), stops.size() - 2);
  const double f = x - static_cast<double>(i);
  int rgb[3];
  for (int c = 0; c < 3; ++c) rgb[c] = static_cast<int>(std::lround((1 - f) * stops[i][c] + f * stops[i + 1][c]));
  return strprintf("#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
}

std::string heat_map_svg(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& values,
                         const PlotLabels& labels) {
  Range vr;
  for (double v : values) vr.add(v);
  std::string svg = frame(labels, left + plot_width + 150);
  svg += "<defs><pattern id=\"invalid\" width=\"6\" height=\"6\" patternUnits=\"userSpaceOnUse\"><rect width=\"6\" "
         "height=\"6\" fill=\"#ddd\"/><path d=\"M0,6 L6,0\" stroke=\"#999\"/></pattern></defs>\n";
  const double cell_w = plot_width / static_cast<double>(std::max<std::size_t>(1, x.size()));
  const double cell_h = plot_height / static_cast<double>(std::max<std::size_t>(1, y.size()));
  bool any_invalid = false;
  for (std::size_t iy = 0; iy < y.size(); ++iy) {
    for (std::size_t ix = 0; ix < x.size(); ++ix) {
      const double v = values[iy * x.size() + ix];
      const bool valid = std::isfinite(v);
      any_invalid = any_invalid || !valid;
      svg += strprintf("<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"%s\"><title>%.5g, %.5g: %s</title></rect>\n",
                       left + static_cast<double>(ix) * cell_w, top + plot_height - static_cast<double>(iy + 1) * cell_h,
                       cell_w + 0.3, cell_h + 0.3,
                       valid ? viridis(vr.empty() ? 0.5 : (v - vr.low) / vr.span()).c_str() : "url(#invalid)", x[ix], y[iy],
                       valid ? strprintf("%.6g", v).c_str() : "invalid design");
    }
  }
  // Axes: cells by index (value lists may be uneven), labelled at up to six cell centres.
  auto labels_at = [&](const std::vector<double>& axis, bool horizontal) {
    std::string text;
    const std::size_t n = axis.size(), every = std::max<std::size_t>(1, (n + 5) / 6);
    for (std::size_t i = 0; i < n; i += every) {
      if (horizontal) {
        text += strprintf("<text x=\"%.1f\" y=\"%.1f\" %s font-size=\"11\" text-anchor=\"middle\">%.4g</text>\n",
                          left + (static_cast<double>(i) + 0.5) * cell_w, top + plot_height + 18, font, axis[i]);
      } else {
        text += strprintf("<text x=\"%.1f\" y=\"%.1f\" %s font-size=\"11\" text-anchor=\"end\">%.4g</text>\n", left - 6,
                          top + plot_height - (static_cast<double>(i) + 0.5) * cell_h + 4, font, axis[i]);
      }
    }
    return text;
  };
  svg += labels_at(x, true) + labels_at(y, false);
  svg += strprintf("<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" stroke=\"#222\"/>\n", left,
                   top, plot_width, plot_height);
  // Colour bar.
  const double bar_x = left + plot_width + 30;
  for (int i = 0; i < 40; ++i) {
    svg += strprintf("<rect x=\"%.1f\" y=\"%.2f\" width=\"20\" height=\"%.2f\" fill=\"%s\"/>\n", bar_x,
                     top + plot_height * (39 - i) / 40.0, plot_height / 40.0 + 0.3, viridis((i + 0.5) / 40).c_str());
  }
  if (!vr.empty()) {
    svg += strprintf("<text x=\"%.1f\" y=\"%.1f\" %s font-size=\"11\">%.5g</text>\n", bar_x + 24, top + 10, font, vr.high);
    svg += strprintf("<text x=\"%.1f\" y=\"%.1f\" %s font-size=\"11\">%.5g</text>\n", bar_x + 24, top + plot_height, font, vr.low);
  }
  svg += strprintf("<text x=\"%.1f\" y=\"%.1f\" %s font-size=\"12\" transform=\"rotate(-90 %.1f %.1f)\" text-anchor=\"middle\">%s</text>\n",
                   bar_x + 70, top + plot_height / 2, font, bar_x + 70, top + plot_height / 2, xml_escape(labels.value_label).c_str());
  if (any_invalid) {
    svg += strprintf("<rect x=\"%.1f\" y=\"%.1f\" width=\"14\" height=\"14\" fill=\"url(#invalid)\" stroke=\"#999\"/>"
                     "<text x=\"%.1f\" y=\"%.1f\" %s font-size=\"11\">invalid design</text>\n",
                     left, top + plot_height + 56, left + 20, top + plot_height + 67, font);
  }
  svg += "</svg>\n";
  return svg;
}

std::string line_plot_svg(const std::vector<double>& x, const std::vector<double>& values, const PlotLabels& labels) {
  Range xr, vr;
  for (double v : x) xr.add(v);
  for (double v : values) vr.add(v);
  if (vr.empty()) vr.add(0), vr.add(1);
  std::string svg = frame(labels, left + plot_width + 40);
  svg += ticks(xr, vr);
  std::string path;
  bool pen_down = false;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double px = left + (x[i] - xr.low) / xr.span() * plot_width;
    if (!std::isfinite(values[i])) {
      svg += strprintf("<text x=\"%.1f\" y=\"%.1f\" %s font-size=\"12\" fill=\"#c00\" text-anchor=\"middle\">x</text>\n", px,
                       top + plot_height - 4, font);
      pen_down = false;
      continue;
    }
    const double py = top + plot_height - (values[i] - vr.low) / vr.span() * plot_height;
    path += strprintf("%s%.2f,%.2f ", pen_down ? "L" : "M", px, py);
    svg += strprintf("<circle cx=\"%.2f\" cy=\"%.2f\" r=\"2.5\" fill=\"#2a788e\"/>\n", px, py);
    pen_down = true;
  }
  svg += strprintf("<path d=\"%s\" fill=\"none\" stroke=\"#2a788e\" stroke-width=\"2\"/>\n", path.c_str());
  svg += "</svg>\n";
  return svg;
}

}  // namespace gerotor
