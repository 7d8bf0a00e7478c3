// Kidney ports, exact chamber–port overlaps (port_overlap.hpp), connections and pressure sides; Clipper for
// the port-on-port check and the tests' independent polygon overlaps.
#include "gerotor/ports.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <polyclipping/clipper.hpp>

#include "gerotor/angle_walk.hpp"
#include "gerotor/polygon.hpp"
#include "gerotor/port_overlap.hpp"
#include "gerotor/text.hpp"

namespace gerotor {
namespace {

constexpr double pi = std::numbers::pi;
ClipperLib::Path to_path(const std::vector<Vec2>& polygon, double scale) {
  ClipperLib::Path path;
  path.reserve(polygon.size());
  for (const Vec2 p : polygon) {
    path.emplace_back(static_cast<ClipperLib::cInt>(std::llround(p.x * scale)), static_cast<ClipperLib::cInt>(std::llround(p.y * scale)));
  }
  return path;
}

struct Box {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
};
Box bounds(const std::vector<Vec2>& polygon) {
  Box b;
  for (const Vec2 p : polygon) {
    b.x0 = std::min(b.x0, p.x), b.x1 = std::max(b.x1, p.x);
    b.y0 = std::min(b.y0, p.y), b.y1 = std::max(b.y1, p.y);
  }
  return b;
}
bool disjoint(const Box& a, const Box& b) { return a.x1 < b.x0 || b.x1 < a.x0 || a.y1 < b.y0 || b.y1 < a.y0; }

double angle_about(Vec2 point, Vec2 centre) { return std::atan2(point.y - centre.y, point.x - centre.x); }

/// Largest |polar angle − centre angle| about `centre` over the polygon's vertices.
double half_width(const std::vector<Vec2>& polygon, Vec2 centre, double centre_angle) {
  // The point farthest in angle from the centre line, found by cross products (the directions turned
  // onto that line and folded into its upper side, where the angle grows as cross(best, v) > 0); then
  // its angle, as for every point before.
  if (polygon.empty()) return 0;
  const Vec2 back = polar(1, -centre_angle);
  const Vec2* widest = &polygon.front();
  Vec2 best{1, 0};
  for (const Vec2& p : polygon) {
    Vec2 v = rotate(p - centre, back.x, back.y);
    v.y = std::abs(v.y);
    if (cross(best, v) > 0) best = v, widest = &p;
  }
  return std::abs(std::remainder(angle_about(*widest, centre) - centre_angle, 2 * pi));
}

/// Kidney between the circle of radius r_inner about the origin and that of radius r_outer about
/// `outer_centre`, from ray angle a to b about `outer_centre` (a < b), counterclockwise.
std::vector<Vec2> kidney(Vec2 outer_centre, double r_inner, double r_outer, double a, double b) {
  constexpr double max_step = 2.0 * pi / 180;  // outer chords circumscribed, inner ones inscribed: both lie outside the band
  std::vector<Vec2> polygon;
  const int n_outer = std::max(4, static_cast<int>(std::ceil((b - a) / max_step)));
  const double step = (b - a) / n_outer;
  const double circumscribed = r_outer / std::cos(0.5 * step);  // chords outside the circle
  polygon.push_back(outer_centre + polar(r_outer, a));
  AngleWalk outer_walk(a + step, step);
  for (int i = 1; i < n_outer; ++i) polygon.push_back(outer_centre + circumscribed * outer_walk.next());
  polygon.push_back(outer_centre + polar(r_outer, b));
  const Vec2 inner_b = ray_exit_from_circle(outer_centre, b, r_inner), inner_a = ray_exit_from_circle(outer_centre, a, r_inner);
  double start = std::atan2(inner_b.y, inner_b.x), end = std::atan2(inner_a.y, inner_a.x);
  while (end > start) end -= 2 * pi;  // clockwise about the origin, from b's end back to a's
  while (start - end > 2 * pi) end += 2 * pi;
  const int n_inner = std::max(4, static_cast<int>(std::ceil((start - end) / max_step)));
  AngleWalk inner_walk(start, (end - start) / n_inner);
  for (int i = 0; i < n_inner; ++i) polygon.push_back(r_inner * inner_walk.next());
  polygon.push_back(polar(r_inner, end));
  return polygon;
}

double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double length_squared = norm_squared(d);
  const double t = length_squared > 0 ? std::clamp(dot(p - a, d) / length_squared, 0.0, 1.0) : 0.0;
  return norm(p - (a + t * d));
}

}  // namespace

