// Inlet and outlet kidney ports and their overlap with every chamber over a revolution
// (docs/flow-models.md §Ports, paper Sect. 3.2). Overlaps come from polygon clipping (Clipper); a
// chamber is connected to a port while its overlap exceeds connection_threshold_m2 (a fraction
// connection_threshold_fraction of the largest chamber area); a sealed chamber's pressure side follows
// the one rule pressure_side(), used by the port table and by the torque table alike.
//
// Port geometry (fixed frame): between a circle about the inner centre (default: the inner root
// circle R2−e−S) and a circle about the outer centre (default: the outer root circle), cut by two
// rays from the outer centre. The outlet lies in the upper half (chambers shrink there), the inlet in
// the lower half. By default each ray sits where the chamber at its extreme volume just touches it.
#pragma once

#include <cstddef>
#include <array>
#include <cstdint>
#include <vector>

#include "gerotor/design.hpp"
#include "gerotor/port_overlap.hpp"
#include "gerotor/result.hpp"
#include "gerotor/rotor_pair.hpp"
#include "gerotor/vec2.hpp"

namespace gerotor {

namespace rule {
inline constexpr const char* port_geometry = "port_geometry";
inline constexpr const char* ports_overlap = "ports_overlap";
inline constexpr const char* port_cross_connection = "port_cross_connection";
}  // namespace rule

struct PortGeometry {
  std::vector<Vec2> inlet;   ///< counterclockwise polygon, fixed frame
  std::vector<Vec2> outlet;
  /// Edge angles about the outer centre (rad): outlet from outlet_open to outlet_close, inlet from
  /// inlet_open to inlet_close (inlet_close in (π, 2π]).
  double outlet_open_rad = 0, outlet_close_rad = 0, inlet_open_rad = 0, inlet_close_rad = 0;
  double inner_radius_m = 0;  ///< inner bound about the inner centre
  double outer_radius_m = 0;  ///< outer bound about the outer centre
  /// Half the angular width, about the outer centre, of the chamber at its largest (0°) and smallest (180°).
  double largest_chamber_half_width_rad = 0, smallest_chamber_half_width_rad = 0;
  double inlet_area_m2 = 0, outlet_area_m2 = 0;
  /// Paper's l of Eq. 6 (sup) and Eq. 7 (inf): least distance between the ports across the land on the
  /// largest-chamber side (x > e, "sup") and on the smallest-chamber side (x < e, "inf").
  double land_length_at_largest_m = 0, land_length_at_smallest_m = 0;
  /// Paper's b of Eqs. 6–7: along the line of centres, from the shaft bore to the outer rotor's outside
  /// circle.
  double film_width_at_largest_m = 0, film_width_at_smallest_m = 0;
};

/// The inlet and outlet as regions for the exact overlaps (port_overlap.hpp): {inlet, outlet}.
std::array<PortRegion, 2> port_regions(const PortGeometry& ports);

/// Where the ray from `origin` at `angle` leaves the circle of radius r about (0, 0) (origin inside):
/// the inner end of a port edge, with origin = the outer centre and r = the ports' inner radius.
Vec2 ray_exit_from_circle(Vec2 origin, double angle, double radius);

/// Builds the ports; fails (port_geometry, ports_overlap) on a port that is empty, inverted, wider than
/// half a turn, or overlapping the other.
Result<PortGeometry> build_ports(const RotorPair& rotors, const PortSettings& settings);

enum class PortSide : std::uint8_t { none, inlet, outlet };

/// A chamber counts as connected to a port while its overlap with the port exceeds this fraction of
/// the largest chamber area: above Clipper's 1 nm rounding, far below any real opening.
inline constexpr double connection_threshold_fraction = 1e-5;
/// The overlap (m²) above which a chamber of these rotors counts as connected to a port:
/// connection_threshold_fraction × the largest chamber area.
double connection_threshold_m2(const RotorPair& rotors);

/// The one rule for a chamber's pressure side: the port it is open to; sealed (open to neither), the
/// port it last left; open to neither over a whole cycle, the inlet. `connection_back(s)` is the
/// chamber's connection s steps back along its own cycle (s = 0: now), asked for s = 0, 1, … up to
/// `steps_per_cycle` until one is open.
template <class ConnectionBack>
PortSide pressure_side(ConnectionBack&& connection_back, std::size_t steps_per_cycle) {
  for (std::size_t s = 0; s <= steps_per_cycle; ++s) {
    const PortSide side = connection_back(s);
    if (side != PortSide::none) return side;
  }
  return PortSide::inlet;
}

/// Overlaps and connections at every angle of the revolution table, [angle j][chamber k].
struct PortTable {
  int chamber_count = 0;
  std::vector<double> shaft_angle_rad;
  std::vector<double> inlet_overlap_m2;
  std::vector<double> outlet_overlap_m2;
  std::vector<PortSide> connection;  ///< the port the chamber is open to, or none (sealed)
  /// The pressure side of the chamber (pressure_side()): its port, or for a sealed chamber the port it
  /// last left.
  std::vector<PortSide> pressure_side;
  [[nodiscard]] std::size_t index(std::size_t angle, int chamber) const {
    return angle * static_cast<std::size_t>(chamber_count) + static_cast<std::size_t>(chamber);
  }
  [[nodiscard]] std::size_t angle_count() const { return shaft_angle_rad.size(); }
};

/// Fails with port_cross_connection (naming the chamber, angle and both overlaps) if a chamber is open
/// to both ports at once.
Result<PortTable> port_table(const RotorPair& rotors, const PortGeometry& ports);

/// Area of the intersection of two simple polygons, by Clipper (integer coordinates, 1 nm grid).
/// `grid_m`: Clipper's integer grid (default 1 nm; the tests' fine checks use 1e-12 m).
double intersection_area_m2(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double grid_m = 1e-9);
/// Least distance between two polylines (closed polygons), restricted to points with x > x_split
/// (side = +1) or x < x_split (side = −1).
double least_distance_m(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double x_split, int side);

}  // namespace gerotor
