// Inner trochoidal profile (Eqs. 1–2, corrected), its exact area primitive, and the outer profile of
// either kind, including the general envelope algorithm for the conjugate outer rotor.
#include "gerotor/profile.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "gerotor/angle_walk.hpp"
#include "gerotor/text.hpp"
#include "gerotor/validation.hpp"

namespace gerotor {
namespace {

constexpr double pi = std::numbers::pi;

}  // namespace

InnerProfile::InnerProfile(const RotorGeometry& g)
    : Z_(g.tooth_count),
      R2_(g.lobe_centre_radius_m),
      e_(g.eccentricity_m),
      S_(g.lobe_radius_m),
      r2_(g.outer_pitch_radius_m()),
      enclosed_area_(0) {
  // Table of ∫m over one period of m, by 5-point Gauss–Legendre per cell (exact to rounding).
  constexpr int cells = 256;  // error ∝ h⁶·m⁽⁶⁾; m has a sharp minimum when k² → 1
  const double period = 2 * pi / (Z_ - 1);
  const double h = period / cells;
  static constexpr double gauss_nodes[] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                           0.9061798459386640};
  static constexpr double gauss_weights[] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                             0.4786286704993665, 0.2369268850561891};
  path_length_table_.assign(cells + 1, 0.0);
  speed_table_.resize(cells + 1);
  speed_rate_table_.resize(cells + 1);
  // m = sqrt(R2² + r2² + 2·R2·r2·cos u), u = (Z−1)θ (Eq. 2, corrected): e^{iu} walked along the cell
  // starts and along each Gauss node's offset.
  auto speed_at = [&](Vec2 turn_u) { return std::sqrt(R2_ * R2_ + r2_ * r2_ + 2 * R2_ * r2_ * turn_u.x); };
  AngleWalk at_start(0, (Z_ - 1) * h);
  std::array<AngleWalk, 5> at_node{AngleWalk((Z_ - 1) * 0.5 * h * (1 + gauss_nodes[0]), (Z_ - 1) * h),
                                   AngleWalk((Z_ - 1) * 0.5 * h * (1 + gauss_nodes[1]), (Z_ - 1) * h),
                                   AngleWalk((Z_ - 1) * 0.5 * h * (1 + gauss_nodes[2]), (Z_ - 1) * h),
                                   AngleWalk((Z_ - 1) * 0.5 * h * (1 + gauss_nodes[3]), (Z_ - 1) * h),
                                   AngleWalk((Z_ - 1) * 0.5 * h * (1 + gauss_nodes[4]), (Z_ - 1) * h)};
  // m is even in u about every multiple of 2π (cos u): the second half of the period mirrors the first
  // (m and each cell's integral the same, dm/dθ of opposite sign), so only the first half is evaluated.
  constexpr int half_cells_of_period = cells / 2;
  std::array<double, cells> cell_integral{};
  for (int i = 0; i <= half_cells_of_period; ++i) {
    const Vec2 turn_u = at_start.next();
    const double m = speed_at(turn_u);
    speed_table_[static_cast<std::size_t>(i)] = m;
    speed_rate_table_[static_cast<std::size_t>(i)] = -(Z_ - 1) * R2_ * r2_ * turn_u.y / m;  // dm/dθ
    speed_table_[static_cast<std::size_t>(cells - i)] = m;
    speed_rate_table_[static_cast<std::size_t>(cells - i)] = -speed_rate_table_[static_cast<std::size_t>(i)];
    if (i == half_cells_of_period) break;
    double integral = 0;
    for (std::size_t q = 0; q < 5; ++q) integral += gauss_weights[q] * speed_at(at_node[q].next());
    cell_integral[static_cast<std::size_t>(i)] = integral;
    cell_integral[static_cast<std::size_t>(cells - 1 - i)] = integral;  // the mirrored cell (nodes mirrored, weights even)
  }
  speed_rate_table_[static_cast<std::size_t>(half_cells_of_period)] = 0;  // u = π: m at its minimum
  for (int i = 0; i < cells; ++i) {
    path_length_table_[static_cast<std::size_t>(i) + 1] =
        path_length_table_[static_cast<std::size_t>(i)] + 0.5 * h * cell_integral[static_cast<std::size_t>(i)];
  }
  enclosed_area_ = area_primitive(2 * pi);
  // Polar moment: ¼∮|P|²·(P × P') dθ, 5-point Gauss–Legendre on 32 panels per tooth (m has a sharp
  // minimum when k² → 1). The integrand repeats every tooth (|P| and P × P' do not change when the
  // profile turns onto itself): one tooth, Z−1 times.
  {
    const int panels = 32;
    const double width = 2 * pi / (Z_ - 1) / panels;
    double sum = 0;
    std::array<AngleWalk, 5> node_theta{AngleWalk(0, 0), AngleWalk(0, 0), AngleWalk(0, 0), AngleWalk(0, 0), AngleWalk(0, 0)};
    std::array<AngleWalk, 5> node_u = node_theta;  // e^{iθ} and e^{iu} at each node, panel after panel
    for (std::size_t q = 0; q < 5; ++q) {
      const double first = width * 0.5 * (1 + gauss_nodes[q]);
      node_theta[q] = AngleWalk(first, width);
      node_u[q] = AngleWalk((Z_ - 1) * first, (Z_ - 1) * width);
    }
    for (int p = 0; p < panels; ++p) {
      for (std::size_t q = 0; q < 5; ++q) {
        const Vec2 turn_theta = node_theta[q].next(), turn_u = node_u[q].next();
        const Vec2 turn_z = rotate(turn_theta, turn_u.x, turn_u.y);  // e^{iZθ} = e^{iθ}·e^{iu}
        const Vec2 N = R2_ * turn_theta + r2_ * turn_z;
        const double m = norm(N);
        const Vec2 n = (1.0 / m) * N;
        const double psi_rate = 1.0 + (Z_ - 1) * r2_ * (r2_ + R2_ * turn_u.x) / (m * m);
        const Vec2 P = R2_ * turn_theta + e_ * turn_z - S_ * n;
        const Vec2 dP = (m - S_ * psi_rate) * Vec2{-n.y, n.x};  // P' = i·n·(m − S·ψ')
        sum += gauss_weights[q] * norm_squared(P) * cross(P, dP);
      }
    }
    polar_moment_ = (Z_ - 1) * 0.25 * 0.5 * width * sum;
  }
  // Tabulate the sampling weight over one tooth: |P'| = |m − S·ψ'| (offset curves share the tangent
  // direction ψ of C), profile curvature κ = ψ'/|P'|; density sqrt(|κ| + 1/R2)·|P'| per unit θ.
  constexpr int table_size = 512;
  const double tooth_pitch = 2 * pi / (Z_ - 1);
  auto density = [&](double cos_u) {
    const double m2 = R2_ * R2_ + r2_ * r2_ + 2 * R2_ * r2_ * cos_u;
    const double psi_rate = 1.0 + (Z_ - 1) * r2_ * (r2_ + R2_ * cos_u) / m2;  // d(arg N)/dθ
    const double speed = std::abs(std::sqrt(m2) - S_ * psi_rate);
    return std::sqrt(speed * (std::abs(psi_rate) + speed / R2_));
  };
  weight_table_.resize(table_size + 1);
  weight_table_[0] = 0;
  const double cell = tooth_pitch / table_size;
  // The density at every half cell, u = k·(Z−1)·cell/2, k = 0 … 2·table_size: even in u about π, so the
  // second half mirrors the first.
  std::array<double, 2 * table_size + 1> at_half_cell{};
  AngleWalk half_cells(0, (Z_ - 1) * 0.5 * cell);
  for (std::size_t k = 0; k <= table_size; ++k) {
    at_half_cell[k] = density(half_cells.next().x);
    at_half_cell[2 * table_size - k] = at_half_cell[k];
  }
  for (std::size_t i = 0; i < table_size; ++i) {  // Simpson on each cell
    weight_table_[i + 1] = weight_table_[i] + cell / 6 * (at_half_cell[2 * i] + 4 * at_half_cell[2 * i + 1] + at_half_cell[2 * i + 2]);
  }
}

