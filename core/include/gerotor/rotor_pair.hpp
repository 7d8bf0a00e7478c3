// The built rotor pair: both profiles and the kinematics that place them at any shaft angle, with the
// contact points and the Z chambers between them (docs/geometry.md §Conventions; §Chamber areas, exactly;
// §Rate formula).
//
// Fixed frame: inner centre O_int at the origin, outer centre O_ext at (+e, 0), pitch point I at
// (−(Z−1)e, 0); shaft angle φ = inner-rotor angle, counterclockwise; outer angle φ_ext = (Z−1)/Z·φ.
// Chamber k lies between the contact on outer lobe k and the one on lobe k+1 (counterclockwise), i.e.
// in the outer rotor's tooth gap k. It is smallest when its gap is centred on the pitch-point side
// (180°) and largest on the opposite side (0°). Chambers grow in the lower half (y < 0) and shrink in
// the upper half: inlet below, outlet above.
#pragma once

#include <vector>

#include "gerotor/design.hpp"
#include "gerotor/profile.hpp"
#include "gerotor/result.hpp"
#include "gerotor/vec2.hpp"

namespace gerotor {

/// State of the mesh at one shaft angle; every vector has Z entries, indexed by outer lobe / gap.
struct MeshState {
  double shaft_angle_rad = 0;
  double outer_angle_rad = 0;
  std::vector<double> contact_parameter_rad;  ///< θ_k: contact on lobe k is the inner-profile point P(θ_k)
  std::vector<Vec2> contact_points;           ///< Q_k, fixed frame
  std::vector<double> chamber_area_m2;        ///< A_k(φ)
  /// dA_k/dφ from the contact points alone, (|Q_{k+1} − I|² − |Q_k − I|²)/(2Z)
  /// (docs/geometry.md §Rate formula).
  std::vector<double> chamber_area_rate_m2_per_rad;
};

/// Contact samples on the uniform grid of a revolution table. With φ_j = 2πj/N, the contact on lobe k
/// is at θ = (2πk − φ_j)/Z = n·δ with n = kN − j and δ = 2π/(NZ). The inner profile repeats every
/// 2π/(Z−1), turned by that angle, its area primitive F up by A/(Z−1): when that period is a whole
/// number p = NZ/(Z−1) of grid steps (Z−1 divides N), p samples serve every contact at every angle,
/// and every phase of a chamber the port table visits. Otherwise the grid keeps every contact of the
/// table (k = 0 … Z, j = 0 … N−1) unless they exceed max_kept_samples, and evaluates any other when
/// asked. The samples come by trigonometric recurrence along the grid. A plain value (no pointer to
/// the profile it samples: pass that profile to at()).
class ContactGrid {
 public:
  ContactGrid() = default;
  ContactGrid(const InnerProfile& inner, int tooth_count, std::size_t angle_count);
  /// The sample at θ = n·δ of `inner`, the profile the grid was built from.
  [[nodiscard]] InnerProfile::ContactSample at(long long n, const InnerProfile& inner) const;
  /// n of the contact on lobe k at angle φ_j (j may exceed N: φ beyond a turn).
  [[nodiscard]] long long index(int lobe, long long angle_index) const {
    return static_cast<long long>(lobe) * static_cast<long long>(angle_count_) - angle_index;
  }
  [[nodiscard]] std::size_t angle_count() const { return angle_count_; }
  [[nodiscard]] bool periodic() const { return period_ > 0; }

  /// The samples at n, n − 1, n − 2, … in turn (chamber 0's contacts as its phase advances): at(n)
  /// without a division per sample.
  class Descent {
   public:
    Descent(const ContactGrid& grid, const InnerProfile& inner, long long n);
    InnerProfile::ContactSample next();

   private:
    const ContactGrid& grid_;
    const InnerProfile& inner_;
    long long n_, remainder_ = 0, turns_ = 0, tooth_ = 0;
  };
  static constexpr std::size_t max_kept_samples = 1 << 18;  ///< 12 MB