std::array<PortRegion, 2> port_regions(const PortGeometry& ports) {
  return {PortRegion{ports.inlet_open_rad, ports.inlet_close_rad, ports.inner_radius_m, ports.outer_radius_m,
                     polar(1, ports.inlet_open_rad), polar(1, ports.inlet_close_rad)},
          PortRegion{ports.outlet_open_rad, ports.outlet_close_rad, ports.inner_radius_m, ports.outer_radius_m,
                     polar(1, ports.outlet_open_rad), polar(1, ports.outlet_close_rad)}};
}

Vec2 ray_exit_from_circle(Vec2 origin, double angle, double r) {
  const Vec2 u = polar(1, angle);
  const double ou = dot(origin, u);
  return origin + (-ou + std::sqrt(ou * ou - norm_squared(origin) + r * r)) * u;
}

double intersection_area_m2(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double grid_m) {
  if (a.size() < 3 || b.size() < 3 || disjoint(bounds(a), bounds(b))) return 0.0;
  const double clipper_scale = 1 / grid_m;
  ClipperLib::Clipper clipper;
  clipper.AddPath(to_path(a, clipper_scale), ClipperLib::ptSubject, true);
  clipper.AddPath(to_path(b, clipper_scale), ClipperLib::ptClip, true);
  ClipperLib::Paths result;
  clipper.Execute(ClipperLib::ctIntersection, result, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  double area = 0;
  for (const auto& path : result) area += ClipperLib::Area(path);
  return std::abs(area) / (clipper_scale * clipper_scale);
}

double least_distance_m(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double x_split, int side) {
  auto on_side = [&](Vec2 p) { return side > 0 ? p.x > x_split : p.x < x_split; };
  double least = std::numeric_limits<double>::infinity();
  auto scan = [&](const std::vector<Vec2>& points, const std::vector<Vec2>& segments) {
    for (const Vec2 p : points) {
      if (!on_side(p)) continue;
      for (std::size_t i = 0; i < segments.size(); ++i) {
        const Vec2 s0 = segments[i], s1 = segments[(i + 1) % segments.size()];
        if (!on_side(s0) && !on_side(s1)) continue;
        least = std::min(least, point_segment_distance(p, s0, s1));
      }
    }
  };
  scan(a, b);
  scan(b, a);
  return least;
}

Result<PortGeometry> build_ports(const RotorPair& rotors, const PortSettings& settings) {
  const RotorGeometry& g = rotors.geometry();
  const int Z = rotors.tooth_count();
  PortGeometry ports;
  ports.inner_radius_m = settings.inner_radius_m > 0 ? settings.inner_radius_m : rotors.inner().root_radius_m();
  ports.outer_radius_m = settings.outer_radius_m > 0 ? settings.outer_radius_m : rotors.outer().root_radius_m();
  const Vec2 outer_centre = rotors.outer_centre();
  const double values[] = {settings.extra_land_rad, settings.outlet_open_advance_rad, settings.outlet_close_delay_rad,
                           settings.inlet_open_advance_rad, settings.inlet_close_delay_rad, settings.inner_radius_m,
                           settings.outer_radius_m};
  if (!std::all_of(std::begin(values), std::end(values), [](double v) { return std::isfinite(v); })) {
    return Result<PortGeometry>::failure(rule::port_geometry, "every port setting must be a finite number");
  }
  if (settings.inner_radius_m < 0 || settings.outer_radius_m < 0) {
    return Result<PortGeometry>::failure(
        rule::port_geometry, strprintf("port radii must not be negative (inner %g mm, outer %g mm; 0 = from the rotors)",
                                       settings.inner_radius_m / units::mm, settings.outer_radius_m / units::mm));
  }
  const double bore_radius = 0.5 * g.bore_diameter_m;
  if (ports.inner_radius_m < std::max(bore_radius, g.eccentricity_m)) {
    return Result<PortGeometry>::failure(
        rule::port_geometry, strprintf("the ports' inner radius %g mm must be at least the shaft bore radius %g mm and the "
                                       "eccentricity %g mm", ports.inner_radius_m / units::mm, bore_radius / units::mm,
                                       g.eccentricity_m / units::mm));
  }
  if (ports.outer_radius_m > 0.5 * g.outer_diameter_m) {
    return Result<PortGeometry>::failure(
        rule::port_geometry, strprintf("the ports' outer radius %g mm must not exceed the outer rotor's radius %g mm",
                                       ports.outer_radius_m / units::mm, 0.5 * g.outer_diameter_m / units::mm));
  }
  if (!(ports.inner_radius_m + g.eccentricity_m < ports.outer_radius_m)) {
    return Result<PortGeometry>::failure(
        rule::port_geometry, strprintf("port radial bounds are empty: inner %g mm (about the inner centre) must be "
                                       "below outer %g mm (about the outer centre) minus e = %g mm",
                                       ports.inner_radius_m / units::mm, ports.outer_radius_m / units::mm,
                                       g.eccentricity_m / units::mm));
  }
  // Extreme chambers: chamber 0 is smallest at φ = π (gap centred at 180°) and largest at
  // φ = −π/(Z−1) (gap centred at 0°).
  ports.smallest_chamber_half_width_rad = half_width(rotors.chamber_polygon(0, pi), outer_centre, pi);
  ports.largest_chamber_half_width_rad = half_width(rotors.chamber_polygon(0, -pi / (Z - 1)), outer_centre, 0.0);
  const double seal = 1e-6;  // rad: the extreme chamber is sealed at the extreme instant, not open to both
  const double half_land = 0.5 * settings.extra_land_rad;
  ports.outlet_open_rad = ports.largest_chamber_half_width_rad + seal + half_land - settings.outlet_open_advance_rad;
  ports.outlet_close_rad = pi - ports.smallest_chamber_half_width_rad - seal - half_land + settings.outlet_close_delay_rad;
  ports.inlet_open_rad = pi + ports.smallest_chamber_half_width_rad + seal + half_land - settings.inlet_open_advance_rad;
  ports.inlet_close_rad = 2 * pi - ports.largest_chamber_half_width_rad - seal - half_land + settings.inlet_close_delay_rad;
  const double outlet_span = ports.outlet_close_rad - ports.outlet_open_rad;
  const double inlet_span = ports.inlet_close_rad - ports.inlet_open_rad;
  for (const auto& [name, span] : {std::pair{"outlet", outlet_span}, std::pair{"inlet", inlet_span}}) {
    if (!(span > 1 * units::degree && span <= pi)) {
      return Result<PortGeometry>::failure(
          rule::port_geometry, strprintf("the %s port would span %.4g deg about the outer centre; it must span more "
                                         "than 1 deg and at most 180 deg (check the lands, advances and delays)",
                                         name, span / units::degree));
    }
  }
  ports.outlet = kidney(outer_centre, ports.inner_radius_m, ports.outer_radius_m, ports.outlet_open_rad, ports.outlet_close_rad);
  ports.inlet = kidney(outer_centre, ports.inner_radius_m, ports.outer_radius_m, ports.inlet_open_rad, ports.inlet_close_rad);
  ports.outlet_area_m2 = signed_area(ports.outlet);
  ports.inlet_area_m2 = signed_area(ports.inlet);
  const double overlap = intersection_area_m2(ports.inlet, ports.outlet);
  if (overlap > 1e-9 * ports.outlet_area_m2) {
    return Result<PortGeometry>::failure(
        rule::ports_overlap, strprintf("the inlet and outlet ports overlap by %.4g mm2 (check the lands, advances, delays "
                                       "and radial bounds)", overlap / units::mm2));
  }
  // The ports face each other across each land with their radial edges: the least distance between
  // the two edge segments (they do not cross: the ports do not overlap).
  auto edge = [&](double angle) {
    return std::pair{ray_exit_from_circle(outer_centre, angle, ports.inner_radius_m),
                     outer_centre + polar(ports.outer_radius_m, angle)};
  };
  auto segment_distance = [](std::pair<Vec2, Vec2> a, std::pair<Vec2, Vec2> b) {
    return std::min({point_segment_distance(a.first, b.first, b.second), point_segment_distance(a.second, b.first, b.second),
                     point_segment_distance(b.first, a.first, a.second), point_segment_distance(b.second, a.first, a.second)});
  };
  ports.land_length_at_largest_m = segment_distance(edge(ports.outlet_open_rad), edge(ports.inlet_close_rad));
  ports.land_length_at_smallest_m = segment_distance(edge(ports.outlet_close_rad), edge(ports.inlet_open_rad));
  const double outside_radius = 0.5 * g.outer_diameter_m;
  ports.film_width_at_largest_m = g.eccentricity_m + outside_radius - bore_radius;
  ports.film_width_at_smallest_m = outside_radius - g.eccentricity_m - bore_radius;
  const double figures[] = {ports.inlet_area_m2, ports.outlet_area_m2, ports.land_length_at_largest_m,
                            ports.land_length_at_smallest_m};
  if (!std::all_of(std::begin(figures), std::end(figures), [](double v) { return std::isfinite(v) && v > 0; })) {
    return Result<PortGeometry>::failure(rule::port_geometry, "the port geometry degenerates (an empty port or land)");
  }
  return ports;
}

double connection_threshold_m2(const RotorPair& rotors) {
  const int Z = rotors.tooth_count();
  return connection_threshold_fraction * rotors.chamber_area(0, -pi / (Z - 1));  // chamber 0 at its largest
}

Result<PortTable> port_table(const RotorPair& rotors, const PortGeometry& ports) {
  const int Z = rotors.tooth_count();
  const double step = rotors.resolution().angular_step_rad;
  const auto count = static_cast<std::size_t>(std::llround(2 * pi / step));
  PortTable table;
  table.chamber_count = Z;
  table.shaft_angle_rad.resize(count);
  for (std::size_t j = 0; j < count; ++j) table.shaft_angle_rad[j] = 2 * pi * static_cast<double>(j) / static_cast<double>(count);
  const std::size_t cells = count * static_cast<std::size_t>(Z);

  // Chamber k at φ is chamber 0 at φ + 2πk/(Z−1) (one inner and one outer pitch on), a whole number
  // of steps (revolution_step_rad): one pass of chamber 0 over its cycle serves every chamber.
  const double shift_steps = 2 * pi / (Z - 1) / step;
  if (std::abs(shift_steps - std::round(shift_steps)) > 1e-9 * shift_steps || shift_steps < 0.5) {
    return Result<PortTable>::failure(rule::internal_error,
                                      strprintf("the angular step %.6g deg is not a whole fraction of the flow period",
                                                step / units::degree));
  }
  const auto shift = static_cast<std::size_t>(std::llround(shift_steps));
  const std::size_t cycle = shift * static_cast<std::size_t>(Z);  // chamber 0's cycle in steps
  // Exact overlaps (port_overlap.hpp): Green's theorem on the chamber's true boundary, no polygons.
  const ExactPortOverlap exact(rotors);
  const std::array<PortRegion, 2> regions = port_regions(ports);
  // Chamber 0 at φ_m = m·Δφ has its contacts at grid indices −m and N − m (θ_0 and θ_1).
  const ContactGrid& grid = rotors.contact_grid();
  std::vector<double> inlet(cycle), outlet(cycle);
  std::array<EdgeTrack, 4> tracks{};  // each edge's crossing, step to step
  AngleWalk shaft_turn(0, step), gap_turn(0, step * (Z - 1) / Z);  // e^{iφ_m}, e^{iφ_ext,m} (chamber 0's gap)
  ContactGrid::Descent first_contacts(grid, rotors.inner(), grid.index(0, 0)), second_contacts(grid, rotors.inner(), grid.index(1, 0));
  for (std::size_t m = 0; m < cycle; ++m) {
    double areas[2];
    const auto phase = static_cast<long long>(m);
    for (EdgeTrack& track : tracks) track.current = phase;
    const ExactPortOverlap::Turns turns{shaft_turn.next(), gap_turn.next()};
    exact.overlaps_m2(0, static_cast<double>(m) * step, first_contacts.next(), second_contacts.next(), regions.data(), areas, 2,
                      tracks.data(), &turns);
    inlet[m] = areas[0], outlet[m] = areas[1];
  }

  // Connections, with a threshold above Clipper's 1 nm rounding; cross-connection is a design error.
  // By phase: a cell has its chamber-0 phase's state.
  const double threshold = connection_threshold_m2(rotors);
  std::vector<PortSide> connection(cycle);
  bool cross_connected = false;
  for (std::size_t m = 0; m < cycle; ++m) {
    const bool to_inlet = inlet[m] > threshold, to_outlet = outlet[m] > threshold;
    cross_connected = cross_connected || (to_inlet && to_outlet);
    connection[m] = to_inlet ? PortSide::inlet : (to_outlet ? PortSide::outlet : PortSide::none);
  }
  if (cross_connected) {  // the first such cell, by angle and then chamber
    for (std::size_t j = 0; j < count; ++j) {
      for (int k = 0; k < Z; ++k) {
        const std::size_t m = (j + static_cast<std::size_t>(k) * shift) % cycle;
        if (!(inlet[m] > threshold && outlet[m] > threshold)) continue;
        return Result<PortTable>::failure(
            rule::port_cross_connection,
            strprintf("chamber %d at shaft angle %.4g deg is open to both ports (inlet %.4g mm2, outlet %.4g mm2): "
                      "widen the lands or reduce the advances/delays",
                      k + 1, table.shaft_angle_rad[j] / units::degree, inlet[m] / units::mm2, outlet[m] / units::mm2));
      }
    }
  }
  // Pressure sides (pressure_side()): a sealed phase keeps the port it last left, following the cycle
  // back (it repeats); a cycle that never connects is on the inlet side. One pass forward from the
  // last connection before phase 0.
  std::vector<PortSide> side(cycle, PortSide::inlet);
  PortSide last = PortSide::none;
  for (std::size_t m = cycle; m-- > 0 && last == PortSide::none;) last = connection[m];
  if (last != PortSide::none) {
    for (std::size_t m = 0; m < cycle; ++m) {
      if (connection[m] != PortSide::none) last = connection[m];
      side[m] = last;
    }
  }
  // Cell (j, k) is chamber 0 at phase j + k·shift < 2·cycle (one wrap at most): index arithmetic.
  table.inlet_overlap_m2.reserve(cells);
  table.outlet_overlap_m2.reserve(cells);
  table.connection.reserve(cells);
  table.pressure_side.reserve(cells);
  for (std::size_t j = 0; j < count; ++j) {
    for (std::size_t k = 0; k < static_cast<std::size_t>(Z); ++k) {
      const std::size_t unwrapped = j + k * shift, m = unwrapped >= cycle ? unwrapped - cycle : unwrapped;
      table.inlet_overlap_m2.push_back(inlet[m]);
      table.outlet_overlap_m2.push_back(outlet[m]);
      table.connection.push_back(connection[m]);
      table.pressure_side.push_back(side[m]);
    }
  }
  return table;
}

}  // namespace gerotor