double InnerProfile::sampling_weight(double theta) const {
  const double tooth_pitch = 2 * pi / (Z_ - 1);
  const double teeth = std::floor(theta / tooth_pitch);
  const double x = (theta - teeth * tooth_pitch) / tooth_pitch * static_cast<double>(weight_table_.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(x), weight_table_.size() - 2);
  const double f = x - static_cast<double>(i);
  return teeth * weight_table_.back() + (1 - f) * weight_table_[i] + f * weight_table_[i + 1];
}

double InnerProfile::parameter_at_weight(double weight) const {
  const double tooth_pitch = 2 * pi / (Z_ - 1);
  const double per_tooth = weight_table_.back();
  const double teeth = std::floor(weight / per_tooth);
  const double w = weight - teeth * per_tooth;
  const auto it = std::upper_bound(weight_table_.begin(), weight_table_.end(), w);
  const auto i = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(it - weight_table_.begin() - 1, 0,
                                                                      static_cast<std::ptrdiff_t>(weight_table_.size()) - 2));
  const double span = weight_table_[i + 1] - weight_table_[i];
  const double f = span > 0 ? (w - weight_table_[i]) / span : 0.0;
  const double cells = static_cast<double>(weight_table_.size() - 1);
  return teeth * tooth_pitch + (static_cast<double>(i) + f) / cells * tooth_pitch;
}

