// Exact chamber–port overlaps by Green's theorem about the outer centre (see port_overlap.hpp and
// docs/flow-models.md §Exact port overlaps).
#include "gerotor/port_overlap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "gerotor/ports.hpp"

namespace gerotor {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double two_pi = 2 * pi;

/// angle + 2πn in [low, low + 2π).
double wrap_into(double angle, double low) { return angle - two_pi * std::floor((angle - low) / two_pi); }

Vec2 perpendicular(Vec2 v) { return {-v.y, v.x}; }  // v turned by +90°

enum class CurveKind { arc, segment, inner_profile };

/// One boundary piece, traversed from `begin` to `end`. arc: centre + radius·e^{iβ}, parameter β;
/// segment: from `centre` to `to`, parameter s in [0, 1]; inner profile: P(θ) placed at the shaft
/// angle, parameter θ.
struct Curve {
  CurveKind kind = CurveKind::arc;
  Vec2 centre{}, to{};
  double radius = 0, begin = 0, end = 1;
};

Curve arc(Vec2 centre, double radius, double begin, double end) { return {CurveKind::arc, centre, {}, radius, begin, end}; }

/// A cut: the line through `centre` along `direction` (a crossing counts on the ray side only) or
/// the circle of `radius` about `centre`.
struct Cut {
  bool is_line = true;
  Vec2 centre{}, direction{};
  double radius = 0;
  /// Signed level of q: positive left of the ray / outside the circle.
  [[nodiscard]] double level(Vec2 q) const {
    return is_line ? cross(direction, q - centre) : norm_squared(q - centre) - radius * radius;
  }
  [[nodiscard]] bool counts(Vec2 q) const { return !is_line || dot(direction, q - centre) > 0; }
};

/// The rotor pair placed at one shaft angle: points, tangents and Green integrals of the pieces.
class Placement {
 public:
  Placement(const RotorPair& rotors, double shaft_angle_rad)
      : inner_(rotors.inner()), cos_(std::cos(shaft_angle_rad)), sin_(std::sin(shaft_angle_rad)), c_(rotors.outer_centre()) {}

  [[nodiscard]] Vec2 outer_centre() const { return c_; }
  [[nodiscard]] Vec2 to_fixed(Vec2 p) const { return rotate(p, cos_, sin_); }
  [[nodiscard]] Vec2 to_inner(Vec2 p) const { return rotate(p, cos_, -sin_); }
  [[nodiscard]] const InnerProfile& inner() const { return inner_; }

  [[nodiscard]] Vec2 point(const Curve& curve, double p) const {
    switch (curve.kind) {
      case CurveKind::arc: return curve.centre + polar(curve.radius, p);
      case CurveKind::segment: return curve.centre + p * (curve.to - curve.centre);
      case CurveKind::inner_profile: return to_fixed(inner_.point(p));
    }
    return {};
  }
  /// Direction of travel at parameter p.
  [[nodiscard]] Vec2 tangent(const Curve& curve, double p) const {
    const double sense = curve.end >= curve.begin ? 1.0 : -1.0;
    switch (curve.kind) {
      case CurveKind::arc: return sense * Vec2{-std::sin(p), std::cos(p)};
      case CurveKind::segment: return curve.to - curve.centre;
      // P' = (m − S·ψ')·i·n with m − S·ψ' > 0 (no undercut): the tangent is n turned by +90°.
      case CurveKind::inner_profile: return sense * to_fixed(perpendicular(inner_.unit_normal(p)));
    }
    return {};
  }
  /// ½∫(q − c) × dq along the curve from parameter p to p2 (points q1, q2 at those parameters).
  [[nodiscard]] double green(const Curve& curve, double p, double p2, Vec2 q1, Vec2 q2) const {
    switch (curve.kind) {
      case CurveKind::arc:  // ½(A − c) × (q2 − q1) + ½ρ²Δβ
        return 0.5 * cross(curve.centre - c_, q2 - q1) + 0.5 * curve.radius * curve.radius * (p2 - p);
      case CurveKind::segment: return 0.5 * cross(q1 - c_, q2 - q1);
      // ½∫q × dq about the inner centre is F(θ2) − F(θ1) (rotation-invariant); moving the origin
      // to c subtracts ½c × (q2 − q1).
      case CurveKind::inner_profile:
        return inner_.area_primitive(p2) - inner_.area_primitive(p) - 0.5 * cross(c_, q2 - q1);
    }
    return 0;
  }

