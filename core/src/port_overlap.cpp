// Exact chamber–port overlaps by Green's theorem about the outer centre (see port_overlap.hpp and
// docs/flow-models.md §Exact port overlaps).
#include "gerotor/port_overlap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "gerotor/angle_walk.hpp"
#include "gerotor/ports.hpp"
#include "gerotor/validation.hpp"

namespace gerotor {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double two_pi = 2 * pi;

/// angle + 2πn in [low, low + 2π).
double wrap_into(double angle, double low) { return angle - two_pi * std::floor((angle - low) / two_pi); }

Vec2 perpendicular(Vec2 v) { return {-v.y, v.x}; }  // v turned by +90°

/// angle + 2πn nearest to `centre` (std::remainder, without its cost).
double unwrap_near(double angle, double centre) {
  const double d = angle - centre;
  return angle - two_pi * std::floor(d / two_pi + 0.5);
}

/// The conjugate root of gap 0 in the outer frame (about c): vertices with ascending polar angles.
struct RootPolyline {
  const std::vector<Vec2>* points = nullptr;
  const std::vector<double>* angles = nullptr;
  const std::vector<double>* prefix = nullptr;  ///< prefix[i] = Σ_{j<i} ½ p_j × p_{j+1}
  double profile_speed_bound = 0;               ///< ≥ |P'(θ)| of the inner profile
  const Vec2* junctions = nullptr;              ///< gap 0 (outer frame): junctions on lobe 0 and 1, lobe 1's centre

  [[nodiscard]] std::size_t segment(double local_angle) const {
    const auto& a = *angles;
    const auto i = static_cast<std::size_t>(std::upper_bound(a.begin(), a.end(), local_angle) - a.begin());
    return std::clamp<std::size_t>(i == 0 ? 0 : i - 1, 0, a.size() - 2);
  }
  /// The point at polar angle b (outer frame): where the ray at b meets its segment.
  [[nodiscard]] Vec2 point(double local_angle, std::size_t i) const {
    const Vec2 p = (*points)[i], d = (*points)[i + 1] - p, u{std::cos(local_angle), std::sin(local_angle)};
    return p + (-cross(u, p) / cross(u, d)) * d;
  }
  /// ½∫ q × dq from angle b1 to b2 ≥ b1 (about c, outer frame).
  [[nodiscard]] double green(double b1, double b2) const {
    const std::size_t i1 = segment(b1), i2 = segment(b2);
    const Vec2 q1 = point(b1, i1), q2 = point(b2, i2);
    if (i1 == i2) return 0.5 * cross(q1, q2);
    const auto& p = *points;
    return 0.5 * cross(q1, p[i1 + 1]) + ((*prefix)[i2] - (*prefix)[i1 + 1]) + 0.5 * cross(p[i2], q2);
  }
};

enum class CurveKind { arc, root_polyline, inner_profile };

/// One boundary piece, traversed from `begin` to `end`, with its end points. arc: centre + ρe^{iβ},
/// parameter β; root polyline: the conjugate root turned by `rotation` about c, parameter its polar
/// angle β about c (fixed frame); inner profile: P(θ) placed at the shaft angle, parameter θ.
struct Curve {
  CurveKind kind = CurveKind::arc;
  Vec2 centre{};
  double radius = 0, begin = 0, end = 1;
  Vec2 first{}, last{};  ///< points at begin and end
  double rotation = 0;
};

Curve arc(Vec2 centre, double radius, double begin, double end) {
  return {CurveKind::arc, centre, radius, begin, end, centre + polar(radius, begin), centre + polar(radius, end)};
}

/// A cut: the line through `centre` along `direction` (a crossing counts on the ray side only) or
/// the circle of `radius` about `centre`.
struct Cut {
  bool is_line = true;
  Vec2 centre{}, direction{};
  double radius = 0;
  double angle = 0;  ///< a line's polar angle (of `direction`)
  /// Signed level of q: positive left of the ray / outside the circle.
  [[nodiscard]] double level(Vec2 q) const {
    return is_line ? cross(direction, q - centre) : norm_squared(q - centre) - radius * radius;
  }
  [[nodiscard]] bool counts(Vec2 q) const { return !is_line || dot(direction, q - centre) > 0; }
};

/// The rotor pair placed at one shaft angle: points, tangents and Green integrals of the pieces.
class Placement {
 public:
  Placement(const RotorPair& rotors, double shaft_angle_rad, RootPolyline root)
      : Placement(rotors, polar(1, shaft_angle_rad), root) {}
  /// With e^{iφ} given.
  Placement(const RotorPair& rotors, Vec2 shaft_turn, RootPolyline root)
      : rotors_(rotors), inner_(rotors.inner()), root_(root), cos_(shaft_turn.x), sin_(shaft_turn.y), c_(rotors.outer_centre()) {}

  [[nodiscard]] const RotorPair& rotors() const { return rotors_; }
  [[nodiscard]] const RootPolyline& root() const { return root_; }
  [[nodiscard]] Vec2 outer_centre() const { return c_; }
  [[nodiscard]] Vec2 to_fixed(Vec2 p) const { return rotate(p, cos_, sin_); }
  [[nodiscard]] Vec2 to_inner(Vec2 p) const { return rotate(p, cos_, -sin_); }
  [[nodiscard]] const InnerProfile& inner() const { return inner_; }
  /// A bound on |P'(θ)| over the inner profile (ExactPortOverlap's constructor).
  [[nodiscard]] double profile_speed_bound() const { return root_.profile_speed_bound; }

  [[nodiscard]] Vec2 point(const Curve& curve, double p) const {
    switch (curve.kind) {
      case CurveKind::arc: return curve.centre + polar(curve.radius, p);
      case CurveKind::root_polyline: {
        const double b = p - curve.rotation;
        return c_ + rotate(root_.point(b, root_.segment(b)), curve.rotation);
      }
      case CurveKind::inner_profile: return to_fixed(inner_.point(p));
    }
    return {};
  }
  /// A point of the curve strictly between parameters p1 and p2 (points q1, q2): on an arc the
  /// bisector of the end radii, without trigonometry (pieces span less than half a turn).
  [[nodiscard]] Vec2 between(const Curve& curve, double p1, double p2, Vec2 q1, Vec2 q2) const {
    if (curve.kind == CurveKind::arc && std::abs(p2 - p1) < 0.9 * pi) {
      const Vec2 sum = (q1 - curve.centre) + (q2 - curve.centre);
      return curve.centre + (curve.radius / norm(sum)) * sum;
    }
    return point(curve, 0.5 * (p1 + p2));
  }
  /// Direction of travel at parameter p.
  [[nodiscard]] Vec2 tangent(const Curve& curve, double p) const {
    const double sense = curve.end >= curve.begin ? 1.0 : -1.0;
    switch (curve.kind) {
      case CurveKind::arc: return sense * Vec2{-std::sin(p), std::cos(p)};
      case CurveKind::root_polyline: {
        const std::size_t i = root_.segment(p - curve.rotation);
        return sense * rotate((*root_.points)[i + 1] - (*root_.points)[i], curve.rotation);
      }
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
      case CurveKind::root_polyline:  // rotation-invariant about c
        return p2 >= p ? root_.green(p - curve.rotation, p2 - curve.rotation)
                       : -root_.green(p2 - curve.rotation, p - curve.rotation);
      // ½∫q × dq about the inner centre is F(θ2) − F(θ1) (rotation-invariant); moving the origin
      // to c subtracts ½c × (q2 − q1).
      case CurveKind::inner_profile:
        return inner_.area_primitive(p2) - inner_.area_primitive(p) - 0.5 * cross(c_, q2 - q1);
    }
    return 0;
  }