std::vector<double> InnerProfile::sampling_parameters(double theta_begin, double theta_end, int segments) const {
  std::vector<double> parameters;
  parameters.reserve(static_cast<std::size_t>(segments) + 1);
  const double w0 = sampling_weight(theta_begin), w1 = sampling_weight(theta_end);
  parameters.push_back(theta_begin);
  for (int i = 1; i < segments; ++i) parameters.push_back(parameter_at_weight(w0 + (w1 - w0) * i / segments));
  parameters.push_back(theta_end);
  return parameters;
}

Vec2 InnerProfile::arc_centre(double theta) const {
  return polar(R2_, theta) + polar(e_, Z_ * theta);
}

Vec2 InnerProfile::unit_normal(double theta) const {
  const Vec2 n = polar(R2_, theta) + polar(r2_, Z_ * theta);
  return (1.0 / norm(n)) * n;
}

double InnerProfile::arc_centre_speed(double theta) const {
  // Eq. 2 of the paper, corrected: cos((Z−1)θ), not cos(θ)(Z−1) as printed, which is not |C'(θ)|
  // (docs/geometry.md §Inner profile).
  return std::sqrt(R2_ * R2_ + r2_ * r2_ + 2 * R2_ * r2_ * std::cos((Z_ - 1) * theta));
}

Vec2 InnerProfile::point(double theta) const {
  // Eq. 1, unmirrored: P = C − S·n, the paper's Eq. 1 mirrored back in the x axis (counterclockwise;
  // docs/geometry.md §Inner profile).
  const double c1 = std::cos(theta), s1 = std::sin(theta);
  const double cz = std::cos(Z_ * theta), sz = std::sin(Z_ * theta);
  const Vec2 normal_dir{R2_ * c1 + r2_ * cz, R2_ * s1 + r2_ * sz};
  const double scale = S_ / norm(normal_dir);
  return Vec2{R2_ * c1 + e_ * cz, R2_ * s1 + e_ * sz} - scale * normal_dir;
}

Vec2 InnerProfile::point(Vec2 turn_theta, Vec2 turn_z_theta) const {
  const Vec2 normal_dir = R2_ * turn_theta + r2_ * turn_z_theta;  // Eq. 1 as in point(θ)
  return R2_ * turn_theta + e_ * turn_z_theta - (S_ / norm(normal_dir)) * normal_dir;
}

InnerProfile::PointAndDerivative InnerProfile::point_and_derivative(double theta) const {
  return point_and_derivative(polar(1, theta), polar(1, (Z_ - 1) * theta));
}

InnerProfile::PointAndDerivative InnerProfile::point_and_derivative(Vec2 turn_theta, Vec2 turn_u) const {
  const double c1 = turn_theta.x, s1 = turn_theta.y, cos_u = turn_u.x, sin_u = turn_u.y;
  const double cz = c1 * cos_u - s1 * sin_u, sz = s1 * cos_u + c1 * sin_u;  // e^{iZθ} = e^{iθ}·e^{iu}
  const Vec2 N{R2_ * c1 + r2_ * cz, R2_ * s1 + r2_ * sz};
  const double m2 = norm_squared(N), m = std::sqrt(m2);
  const Vec2 n = (1.0 / m) * N;
  const double psi_rate = 1.0 + (Z_ - 1) * r2_ * (r2_ + R2_ * cos_u) / m2;  // d(arg N)/dθ
  return {Vec2{R2_ * c1 + e_ * cz, R2_ * s1 + e_ * sz} - S_ * n, (m - S_ * psi_rate) * Vec2{-n.y, n.x}, {c1, s1}, {cos_u, sin_u}};
}

