// Exact overlap of a chamber with a port (docs/flow-models.md §Exact port overlaps).
//
// A chamber is bounded by four curves the core knows exactly: the arc of lobe k, the root piece of
// gap k (the root circle G, or the conjugate root's polyline), the arc of lobe k+1 and the inner
// profile between the two contacts. A port is the region of polar angle [open, close] about the
// outer centre c, inside the circle of its outer radius about c and outside the circle of its inner
// radius about the inner centre. Their common area follows from Green's theorem taken about c,
//     A = ½∮ (q − c) × dq  over the boundary of chamber ∩ port,
// which is the part of the chamber's boundary inside the port plus the part of the port's boundary
// inside the chamber. The port's radial edges pass through c and contribute nothing; its circles
// only where the radial bounds cut into the chambers (non-default bounds). Every piece has a closed
// form (arcs; the conjugate root, a polyline polar about c, by prefix sums; the inner profile by its
// area primitive F), and the points where the curves cross are found in closed form (line–circle,
// circle–circle, ray–polyline by its polar angles, circle–segment) or, on the inner profile,
// bracketed on the rotor pair's sample grid of it and refined by the Illinois method to rounding. A
// chamber that no port edge crosses is wholly inside or outside: one point decides. No
// polygon and no clipping: the polygon overlaps by Clipper are the independent check in the tests.
//
// The polar path: the port's edges are rays from c and add nothing to ½∮(q − c) × dq, so when its
// radial bounds do not cut the chambers the overlap is the Green integral of the chamber boundary's
// points whose polar angle about c lies in the port. Split into stretches of monotone polar angle
// (the root; each lobe arc, in two where it runs past its tangent point from c; the inner profile),
// each stretch meets an edge's ray at most once, in closed form on the arcs and the root and by one
// root-find on the inner profile. It holds when (i) the inner profile's tangent lines all pass
// farther than e from its centre (the profile is then star-shaped about every point where c can lie
// in its frame) and (ii) the port's radial bounds do not cut the chambers. Otherwise the crossings
// path above applies; the tests hold the two to each other.
#pragma once

#include <array>
#include <vector>

#include "gerotor/rotor_pair.hpp"
#include "gerotor/vec2.hpp"

namespace gerotor {

/// A port as a region about the outer centre c (fixed frame).
struct PortRegion {
  double open_rad = 0;        ///< first edge: polar angle about c
  double close_rad = 0;       ///< second edge, open < close ≤ open + 2π (counterclockwise from open)
  double inner_radius_m = 0;  ///< inner bound: a circle about the inner centre (origin)
  double outer_radius_m = 0;  ///< outer bound: a circle about the outer centre c
  /// Unit vectors of the edges, (cos, sin) of open and close: computed per call when left zero;
  /// port_regions() (ports.hpp) fills them once for the tables.
  Vec2 open_direction{}, close_direction{};
};

/// Where one port edge last met the inner profile, for tables that walk the angles in order: the next
/// step's root-find starts from the linear extrapolation of the last two (the crossing moves smoothly
/// with the shaft angle), and falls back to its own start when that leaves the chamber's bracket.
/// Only the starting point: the result is the same root to rounding.
struct EdgeTrack {
  long long step[2] = {-2, -2};  ///< the last two steps at which the edge met the profile (latest first)
  double theta[2] = {0, 0};
  long long current = -1;        ///< the step being evaluated (set by the table)
  /// The extrapolated parameter for `current`, when the last two steps precede it.
  [[nodiscard]] bool predict(double& theta_out) const {
    if (step[0] != current - 1) return false;
    theta_out = step[1] == current - 2 ? 2 * theta[0] - theta[1] : theta[0];
    return true;
  }
  void record(double found) {
    if (step[0] == current) return;
    step[1] = step[0], theta[1] = theta[0];
    step[0] = current, theta[0] = found;
  }
};

/// Exact chamber–port overlaps for one rotor pair. Brackets crossings with the inner profile on the
/// rotor pair's own sample grid of it; keeps a pointer to `rotors`, which must outlive it. Cheap to
/// build; thread-safe for concurrent calls (no mutable state).
class ExactPortOverlap {
 public:
  enum class Method {
    fastest,    ///< the polar path where it holds, else the crossings
    crossings,  ///< always the crossings (the general path; the tests' second method)
  };
  explicit ExactPortOverlap(const RotorPair& rotors, Method method = Method::fastest);