 private:
  const InnerProfile& inner_;
  double cos_, sin_;
  Vec2 c_;
};

/// Illinois (modified regula falsi) root of f on [a, b], f(a)·f(b) < 0, to rounding.
template <typename F>
double illinois_root(F&& f, double a, double fa, double b, double fb) {
  for (int iteration = 0; iteration < 80; ++iteration) {
    const double x = (a * fb - b * fa) / (fb - fa);
    const double fx = f(x);
    if (fx == 0 || std::abs(b - a) <= 4 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(x))) return x;
    if ((fx > 0) != (fb > 0)) {
      a = b, fa = fb;
    } else {
      fa *= 0.5;
    }
    b = x, fb = fx;
  }
  return b;
}

}  // namespace

ExactPortOverlap::ExactPortOverlap(const RotorPair& rotors) : rotors_(&rotors) {
  const Vec2 junction = rotors.outer().lobe_point(0, rotors.outer().junction_angle_rad());
  junction_polar_angle_rad_ = std::atan2(junction.y, junction.x);
}

namespace {

/// The exact boundary of chamber k at φ, counterclockwise: lobe k's arc from the contact to its
/// junction, the root piece of gap k, lobe k+1's arc from its junction to the contact, the inner
/// profile back from θ_{k+1} to θ_k.
std::vector<Curve> chamber_boundary(const RotorPair& rotors, double junction_polar_angle, int k, double phi) {
  const int Z = rotors.tooth_count();
  const RotorGeometry& g = rotors.geometry();
  const OuterProfile& outer = rotors.outer();
  const Vec2 c = rotors.outer_centre();
  const double pitch = two_pi / Z, t_j = outer.junction_angle_rad();
  const double theta_a = rotors.contact_parameter_rad(k, phi), theta_b = rotors.contact_parameter_rad(k + 1, phi);
  const auto contact_a = rotors.inner().contact_sample(theta_a), contact_b = rotors.inner().contact_sample(theta_b);
  const double gap = rotors.outer_angle_rad(phi) + pitch * k;  // lobe k's angle; lobe k+1 at gap + pitch
  std::vector<Curve> curves;
  curves.push_back(arc(c + polar(g.lobe_centre_radius_m, gap), g.lobe_radius_m, gap + contact_a.lobe_angle, gap + t_j));
  if (outer.kind() == OuterRotorKind::circular_arc) {
    curves.push_back(arc(c, outer.root_radius_m(), gap + junction_polar_angle, gap + pitch - junction_polar_angle));
  } else {
    const auto& root = outer.root_piece();
    const double cos_gap = std::cos(gap), sin_gap = std::sin(gap);
    for (std::size_t i = 0; i + 1 < root.size(); ++i) {
      curves.push_back({CurveKind::segment, c + rotate(root[i], cos_gap, sin_gap), c + rotate(root[i + 1], cos_gap, sin_gap)});
    }
  }
  curves.push_back(arc(c + polar(g.lobe_centre_radius_m, gap + pitch), g.lobe_radius_m, gap + pitch + two_pi - t_j,
                       gap + pitch + contact_b.lobe_angle));
  curves.push_back({CurveKind::inner_profile, {}, {}, 0, theta_b, theta_a});
  return curves;
}

struct Crossing {
  double parameter;  ///< on the chamber's curve
  Vec2 point;
};

/// Crossings of a chamber curve with a cut (closed forms; the inner profile bracketed on the grid).
void find_crossings(const Placement& at, const Curve& curve, const Cut& cut, const RotorPair& rotors,
                    std::vector<Crossing>& out) {
  out.clear();
  const double low = std::min(curve.begin, curve.end), high = std::max(curve.begin, curve.end);
  auto keep = [&](double p) {
    const Vec2 q = at.point(curve, p);
    if (cut.counts(q)) out.push_back({p, q});
  };
  switch (curve.kind) {
    case CurveKind::arc: {
      // On the circle q = A + ρe^{iβ} the level is a + b·cos(β − β0): solve cos(β − β0) = −a/b.
      double a = 0, b = 0, beta0 = 0;
      const Vec2 d = curve.centre - cut.centre;
      if (cut.is_line) {
        const Vec2 normal = perpendicular(cut.direction);  // level = normal · (q − centre)
        a = dot(normal, d), b = curve.radius, beta0 = std::atan2(normal.y, normal.x);
      } else {
        a = norm_squared(d) + curve.radius * curve.radius - cut.radius * cut.radius;
        b = 2 * curve.radius * norm(d), beta0 = std::atan2(d.y, d.x);
      }
      if (!(b > 0) || std::abs(a) >= b) return;
      const double spread = std::acos(-a / b);
      for (const double beta : {beta0 - spread, beta0 + spread}) {
        const double p = wrap_into(beta, low);
        if (p <= high) keep(p);
      }
      return;
    }
    case CurveKind::segment: {
      const Vec2 a = curve.centre, d = curve.to - curve.centre;
      if (cut.is_line) {
        const double la = cut.level(a), lb = cut.level(curve.to);
        if ((la < 0) != (lb < 0) && la != lb) keep(la / (la - lb));
        return;
      }
      const double qa = norm_squared(d), qb = 2 * dot(a - cut.centre, d), qc = cut.level(a);
      const double discriminant = qb * qb - 4 * qa * qc;
      if (!(qa > 0) || discriminant <= 0) return;
      const double root = std::sqrt(discriminant);
      for (const double s : {(-qb - root) / (2 * qa), (-qb + root) / (2 * qa)}) {
        if (s >= 0 && s <= 1) keep(s);
      }
      return;
    }
    case CurveKind::inner_profile: {
      // The cut moved into the inner frame, where the grid lies.
      Cut local = cut;
      local.centre = at.to_inner(cut.centre);
      local.direction = at.to_inner(cut.direction);
      const InnerProfile& inner = at.inner();
      auto level = [&](double theta) { return local.level(inner.point(theta)); };
      // Bracket on the rotor pair's grid of the profile (adaptive: denser where it bends), unrolled
      // past 2π: grid point i is θ = grid[i mod n] + 2π·(i div n) + offset.
      const std::vector<double>& thetas = rotors.inner_grid_parameters();
      const std::vector<Vec2>& points = rotors.inner_grid_points();
      const std::size_t n = thetas.size();
      const double offset = two_pi * std::floor(low / two_pi);
      double previous_theta = low, previous_level = level(low);
      auto step_to = [&](double theta, double value) {
        if ((value < 0) != (previous_level < 0)) {
          keep(illinois_root(level, previous_theta, previous_level, theta, value));
        }
        previous_theta = theta, previous_level = value;
      };
      for (auto i = static_cast<std::size_t>(std::upper_bound(thetas.begin(), thetas.end(), low - offset) - thetas.begin());; ++i) {
        const double theta = thetas[i % n] + two_pi * static_cast<double>(i / n) + offset;
        if (theta >= high) break;
        step_to(theta, local.level(points[i % n]));
      }
      step_to(high, level(high));
      return;
    }
  }
}

/// Whether q lies in the port; the radial bounds are tested only where they cut the chambers (where
/// they do not, the chamber's own boundary may lie on them, e.g. the root circle at the default outer
/// bound, and rounding must not decide).
bool inside_port(Vec2 q, Vec2 c, const PortRegion& port, bool inner_cuts, bool outer_cuts) {
  const Vec2 d = q - c;
  if (outer_cuts && norm_squared(d) > port.outer_radius_m * port.outer_radius_m) return false;
  if (inner_cuts && norm_squared(q) < port.inner_radius_m * port.inner_radius_m) return false;
  const double w = std::atan2(d.y, d.x);
  return wrap_into(w, port.open_rad) - port.open_rad <= port.close_rad - port.open_rad;
}

/// Where a port circle crosses the chamber's boundary, and whether the port's boundary (travelled
/// counterclockwise round the port) enters the chamber there.
struct CircleCrossing {
  Vec2 point;
  bool enters;
};

}  // namespace