double InnerProfile::area_primitive(double theta) const { return contact_sample(theta).primitive; }

double InnerProfile::arc_centre_path_length(double theta) const {
  const double period = 2 * pi / (Z_ - 1);
  const auto cells = static_cast<double>(path_length_table_.size() - 1);
  const double periods = std::floor(theta / period);
  const double x = (theta - periods * period) / period * cells;
  const auto i = std::min(static_cast<std::size_t>(x), path_length_table_.size() - 2);
  const double s = x - static_cast<double>(i), h = period / cells;
  // Quintic Hermite basis on [0, 1] for value, first and second derivative at both ends.
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  const double h0 = 1 - 10 * s3 + 15 * s4 - 6 * s5, h1 = s - 6 * s3 + 8 * s4 - 3 * s5;
  const double h2 = 0.5 * s2 - 1.5 * s3 + 1.5 * s4 - 0.5 * s5, h3 = 10 * s3 - 15 * s4 + 6 * s5;
  const double h4 = -4 * s3 + 7 * s4 - 3 * s5, h5 = 0.5 * s3 - s4 + 0.5 * s5;
  const double local = h0 * path_length_table_[i] + h * h1 * speed_table_[i] + h * h * h2 * speed_rate_table_[i] +
                       h3 * path_length_table_[i + 1] + h * h4 * speed_table_[i + 1] +
                       h * h * h5 * speed_rate_table_[i + 1];
  return periods * path_length_table_.back() + local;
}

InnerProfile::ContactSample InnerProfile::contact_sample(double theta) const {
  const double u = (Z_ - 1) * theta;
  return contact_sample(theta, {std::cos(theta), std::sin(theta)}, {std::cos(u), std::sin(u)});
}

InnerProfile::ContactSample InnerProfile::contact_sample(double theta, Vec2 turn_theta, Vec2 turn_u) const {
  // P × P' = Re(C̄·N) − S·[d/dθ (C × n) + 2m] + S²·ψ',  with N = R2e^{iθ}+r2e^{iZθ} = m·n and ψ = arg N.
  // Integrating from 0 to θ term by term gives this closed form (derivation in docs/geometry.md).
  const double c1 = turn_theta.x, s1 = turn_theta.y;
  const double cos_u = turn_u.x, sin_u = turn_u.y;
  const double cz = c1 * cos_u - s1 * sin_u, sz = s1 * cos_u + c1 * sin_u;  // e^{iZθ} = e^{iθ}·e^{iu}
  const Vec2 C{R2_ * c1 + e_ * cz, R2_ * s1 + e_ * sz};
  const Vec2 N{R2_ * c1 + r2_ * cz, R2_ * s1 + r2_ * sz};
  const double m = norm(N);
  const Vec2 n = (1.0 / m) * N;
  // C(0) and n(0) both lie on the +x axis, so C × n vanishes at θ = 0; so does ψ = arg N.
  const double term_polar = (R2_ * R2_ + e_ * r2_) * theta + R2_ * (r2_ + e_) * sin_u / (Z_ - 1);
  const double turn = std::atan2(r2_ * sin_u, R2_ + r2_ * cos_u);  // ψ − θ; R2 > r2: never wraps
  const double psi = theta + turn;
  // docs/geometry.md §Area primitive of the inner profile.
  const double twice_area = term_polar - S_ * cross(C, n) - 2.0 * S_ * arc_centre_path_length(theta) + S_ * S_ * psi;
  return {C - S_ * n, 0.5 * twice_area, pi + turn, -r2_ * sin_u / m};
}

void InnerProfile::contact_samples(double theta_0, double step, std::size_t count, ContactSample* out) const {
  AngleWalk turn_theta(theta_0, step), turn_u((Z_ - 1) * theta_0, (Z_ - 1) * step);
  for (std::size_t i = 0; i < count; ++i) {
    const Vec2 a = turn_theta.next(), b = turn_u.next();
    out[i] = contact_sample(theta_0 + step * static_cast<double>(i), a, b);
  }
}