  /// Whether the inner profile is star-shaped about c in every placement (condition (i) above): the
  /// polar path is then in use for ports whose radial bounds do not cut the chambers.
  [[nodiscard]] bool polar_path() const { return polar_; }

  /// Area of chamber k at shaft angle φ inside the port (m²).
  [[nodiscard]] double overlap_m2(int chamber, double shaft_angle_rad, const PortRegion& port) const;
  /// The same for several ports at once (the chamber's boundary built once): areas[i] for ports[i].
  void overlaps_m2(int chamber, double shaft_angle_rad, const PortRegion* ports, double* areas, int port_count) const;
  /// The same with the chamber's contact samples given: `contact_a` at θ_k(φ) and `contact_b` at
  /// θ_{k+1}(φ) (RotorPair::contact_parameter_rad), e.g. from a ContactGrid.
  /// `tracks` (optional): 2·port_count EdgeTracks, the open and close edge of each port, whose
  /// `current` the caller sets to the table step.
  /// `turns` (optional): e^{iφ} and e^{i(φ_ext + 2πk/Z)} (the chamber's gap), when a table walks them.
  struct Turns {
    Vec2 shaft, gap;
  };
  void overlaps_m2(int chamber, double shaft_angle_rad, const InnerProfile::ContactSample& contact_a,
                   const InnerProfile::ContactSample& contact_b, const PortRegion* ports, double* areas, int port_count,
                   EdgeTrack* tracks = nullptr, const Turns* turns = nullptr) const;

  /// Every chamber at φ at once: `contacts` holds the Z + 1 contact samples at θ_0(φ) … θ_Z(φ) (e.g.
  /// from the rotor pair's ContactGrid), areas[k·port_count + i] receives chamber k's overlap with
  /// ports[i]. On the polar path a chamber no edge cuts costs its span's two polar angles (shared
  /// with its neighbours) and its area is the rotor pair's (RotorPair::chamber_areas_and_rates).
  void overlaps_at_angle(double shaft_angle_rad, const InnerProfile::ContactSample* contacts, const PortRegion* ports,
                         int port_count, double* areas, EdgeTrack* tracks = nullptr) const;

  /// Area of chamber k at φ by Green's theorem about c over its exact boundary pieces: equals
  /// RotorPair::chamber_area (which integrates about the inner centre in the inner frame) to rounding.
  [[nodiscard]] double chamber_area_by_pieces_m2(int chamber, double shaft_angle_rad) const;

 private:
  const RotorPair* rotors_;
  bool polar_ = false;
  // Where rays from c touch a lobe circle (the polar path splits lobe arcs there): lobe-frame angle
  // acos(−S/R2), polar angle asin(S/R2) off the lobe centre's, and the point from c (+ side).
  double lobe_tangent_angle_rad_ = 0, tangent_polar_offset_rad_ = 0;
  Vec2 tangent_point_from_c_m_{};
  double junction_polar_angle_rad_ = 0;  ///< polar angle about c (outer frame) of lobe 0's junction
  // A conjugate root (a polyline, polar about c): its vertices' polar angles (ascending) and the
  // prefix sums of ½ p_i × p_{i+1}, so that any stretch of it integrates in O(log n).
  std::vector<double> root_angles_rad_;
  double profile_speed_bound_ = 0;  ///< ≥ |P'(θ)|, for ruling out crossings without sampling
  /// Gap 0 in the outer frame: its junctions on lobe 0 and on lobe 1, and lobe 1's centre.
  std::array<Vec2, 3> junction_points_m_{};
  std::vector<double> root_prefix_m2_;
};

}  // namespace gerotor
