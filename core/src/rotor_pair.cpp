// Placement of the rotors, contact points and exact chamber areas at any shaft angle.
//
// Chamber k's area, by Green's theorem in the inner-rotor frame, is the outer boundary's ½∮q×dq from
// Q_k to Q_{k+1} (lobe k's arc, the root piece, lobe k+1's arc; exact arcs, a constant for the root
// piece, moved from the outer to the inner frame by ½ c × (Q_{k+1} − Q_k)) minus the inner profile's
// F(θ_{k+1}) − F(θ_k) (closed form). No polygon is involved: the polygons are an independent check.
#include "gerotor/rotor_pair.hpp"

#include <cmath>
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
  auto outer = OuterProfile::build(design.geometry, inner, design.resolution);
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

RotorPair::RotorPair(const Design& design, InnerProfile inner, OuterProfile outer)
    : geometry_(design.geometry), resolution_(design.resolution), inner_(std::move(inner)), outer_(std::move(outer)) {}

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
  const double cos_phi = std::cos(shaft_angle_rad), sin_phi = std::sin(shaft_angle_rad);
  const Vec2 c = rotate(outer_centre(), cos_phi, -sin_phi);    // outer centre in the inner frame
  const Vec2 pitch = rotate(pitch_point(), cos_phi, -sin_phi);  // pitch point in the inner frame
  const InnerProfile::ContactSample first = inner_.contact_sample(contact_parameter_rad(0, shaft_angle_rad));
  InnerProfile::ContactSample start = first;
  double start_distance_squared = norm_squared(first.point - pitch);
  for (int k = 0; k < Z; ++k) {
    InnerProfile::ContactSample end = first;
    if (k + 1 < Z) {
      end = inner_.contact_sample(contact_parameter_rad(k + 1, shaft_angle_rad));
    } else {
      end.primitive += inner_.enclosed_area_m2();  // θ_Z = θ_0 + 2π
    }
    const double end_distance_squared = norm_squared(end.point - pitch);
    areas[static_cast<std::size_t>(k)] = chamber_area_from(c, start, end);
    // SPEC §5: dA_k/dφ = (|Q_{k+1} − I|² − |Q_k − I|²)/(2Z).
    rates[static_cast<std::size_t>(k)] = (end_distance_squared - start_distance_squared) / (2.0 * Z);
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
  // SPEC §5: dA_k/dφ = (|Q_{k+1} − I|² − |Q_k − I|²)/(2Z), frame-independent; here in the inner frame.
  const Vec2 pitch = rotate(pitch_point(), -shaft_angle_rad);
  const Vec2 q0 = inner_.point(contact_parameter_rad(chamber, shaft_angle_rad));
  const Vec2 q1 = inner_.point(contact_parameter_rad(chamber + 1, shaft_angle_rad));
  return (norm_squared(q1 - pitch) - norm_squared(q0 - pitch)) / (2.0 * tooth_count());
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
  const int Z = tooth_count();
  const int samples = resolution_.profile_samples_per_tooth;
  const double t_j = outer_.junction_angle_rad();
  std::vector<std::vector<Vec2>> polygons;
  polygons.reserve(static_cast<std::size_t>(Z));
  for (int k = 0; k < Z; ++k) {
    std::vector<Vec2> polygon;
    const double t_start = inner_.contact_sample(contact_parameter_rad(k, shaft_angle_rad)).lobe_angle;
    const double t_end = inner_.contact_sample(contact_parameter_rad(k + 1, shaft_angle_rad)).lobe_angle;
    // Outer boundary, counterclockwise: lobe k from the contact to its junction, the root piece of
    // gap k, lobe k+1 from its junction to the contact.
    const int n_start = arc_segments(t_start - t_j, samples);
    for (int i = 0; i < n_start; ++i) {
      polygon.push_back(outer_to_fixed(outer_.lobe_point(k, t_start + (t_j - t_start) * i / n_start), shaft_angle_rad));
    }
    const double gamma = 2 * pi * k / Z;
    for (const Vec2 q : outer_.root_piece()) polygon.push_back(outer_to_fixed(rotate(q, gamma), shaft_angle_rad));
    const int n_end = arc_segments(2 * pi - t_j - t_end, samples);
    for (int i = 1; i < n_end; ++i) {
      const double t = (2 * pi - t_j) + (t_end - (2 * pi - t_j)) * i / n_end;
      polygon.push_back(outer_to_fixed(outer_.lobe_point(k + 1, t), shaft_angle_rad));
    }
    // Inner boundary back from θ_{k+1} to θ_k (the profile's own sense is counterclockwise).
    const double theta_a = contact_parameter_rad(k, shaft_angle_rad);
    const double theta_b = contact_parameter_rad(k + 1, shaft_angle_rad);
    const int n_inner = std::max(4, samples * (Z - 1) / Z);
    const std::vector<double> parameters = inner_.sampling_parameters(theta_b, theta_a, n_inner);
    for (int i = 0; i < n_inner; ++i) {
      polygon.push_back(inner_to_fixed(inner_.point(parameters[static_cast<std::size_t>(i)]), shaft_angle_rad));
    }
    polygons.push_back(std::move(polygon));
  }
  return polygons;
}

std::vector<Vec2> RotorPair::inner_outline(double shaft_angle_rad) const {
  std::vector<Vec2> points = inner_.polyline(resolution_.profile_samples_per_tooth);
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