double InnerProfile::curvature(double theta) const {
  const double u = (Z_ - 1) * theta;
  const double m2 = R2_ * R2_ + r2_ * r2_ + 2 * R2_ * r2_ * std::cos(u);
  const double psi_rate = 1.0 + (Z_ - 1) * r2_ * (r2_ + R2_ * std::cos(u)) / m2;
  return psi_rate / (std::sqrt(m2) - S_ * psi_rate);
}

double InnerProfile::tip_radius_m() const { return R2_ + e_ - S_; }
double InnerProfile::root_radius_m() const { return R2_ - e_ - S_; }

std::vector<Vec2> InnerProfile::polyline(int samples_per_tooth) const {
  const int count = samples_per_tooth * (Z_ - 1);
  const std::vector<double> parameters = sampling_parameters(0, 2 * pi, count);
  std::vector<Vec2> points;
  points.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) points.push_back(point(parameters[static_cast<std::size_t>(i)]));
  return points;
}

// ---------------------------------------------------------------------------------------------------

PolarEnvelope envelope_of_inner_profile(const std::vector<Vec2>& inner_polyline, int tooth_count,
                                        double eccentricity_m, int positions, int bins,
                                        double cutoff_radius_m) {
  PolarEnvelope envelope;
  envelope.pitch_rad = 2 * pi / tooth_count;
  envelope.radius.assign(static_cast<std::size_t>(bins), 0.0);
  const std::size_t n = inner_polyline.size();
  if (n < 3 || positions < 1 || bins < 1) return envelope;

  double longest_segment = 0;
  for (std::size_t i = 0; i < n; ++i) {
    longest_segment = std::max(longest_segment, norm(inner_polyline[(i + 1) % n] - inner_polyline[i]));
  }
  const double active_radius = std::max(0.0, cutoff_radius_m - 2 * longest_segment);
  const double active_radius_squared = active_radius * active_radius;
  const double pitch = envelope.pitch_rad;

  std::vector<Vec2> bin_direction(static_cast<std::size_t>(bins));
  for (int j = 0; j < bins; ++j) bin_direction[static_cast<std::size_t>(j)] = polar(1.0, pitch * j / bins);
  std::vector<Vec2> fold_rotation(static_cast<std::size_t>(tooth_count) + 1);  // rotations by −m·pitch
  for (int m = 0; m <= tooth_count; ++m) fold_rotation[static_cast<std::size_t>(m)] = polar(1.0, -m * pitch);

  std::vector<Vec2> folded(n);
  std::vector<double> angle(n);
  std::vector<char> active(n);
  const double fold_period = 2 * pi / (tooth_count - 1);
  for (int p = 0; p < positions; ++p) {
    const double shaft = fold_period * p / positions;
    const double outer_angle = (tooth_count - 1) * shaft / tooth_count;
    // Inner-frame point → outer frame: q = R(φ_int − φ_ext)·p − R(−φ_ext)·(e, 0).
    const double relative = shaft - outer_angle;
    const double cr = std::cos(relative), sr = std::sin(relative);
    const Vec2 offset = polar(eccentricity_m, -outer_angle);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 q = rotate(inner_polyline[i], cr, sr) - offset;
      active[i] = norm_squared(q) >= active_radius_squared;
      if (!active[i]) continue;
      double beta = std::atan2(q.y, q.x);
      if (beta < 0) beta += 2 * pi;
      int fold = static_cast<int>(beta / pitch);
      fold = std::clamp(fold, 0, tooth_count - 1);
      angle[i] = beta - fold * pitch;
      const Vec2 rot = fold_rotation[static_cast<std::size_t>(fold)];
      folded[i] = rotate(q, rot.x, rot.y);
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = (i + 1) % n;
      if (!active[i] || !active[k]) continue;
      double b0 = angle[i], b1 = angle[k];
      Vec2 a = folded[i], b = folded[k];
      if (std::abs(b1 - b0) > 0.5 * pitch) continue;  // crosses a fold boundary (a lobe centre)
      if (b0 > b1) {
        std::swap(b0, b1);
        std::swap(a, b);
      }
      const int first = static_cast<int>(std::ceil(b0 / pitch * bins));
      const int last = std::min(bins - 1, static_cast<int>(std::floor(b1 / pitch * bins)));
      const Vec2 d = b - a;
      for (int j = first; j <= last; ++j) {
        const Vec2 u = bin_direction[static_cast<std::size_t>(j)];
        const double denominator = cross(u, d);
        const double s = denominator != 0 ? std::clamp(-cross(u, a) / denominator, 0.0, 1.0) : 0.0;
        const double r = dot(a + s * d, u);
        double& slot = envelope.radius[static_cast<std::size_t>(j)];
        slot = std::max(slot, r);
      }
    }
  }
  return envelope;
}

