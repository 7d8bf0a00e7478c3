// Rotor profiles in their own frames (docs/geometry.md §Inner profile, §Outer profile, §Conjugate outer rotor).
//
// Inner rotor (Eqs. 1–2 of the paper, Eq. 2 corrected: docs/geometry.md §Inner profile): the arc-centre path
//     C(θ) = R2·e^{iθ} + e·e^{iZθ}
// is the path of an outer lobe-arc centre seen from the inner rotor; the inner profile is its inner
// offset by S,  P(θ) = C(θ) − S·n(θ),  n = (R2·e^{iθ} + r2·e^{iZθ}) / m,  m = |C'(θ)| (Eq. 2 corrected),
// r2 = Z·e. θ runs counterclockwise. The paper's Eq. 1 is this curve mirrored in the x axis; mirroring
// changes only the sense of rotation, so we keep the unmirrored, counterclockwise form.
//
// Outer rotor (outer frame, centre at the origin): lobe k is an arc of radius S about
// A_k = R2·e^{i·2πk/Z}. A point of lobe k is A_k + S·e^{i(γ_k + t)} with γ_k = 2πk/Z; t = π is the
// lobe tip (nearest the centre). The retained lobe arc is t ∈ [t_J, 2π − t_J]; between lobes lies the
// root piece: the root circle G (circular-arc kind) or the envelope of the inner tips (conjugate kind).
#pragma once

#include <vector>

#include "gerotor/design.hpp"
#include "gerotor/result.hpp"
#include "gerotor/vec2.hpp"

namespace gerotor {

class InnerProfile {
 public:
  /// Precondition: validate_geometry(geometry) is empty.
  explicit InnerProfile(const RotorGeometry& geometry);

  [[nodiscard]] Vec2 arc_centre(double theta) const;   ///< C(θ)
  [[nodiscard]] Vec2 unit_normal(double theta) const;  ///< n(θ), outward normal of C
  [[nodiscard]] double arc_centre_speed(double theta) const;  ///< m(θ) = |C'(θ)|, Eq. 2 (corrected)
  [[nodiscard]] Vec2 point(double theta) const;        ///< P(θ) = C − S·n, Eq. 1 (corrected, unmirrored)
  /// P(θ) from e^{iθ} and e^{iZθ} known already (the contacts at one shaft angle share e^{iZθ_k} = e^{−iφ}).
  [[nodiscard]] Vec2 point(Vec2 turn_theta, Vec2 turn_z_theta) const;
  /// P(θ) and P'(θ) = (m − S·ψ')·i·n together (one set of trigonometric values), for Newton steps.
  struct PointAndDerivative {
    Vec2 point, derivative;
    Vec2 turn_theta, turn_u;  ///< e^{iθ} and e^{iu}, u = (Z−1)θ, for a contact_sample nearby
  };
  [[nodiscard]] PointAndDerivative point_and_derivative(double theta) const;
  /// The same from e^{iθ} and e^{iu}, u = (Z−1)θ, known already (a Newton step turns the last ones).
  [[nodiscard]] PointAndDerivative point_and_derivative(Vec2 turn_theta, Vec2 turn_u) const;

  /// F(θ) = ½∫₀^θ P × dP (m²), in closed form but for ∫m dθ (an elliptic integral of the second
  /// kind, 2(R2+r2)/(Z−1)·E((Z−1)θ/2, k)), which comes from a quintic Hermite table built with the
  /// exact m and m' (relative error below 1e-12; tests check it against quadrature and ellint_2).
  /// F(b) − F(a) is the signed area swept about the inner centre by the profile from a to b.
  [[nodiscard]] double area_primitive(double theta) const;
  /// ∫₀^θ m dθ' (m), from the table.
  [[nodiscard]] double arc_centre_path_length(double theta) const;