 private:
  std::size_t angle_count_ = 0;
  int tooth_count_ = 0;
  double step_rad_ = 0;      ///< δ
  long long period_ = 0;     ///< p, or 0 when not whole
  long long first_index_ = 0;  ///< n of samples_[0] when not periodic
  double area_per_tooth_m2_ = 0;
  std::vector<InnerProfile::ContactSample> samples_;  ///< θ = r·δ, r = 0 … p−1
  std::vector<Vec2> turns_;  ///< (cos, sin) of m·2π/(Z−1), m = 0 … Z−2
};

/// The revolution table's angular step for a requested step (which divides 360°): the largest step
/// no longer than it that makes a flow period 360°/(Z−1) a whole number of steps, 2π/N with N the
/// least multiple of Z−1 not below round(2π/requested). Chamber k at φ is then chamber 0 at φ plus a
/// whole number of steps, so every chamber passes through the same sampled phases (its openings,
/// closings and extremes at the same points of its cycle) and one pass of chamber 0 over its cycle
/// serves the whole table. Z = 8 at 1°: 364 steps of 0.989°; Z = 9 at 1°: 360 steps, unchanged.
[[nodiscard]] double revolution_step_rad(double requested_step_rad, int tooth_count);

class RotorPair {
 public:
  /// Validates the design (all rules) and builds both profiles.
  static Result<RotorPair> build(const Design& design);

  [[nodiscard]] const RotorGeometry& geometry() const { return geometry_; }
  /// The design's resolution with the revolution table's step (revolution_step_rad) in place of the
  /// requested one.
  [[nodiscard]] const Resolution& resolution() const { return resolution_; }
  [[nodiscard]] const InnerProfile& inner() const { return inner_; }
  [[nodiscard]] const OuterProfile& outer() const { return outer_; }
  [[nodiscard]] int tooth_count() const { return geometry_.tooth_count; }

  [[nodiscard]] double outer_angle_rad(double shaft_angle_rad) const;
  [[nodiscard]] Vec2 inner_centre() const { return {0, 0}; }
  [[nodiscard]] Vec2 outer_centre() const { return {geometry_.eccentricity_m, 0}; }
  [[nodiscard]] Vec2 pitch_point() const { return {-geometry_.inner_pitch_radius_m(), 0}; }
  /// Inner-frame point → fixed frame at shaft angle φ.
  [[nodiscard]] Vec2 inner_to_fixed(Vec2 point, double shaft_angle_rad) const;
  /// Outer-frame point → fixed frame at shaft angle φ.
  [[nodiscard]] Vec2 outer_to_fixed(Vec2 point, double shaft_angle_rad) const;
  /// θ_k = (2πk − φ)/Z, the inner-profile parameter of the contact on outer lobe k.
  [[nodiscard]] double contact_parameter_rad(int lobe, double shaft_angle_rad) const;

  [[nodiscard]] MeshState mesh_state(double shaft_angle_rad) const;
  /// The Z contact points at φ in the inner frame, out[k] = P(θ_k(φ)), from one e^{−iφ/Z} and one
  /// e^{−iφ} (θ_k = (2πk − φ)/Z: e^{iθ_k} is e^{−iφ/Z} turned by 2πk/Z, e^{iZθ_k} = e^{−iφ}).
  void contact_points_inner_frame(double shaft_angle_rad, Vec2* out) const;
  /// Chamber areas (exact) and their rates dA_k/dφ (rate formula) at φ, Z values each, written into
  /// caller-owned buffers so that the revolution loop allocates nothing.
  void chamber_areas_and_rates(double shaft_angle_rad, std::vector<double>& areas, std::vector<double>& rates) const;
  /// The same from the Z contact samples at φ (contacts[k] at θ_k(φ), e.g. from a ContactGrid).
  void chamber_areas_and_rates(double shaft_angle_rad, const InnerProfile::ContactSample* contacts, double* areas,
                               double* rates) const;
  void chamber_areas(double shaft_angle_rad, std::vector<double>& areas) const;
  /// Rate dA_k/dφ of chamber k from its two contact points.
  [[nodiscard]] double chamber_area_rate(int chamber, double shaft_angle_rad) const;
  /// Area (exact) of the chamber between two contact samples at φ: `start` on lobe k, `end` on lobe
  /// k+1 (its area primitive continued past a turn for the last chamber, as the ContactGrid gives it).
  [[nodiscard]] double chamber_area_between(double shaft_angle_rad, const InnerProfile::ContactSample& start,
                                            const InnerProfile::ContactSample& end) const {
    return chamber_area_from(rotate(outer_centre(), -shaft_angle_rad), start, end);
  }
  /// The same with e^{−iφ} given (a loop over uniform angles walks it without sin and cos).
  [[nodiscard]] double chamber_area_between(Vec2 inverse_turn, const InnerProfile::ContactSample& start,
                                            const InnerProfile::ContactSample& end) const {
    return chamber_area_from(geometry_.eccentricity_m * inverse_turn, start, end);
  }
  /// Area of chamber k at φ (exact).
  [[nodiscard]] double chamber_area(int chamber, double shaft_angle_rad) const;