// ---------------------------------------------------------------------------------------------------

ConjugatePoint conjugate_root_point(const RotorGeometry& g, double u) {
  const int Z = g.tooth_count;
  const double R2 = g.lobe_centre_radius_m, e = g.eccentricity_m, S = g.lobe_radius_m, r2 = Z * e;
  const double theta = u / (Z - 1);
  const Vec2 turn_theta = polar(1, theta), turn_z = polar(1, Z * theta);
  const Vec2 N = R2 * turn_theta + r2 * turn_z;
  const double m = norm(N);
  const Vec2 n = (1 / m) * N;
  const Vec2 p = R2 * turn_theta + e * turn_z - S * n;  // P(θ), Eq. 1 (corrected)
  // The normal line p + t·n meets the inner pitch circle (radius (Z−1)e about O1) where
  // t² + 2(p·n)t + |p|² − ((Z−1)e)² = 0, whose discriminant is the square ((Z−1)e·(R2·cos u + r2)/m)²
  // (|p × n| = |C × n| = R2·e·(Z−1)·|sin u|/m): the root's branch is the analytic one.
  const double cos_u = dot(turn_theta, turn_z);  // cos((Z−1)θ)
  const double t = -dot(p, n) + (Z - 1) * e * (R2 * cos_u + r2) / m;
  const Vec2 pitch_point = p + t * n;  // inner frame, at angle χ = π − Z·α
  const double alpha = (pi - std::atan2(pitch_point.y, pitch_point.x)) / Z;
  const double cos_alpha = std::cos(alpha), sin_alpha = std::sin(alpha);
  // q = R(α)·p + o1 with o1 = R(α)·x/(Z−1), x the pitch point (the outer frame's inner centre).
  return {rotate(p + (1.0 / (Z - 1)) * pitch_point, cos_alpha, sin_alpha), rotate(Vec2{-n.y, n.x}, cos_alpha, sin_alpha), alpha};
}

std::vector<Vec2> conjugate_root_polyline(const RotorGeometry& g, int segments) {
  const double u_limit = std::acos(-g.outer_pitch_radius_m() / g.lobe_centre_radius_m);
  segments = std::max(segments, 2);
  std::vector<ConjugatePoint> touch(static_cast<std::size_t>(segments) + 1);
  for (int i = 0; i <= segments; ++i) {
    touch[static_cast<std::size_t>(i)] = conjugate_root_point(g, u_limit * (2.0 * i / segments - 1));
  }
  // Consecutive tangent lines meet outside the root (it is concave towards the chamber): the polyline
  // through those meeting points touches the root at every sample and lies outside it between them.
  std::vector<Vec2> polyline;
  polyline.reserve(touch.size() + 1);
  polyline.push_back(touch.front().point);
  for (std::size_t i = 0; i + 1 < touch.size(); ++i) {
    const ConjugatePoint& a = touch[i];
    const ConjugatePoint& b = touch[i + 1];
    const double turn = cross(a.tangent, b.tangent);
    const double along = turn != 0 ? cross(b.point - a.point, b.tangent) / turn : -1;
    const Vec2 corner = a.point + along * a.tangent;
    // Only a corner between the two touching points (an inflection or parallel tangents: the chord).
    if (along > 0 && dot(b.point - corner, a.tangent) > 0) polyline.push_back(corner);
  }
  polyline.push_back(touch.back().point);
  return polyline;
}

// ---------------------------------------------------------------------------------------------------