  /// What the chamber computation needs at a contact parameter θ, sharing the trigonometry.
  struct ContactSample {
    Vec2 point;             ///< P(θ)
    double primitive;       ///< F(θ)
    /// Lobe-local angle of P(θ) on the outer lobe whose arc centre is C(θ): t = π + ψ(θ) − θ, with
    /// ψ = arg N, so t − π = atan2(r2·sin u, R2 + r2·cos u), u = (Z−1)θ.
    double lobe_angle;
    double sin_lobe_angle;  ///< sin t = −r2·sin u / m
  };
  [[nodiscard]] ContactSample contact_sample(double theta) const;
  /// The same from e^{iθ} and e^{iu}, u = (Z−1)θ, known already.
  [[nodiscard]] ContactSample contact_sample(double theta, Vec2 turn_theta, Vec2 turn_u) const;
  /// Samples at θ_0 + i·step, i = 0 … count−1, into out[i] (the angles by recurrence: no sin/cos per sample).
  void contact_samples(double theta_0, double step, std::size_t count, ContactSample* out) const;
  /// Signed curvature of the inner profile at θ (1/m): positive where convex (tips), negative where
  /// concave. κ = ψ'/(m − S·ψ'), ψ' = 1 + (Z−1)·r2·(r2 + R2·cos u)/m² (offset curves share tangents).
  [[nodiscard]] double curvature(double theta) const;
  /// Area enclosed by the inner profile (no bore subtracted), F(2π).
  [[nodiscard]] double enclosed_area_m2() const { return enclosed_area_; }
  /// ∫ r² dA over the region inside the profile, about the inner centre (m⁴): ¼∮|P|²·(P × P')dθ by
  /// Gauss–Legendre on the analytic curve, P' = i·n·(m − S·ψ').
  [[nodiscard]] double polar_moment_m4() const { return polar_moment_; }
  [[nodiscard]] double tip_radius_m() const;   ///< R2 + e − S
  [[nodiscard]] double root_radius_m() const;  ///< R2 − e − S

  /// Closed polyline (first point not repeated) with `samples_per_tooth` points per inner tooth, spaced
  /// adaptively (see sampling_parameters).
  [[nodiscard]] std::vector<Vec2> polyline(int samples_per_tooth) const;
  /// Parameters θ from begin to end inclusive (`segments` segments), spaced so that every chord has
  /// about the same sagitta: point density ∝ sqrt(|κ| + 1/R2)·ds (uniform θ would put 30× more points
  /// on the flanks than at the tips). Works for begin > end too (descending).
  [[nodiscard]] std::vector<double> sampling_parameters(double theta_begin, double theta_end, int segments) const;

 private:
  int Z_;
  double R2_, e_, S_, r2_;
  double enclosed_area_;
  double polar_moment_ = 0;
  // ∫m dθ over one period 2π/(Z−1) of m: value, m and m' at equally spaced nodes (quintic Hermite).
  std::vector<double> path_length_table_;
  std::vector<double> speed_table_;
  std::vector<double> speed_rate_table_;
  // Sampling weight W(θ) = ∫ sqrt(|P'|·(|ψ'| + |P'|/R2)) dθ over one tooth, tabulated uniformly in θ.
  std::vector<double> weight_table_;
  [[nodiscard]] double sampling_weight(double theta) const;
  [[nodiscard]] double parameter_at_weight(double weight) const;
};

/// The outer rotor's profile in its own frame.
class OuterProfile {
 public:
  /// Builds either kind; the conjugate kind's root by the law of gearing (conjugate_root_polyline).
  /// Fails (rule "outer_profile") if a contact point would fall off the retained lobe arc.
  static Result<OuterProfile> build(const RotorGeometry& geometry, const Resolution& resolution);

  [[nodiscard]] OuterRotorKind kind() const { return kind_; }
  /// t_J: the retained arc of each lobe is t ∈ [t_J, 2π − t_J] (lobe-local angle, see file comment).
  [[nodiscard]] double junction_angle_rad() const { return junction_t_; }
  /// ½∫ q × dq along lobe 0 from lobe angle t_from to t_to (m²). Rotation-invariant: same for any lobe.
  [[nodiscard]] double lobe_arc_integral(double t_from, double t_to) const;
  /// ½∫ q × dq along the outer boundary of a chamber, from its contact on the first lobe (lobe angle
  /// t_start) over that lobe's arc, the root piece and the next lobe's arc to the contact at t_end.
  [[nodiscard]] double chamber_outer_integral(double t_start, double sin_t_start, double t_end, double sin_t_end) const {
    return chamber_outer_constant_ + 0.5 * S_ * R2_ * (sin_t_end - sin_t_start) + 0.5 * S_ * S_ * (t_end - t_start);
  }
  /// ½∫ q × dq along the root piece of gap 0, from lobe 0 (t_J) to lobe 1 (2π − t_J), counterclockwise.
  [[nodiscard]] double root_piece_integral() const { return root_integral_; }
  /// The root piece of gap 0 as a polyline (outer frame), from the junction on lobe 0 to that on lobe 1.
  [[nodiscard]] const std::vector<Vec2>& root_piece() const { return root_piece_; }
  /// Point of lobe k at lobe angle t (outer frame).
  [[nodiscard]] Vec2 lobe_point(int lobe, double t) const;
  /// Area enclosed by the outer profile (the pump's working space plus the inner rotor), m².
  [[nodiscard]] double enclosed_area_m2() const;
  /// ∫ r² dA over the region inside the outer profile, about the outer centre (m⁴): closed forms on
  /// the lobe arcs and the root circle, the polyline for a conjugate root.
  [[nodiscard]] double polar_moment_m4() const { return polar_moment_; }
  /// Largest distance of the profile from the outer centre (root radius), m.
  [[nodiscard]] double root_radius_m() const { return root_radius_; }
  /// Closed polyline of the whole profile, counterclockwise, `samples_per_arc` points per lobe arc.
  [[nodiscard]] std::vector<Vec2> polyline(int samples_per_arc) const;
  /// Lobe angle t_Q ∈ [π − asin(Ze/R2), π + asin(Ze/R2)] of the contact range bound on the CCW side.
  [[nodiscard]] double contact_range_start_rad() const { return contact_start_t_; }