  /// Closed polygons (fixed frame, counterclockwise, first point not repeated) of the Z chambers.
  [[nodiscard]] std::vector<std::vector<Vec2>> chamber_polygons(double shaft_angle_rad) const;
  /// The polygon of chamber k alone.
  [[nodiscard]] std::vector<Vec2> chamber_polygon(int chamber, double shaft_angle_rad) const;
  /// The same, written into a caller-owned buffer (its old content replaced), so that a loop over
  /// angles reuses one allocation.
  void chamber_polygon(int chamber, double shaft_angle_rad, std::vector<Vec2>& polygon) const;
  /// Outlines of the rotors' profiles placed at φ (fixed frame, closed, counterclockwise).
  [[nodiscard]] std::vector<Vec2> inner_outline(double shaft_angle_rad) const;
  [[nodiscard]] std::vector<Vec2> outer_outline(double shaft_angle_rad) const;
  /// The inner profile's sample grid (its own frame, one turn, parameters ascending in [0, 2π)), from
  /// which the chamber polygons take their inner boundary; exact overlaps bracket crossings on it.
  [[nodiscard]] const std::vector<double>& inner_grid_parameters() const { return inner_grid_theta_; }
  [[nodiscard]] const std::vector<Vec2>& inner_grid_points() const { return inner_grid_points_; }
  /// Sum of all chamber areas, constant over the angle: outer enclosed area − inner enclosed area.
  [[nodiscard]] double chamber_area_sum_m2() const;
  /// The number of steps of the revolution table, 2π/revolution_step_rad: a multiple of Z−1.
  [[nodiscard]] std::size_t revolution_angle_count() const { return contact_grid_.angle_count(); }
  /// Contact samples on the revolution table's grid (ContactGrid): the contact on lobe k at φ_j is
  /// grid_contact(contact_grid().index(k, j)).
  [[nodiscard]] const ContactGrid& contact_grid() const { return contact_grid_; }
  [[nodiscard]] InnerProfile::ContactSample grid_contact(long long n) const { return contact_grid_.at(n, inner_); }

 private:
  RotorPair(const Design& design, InnerProfile inner, OuterProfile outer);
  [[nodiscard]] double chamber_area_from(Vec2 outer_centre_inner_frame, const InnerProfile::ContactSample& start,
                                         const InnerProfile::ContactSample& end) const;

  RotorGeometry geometry_;
  Resolution resolution_;
  InnerProfile inner_;
  OuterProfile outer_;
  // The inner profile sampled once (adaptive parameters over [0, 2π), inner frame): chamber polygons
  // take their inner boundary from it.
  std::vector<double> inner_grid_theta_;
  std::vector<Vec2> inner_grid_points_;
  std::vector<Vec2> lobe_turns_;  ///< e^{i2πk/Z}, k = 0 … Z−1
  ContactGrid contact_grid_;
};

}  // namespace gerotor

