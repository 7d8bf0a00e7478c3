// SVG rendering of the rotor pair. The geometry is drawn in a group with y flipped (SVG's y points
// down); text is placed outside that group at flipped coordinates so it reads normally.
#include "gerotor/profile_svg.hpp"

#include <algorithm>
#include <cmath>

#include "gerotor/polygon.hpp"
#include "gerotor/svg_plot.hpp"
#include "gerotor/text.hpp"
#include "gerotor/units.hpp"

namespace gerotor {
namespace {



std::string path_of(const std::vector<Vec2>& points) {
  std::string d;
  for (std::size_t i = 0; i < points.size(); ++i) {
    d += strprintf("%s%.5f,%.5f ", i == 0 ? "M" : "L", points[i].x / units::mm, points[i].y / units::mm);
  }
  d += "Z ";
  return d;
}

std::string circle_path(Vec2 centre, double radius) {
  const double cx = centre.x / units::mm, cy = centre.y / units::mm, r = radius / units::mm;
  return strprintf("M%.5f,%.5f A%.5f,%.5f 0 1 0 %.5f,%.5f A%.5f,%.5f 0 1 0 %.5f,%.5f Z ", cx + r, cy, r, r, cx - r,
                   cy, r, r, cx + r, cy);
}


}  // namespace

std::string render_profile_svg(const Analysis& analysis, const ProfileSvgOptions& options) {
  const Design& design = analysis.design();
  const RotorPair& rotors = analysis.rotors();
  const double volume_scale_min_m3 = analysis.geometry().summary.minimum.volume_m3;
  const double volume_scale_max_m3 = analysis.geometry().summary.maximum.volume_m3;
  const RotorGeometry& g = rotors.geometry();
  const double phi = options.shaft_angle_rad;
  const double outer_radius_mm = 0.5 * g.outer_diameter_m / units::mm;
  const double margin = 0.08 * outer_radius_mm;
  // Frame: the outer rotor's outside circle centred at (e, 0), plus room for the legend on the right.
  const double left = g.eccentricity_m / units::mm - outer_radius_mm - margin;
  const double top = -(outer_radius_mm + margin) - 0.12 * outer_radius_mm;
  const double width = 2 * (outer_radius_mm + margin) + 0.45 * outer_radius_mm;
  const double height = 2 * (outer_radius_mm + margin) + 0.2 * outer_radius_mm;
  const double unit = outer_radius_mm / 60.0;  // size of marks and text, relative to the drawing
  const int pixel_height = static_cast<int>(options.pixel_width * height / width);

  std::string svg;
  svg += strprintf("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" viewBox=\"%.4f %.4f %.4f %.4f\">\n",
                   options.pixel_width, pixel_height, left, top, width, height);
  svg += strprintf("<rect x=\"%.4f\" y=\"%.4f\" width=\"%.4f\" height=\"%.4f\" fill=\"white\"/>\n", left, top, width, height);
  svg += "<g transform=\"scale(1,-1)\">\n";

  // Outer rotor: outside circle minus the profile.
  svg += strprintf("<path d=\"%s%s\" fill=\"#c9d3de\" fill-rule=\"evenodd\" stroke=\"#2f3e4e\" stroke-width=\"%.4f\"/>\n",
                   circle_path(rotors.outer_centre(), 0.5 * g.outer_diameter_m).c_str(),
                   path_of(rotors.outer_outline(phi)).c_str(), 0.15 * unit);
  // Ports in the plate behind the rotors, seen through the chambers.
  for (const auto& [port, colour] : {std::pair{&analysis.ports().inlet, "#3a86ff"}, std::pair{&analysis.ports().outlet, "#ff5a36"}}) {
    if (port->size() < 3) continue;
    svg += strprintf("<path d=\"%s\" fill=\"none\" stroke=\"%s\" stroke-width=\"%.4f\" stroke-dasharray=\"%.4f %.4f\"/>\n",
                     path_of(*port).c_str(), colour, 0.35 * unit, 1.2 * unit, 0.5 * unit);
  }
  // Chambers coloured by volume.
  const auto polygons = rotors.chamber_polygons(phi);
  std::vector<double> areas;
  rotors.chamber_areas(phi, areas);
  const double span = volume_scale_max_m3 - volume_scale_min_m3;
  for (std::size_t k = 0; k < polygons.size(); ++k) {
    const double volume = areas[k] * g.width_m;
    const double t = span > 0 ? (volume - volume_scale_min_m3) / span : 0.5;
    svg += strprintf("<path d=\"%s\" fill=\"%s\" fill-opacity=\"0.85\" stroke=\"#1d2b38\" stroke-width=\"%.4f\"/>\n",
                     path_of(polygons[k]).c_str(), viridis(t).c_str(), 0.05 * unit);
  }
  // Inner rotor: profile minus bore.
  svg += strprintf("<path d=\"%s%s\" fill=\"#e9c46a\" fill-rule=\"evenodd\" stroke=\"#7a5a1c\" stroke-width=\"%.4f\"/>\n",
                   path_of(rotors.inner_outline(phi)).c_str(),
                   circle_path(rotors.inner_centre(), 0.5 * g.bore_diameter_m).c_str(), 0.15 * unit);
  // Line of centres, centres, pitch point.
  const Vec2 pitch = rotors.pitch_point();
  svg += strprintf("<line x1=\"%.4f\" y1=\"0\" x2=\"%.4f\" y2=\"0\" stroke=\"#555\" stroke-width=\"%.4f\" "
                   "stroke-dasharray=\"%.4f %.4f\"/>\n",
                   -outer_radius_mm, outer_radius_mm + g.eccentricity_m / units::mm, 0.08 * unit, unit, 0.6 * unit);
  for (const Vec2 c : {rotors.inner_centre(), rotors.outer_centre()}) {
    const double x = c.x / units::mm, y = c.y / units::mm;
    svg += strprintf("<path d=\"M%.4f,%.4f L%.4f,%.4f M%.4f,%.4f L%.4f,%.4f\" stroke=\"#111\" stroke-width=\"%.4f\"/>\n",
                     x - unit, y, x + unit, y, x, y - unit, x, y + unit, 0.12 * unit);
  }
  svg += strprintf("<circle cx=\"%.4f\" cy=\"0\" r=\"%.4f\" fill=\"#111\"/>\n", pitch.x / units::mm, 0.45 * unit);
  // Contact points.
  const MeshState state = rotors.mesh_state(phi);
  for (const Vec2 q : state.contact_points) {
    svg += strprintf("<circle cx=\"%.4f\" cy=\"%.4f\" r=\"%.4f\" fill=\"#d62828\" stroke=\"white\" stroke-width=\"%.4f\"/>\n",
                     q.x / units::mm, q.y / units::mm, 0.55 * unit, 0.1 * unit);
  }
  svg += "</g>\n";

  // Text (unflipped): chamber numbers, labels, title and legend.
  const double font = 1.6 * unit;
  for (std::size_t k = 0; k < polygons.size(); ++k) {
    const Vec2 c = centroid(polygons[k]);
    svg += strprintf("<text x=\"%.4f\" y=\"%.4f\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"%.4f\" "
                     "text-anchor=\"middle\" dominant-baseline=\"middle\" fill=\"#111\">%zu</text>\n",
                     c.x / units::mm, -c.y / units::mm, font, k + 1);
  }
  svg += strprintf("<text x=\"%.4f\" y=\"%.4f\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"%.4f\" fill=\"#111\">I</text>\n",
                   pitch.x / units::mm + 0.6 * unit, -1.0 * unit, font);
  const std::string title = strprintf("%s  |  Z = %d, %s outer rotor  |  shaft angle %.2f deg",
                                      design.name.empty() ? "design" : design.name.c_str(), g.tooth_count,
                                      g.outer_kind == OuterRotorKind::circular_arc ? "circular-arc" : "conjugate",
                                      phi / units::degree);
  svg += strprintf("<text x=\"%.4f\" y=\"%.4f\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"%.4f\" "
                   "font-weight=\"bold\" fill=\"#111\">%s</text>\n",
                   left + 0.5 * margin, top + 2.2 * font, 1.25 * font, xml_escape(title).c_str());
  // Legend: colour bar of chamber volume.
  const double bar_x = left + width - 0.3 * outer_radius_mm;
  const double bar_top = -0.7 * outer_radius_mm, bar_height = 1.4 * outer_radius_mm, bar_width = 0.06 * outer_radius_mm;
  constexpr int bands = 24;
  for (int i = 0; i < bands; ++i) {
    svg += strprintf("<rect x=\"%.4f\" y=\"%.4f\" width=\"%.4f\" height=\"%.4f\" fill=\"%s\"/>\n", bar_x,
                     bar_top + bar_height * (bands - 1 - i) / bands, bar_width, bar_height / bands + 0.01,
                     viridis((i + 0.5) / bands).c_str());
  }
  svg += strprintf("<text x=\"%.4f\" y=\"%.4f\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"%.4f\" fill=\"#111\">%.1f mm3</text>\n",
                   bar_x - 0.02 * outer_radius_mm, bar_top - 0.6 * font, font, volume_scale_max_m3 / units::mm3);
  svg += strprintf("<text x=\"%.4f\" y=\"%.4f\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"%.4f\" fill=\"#111\">%.1f mm3</text>\n",
                   bar_x - 0.02 * outer_radius_mm, bar_top + bar_height + 1.3 * font, font, volume_scale_min_m3 / units::mm3);
  svg += strprintf("<text x=\"%.4f\" y=\"%.4f\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"%.4f\" fill=\"#111\" "
                   "transform=\"rotate(-90 %.4f %.4f)\">chamber volume</text>\n",
                   bar_x - 0.6 * font, bar_top + 0.5 * bar_height + 3 * font, font, bar_x - 0.6 * font,
                   bar_top + 0.5 * bar_height + 3 * font);
  svg += strprintf("<text x=\"%.4f\" y=\"%.4f\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"%.4f\" fill=\"#444\">"
                   "red dots: contacts; I: pitch point; +: rotor centres; dashed: inlet (blue), outlet (red) ports; "
                   "rotation counterclockwise</text>\n",
                   left + 0.5 * margin, top + height - 0.8 * font, 0.85 * font);
  svg += "</svg>\n";
  return svg;
}

}  // namespace gerotor