double OuterProfile::lobe_arc_integral(double t_from, double t_to) const {
  // Lobe 0: q(t) = (R2 + S cos t, S sin t); ½ q × q' = ½ (S·R2·cos t + S²).
  return 0.5 * (S_ * R2_ * (std::sin(t_to) - std::sin(t_from)) + S_ * S_ * (t_to - t_from));
}

Vec2 OuterProfile::lobe_point(int lobe, double t) const {
  const Vec2 local{R2_ + S_ * std::cos(t), S_ * std::sin(t)};
  return rotate(local, 2 * pi * lobe / Z_);
}

double OuterProfile::enclosed_area_m2() const {
  return Z_ * (lobe_arc_integral(2 * pi - junction_t_, junction_t_) + root_integral_);
}

std::vector<Vec2> OuterProfile::polyline(int samples_per_arc) const {
  std::vector<Vec2> points;
  points.reserve(static_cast<std::size_t>(Z_) * (static_cast<std::size_t>(samples_per_arc) + root_piece_.size()));
  for (int lobe = 0; lobe < Z_; ++lobe) {
    for (int i = 0; i < samples_per_arc; ++i) {  // arc from 2π − t_J down to t_J (counterclockwise about O)
      const double t = (2 * pi - junction_t_) + (2 * junction_t_ - 2 * pi) * i / samples_per_arc;
      points.push_back(lobe_point(lobe, t));
    }
    const double gamma = 2 * pi * lobe / Z_;
    const double cos_gamma = std::cos(gamma), sin_gamma = std::sin(gamma);
    for (std::size_t i = 0; i + 1 < root_piece_.size(); ++i) points.push_back(rotate(root_piece_[i], cos_gamma, sin_gamma));
  }
  return points;
}

Result<OuterProfile> OuterProfile::build(const RotorGeometry& g, const Resolution& resolution) {
  auto result = build_profile(g, resolution);
  if (result) {
    // L(t_start → t_J) + root + L(2π − t_J → t_end) with L from lobe_arc_integral, the t-independent
    // part gathered: root + S·R2·sin t_J + S²·(t_J − π).
    OuterProfile profile = std::move(result).value();
    profile.chamber_outer_constant_ = profile.root_integral_ + profile.S_ * profile.R2_ * std::sin(profile.junction_t_) +
                                      profile.S_ * profile.S_ * (profile.junction_t_ - pi);
    // Polar moment: Z × (lobe arc from 2π − t_J to t_J + root piece), each ¼∫|q|²·(q × dq).
    // Lobe (A on the x axis): |q|² = a0 + a1·cos t, q × q' = b0 + b1·cos t.
    const double R2 = profile.R2_, S = profile.S_;
    const double a0 = R2 * R2 + S * S, a1 = 2 * R2 * S, b0 = S * S, b1 = S * R2;
    auto lobe = [&](double ta, double tb) {
      const double cos2 = 0.5 * (tb - ta) + 0.25 * (std::sin(2 * tb) - std::sin(2 * ta));
      return 0.25 * (a0 * b0 * (tb - ta) + (a0 * b1 + a1 * b0) * (std::sin(tb) - std::sin(ta)) + a1 * b1 * cos2);
    };
    double root = 0;
    if (g.outer_kind == OuterRotorKind::circular_arc) {
      const Vec2 junction = profile.lobe_point(0, profile.junction_t_);
      const double span = 2 * pi / g.tooth_count - 2 * std::atan2(junction.y, junction.x);
      root = 0.25 * std::pow(g.root_radius_m, 4) * span;
    } else {
      for (std::size_t i = 0; i + 1 < profile.root_piece_.size(); ++i) {
        const Vec2 a = profile.root_piece_[i], b = profile.root_piece_[i + 1];
        root += cross(a, b) * (a.x * a.x + a.x * b.x + b.x * b.x + a.y * a.y + a.y * b.y + b.y * b.y) / 12.0;
      }
    }
    profile.polar_moment_ = g.tooth_count * (lobe(2 * pi - profile.junction_t_, profile.junction_t_) + root);
    return profile;
  }
  return result;
}