 private:
  const RotorPair& rotors_;
  const InnerProfile& inner_;
  RootPolyline root_;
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

/// The exact boundary of chamber k at φ, counterclockwise: lobe k's arc from the contact to its
/// junction, the root piece of gap k, lobe k+1's arc from its junction to the contact, the inner
/// profile back from θ_{k+1} to θ_k; and its area (Green over the whole boundary, about c).
struct ChamberBoundary {
  std::array<Curve, 4> curves;
  double area = 0;
  std::array<double, 3> outer_green{};  ///< ½∫(q − c) × dq over each of curves 0–2, whole
  double primitive_a = 0, primitive_b = 0;  ///< F(θ_k), F(θ_{k+1}) of the contacts
  double gap_centre = 0;  ///< polar angle about c of the gap's centre (every point of the chamber is within π of it)
  std::array<double, 2> lobe_angle{};      ///< polar angles about c of the centres of lobes k and k+1
  std::array<Vec2, 2> lobe_direction{};    ///< their unit vectors from c
};

/// `contact_a`, `contact_b`: the contact samples at θ_k(φ) and θ_{k+1}(φ).
ChamberBoundary chamber_boundary(const Placement& at, double junction_polar_angle, int k, double phi,
                                 const InnerProfile::ContactSample& contact_a, const InnerProfile::ContactSample& contact_b,
                                 const Vec2* gap_turn = nullptr) {
  const RotorPair& rotors = at.rotors();
  const int Z = rotors.tooth_count();
  const RotorGeometry& g = rotors.geometry();
  const OuterProfile& outer = rotors.outer();
  const Vec2 c = rotors.outer_centre();
  const double pitch = two_pi / Z, t_j = outer.junction_angle_rad();
  const double theta_a = rotors.contact_parameter_rad(k, phi), theta_b = rotors.contact_parameter_rad(k + 1, phi);
  const Vec2 q_a = at.to_fixed(contact_a.point), q_b = at.to_fixed(contact_b.point);
  const double gap = rotors.outer_angle_rad(phi) + pitch * k;  // lobe k's angle; lobe k+1 at gap + pitch
  // The outer rotor's points from its own frame by one rotation: lobe centres and junctions.
  const Vec2 gap_direction = gap_turn != nullptr ? *gap_turn : polar(1, gap);
  const double cos_gap = gap_direction.x, sin_gap = gap_direction.y;
  auto from_outer = [&](Vec2 p) { return c + rotate(p, cos_gap, sin_gap); };
  const Vec2 junction_k = from_outer(at.root().junctions[0]), junction_next = from_outer(at.root().junctions[1]);
  const Vec2 centre_k = from_outer({g.lobe_centre_radius_m, 0});
  const Vec2 centre_next = from_outer(at.root().junctions[2]);
  ChamberBoundary b;
  b.curves[0] = {CurveKind::arc, centre_k, g.lobe_radius_m, gap + contact_a.lobe_angle, gap + t_j, q_a, junction_k};
  b.curves[2] = {CurveKind::arc, centre_next, g.lobe_radius_m, gap + pitch + two_pi - t_j, gap + pitch + contact_b.lobe_angle,
                 junction_next, q_b};
  if (outer.kind() == OuterRotorKind::circular_arc) {
    b.curves[1] = {CurveKind::arc, c, outer.root_radius_m(), gap + junction_polar_angle, gap + pitch - junction_polar_angle};
  } else {
    const RootPolyline& root = at.root();
    b.curves[1] = {CurveKind::root_polyline, c, 0, gap + root.angles->front(), gap + root.angles->back()};
    b.curves[1].rotation = gap;
  }
  b.curves[1].first = b.curves[0].last;  // the junctions are shared
  b.curves[1].last = b.curves[2].first;
  b.curves[3] = {CurveKind::inner_profile, {}, 0, theta_b, theta_a, q_b, q_a};
  for (std::size_t i = 0; i < 3; ++i) {
    b.outer_green[i] = at.green(b.curves[i], b.curves[i].begin, b.curves[i].end, b.curves[i].first, b.curves[i].last);
    b.area += b.outer_green[i];
  }
  b.primitive_a = contact_a.primitive, b.primitive_b = contact_b.primitive;
  b.gap_centre = gap + 0.5 * pitch;
  b.lobe_angle = {gap, gap + pitch};
  b.lobe_direction = {Vec2{cos_gap, sin_gap}, (1.0 / g.lobe_centre_radius_m) * (centre_next - c)};
  b.area += contact_a.primitive - contact_b.primitive - 0.5 * cross(c, q_a - q_b);  // the inner piece, from θ_b to θ_a
  return b;
}

struct Crossing {
  double parameter;  ///< on the chamber's curve
  Vec2 point;
};

/// Crossings of a chamber curve with a cut, appended to `out` (closed forms; the inner profile
/// bracketed on the rotor pair's grid of it).
void find_crossings(const Placement& at, const Curve& curve, const Cut& cut, std::vector<Crossing>& out) {
  const double low = std::min(curve.begin, curve.end), high = std::max(curve.begin, curve.end);
  auto keep = [&](double p) {
    const Vec2 q = at.point(curve, p);
    if (cut.counts(q)) out.push_back({p, q});
  };
  switch (curve.kind) {
    case CurveKind::arc: {
      const Vec2 d = curve.centre - cut.centre;
      if (cut.is_line && norm_squared(d) == 0) {  // a circle about c (the root): the ray meets it at its own angle
        const double p = wrap_into(cut.angle, low);
        if (p <= high) out.push_back({p, curve.centre + curve.radius * cut.direction});
        return;
      }
      // On the circle q = A + ρe^{iβ} the level is a + b·cos(β − β0): solve cos(β − β0) = −a/b.
      double a = 0, b = 0;
      Vec2 towards{};
      if (cut.is_line) {
        towards = perpendicular(cut.direction);  // level = normal · (q − centre)
        a = dot(towards, d), b = curve.radius;
      } else {
        a = norm_squared(d) + curve.radius * curve.radius - cut.radius * cut.radius;
        b = 2 * curve.radius * norm(d), towards = d;
      }
      if (!(b > 0) || std::abs(a) >= b) return;  // no crossing: decided without trigonometry
      const double beta0 = std::atan2(towards.y, towards.x), spread = std::acos(-a / b);
      for (const double beta : {beta0 - spread, beta0 + spread}) {
        const double p = wrap_into(beta, low);
        if (p <= high) keep(p);
      }
      return;
    }
    case CurveKind::root_polyline: {
      if (cut.is_line) {  // the root is polar about c: the ray at α meets it once, at α
        const double p = wrap_into(cut.angle, low);
        if (p <= high) keep(p);
        return;
      }
      const auto& points = *at.root().points;
      for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        const Vec2 a = curve.centre + rotate(points[i], curve.rotation);  // fixed frame
        const Vec2 d = rotate(points[i + 1] - points[i], curve.rotation);
        const Vec2 from_centre = a - cut.centre;
        const double qa = norm_squared(d), qb = 2 * dot(from_centre, d), qc = norm_squared(from_centre) - cut.radius * cut.radius;
        const double discriminant = qb * qb - 4 * qa * qc;
        if (!(qa > 0) || discriminant <= 0) continue;
        const double root = std::sqrt(discriminant);
        for (const double s : {(-qb - root) / (2 * qa), (-qb + root) / (2 * qa)}) {
          if (s < 0 || s > 1) continue;
          const Vec2 q = a + s * d;
          const Vec2 about_c = q - curve.centre;
          const double p = wrap_into(std::atan2(about_c.y, about_c.x), low);
          if (p <= high) out.push_back({p, q});
        }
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
      // past 2π: grid point i is θ = grid[i mod n] + 2π·(i div n) + offset. The ends are the contacts.
      const std::vector<double>& thetas = at.rotors().inner_grid_parameters();
      const std::vector<Vec2>& points = at.rotors().inner_grid_points();
      const std::size_t n = thetas.size();
      const double offset = two_pi * std::floor(low / two_pi);
      const Vec2 low_point = at.to_inner(curve.begin < curve.end ? curve.first : curve.last);
      const Vec2 high_point = at.to_inner(curve.begin < curve.end ? curve.last : curve.first);
      // |level'| ≤ slope on the profile (|(P − O)·P'| or |u × P'|, with |P'| ≤ the profile's speed
      // bound): a stretch whose end values share a sign and exceed slope × its length together
      // holds no crossing. Bisect the grid's index range so; cells that remain are bracketed.
      const double speed = at.profile_speed_bound();
      const double slope = cut.is_line ? speed : 2 * (inner.tip_radius_m() + norm(cut.centre)) * speed;
      auto theta_at = [&](std::size_t i) { return thetas[i % n] + two_pi * static_cast<double>(i / n) + offset; };
      auto level_at = [&](std::size_t i) { return local.level(points[i % n]); };
      const auto first = static_cast<std::size_t>(std::upper_bound(thetas.begin(), thetas.end(), low - offset) - thetas.begin());
      std::size_t last = first;  // one past the last grid point below `high`
      while (theta_at(last) < high) ++last;
      // Stretch (θ0, f0) … (θ1, f1) with grid points first_index … last_index − 1 strictly inside.
      auto search = [&](auto&& self, double theta0, double level0, double theta1, double level1, std::size_t first_index,
                        std::size_t last_index) -> void {
        if ((level0 < 0) == (level1 < 0) && std::abs(level0) + std::abs(level1) > slope * (theta1 - theta0)) return;
        if (first_index == last_index) {  // one grid cell
          if ((level0 < 0) != (level1 < 0)) keep(illinois_root(level, theta0, level0, theta1, level1));
          return;
        }
        const std::size_t middle = first_index + (last_index - first_index) / 2;
        const double theta_m = theta_at(middle), level_m = level_at(middle);
        self(self, theta0, level0, theta_m, level_m, first_index, middle);
        self(self, theta_m, level_m, theta1, level1, middle + 1, last_index);
      };
      search(search, low, local.level(low_point), high, local.level(high_point), first, last);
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

/// Whether the port's radial bounds cut into the chambers, which lie between the inner root circle
/// and the outer one (1e-12 relative: a bound at a root circle does not cut).
bool inner_bound_cuts(const PortRegion& port, double inner_root_radius) { return port.inner_radius_m > inner_root_radius * (1 + 1e-12); }
bool outer_bound_cuts(const PortRegion& port, double outer_root_radius) { return port.outer_radius_m < outer_root_radius * (1 - 1e-12); }
bool radial_bounds_cut(const PortRegion& port, double inner_root_radius, double outer_root_radius) {
  return inner_bound_cuts(port, inner_root_radius) || outer_bound_cuts(port, outer_root_radius);
}

/// Where a port circle crosses the chamber's boundary, and whether the port's boundary (travelled
/// counterclockwise round the port) enters the chamber there.
struct CircleCrossing {
  Vec2 point;
  bool enters;
};

/// Reused buffers of one overlaps_m2 call.
struct Workspace {
  std::array<std::vector<Crossing>, 4> crossings;  ///< per curve
  std::vector<Crossing> scratch;
  std::vector<Crossing> splits;
  std::array<std::vector<CircleCrossing>, 2> circle_crossings;
};

/// The overlap of the chamber with the port.
double overlap_with_boundary(const Placement& at, const ChamberBoundary& chamber, const PortRegion& port, Workspace& w) {
  const RotorPair& rotors = at.rotors();
  const Vec2 c = at.outer_centre();
  // The port's circles cut the chambers only where the radial bounds lie inside the root circles
  // (the chambers lie between the inner root circle and the outer one).
  const bool inner_cuts = inner_bound_cuts(port, rotors.inner().root_radius_m());
  const bool outer_cuts = outer_bound_cuts(port, rotors.outer().root_radius_m());
  std::array<Cut, 4> cuts{};
  std::size_t cut_count = 0;
  const bool given = port.open_direction.x != 0 || port.open_direction.y != 0;
  cuts[cut_count++] = {true, c, given ? port.open_direction : polar(1, port.open_rad), 0, port.open_rad};
  cuts[cut_count++] = {true, c, given ? port.close_direction : polar(1, port.close_rad), 0, port.close_rad};
  // Port circles, counterclockwise round the port: the inner one about the inner centre, clockwise,
  // from the close edge back to the open edge; the outer one about c from open to close.
  std::array<Curve, 2> port_circles{};
  std::array<std::size_t, 2> cut_of_circle{4, 4};
  if (inner_cuts) {
    const Vec2 inner_close = ray_exit_from_circle(c, port.close_rad, port.inner_radius_m);
    const Vec2 inner_open = ray_exit_from_circle(c, port.open_rad, port.inner_radius_m);
    const double gamma_close = std::atan2(inner_close.y, inner_close.x);
    const double gamma_open = gamma_close - wrap_into(gamma_close - std::atan2(inner_open.y, inner_open.x), 0);
    port_circles[0] = arc({0, 0}, port.inner_radius_m, gamma_close, gamma_open);
    cut_of_circle[0] = cut_count;
    cuts[cut_count++] = {false, {0, 0}, {}, port.inner_radius_m};
  }
  if (outer_cuts) {
    port_circles[1] = arc(c, port.outer_radius_m, port.open_rad, port.close_rad);
    cut_of_circle[1] = cut_count;
    cuts[cut_count++] = {false, c, {}, port.outer_radius_m};
  }

  std::size_t crossing_count = 0;
  for (std::size_t i = 0; i < chamber.curves.size(); ++i) {
    w.crossings[i].clear();
    for (std::size_t cut = 0; cut < cut_count; ++cut) {
      w.scratch.clear();
      find_crossings(at, chamber.curves[i], cuts[cut], w.scratch);
      crossing_count += w.scratch.size();
      w.crossings[i].insert(w.crossings[i].end(), w.scratch.begin(), w.scratch.end());
      for (int circle = 0; circle < 2; ++circle) {
        if (cut_of_circle[static_cast<std::size_t>(circle)] != cut) continue;
        const Curve& port_circle = port_circles[static_cast<std::size_t>(circle)];
        for (const Crossing& x : w.scratch) {
          const Vec2 d = x.point - port_circle.centre;
          const Vec2 travel = at.tangent(port_circle, std::atan2(d.y, d.x));
          w.circle_crossings[static_cast<std::size_t>(circle)].push_back(
              {x.point, cross(at.tangent(chamber.curves[i], x.parameter), travel) > 0});
        }
      }
    }
  }
  // No edge crosses the chamber (and so no port boundary enters it): it is wholly inside or outside.
  if (crossing_count == 0) {
    return inside_port(chamber.curves[1].first, c, port, inner_cuts, outer_cuts) ? chamber.area : 0.0;
  }

  double area = 0;
  for (std::size_t i = 0; i < chamber.curves.size(); ++i) {
    const Curve& curve = chamber.curves[i];
    // The chamber's boundary inside the port, piece by piece between the crossings.
    w.splits.assign({{curve.begin, curve.first}, {curve.end, curve.last}});
    w.splits.insert(w.splits.end(), w.crossings[i].begin(), w.crossings[i].end());
    const bool forward = curve.end >= curve.begin;
    std::sort(w.splits.begin(), w.splits.end(), [forward](const Crossing& a, const Crossing& b) {
      return forward ? a.parameter < b.parameter : a.parameter > b.parameter;
    });
    for (std::size_t j = 0; j + 1 < w.splits.size(); ++j) {
      const Crossing& from = w.splits[j];
      const Crossing& to = w.splits[j + 1];
      if (to.parameter == from.parameter) continue;
      if (inside_port(at.between(curve, from.parameter, to.parameter, from.point, to.point), c, port, inner_cuts, outer_cuts)) {
        area += at.green(curve, from.parameter, to.parameter, from.point, to.point);
      }
    }
  }
  // The port's circles inside the chamber: between crossings, entering or leaving as the crossing says.
  for (std::size_t circle = 0; circle < 2; ++circle) {
    if (cut_of_circle[circle] == 4) continue;
    const Curve& arc_curve = port_circles[circle];
    const double low = std::min(arc_curve.begin, arc_curve.end);
    struct Event {
      double parameter;
      bool enters;
    };
    std::vector<Event> events;
    for (const CircleCrossing& x : w.circle_crossings[circle]) {
      const Vec2 d = x.point - arc_curve.centre;
      const double p = wrap_into(std::atan2(d.y, d.x), low);
      if (p <= std::max(arc_curve.begin, arc_curve.end)) events.push_back({p, x.enters});
    }
    w.circle_crossings[circle].clear();
    const bool forward = arc_curve.end >= arc_curve.begin;
    std::sort(events.begin(), events.end(),
              [forward](const Event& a, const Event& b) { return forward ? a.parameter < b.parameter : a.parameter > b.parameter; });
    bool inside = false;
    if (events.empty()) {
      // Wholly inside or wholly outside the chamber: count the chamber's crossings on the ray from c
      // (outside every chamber) to the arc's midpoint.
      const Vec2 middle = at.point(arc_curve, 0.5 * (arc_curve.begin + arc_curve.end));
      const Cut ray{true, c, (1.0 / norm(middle - c)) * (middle - c), 0, std::atan2(middle.y - c.y, middle.x - c.x)};
      int count = 0;
      for (const Curve& curve : chamber.curves) {
        w.scratch.clear();
        find_crossings(at, curve, ray, w.scratch);
        for (const Crossing& x : w.scratch) count += norm_squared(x.point - c) < norm_squared(middle - c) ? 1 : 0;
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

/// Whether direction d (from c) lies in the port's sector [open, close] (counterclockwise, span ≤ 2π),
/// by cross products with the edges' unit vectors; a direction on an edge counts as inside.
bool direction_in_sector(Vec2 d, const PortRegion& port) {
  const Vec2 open = port.open_direction, close = port.close_direction;
  if (port.close_rad - port.open_rad <= pi) return cross(open, d) >= 0 && cross(d, close) >= 0;
  return !(cross(close, d) > 0 && cross(d, open) > 0);  // not strictly inside the complement (< π)
}

/// The classification of a chamber against the ports without its polar angles: true when the chamber
/// (contacts qa, qb from c, counterclockwise) spans less than half a turn about c round its gap's
/// centre `gap` and no port edge lies strictly inside it, so that it is wholly inside or outside each
/// port. False (ask the polar angles) otherwise, or when a port's edge vectors are not given.
bool uncut_by_cross_products(Vec2 qa, Vec2 qb, Vec2 gap, const PortRegion* ports, int port_count) {
  if (!(cross(qa, qb) > 0 && cross(qa, gap) >= 0 && cross(gap, qb) >= 0)) return false;
  auto strictly_inside = [&](Vec2 e) { return cross(qa, e) > 0 && cross(e, qb) > 0; };
  for (int i = 0; i < port_count; ++i) {
    const Vec2 open = ports[i].open_direction, close = ports[i].close_direction;
    if ((open.x == 0 && open.y == 0) || (close.x == 0 && close.y == 0)) return false;
    if (strictly_inside(open) || strictly_inside(close)) return false;
  }
  return true;
}

/// A chamber by its polar angles about c (ExactPortOverlap's polar path). With the port's edges on
/// rays from c (which add nothing to ½∮(q − c) × dq) and radial bounds that do not cut, the overlap
/// with the sector is the chamber boundary's Green integral over its points whose polar angle lies
/// in the sector. The boundary splits into branches along which the polar angle is monotone: the
/// inner profile is one (condition (i) of port_overlap.hpp), the root another; a lobe arc is one, or
/// two where it runs past the point at which the ray from c touches it (a junction beyond that
/// tangent point, root radius² > R2² − S², folds the boundary back). On a branch the point at a given
/// polar angle is closed-form (ray–circle; the root by its angle) or, on the inner profile, one root
/// of the ray's level (Illinois). A chamber inside the sector is its exact area.
class PolarChamber {
 public:
  /// Where rays from c touch a lobe circle: in the lobe's frame (lobe centre on the +x axis at R2
  /// from c) at lobe-frame angles ±acos(−S/R2), at the point (R2 − S²/R2, ±S·sqrt(1 − S²/R2²)) from c,
  /// of polar angle ±asin(S/R2).
  struct LobeTangent {
    double lobe_frame_angle = 0, polar_offset = 0;
    Vec2 point_from_c{};  ///< for the + sign
  };

  /// `alpha_a`, `alpha_b`: the contacts' polar angles about c unwrapped near the gap's centre, when
  /// known already (else NaN: from the boundary).
  PolarChamber(const Placement& at, const ChamberBoundary& b, const LobeTangent& tangent, double alpha_a, double alpha_b)
      : at_(at), b_(b), tangent_(tangent), c_(at.outer_centre()), middle_(b.gap_centre), alpha_a_(alpha_a), alpha_b_(alpha_b) {
    if (std::isnan(alpha_a_) || std::isnan(alpha_b_)) {
      const Vec2 qa = b.curves[0].first - c_, qb = b.curves[2].last - c_;
      alpha_a_ = unwrap_near(std::atan2(qa.y, qa.x), middle_);
      alpha_b_ = unwrap_near(std::atan2(qb.y, qb.x), middle_);
    }
  }

  /// Overlap with the sector [open, open + span] about c (span ≤ 2π); `tracks` (optional): the
  /// open and the close edge's EdgeTrack.
  /// `open_direction`, `close_direction`: the edges' unit vectors when known (else zero).
  [[nodiscard]] double overlap(double open, double span, EdgeTrack* tracks = nullptr, Vec2 open_direction = {},
                               Vec2 close_direction = {}) {
    if (!(alpha_b_ > alpha_a_)) return 0.0;  // an empty chamber
    const double o = unwrap_near(open, middle_);
    double area = 0;
    for (const double shift : {0.0, -two_pi}) {  // the sector unwrapped near the chamber, and one turn back
      const double low = o + shift, high = o + shift + span;
      edges_ = {Ray{low, open_direction}, Ray{high, close_direction}};
      if (low <= alpha_a_ && high >= alpha_b_) {
        area += b_.area;
      } else if (high > alpha_a_ && low < alpha_b_) {
        const InnerPoint q1 = low > alpha_a_ ? inner_at(low, tracks) : inner_at(alpha_a_, nullptr);
        const InnerPoint q2 = high < alpha_b_ ? inner_at(high, tracks ? tracks + 1 : nullptr) : inner_at(alpha_b_, nullptr);
        const double beta1 = std::max(low, alpha_a_), beta2 = std::min(high, alpha_b_);
        // The outer boundary forward, the inner one back.
        area += outer_green(beta1, beta2) + (q1.primitive - q2.primitive) - 0.5 * cross(c_, q1.point - q2.point);
      }
    }
    return area;
  }

 private:
  /// A stretch of a chamber curve along which the polar angle about c is monotone.
  struct Branch {
    std::size_t curve;
    double p_begin, p_end;  ///< curve parameters, in the curve's direction
    double a_begin, a_end;  ///< polar angles about c there (unwrapped near the gap's centre)
    Vec2 q_begin, q_end;
    bool far_side;  ///< a lobe stretch seen from c behind its tangent point (the ray's farther meeting)
  };

  /// The outer boundary's branches (on first use: a chamber no edge crosses needs none).
  void make_branches() {
    const Curve& root = b_.curves[1];  // its parameter is its polar angle about c (near the gap's centre)
    add_lobe_branches(0, 0, alpha_a_, root.begin);
    branches_[branch_count_++] = {1, root.begin, root.end, root.begin, root.end, root.first, root.last, false};
    add_lobe_branches(2, 1, root.end, alpha_b_);
  }

  /// Lobe curve i (0 or 2; lobe j = 0 or 1 of the chamber) from polar angle a_begin to a_end, as one
  /// branch, or two split at its tangent point from c. The arc's parameter is the lobe's polar angle
  /// about c + the lobe-frame angle.
  void add_lobe_branches(std::size_t i, std::size_t j, double a_begin, double a_end) {
    const Curve& curve = b_.curves[i];
    const double low = std::min(curve.begin, curve.end), high = std::max(curve.begin, curve.end);
    const double mid = 0.5 * (low + high), lobe_angle = b_.lobe_angle[j];
    double split = 0, sign = 0;
    for (const double side : {1.0, -1.0}) {
      const double p = unwrap_near(lobe_angle + side * tangent_.lobe_frame_angle, mid);
      if (p > low && p < high) split = p, sign = side;
    }
    // Near or far side at a stretch's end that is not the tangent point: (q − c)·(q − A) < 0 facing c.
    auto far_side = [&](Vec2 q) { return dot(q - c_, q - curve.centre) > 0; };
    if (sign == 0) {
      branches_[branch_count_++] = {i, curve.begin, curve.end, a_begin, a_end, curve.first, curve.last,
                                    far_side(curve.first) || far_side(curve.last)};
      return;
    }
    const Vec2 local{tangent_.point_from_c.x, sign * tangent_.point_from_c.y};
    const Vec2 q = c_ + rotate(local, b_.lobe_direction[j].x, b_.lobe_direction[j].y);
    const double a = unwrap_near(lobe_angle + sign * tangent_.polar_offset, middle_);
    branches_[branch_count_++] = {i, curve.begin, split, a_begin, a, curve.first, q, far_side(curve.first)};
    branches_[branch_count_++] = {i, split, curve.end, a, a_end, q, curve.last, far_side(curve.last)};
  }

  /// A ray from c at polar angle β, with its unit vector when known (zero: not known).
  struct Ray {
    double angle = std::numeric_limits<double>::quiet_NaN();
    Vec2 direction{};
  };
  /// (cos β, sin β): an edge's known unit vector, else afresh.
  [[nodiscard]] Vec2 direction_at(double beta) const {
    for (const Ray& edge : edges_) {
      if (beta == edge.angle && (edge.direction.x != 0 || edge.direction.y != 0)) return edge.direction;
    }
    return {std::cos(beta), std::sin(beta)};
  }

  /// The branch's parameter and point at polar angle β (between its end angles).
  [[nodiscard]] std::pair<double, Vec2> on_branch(const Branch& branch, double beta) const {
    if (beta == branch.a_begin) return {branch.p_begin, branch.q_begin};
    if (beta == branch.a_end) return {branch.p_end, branch.q_end};
    const Curve& curve = b_.curves[branch.curve];
    if (branch.curve == 1) return {beta, at_.point(curve, beta)};
    const Vec2 u = direction_at(beta);
    const Vec2 d = curve.centre - c_;  // |c + t·u − A| = S
    const double along = dot(u, d);
    const double root = std::sqrt(std::max(0.0, along * along - norm_squared(d) + curve.radius * curve.radius));
    const Vec2 q = c_ + (branch.far_side ? along + root : along - root) * u, from_centre = q - curve.centre;
    return {unwrap_near(std::atan2(from_centre.y, from_centre.x), 0.5 * (branch.p_begin + branch.p_end)), q};
  }

  /// ½∫(q − c) × dq over the outer boundary's points with polar angle in [β1, β2].
  [[nodiscard]] double outer_green(double beta1, double beta2) {
    if (branch_count_ == 0) make_branches();
    double sum = 0;
    for (std::size_t j = 0; j < branch_count_; ++j) {
      const Branch& branch = branches_[j];
      const bool rising = branch.a_end >= branch.a_begin;
      const double low = rising ? branch.a_begin : branch.a_end, high = rising ? branch.a_end : branch.a_begin;
      if (!(high > beta1 && low < beta2)) continue;
      if (low >= beta1 && high <= beta2 && branch.p_begin == b_.curves[branch.curve].begin &&
          branch.p_end == b_.curves[branch.curve].end) {
        sum += b_.outer_green[branch.curve];  // a whole curve
        continue;
      }
      // In the curve's direction: from the angle at which the branch enters [β1, β2] to where it leaves.
      const double enter = rising ? std::max(low, beta1) : std::min(high, beta2);
      const double leave = rising ? std::min(high, beta2) : std::max(low, beta1);
      const auto [p1, q1] = on_branch(branch, enter);
      const auto [p2, q2] = on_branch(branch, leave);
      sum += at_.green(b_.curves[branch.curve], p1, p2, q1, q2);
    }
    return sum;
  }

  struct InnerPoint {
    double primitive;  ///< F(θ)
    Vec2 point;        ///< fixed frame
  };
  /// The inner profile's point at polar angle β about c, between the contacts: the root of the ray's
  /// level u × (P(θ) − c) by Newton steps from the angle's proportion of the span, kept in the bracket
  /// (the level rises through the one root when the span is below π; beyond, the level is the angle
  /// difference and the bracket is bisected instead).
  [[nodiscard]] InnerPoint inner_at(double beta, EdgeTrack* track) const {
    const Curve& inner = b_.curves[3];  // from θ_b (at α_b) back to θ_a (at α_a)
    if (beta == alpha_a_) return {b_.primitive_a, inner.last};
    if (beta == alpha_b_) return {b_.primitive_b, inner.first};
    const Vec2 u = direction_at(beta);
    const Vec2 u_local = at_.to_inner(u), c_local = at_.to_inner(c_);
    const InnerProfile& profile = at_.inner();
    double low = inner.end, high = inner.begin;  // θ_a, θ_b
    double theta = low + (beta - alpha_a_) / (alpha_b_ - alpha_a_) * (high - low);
    double predicted = 0;
    double evaluated_theta = std::numeric_limits<double>::quiet_NaN();  // the last Newton evaluation
    const int teeth = at_.rotors().tooth_count() - 1;
    Vec2 evaluated_turn_theta{}, evaluated_turn_u{};
    if (track && track->predict(predicted)) {  // the same crossing one step on, perhaps a turn of θ away
      predicted = unwrap_near(predicted, 0.5 * (low + high));
      if (predicted > low && predicted < high) theta = predicted;
    }
    if (alpha_b_ - alpha_a_ < 0.9 * pi) {
      // The level rises through its one root: narrow the bracket to a cell of the rotor pair's inner
      // grid (exact profile points, denser where it curves) by bisection on the cells, and start from
      // the secant in that cell (the crossing can move fast from one table step to the next, near a
      // tooth tip, where an extrapolated start is poor).
      theta = grid_start(low, high, u_local, c_local, cross(u, inner.last - c_), cross(u, inner.first - c_), theta);
      for (int iteration = 0; iteration < 60; ++iteration) {
        // After the first evaluation the steps are small: its e^{iθ}, e^{iu} turned by the step.
        const double moved = theta - evaluated_theta;
        const InnerProfile::PointAndDerivative p =
            std::abs(moved) * teeth < 1e-3 ? profile.point_and_derivative(small_turn(evaluated_turn_theta, moved),
                                                                          small_turn(evaluated_turn_u, teeth * moved))
                                           : profile.point_and_derivative(theta);
        evaluated_theta = theta, evaluated_turn_theta = p.turn_theta, evaluated_turn_u = p.turn_u;
        const double level = cross(u_local, p.point - c_local), slope = cross(u_local, p.derivative);
        if (level == 0) break;
        (level < 0 ? low : high) = theta;
        const double tolerance = 4 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(theta));
        double next = slope > 0 ? theta - level / slope : 0.5 * (low + high);
        if (std::abs(next - theta) <= tolerance) break;  // the step is below rounding: θ is the root
        if (!(next > low && next < high)) next = 0.5 * (low + high);
        // A Newton step this small leaves an error of the order of its square (the level is smooth,
        // |P''| ~ |P'|): below rounding, so the next evaluation would only confirm it.
        const bool last = std::abs(next - theta) <= 1e-9 && next == theta - level / slope;
        theta = next;
        if (last) break;
        if (high - low <= tolerance) break;
      }
    } else {
      auto level = [&](double t) {
        const Vec2 d = profile.point(t) - c_local;
        return std::atan2(cross(u_local, d), dot(u_local, d));
      };
      auto level_of = [&](Vec2 fixed) { return std::atan2(cross(u, fixed - c_), dot(u, fixed - c_)); };
      theta = illinois_root(level, low, level_of(inner.last), high, level_of(inner.first));
    }
    if (track) track->record(theta);
    // The last Newton step is small: e^{iθ} and e^{iu} from the last evaluation's, turned by the step
    // (its sine and cosine by their series, exact to rounding below 1e-3), not afresh.
    const double delta = theta - evaluated_theta;
    const InnerProfile::ContactSample sample =
        std::abs(delta) * teeth < 1e-3 ? profile.contact_sample(theta, small_turn(evaluated_turn_theta, delta),
                                                                small_turn(evaluated_turn_u, teeth * delta))
                                       : profile.contact_sample(theta);
    return {sample.primitive, at_.to_fixed(sample.point)};
  }

  /// A start in the inner-grid cell that holds the root of the ray's level, [low, high] narrowed to
  /// that cell (level_low < 0 < level_high at the ends); `fallback` where the grid has no
  /// point inside the bracket or the levels do not bracket a root.
  [[nodiscard]] double grid_start(double& low, double& high, Vec2 u_local, Vec2 c_local, double level_low, double level_high,
                                  double fallback) const {
    if (!(level_low < 0 && level_high > 0)) return fallback;
    const std::vector<double>& thetas = at_.rotors().inner_grid_parameters();
    const std::vector<Vec2>& points = at_.rotors().inner_grid_points();
    const std::size_t n = thetas.size();
    if (n == 0) return fallback;
    const double base = two_pi * std::floor(low / two_pi);  // grid index i ↦ θ_i + 2π·⌊i/n⌋ + base
    const double low_rel = low - base, high_rel = high - base;  // low_rel in [0, 2π), high_rel < low_rel + 2π
    auto index_above = [&](double theta_rel) {  // the first unrolled index whose θ ≥ theta_rel
      const bool second_turn = theta_rel >= two_pi;
      const double x = second_turn ? theta_rel - two_pi : theta_rel;
      const auto i = static_cast<std::size_t>(std::lower_bound(thetas.begin(), thetas.end(), x) - thetas.begin());
      return second_turn ? i + n : i;
    };
    auto theta_of = [&](std::size_t i) { return i < n ? thetas[i] + base : thetas[i - n] + two_pi + base; };  // i < 2n
    auto level_of = [&](std::size_t i) { return cross(u_local, points[i < n ? i : i - n] - c_local); };
    std::size_t first = index_above(low_rel);
    if (first < 2 * n && theta_of(first) <= low) ++first;
    const std::size_t end = index_above(high_rel);  // indices first … end − 1 lie strictly inside
    // Bisection on the cells: the last point with a negative level (low itself if none) and the
    // first with a level ≥ 0 (high itself if none).
    double theta_below = low, theta_above = high, f_below = level_low, f_above = level_high;
    std::size_t lo = first, hi = end;  // candidates [lo, hi)
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      const double f = level_of(mid);
      if (f < 0) {
        theta_below = theta_of(mid), f_below = f, lo = mid + 1;
      } else {
        theta_above = theta_of(mid), f_above = f, hi = mid;
      }
    }
    low = theta_below, high = theta_above;
    // Inverse quadratic interpolation through a third grid point beside the cell (its error is of
    // the order of the cell cubed, so that two Newton evaluations reach rounding), else the secant.
    const std::size_t third = lo + 1 < end ? lo + 1 : (lo >= first + 2 ? lo - 2 : end);
    if (third < end) {
      const double theta_3 = theta_of(third), f_3 = level_of(third);
      const double f0 = f_below, f1 = f_above, f2 = f_3;
      if (f0 != f1 && f0 != f2 && f1 != f2) {
        const double start = theta_below * f1 * f2 / ((f0 - f1) * (f0 - f2)) + theta_above * f0 * f2 / ((f1 - f0) * (f1 - f2)) +
                             theta_3 * f0 * f1 / ((f2 - f0) * (f2 - f1));
        if (start > low && start < high) return start;
      }
    }
    const double start = theta_below - f_below * (theta_above - theta_below) / (f_above - f_below);
    return start > low && start < high ? start : 0.5 * (low + high);
  }

  /// e^{i(a + δ)} from e^{ia} for |δ| < 1e-3: cos δ and sin δ by their series to δ⁷ (error < 1e-24).
  static Vec2 small_turn(Vec2 turn, double delta) {
    const double d2 = delta * delta;
    const double cos_delta = 1 - d2 / 2 * (1 - d2 / 12 * (1 - d2 / 30));
    const double sin_delta = delta * (1 - d2 / 6 * (1 - d2 / 20 * (1 - d2 / 42)));
    return rotate(turn, cos_delta, sin_delta);
  }

  const Placement& at_;
  const ChamberBoundary& b_;
  const LobeTangent& tangent_;
  Vec2 c_;
  double middle_;
  double alpha_a_ = 0, alpha_b_ = 0;
  std::array<Branch, 5> branches_{};
  std::size_t branch_count_ = 0;
  std::array<Ray, 2> edges_{};  ///< the sector's edges in the current overlap()
};

}  // namespace

ExactPortOverlap::ExactPortOverlap(const RotorPair& rotors, Method method) : rotors_(&rotors) {
  const Vec2 junction = rotors.outer().lobe_point(0, rotors.outer().junction_angle_rad());
  junction_polar_angle_rad_ = std::atan2(junction.y, junction.x);
  // |P'| = m − S·ψ' (no undercut) is periodic in u = (Z−1)θ: its largest value over 64 samples of
  // one period, with 5 % to spare (the samples miss the true maximum by O(h²), far less).
  const RotorGeometry& g = rotors.geometry();
  const double R2 = g.lobe_centre_radius_m, r2 = g.tooth_count * g.eccentricity_m, S = g.lobe_radius_m;
  AngleWalk samples_64(0, two_pi / 64), samples_256(0, two_pi / 256);
  for (int i = 0; i < 64; ++i) {
    const double cos_u = samples_64.next().x, m2 = R2 * R2 + r2 * r2 + 2 * R2 * r2 * cos_u;
    const double turn_rate = 1.0 + (g.tooth_count - 1) * r2 * (r2 + R2 * cos_u) / m2;  // ψ', as InnerProfile::curvature
    profile_speed_bound_ = std::max(profile_speed_bound_, std::abs(std::sqrt(m2) - S * turn_rate));
  }
  profile_speed_bound_ *= 1.05;
  // The polar path's conditions (port_overlap.hpp). (i) The distance of the inner profile's tangent
  // line from its centre is P·n = C·n − S = (R2² + e·r2 + R2(e + r2)·cos u)/m − S, a function of
  // u = (Z−1)θ alone: its least value over 256 samples of one period, 2 % and 1e-9·R2 to spare, must
  // exceed e.
  if (method == Method::fastest) {
    const double e = g.eccentricity_m;
    double least_support = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 256; ++i) {
      const double cos_u = samples_256.next().x;
      const double m = std::sqrt(R2 * R2 + r2 * r2 + 2 * R2 * r2 * cos_u);
      least_support = std::min(least_support, (R2 * R2 + e * r2 + R2 * (e + r2) * cos_u) / m - S);
    }
    polar_ = least_support > 1.02 * e + 1e-9 * R2;
  }
  lobe_tangent_angle_rad_ = std::acos(-S / R2);  // PolarChamber::LobeTangent
  tangent_polar_offset_rad_ = std::asin(S / R2);
  tangent_point_from_c_m_ = {R2 - S * S / R2, S * std::sqrt(1 - (S / R2) * (S / R2))};
  junction_points_m_[0] = rotors.outer().lobe_point(0, rotors.outer().junction_angle_rad());
  junction_points_m_[1] = rotors.outer().lobe_point(1, 2 * pi - rotors.outer().junction_angle_rad());
  junction_points_m_[2] = rotate(Vec2{R2, 0}, two_pi / g.tooth_count);
  if (rotors.outer().kind() == OuterRotorKind::conjugate) {
    const std::vector<Vec2>& root = rotors.outer().root_piece();
    root_prefix_m2_.assign(1, 0.0);
    for (std::size_t i = 0; i < root.size(); ++i) {
      root_angles_rad_.push_back(std::atan2(root[i].y, root[i].x));
      if (i + 1 < root.size()) root_prefix_m2_.push_back(root_prefix_m2_.back() + 0.5 * cross(root[i], root[i + 1]));
    }
  }
}

double ExactPortOverlap::chamber_area_by_pieces_m2(int chamber, double shaft_angle_rad) const {
  const Placement at(*rotors_, shaft_angle_rad, {&rotors_->outer().root_piece(), &root_angles_rad_, &root_prefix_m2_, profile_speed_bound_, junction_points_m_.data()});
  const ChamberBoundary boundary = chamber_boundary(at, junction_polar_angle_rad_, chamber, shaft_angle_rad,
                                                    rotors_->inner().contact_sample(rotors_->contact_parameter_rad(chamber, shaft_angle_rad)),
                                                    rotors_->inner().contact_sample(rotors_->contact_parameter_rad(chamber + 1, shaft_angle_rad)));
  double area = 0;  // every piece by its own Green integral, the inner one by the primitive at both ends
  for (const Curve& curve : boundary.curves) area += at.green(curve, curve.begin, curve.end, curve.first, curve.last);
  return area;
}

double ExactPortOverlap::overlap_m2(int chamber, double shaft_angle_rad, const PortRegion& port) const {
  double area = 0;
  overlaps_m2(chamber, shaft_angle_rad, &port, &area, 1);
  return area;
}

void ExactPortOverlap::overlaps_m2(int chamber, double shaft_angle_rad, const PortRegion* ports, double* areas,
                                   int port_count) const {
  overlaps_m2(chamber, shaft_angle_rad, rotors_->inner().contact_sample(rotors_->contact_parameter_rad(chamber, shaft_angle_rad)),
              rotors_->inner().contact_sample(rotors_->contact_parameter_rad(chamber + 1, shaft_angle_rad)), ports, areas,
              port_count);
}

void ExactPortOverlap::overlaps_m2(int chamber, double shaft_angle_rad, const InnerProfile::ContactSample& contact_a,
                                   const InnerProfile::ContactSample& contact_b, const PortRegion* ports, double* areas,
                                   int port_count, EdgeTrack* tracks, const Turns* turns) const {
  const RootPolyline root{&rotors_->outer().root_piece(), &root_angles_rad_, &root_prefix_m2_, profile_speed_bound_, junction_points_m_.data()};
  const Placement at = turns != nullptr ? Placement(*rotors_, turns->shaft, root) : Placement(*rotors_, shaft_angle_rad, root);
  const double inner_root = rotors_->inner().root_radius_m(), outer_root = rotors_->outer().root_radius_m();
  bool polar_for_all = polar_;
  for (int i = 0; i < port_count && polar_for_all; ++i) polar_for_all = !radial_bounds_cut(ports[i], inner_root, outer_root);
  double alpha_a = std::numeric_limits<double>::quiet_NaN(), alpha_b = alpha_a;
  if (polar_for_all) {
    // The chamber's span about c from its contacts' polar angles, as in overlaps_at_angle: a chamber
    // that no edge cuts is wholly inside or outside each port, and needs no boundary.
    const Vec2 c = rotors_->outer_centre();
    const Vec2 qa = at.to_fixed(contact_a.point) - c, qb = at.to_fixed(contact_b.point) - c;
    const double pitch = two_pi / rotors_->tooth_count();
    const double middle = rotors_->outer_angle_rad(shaft_angle_rad) + pitch * chamber + 0.5 * pitch;
    if (uncut_by_cross_products(qa, qb, polar(1, middle), ports, port_count)) {
      // Wholly inside or outside every port: its area where inside (the bisector decides).
      const Vec2 bisector = (1 / norm(qa)) * qa + (1 / norm(qb)) * qb;
      double whole = std::numeric_limits<double>::quiet_NaN();
      for (int i = 0; i < port_count; ++i) {
        areas[i] = 0;
        if (!direction_in_sector(bisector, ports[i])) continue;
        if (std::isnan(whole)) whole = rotors_->chamber_area_between(at.to_inner({1, 0}), contact_a, contact_b);
        areas[i] = whole;
      }
      return;
    }
    alpha_a = unwrap_near(std::atan2(qa.y, qa.x), middle), alpha_b = unwrap_near(std::atan2(qb.y, qb.x), middle);
    bool cut = false;
    double whole = std::numeric_limits<double>::quiet_NaN();
    for (int i = 0; i < port_count && !cut; ++i) {
      areas[i] = 0;
      if (!(alpha_b > alpha_a)) continue;  // an empty chamber
      const double open = unwrap_near(ports[i].open_rad, middle), span = ports[i].close_rad - ports[i].open_rad;
      for (const double shift : {0.0, -two_pi}) {
        const double low = open + shift, high = low + span;
        if (low <= alpha_a && high >= alpha_b) {
          if (std::isnan(whole)) whole = rotors_->chamber_area_between(at.to_inner({1, 0}), contact_a, contact_b);
          areas[i] += whole;
        } else if (high > alpha_a && low < alpha_b) {
          cut = true;
        }
      }
    }
    if (!cut) return;
  }
  const ChamberBoundary boundary = chamber_boundary(at, junction_polar_angle_rad_, chamber, shaft_angle_rad, contact_a, contact_b,
                                                    turns != nullptr ? &turns->gap : nullptr);
  std::optional<Workspace> workspace;
  std::optional<PolarChamber> polar;
  const PolarChamber::LobeTangent tangent{lobe_tangent_angle_rad_, tangent_polar_offset_rad_, tangent_point_from_c_m_};
  for (int i = 0; i < port_count; ++i) {
    const PortRegion& port = ports[i];
    if (polar_ && !radial_bounds_cut(port, inner_root, outer_root)) {
      if (!polar) polar.emplace(at, boundary, tangent, alpha_a, alpha_b);
      areas[i] = polar->overlap(port.open_rad, port.close_rad - port.open_rad, tracks ? tracks + 2 * i : nullptr,
                                port.open_direction, port.close_direction);
    } else {
      if (!workspace) workspace.emplace();
      areas[i] = overlap_with_boundary(at, boundary, port, *workspace);
    }
  }
}

}  // namespace gerotor

namespace gerotor {

void ExactPortOverlap::overlaps_at_angle(double shaft_angle_rad, const InnerProfile::ContactSample* contacts,
                                         const PortRegion* ports, int port_count, double* areas, EdgeTrack* tracks) const {
  const int Z = rotors_->tooth_count();
  const double inner_root = rotors_->inner().root_radius_m(), outer_root = rotors_->outer().root_radius_m();
  bool polar = polar_ && Z <= max_tooth_count;
  for (int i = 0; i < port_count && polar; ++i) polar = !radial_bounds_cut(ports[i], inner_root, outer_root);
  if (!polar) {
    for (int k = 0; k < Z; ++k) {
      overlaps_m2(k, shaft_angle_rad, contacts[k], contacts[k + 1], ports, areas + k * port_count, port_count, tracks);
    }
    return;
  }
  // Every chamber's span about c from its contacts' polar angles; the boundary only for a chamber an
  // edge cuts (PolarChamber): one placement for all.
  const Placement at(*rotors_, shaft_angle_rad, {&rotors_->outer().root_piece(), &root_angles_rad_, &root_prefix_m2_, profile_speed_bound_, junction_points_m_.data()});
  const Vec2 c = rotors_->outer_centre();
  std::array<double, max_tooth_count + 1> alpha{};
  for (int k = 0; k <= Z; ++k) {
    const Vec2 q = at.to_fixed(contacts[k].point) - c;
    alpha[static_cast<std::size_t>(k)] = std::atan2(q.y, q.x);
  }
  std::array<double, max_tooth_count> chamber_area{}, rate{};
  rotors_->chamber_areas_and_rates(shaft_angle_rad, contacts, chamber_area.data(), rate.data());
  const PolarChamber::LobeTangent tangent{lobe_tangent_angle_rad_, tangent_polar_offset_rad_, tangent_point_from_c_m_};
  const double pitch = two_pi / Z, outer_angle = rotors_->outer_angle_rad(shaft_angle_rad);
  for (int k = 0; k < Z; ++k) {
    const double middle = outer_angle + pitch * k + 0.5 * pitch;  // the gap's centre (ChamberBoundary::gap_centre)
    const double alpha_a = unwrap_near(alpha[static_cast<std::size_t>(k)], middle);
    const double alpha_b = unwrap_near(alpha[static_cast<std::size_t>(k) + 1], middle);
    std::optional<ChamberBoundary> boundary;
    std::optional<PolarChamber> chamber;
    for (int i = 0; i < port_count; ++i) {
      double& area = areas[k * port_count + i];
      area = 0;
      if (!(alpha_b > alpha_a)) continue;  // an empty chamber
      const double open = unwrap_near(ports[i].open_rad, middle), span = ports[i].close_rad - ports[i].open_rad;
      bool cut = false;
      for (const double shift : {0.0, -two_pi}) {
        const double low = open + shift, high = low + span;
        if (low <= alpha_a && high >= alpha_b) {
          area += chamber_area[static_cast<std::size_t>(k)];
        } else if (high > alpha_a && low < alpha_b) {
          cut = true;
        }
      }
      if (!cut) continue;
      if (!chamber) {
        boundary.emplace(chamber_boundary(at, junction_polar_angle_rad_, k, shaft_angle_rad, contacts[k], contacts[k + 1]));
        chamber.emplace(at, *boundary, tangent, alpha_a, alpha_b);
      }
      area = chamber->overlap(ports[i].open_rad, span, tracks ? tracks + 2 * i : nullptr, ports[i].open_direction,
                              ports[i].close_direction);
    }
  }
}

}  // namespace gerotor
