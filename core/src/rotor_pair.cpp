// Placement of the rotors, contact points and exact chamber areas at any shaft angle.
//
// Chamber k's area, by Green's theorem in the inner-rotor frame, is the outer boundary's ½∮q×dq from
// Q_k to Q_{k+1} (lobe k's arc, the root piece, lobe k+1's arc; exact arcs, a constant for the root
// piece, moved from the outer to the inner frame by ½ c × (Q_{k+1} − Q_k)) minus the inner profile's
// F(θ_{k+1}) − F(θ_k) (closed form). No polygon is involved: the polygons are an independent check.
#include "gerotor/rotor_pair.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "gerotor/text.hpp"
#include "gerotor/validation.hpp"

namespace gerotor {
namespace {
constexpr double pi = std::numbers::pi;

int arc_segments(double span_rad, int samples_per_tooth) {
  // samples_per_tooth/4 segments per radian of lobe arc, never fewer than 2 (sagitta ≈ S·Δt²/8).
  return std::max(2, static_cast<int>(std::ceil(std::abs(span_rad) * samples_per_tooth / 4.0)));
}
}  // namespace

Result<RotorPair> RotorPair::build(const Design& design) {
  Diagnostics problems = validate(design);
  if (!problems.empty()) return problems;
  InnerProfile inner(design.geometry);
  auto outer = OuterProfile::build(design.geometry, design.resolution);
  if (!outer) return outer.diagnostics();
  RotorPair rotors(design, std::move(inner), std::move(outer).value());
  // Chamber 0 is at its smallest at φ = π (its gap centred on the pitch-point side): it must not be
  // negative, which would mean the rotors interfere.
  const double least_area = rotors.chamber_area(0, pi);
  const double scale = design.geometry.lobe_centre_radius_m * design.geometry.lobe_centre_radius_m;
  if (least_area < -1e-12 * scale) {
    return Result<RotorPair>::failure(
        rule::outer_profile, strprintf("the smallest chamber has a negative area (%.6g mm2): the rotors interfere",
                                       least_area / units::mm2));
  }
  return rotors;
}

ContactGrid::ContactGrid(const InnerProfile& inner, int tooth_count, std::size_t angle_count)
    : angle_count_(angle_count), tooth_count_(tooth_count),
      step_rad_(angle_count > 0 ? 2 * pi / (static_cast<double>(angle_count) * tooth_count) : 0.0) {
  const auto teeth = static_cast<std::size_t>(tooth_count - 1);  // of the inner rotor
  if (angle_count == 0 || teeth == 0) return;
  if (angle_count % teeth == 0) {
    period_ = static_cast<long long>(angle_count / teeth * static_cast<std::size_t>(tooth_count));
    area_per_tooth_m2_ = inner.enclosed_area_m2() / static_cast<double>(teeth);
    const auto p = static_cast<std::size_t>(period_);
    samples_.resize(p);
    // Half a tooth from the profile, the rest by its mirror symmetry: P(−θ) = conj P(θ) and F is odd,
    // so at θ = T − θ' (T = 2π/(Z−1)) P is conj P(θ') turned by T, F = A/(Z−1) − F(θ'), and the lobe
    // angle t = π + atan2(r2·sin u, R2 + r2·cos u) becomes 2π − t' (u → 2π − u').
    const std::size_t half = p / 2;
    inner.contact_samples(0, step_rad_, half + 1, samples_.data());
    const Vec2 tooth = polar(1, 2 * pi / static_cast<double>(teeth));
    for (std::size_t r = half + 1; r < p; ++r) {
      const InnerProfile::ContactSample& mirror = samples_[p - r];
      samples_[r] = {rotate(Vec2{mirror.point.x, -mirror.point.y}, tooth.x, tooth.y), area_per_tooth_m2_ - mirror.primitive,
                     2 * pi - mirror.lobe_angle, -mirror.sin_lobe_angle};
    }
    for (std::size_t m = 0; m < teeth; ++m) turns_.push_back(polar(1, 2 * pi * static_cast<double>(m) / static_cast<double>(teeth)));
    return;
  }
  // No whole period: every contact of the table, n = kN − j for k = 0 … Z, j = 0 … N−1, unless that is
  // too many to keep (then each is evaluated when asked).
  const auto count = static_cast<std::size_t>(tooth_count + 1) * angle_count;
  if (count > max_kept_samples) return;
  first_index_ = -static_cast<long long>(angle_count) + 1;
  samples_.resize(count);
  inner.contact_samples(static_cast<double>(first_index_) * step_rad_, step_rad_, count, samples_.data());
}

InnerProfile::ContactSample ContactGrid::at(long long n, const InnerProfile& inner) const {
  if (period_ == 0) {
    const long long i = n - first_index_;
    if (!samples_.empty() && i >= 0 && i < static_cast<long long>(samples_.size())) return samples_[static_cast<std::size_t>(i)];
    return inner.contact_sample(static_cast<double>(n) * step_rad_);
  }
  const long long teeth = tooth_count_ - 1;
  long long m = n / period_;  // floor division: n = m·p + r, 0 ≤ r < p
  if (m * period_ > n) --m;
  InnerProfile::ContactSample sample = samples_[static_cast<std::size_t>(n - m * period_)];
  const Vec2 turn = turns_[static_cast<std::size_t>(((m % teeth) + teeth) % teeth)];
  sample.point = rotate(sample.point, turn.x, turn.y);
  sample.primitive += static_cast<double>(m) * area_per_tooth_m2_;
  return sample;
}

double revolution_step_rad(double requested_step_rad, int tooth_count) {
  const long long teeth = std::max(1, tooth_count - 1);
  const long long requested = std::max(1LL, std::llround(2 * pi / requested_step_rad));
  const long long steps = (requested + teeth - 1) / teeth * teeth;
  const double exact = 2 * pi / static_cast<double>(steps);
  // The step as given where it is that fraction to rounding (every example: its results to the bit);
  // otherwise exactly 2π/N (validation lets a step be 1e-9 off a divisor of 360°, and the tables'
  // walks and grid must agree on the angles far closer than that).
  return std::abs(requested_step_rad - exact) <= 4 * std::numeric_limits<double>::epsilon() * exact ? requested_step_rad : exact;
}

namespace {
Resolution with_revolution_step(Resolution resolution, int tooth_count) {
  resolution.angular_step_rad = revolution_step_rad(resolution.angular_step_rad, tooth_count);
  return resolution;
}
}  // namespace

ContactGrid::Descent::Descent(const ContactGrid& grid, const InnerProfile& inner, long long n) : grid_(grid), inner_(inner), n_(n) {
  if (grid.period_ == 0) return;
  turns_ = n / grid.period_;  // floor division: n = m·p + r, 0 ≤ r < p
  if (turns_ * grid.period_ > n) --turns_;
  remainder_ = n - turns_ * grid.period_;
  const long long teeth = grid.tooth_count_ - 1;
  tooth_ = ((turns_ % teeth) + teeth) % teeth;
}

InnerProfile::ContactSample ContactGrid::Descent::next() {
  if (grid_.period_ == 0) return grid_.at(n_--, inner_);
  InnerProfile::ContactSample sample = grid_.samples_[static_cast<std::size_t>(remainder_)];
  const Vec2 turn = grid_.turns_[static_cast<std::size_t>(tooth_)];
  sample.point = rotate(sample.point, turn.x, turn.y);
  sample.primitive += static_cast<double>(turns_) * grid_.area_per_tooth_m2_;
  --n_;
  if (--remainder_ < 0) {  // one period down: a tooth back
    remainder_ = grid_.period_ - 1;
    --turns_;
    tooth_ = tooth_ == 0 ? grid_.tooth_count_ - 2 : tooth_ - 1;
  }
  return sample;
}

RotorPair::RotorPair(const Design& design, InnerProfile inner, OuterProfile outer)
    : geometry_(design.geometry), resolution_(with_revolution_step(design.resolution, design.geometry.tooth_count)),
      inner_(std::move(inner)), outer_(std::move(outer)),
      contact_grid_(inner_, geometry_.tooth_count,
                    static_cast<std::size_t>(std::llround(2 * pi / resolution_.angular_step_rad))) {
  for (int k = 0; k < tooth_count(); ++k) lobe_turns_.push_back(polar(1, 2 * pi * k / tooth_count()));
  // One tooth sampled, the others by the profile's symmetry: P(θ + 2π/(Z−1)) is P(θ) turned by 2π/(Z−1).
  const int teeth = tooth_count() - 1, per_tooth = resolution_.profile_samples_per_tooth;
  const double tooth_pitch = 2 * pi / teeth;
  std::vector<double> first = inner_.sampling_parameters(0, tooth_pitch, per_tooth);
  first.pop_back();  // the next tooth's first sample
  const auto count = static_cast<std::size_t>(teeth) * first.size();
  inner_grid_theta_.reserve(count);
  inner_grid_points_.reserve(count);
  for (double theta : first) {
    inner_grid_theta_.push_back(theta);
    inner_grid_points_.push_back(inner_.point(theta));
  }
  for (int t = 1; t < teeth; ++t) {
    const double turn = tooth_pitch * t, cos_turn = std::cos(turn), sin_turn = std::sin(turn);
    for (std::size_t i = 0; i < first.size(); ++i) {
      inner_grid_theta_.push_back(first[i] + turn);
      inner_grid_points_.push_back(rotate(inner_grid_points_[i], cos_turn, sin_turn));
    }
  }
}

double RotorPair::outer_angle_rad(double shaft_angle_rad) const {
  return (tooth_count() - 1) * shaft_angle_rad / tooth_count();
}

Vec2 RotorPair::inner_to_fixed(Vec2 point, double shaft_angle_rad) const { return rotate(point, shaft_angle_rad); }

Vec2 RotorPair::outer_to_fixed(Vec2 point, double shaft_angle_rad) const {
  return outer_centre() + rotate(point, outer_angle_rad(shaft_angle_rad));
}

double RotorPair::contact_parameter_rad(int lobe, double shaft_angle_rad) const {
  return (2 * pi * lobe - shaft_angle_rad) / tooth_count();
}

double RotorPair::chamber_area_from(Vec2 c, const InnerProfile::ContactSample& a,
                                    const InnerProfile::ContactSample& b) const {
  const double outer_local = outer_.chamber_outer_integral(a.lobe_angle, a.sin_lobe_angle, b.lobe_angle, b.sin_lobe_angle);
  const double outer_part = outer_local + 0.5 * cross(c, b.point - a.point);
  return outer_part - (b.primitive - a.primitive);
}

void RotorPair::chamber_areas_and_rates(double shaft_angle_rad, std::vector<double>& areas,
                                        std::vector<double>& rates) const {
  const int Z = tooth_count();
  areas.resize(static_cast<std::size_t>(Z));
  rates.resize(static_cast<std::size_t>(Z));
  std::vector<InnerProfile::ContactSample> contacts(static_cast<std::size_t>(Z));
  for (int k = 0; k < Z; ++k) contacts[static_cast<std::size_t>(k)] = inner_.contact_sample(contact_parameter_rad(k, shaft_angle_rad));
  chamber_areas_and_rates(shaft_angle_rad, contacts.data(), areas.data(), rates.data());
}

void RotorPair::chamber_areas_and_rates(double shaft_angle_rad, const InnerProfile::ContactSample* contacts, double* areas,
                                        double* rates) const {
  const int Z = tooth_count();
  const double cos_phi = std::cos(shaft_angle_rad), sin_phi = std::sin(shaft_angle_rad);
  const Vec2 c = rotate(outer_centre(), cos_phi, -sin_phi);    // outer centre in the inner frame
  const Vec2 pitch = rotate(pitch_point(), cos_phi, -sin_phi);  // pitch point in the inner frame
  InnerProfile::ContactSample start = contacts[0];
  double start_distance_squared = norm_squared(start.point - pitch);
  for (int k = 0; k < Z; ++k) {
    InnerProfile::ContactSample end = contacts[0];
    if (k + 1 < Z) {
      end = contacts[k + 1];
    } else {
      end.primitive += inner_.enclosed_area_m2();  // θ_Z = θ_0 + 2π
    }
    const double end_distance_squared = norm_squared(end.point - pitch);
    areas[k] = chamber_area_from(c, start, end);
    // Rate formula (docs/geometry.md §Rate formula): dA_k/dφ = (|Q_{k+1} − I|² − |Q_k − I|²)/(2Z).
    rates[k] = (end_distance_squared - start_distance_squared) / (2.0 * Z);
    start = end;
    start_distance_squared = end_distance_squared;
  }
}

void RotorPair::chamber_areas(double shaft_angle_rad, std::vector<double>& areas) const {
  std::vector<double> rates;
  chamber_areas_and_rates(shaft_angle_rad, areas, rates);
}

double RotorPair::chamber_area(int chamber, double shaft_angle_rad) const {
  const Vec2 c = rotate(outer_centre(), -shaft_angle_rad);
  const auto a = inner_.contact_sample(contact_parameter_rad(chamber, shaft_angle_rad));
  const auto b = inner_.contact_sample(contact_parameter_rad(chamber + 1, shaft_angle_rad));
  return chamber_area_from(c, a, b);
}

double RotorPair::chamber_area_rate(int chamber, double shaft_angle_rad) const {
  // Rate formula (docs/geometry.md §Rate formula): dA_k/dφ = (|Q_{k+1} − I|² − |Q_k − I|²)/(2Z),
  // frame-independent; here in the inner frame.
  const Vec2 pitch = rotate(pitch_point(), -shaft_angle_rad);
  const Vec2 q0 = inner_.point(contact_parameter_rad(chamber, shaft_angle_rad));
  const Vec2 q1 = inner_.point(contact_parameter_rad(chamber + 1, shaft_angle_rad));
  return (norm_squared(q1 - pitch) - norm_squared(q0 - pitch)) / (2.0 * tooth_count());
}

void RotorPair::contact_points_inner_frame(double shaft_angle_rad, Vec2* out) const {
  const Vec2 first = polar(1, -shaft_angle_rad / tooth_count()), turn_z = polar(1, -shaft_angle_rad);
  for (std::size_t k = 0; k < lobe_turns_.size(); ++k) {
    out[k] = inner_.point(rotate(first, lobe_turns_[k].x, lobe_turns_[k].y), turn_z);
  }
}

MeshState RotorPair::mesh_state(double shaft_angle_rad) const {
  const int Z = tooth_count();
  MeshState state;
  state.shaft_angle_rad = shaft_angle_rad;
  state.outer_angle_rad = outer_angle_rad(shaft_angle_rad);
  chamber_areas_and_rates(shaft_angle_rad, state.chamber_area_m2, state.chamber_area_rate_m2_per_rad);
  for (int k = 0; k < Z; ++k) {
    const double theta = contact_parameter_rad(k, shaft_angle_rad);
    state.contact_parameter_rad.push_back(theta);
    state.contact_points.push_back(inner_to_fixed(inner_.point(theta), shaft_angle_rad));
  }
  return state;
}

std::vector<std::vector<Vec2>> RotorPair::chamber_polygons(double shaft_angle_rad) const {
  std::vector<std::vector<Vec2>> polygons;
  polygons.reserve(static_cast<std::size_t>(tooth_count()));
  for (int k = 0; k < tooth_count(); ++k) polygons.push_back(chamber_polygon(k, shaft_angle_rad));
  return polygons;
}

std::vector<Vec2> RotorPair::chamber_polygon(int k, double shaft_angle_rad) const {
  std::vector<Vec2> polygon;
  chamber_polygon(k, shaft_angle_rad, polygon);
  return polygon;
}

void RotorPair::chamber_polygon(int k, double shaft_angle_rad, std::vector<Vec2>& polygon) const {
  const int Z = tooth_count();
  const int samples = resolution_.profile_samples_per_tooth;
  const double t_j = outer_.junction_angle_rad();
  const double R2 = geometry_.lobe_centre_radius_m, S = geometry_.lobe_radius_m;
  const double theta_a = contact_parameter_rad(k, shaft_angle_rad);
  const double theta_b = contact_parameter_rad(k + 1, shaft_angle_rad);
  const auto contact_a = inner_.contact_sample(theta_a), contact_b = inner_.contact_sample(theta_b);
  const double phi_ext = outer_angle_rad(shaft_angle_rad);
  const Vec2 centre = outer_centre();
  polygon.clear();
  polygon.reserve(static_cast<std::size_t>(samples) * 2);
  // Points of lobe `lobe` in the fixed frame for t from t0 by n steps of dt (first point included,
  // last excluded), by rotating the radius vector step by step.
  auto lobe_arc = [&](int lobe, double t0, double dt, int n, int first) {
    const double lobe_angle = phi_ext + 2 * pi * lobe / Z;
    const Vec2 lobe_centre = centre + polar(R2, lobe_angle);
    const double c = std::cos(dt), s_ = std::sin(dt);
    Vec2 radius = polar(S, lobe_angle + t0 + first * dt);
    for (int i = first; i < n; ++i) {
      polygon.push_back(lobe_centre + radius);
      radius = rotate(radius, c, s_);
    }
  };
  // Outer boundary, counterclockwise: lobe k from the contact to its junction, the root piece of
  // gap k, lobe k+1 from its junction to the contact.
  const int n_start = arc_segments(contact_a.lobe_angle - t_j, samples);
  lobe_arc(k, contact_a.lobe_angle, (t_j - contact_a.lobe_angle) / n_start, n_start, 0);
  const double gap_angle = phi_ext + 2 * pi * k / Z;
  const double cos_gap = std::cos(gap_angle), sin_gap = std::sin(gap_angle);
  for (const Vec2 q : outer_.root_piece()) polygon.push_back(centre + rotate(q, cos_gap, sin_gap));
  const int n_end = arc_segments(2 * pi - t_j - contact_b.lobe_angle, samples);
  lobe_arc(k + 1, 2 * pi - t_j, (contact_b.lobe_angle - (2 * pi - t_j)) / n_end, n_end, 1);
  // Inner boundary back from θ_{k+1} to θ_k: the exact end point, then the cached samples strictly
  // between, in descending θ (the first polygon point is the contact on lobe k, P(θ_k)).
  const double cos_phi = std::cos(shaft_angle_rad), sin_phi = std::sin(shaft_angle_rad);
  polygon.push_back(rotate(contact_b.point, cos_phi, sin_phi));
  const auto n = inner_grid_theta_.size();
  const double turn = 2 * pi;
  const double low = theta_a - turn * std::floor(theta_a / turn);  // θ_k in [0, 2π)
  const double high = low + (theta_b - theta_a);                   // may exceed 2π
  auto grid_theta = [&](std::size_t i) { return inner_grid_theta_[i % n] + turn * static_cast<double>(i / n); };
  // Last grid index below `high` (on the unrolled grid of two turns), walking down while above `low`.
  std::size_t i = static_cast<std::size_t>(std::lower_bound(inner_grid_theta_.begin(), inner_grid_theta_.end(),
                                                            high - (high >= turn ? turn : 0.0)) -
                                           inner_grid_theta_.begin());
  if (high >= turn) i += n;
  while (i > 0) {
    --i;
    const double theta = grid_theta(i);
    if (theta >= high) continue;
    if (theta <= low) break;
    polygon.push_back(rotate(inner_grid_points_[i % n], cos_phi, sin_phi));
  }
}

std::vector<Vec2> RotorPair::inner_outline(double shaft_angle_rad) const {
  std::vector<Vec2> points = inner_grid_points_;
  for (Vec2& p : points) p = inner_to_fixed(p, shaft_angle_rad);
  return points;
}

std::vector<Vec2> RotorPair::outer_outline(double shaft_angle_rad) const {
  std::vector<Vec2> points = outer_.polyline(arc_segments(2 * pi - 2 * outer_.junction_angle_rad(),
                                                         resolution_.profile_samples_per_tooth));
  for (Vec2& p : points) p = outer_to_fixed(p, shaft_angle_rad);
  return points;
}

double RotorPair::chamber_area_sum_m2() const { return outer_.enclosed_area_m2() - inner_.enclosed_area_m2(); }

}  // namespace gerotor