Result<OuterProfile> OuterProfile::build_profile(const RotorGeometry& g, const Resolution& resolution) {
  OuterProfile profile;
  profile.kind_ = g.outer_kind;
  profile.Z_ = g.tooth_count;
  profile.R2_ = g.lobe_centre_radius_m;
  profile.S_ = g.lobe_radius_m;
  const double R2 = profile.R2_, S = profile.S_;
  const double pitch = 2 * pi / g.tooth_count;
  // Contacts sit where the line from the lobe centre to the pitch point meets the arc; the pitch point
  // runs on the circle of radius Z·e about the outer centre, so |t − π| ≤ asin(Z·e/R2).
  profile.contact_start_t_ = pi - std::asin(g.outer_pitch_radius_m() / R2);

  if (g.outer_kind == OuterRotorKind::circular_arc) {
    const double G = g.root_radius_m;
    const double cos_t = std::clamp((G * G - R2 * R2 - S * S) / (2 * R2 * S), -1.0, 1.0);
    profile.junction_t_ = std::acos(cos_t);
    const Vec2 junction = profile.lobe_point(0, profile.junction_t_);
    const double beta_j = std::atan2(junction.y, junction.x);
    profile.root_integral_ = 0.5 * G * G * (pitch - 2 * beta_j);
    profile.root_radius_ = G;
    // Chords as long as the lobe arcs' (samples_per_tooth/4 per radian of lobe arc, hence G/S times
    // that per radian of root), but never a finer angular step than the inner profile's mean one,
    // 2π/((Z−1)·samples_per_tooth): the root faces the inner profile across the chamber, whose chords
    // set the outline's error, so finer root chords only lengthen every chamber polygon. Without
    // that bound the count grew as G/S (5600 points per gap at S/R2 = 0.003, issue 11); with it a
    // gap has at most samples_per_tooth·(Z−1)/Z segments, whatever the ratios.
    const double root_span = pitch - 2 * beta_j;
    const double per_radian = std::min(G / S * resolution.profile_samples_per_tooth / 4.0,
                                       (g.tooth_count - 1) * resolution.profile_samples_per_tooth / (2 * pi));
    const int segments = std::max(8, static_cast<int>(std::ceil(root_span * per_radian)));
    for (int i = 0; i <= segments; ++i) {
      profile.root_piece_.push_back(polar(G, beta_j + root_span * i / segments));
    }
    if (profile.junction_t_ > profile.contact_start_t_ + 1e-12) {
      return Result<OuterProfile>::failure(
          rule::outer_profile,
          strprintf("the root circle G = %g mm cuts the lobe arcs inside the contact range "
                    "(junction at %.6g deg from the lobe tip, contacts reach %.6g deg)",
                    G / units::mm, (pi - profile.junction_t_) / units::degree,
                    (pi - profile.contact_start_t_) / units::degree));
    }
    return profile;
  }

  // Conjugate: the root piece is the conjugate of the inner tips by the law of gearing (one closed-form
  // point per inner sample), held as the polyline of its tangent lines, which circumscribes it; the
  // lobe arcs over the contact range are exact.
  profile.junction_t_ = profile.contact_start_t_;
  profile.root_piece_ = conjugate_root_polyline(g, resolution.envelope_samples_per_tooth);
  const Vec2 start = profile.lobe_point(0, profile.junction_t_);
  profile.root_piece_.front() = start;  // the same point to ~1e-18 m: the junction exactly
  profile.root_piece_.back() = polar(norm(start), pitch - std::atan2(start.y, start.x));
  double root_radius = 0, previous_angle = -pi;
  for (const Vec2 q : profile.root_piece_) {
    const double angle = std::atan2(q.y, q.x);
    if (!(angle > previous_angle) || !std::isfinite(norm(q))) {  // cannot happen for a valid geometry
      return Result<OuterProfile>::failure(
          rule::outer_profile, strprintf("the conjugate root is not polar about the outer centre at %.6g deg "
                                         "(envelope_samples_per_tooth %d)", angle / units::degree,
                                         resolution.envelope_samples_per_tooth));
    }
    previous_angle = angle;
    root_radius = std::max(root_radius, norm(q));
  }
  double integral = 0;
  for (std::size_t i = 0; i + 1 < profile.root_piece_.size(); ++i) {
    integral += 0.5 * cross(profile.root_piece_[i], profile.root_piece_[i + 1]);
  }
  profile.root_integral_ = integral;
  profile.root_radius_ = root_radius;
  return profile;
}

}  // namespace gerotor