 private:
  OuterProfile() = default;
  static Result<OuterProfile> build_profile(const RotorGeometry& geometry, const Resolution& resolution);
  OuterRotorKind kind_ = OuterRotorKind::circular_arc;
  int Z_ = 0;
  double R2_ = 0, S_ = 0;
  double junction_t_ = 0;
  double contact_start_t_ = 0;
  double root_integral_ = 0;
  double chamber_outer_constant_ = 0;  // root piece + both lobe arcs' junction terms
  double polar_moment_ = 0;
  double root_radius_ = 0;
  std::vector<Vec2> root_piece_;
};

/// The conjugate outer rotor's root by the law of gearing (docs/geometry.md §Conjugate outer rotor):
/// the inner profile's point at u = (Z−1)θ touches the outer rotor where its normal passes through the
/// pitch point, one relative rotation α per point, in closed form. For |u| ≤ acos(−Z·e/R2) these are
/// the points of gap 0's root, from the junction on lobe 0 (u = −acos(−Ze/R2)) through the gap centre
/// (u = 0, radius R2 + 2e − S) to lobe 1.
struct ConjugatePoint {
  Vec2 point;                   ///< outer frame
  Vec2 tangent;                 ///< unit tangent there (the inner profile's, turned by α)
  double relative_rotation_rad; ///< α = φ/Z: the inner rotor's turn in the outer frame at the touch
};
ConjugatePoint conjugate_root_point(const RotorGeometry& geometry, double u);
/// The root piece as `segments` + 1 touching points (uniform in u) joined through the meeting points of
/// their tangent lines: it circumscribes the root, so the inner rotor never crosses it; it lies outside
/// the root by at most ~2e-9·(512/segments)² m for the tested designs (tests).
std::vector<Vec2> conjugate_root_polyline(const RotorGeometry& geometry, int segments);

/// The outer boundary of the region swept by the inner rotor, seen in the outer rotor's frame, as a
/// polar function r(β) folded to one outer pitch [0, 2π/Z): the general envelope algorithm
/// (docs/geometry.md §Conjugate outer rotor: the general envelope algorithm).
/// Works for any closed inner profile given as a polyline in the inner frame (e.g. one offset by a
/// clearance). r(β) = max over positions of the outermost crossing of the ray at β with the profile.
struct PolarEnvelope {
  double pitch_rad = 0;        ///< 2π/Z
  std::vector<double> radius;  ///< r at β_j = j·pitch/bins, j = 0 … bins−1 (0 where no profile crossed)
  [[nodiscard]] double angle_of(std::size_t bin) const {
    return pitch_rad * static_cast<double>(bin) / static_cast<double>(radius.size());
  }
};

/// `positions` shaft positions over one inner-tooth pitch 2π/(Z−1) (which, folded by the outer
/// symmetry, covers the whole relative motion); `bins` polar bins per outer pitch. Only profile parts
/// beyond `cutoff_radius_m` from the outer centre are rasterised (pass the least envelope radius).
PolarEnvelope envelope_of_inner_profile(const std::vector<Vec2>& inner_polyline, int tooth_count,
                                        double eccentricity_m, int positions, int bins,
                                        double cutoff_radius_m);

}  // namespace gerotor