double ExactPortOverlap::chamber_area_by_pieces_m2(int chamber, double shaft_angle_rad) const {
  const Placement at(*rotors_, shaft_angle_rad);
  double area = 0;
  for (const Curve& curve : chamber_boundary(*rotors_, junction_polar_angle_rad_, chamber, shaft_angle_rad)) {
    area += at.green(curve, curve.begin, curve.end, at.point(curve, curve.begin), at.point(curve, curve.end));
  }
  return area;
}

namespace {

/// The overlap of the chamber bounded by `boundary` with the port.
double overlap_with_boundary(const RotorPair& rotors, const Placement& at, const std::vector<Curve>& boundary,
                             const PortRegion& port) {
  const Vec2 c = at.outer_centre();
  // The port's circles cut the chambers only where the radial bounds lie inside the root circles
  // (the chambers lie between the inner root circle and the outer one).
  const double tolerance = 1e-12;
  const bool inner_cuts = port.inner_radius_m > rotors.inner().root_radius_m() * (1 + tolerance);
  const bool outer_cuts = port.outer_radius_m < rotors.outer().root_radius_m() * (1 - tolerance);
  std::vector<Cut> cuts = {{true, c, polar(1, port.open_rad), 0}, {true, c, polar(1, port.close_rad), 0}};
  // Port circles, counterclockwise round the port: the inner one about the inner centre, clockwise,
  // from the close edge back to the open edge; the outer one about c from open to close.
  Curve port_circles[2];
  bool circle_cuts[2] = {inner_cuts, outer_cuts};
  std::size_t cut_of_circle[2] = {0, 0};
  std::vector<CircleCrossing> circle_crossings[2];
  if (inner_cuts) {
    const Vec2 inner_close = ray_exit_from_circle(c, port.close_rad, port.inner_radius_m);
    const Vec2 inner_open = ray_exit_from_circle(c, port.open_rad, port.inner_radius_m);
    const double gamma_close = std::atan2(inner_close.y, inner_close.x);
    const double gamma_open = gamma_close - wrap_into(gamma_close - std::atan2(inner_open.y, inner_open.x), 0);
    port_circles[0] = arc({0, 0}, port.inner_radius_m, gamma_close, gamma_open);
    cut_of_circle[0] = cuts.size();
    cuts.push_back({false, {0, 0}, {}, port.inner_radius_m});
  }
  if (outer_cuts) {
    port_circles[1] = arc(c, port.outer_radius_m, port.open_rad, port.close_rad);
    cut_of_circle[1] = cuts.size();
    cuts.push_back({false, c, {}, port.outer_radius_m});
  }

  double area = 0;
  std::vector<Crossing> crossings;
  std::vector<double> splits;
  for (const Curve& curve : boundary) {
    splits.assign({curve.begin, curve.end});
    for (std::size_t cut_index = 0; cut_index < cuts.size(); ++cut_index) {
      find_crossings(at, curve, cuts[cut_index], rotors, crossings);
      for (const Crossing& x : crossings) {
        splits.push_back(x.parameter);
        if (cut_index >= 2) {
          const std::size_t circle = cut_of_circle[0] == cut_index && inner_cuts ? 0 : 1;
          const Vec2 travel = at.tangent(port_circles[circle], std::atan2(x.point.y - port_circles[circle].centre.y,
                                                                          x.point.x - port_circles[circle].centre.x));
          circle_crossings[circle].push_back({x.point, cross(at.tangent(curve, x.parameter), travel) > 0});
        }
      }
    }
    // The chamber's boundary inside the port, piece by piece between the crossings.
    if (curve.end >= curve.begin) {
      std::sort(splits.begin(), splits.end());
    } else {
      std::sort(splits.begin(), splits.end(), std::greater<>());
    }
    Vec2 q1 = at.point(curve, splits.front());
    for (std::size_t i = 0; i + 1 < splits.size(); ++i) {
      const double p1 = splits[i], p2 = splits[i + 1];
      const Vec2 q2 = at.point(curve, p2);
      if (p2 != p1 && inside_port(at.point(curve, 0.5 * (p1 + p2)), c, port, inner_cuts, outer_cuts)) area += at.green(curve, p1, p2, q1, q2);
      q1 = q2;
    }
  }
  // The port's circles inside the chamber: between crossings, entering or leaving as the crossing says.
  for (int circle = 0; circle < 2; ++circle) {
    if (!circle_cuts[circle]) continue;
    const Curve& arc_curve = port_circles[circle];
    const double low = std::min(arc_curve.begin, arc_curve.end);
    struct Event {
      double parameter;
      bool enters;
    };
    std::vector<Event> events;
    for (const CircleCrossing& x : circle_crossings[circle]) {
      const Vec2 d = x.point - arc_curve.centre;
      const double p = wrap_into(std::atan2(d.y, d.x), low);
      if (p <= std::max(arc_curve.begin, arc_curve.end)) events.push_back({p, x.enters});
    }
    const bool forward = arc_curve.end >= arc_curve.begin;
    std::sort(events.begin(), events.end(),
              [forward](const Event& a, const Event& b) { return forward ? a.parameter < b.parameter : a.parameter > b.parameter; });
    bool inside = false;
    if (events.empty()) {
      // Wholly inside or wholly outside the chamber: count the chamber's crossings on the ray from c
      // (outside every chamber) to the arc's midpoint.
      const Vec2 middle = at.point(arc_curve, 0.5 * (arc_curve.begin + arc_curve.end));
      const Cut ray{true, c, (1.0 / norm(middle - c)) * (middle - c), 0};
      int count = 0;
      for (const Curve& curve : boundary) {
        find_crossings(at, curve, ray, rotors, crossings);
        for (const Crossing& x : crossings) count += norm_squared(x.point - c) < norm_squared(middle - c) ? 1 : 0;
      }
      inside = count % 2 == 1;
    } else {
      inside = !events.front().enters;
    }
    double from = arc_curve.begin;
    auto add = [&](double to) {
      if (inside) area += at.green(arc_curve, from, to, at.point(arc_curve, from), at.point(arc_curve, to));
      from = to;
    };
    for (const Event& event : events) {
      add(event.parameter);
      inside = event.enters;
    }
    add(arc_curve.end);
  }
  return area;
}

}  // namespace

double ExactPortOverlap::overlap_m2(int chamber, double shaft_angle_rad, const PortRegion& port) const {
  double area = 0;
  overlaps_m2(chamber, shaft_angle_rad, &port, &area, 1);
  return area;
}

void ExactPortOverlap::overlaps_m2(int chamber, double shaft_angle_rad, const PortRegion* ports, double* areas,
                                   int port_count) const {
  const Placement at(*rotors_, shaft_angle_rad);
  const std::vector<Curve> boundary = chamber_boundary(*rotors_, junction_polar_angle_rad_, chamber, shaft_angle_rad);
  for (int i = 0; i < port_count; ++i) areas[i] = overlap_with_boundary(*rotors_, at, boundary, ports[i]);
}

}  // namespace gerotor
