// Flow with ideal and real ports, leakage models and volumetric efficiency.
#include "gerotor/flow.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gerotor {
namespace {

constexpr double pi = std::numbers::pi;

/// Mean polar radius of a closed polyline about `centre`, weighted by polar angle (∮ r dβ / 2π). The
/// polyline repeats `periods` times round the centre (turned), each period the same number of points:
/// one period's edges give the mean. `polygon` may hold just one period and the next period's first
/// point (periods = 0: its edges in order, no closing edge).
double mean_polar_radius(const std::vector<Vec2>& polygon, Vec2 centre, std::size_t periods) {
  const std::size_t edges = periods == 0 ? polygon.size() - 1
                                         : (polygon.size() % periods == 0 ? polygon.size() / periods : polygon.size());
  double weighted = 0, turned = 0;
  for (std::size_t i = 0; i < edges; ++i) {
    const Vec2 a = polygon[i] - centre, b = polygon[(i + 1) % polygon.size()] - centre;
    const double d_beta = std::atan2(cross(a, b), dot(a, b));
    weighted += 0.5 * (norm(a) + norm(b)) * d_beta;
    turned += d_beta;
  }
  return turned != 0 ? weighted / turned : 0.0;
}

/// The first period of OuterProfile::polyline (lobe 0's arc, the root piece of gap 0) and the first
/// point of the next: the same points, without the other Z−1 periods.
std::vector<Vec2> outer_period_points(const OuterProfile& outer, int samples_per_arc) {
  const double t_j = outer.junction_angle_rad();
  const std::vector<Vec2>& root = outer.root_piece();
  std::vector<Vec2> points;
  points.reserve(static_cast<std::size_t>(samples_per_arc) + root.size());
  for (int i = 0; i < samples_per_arc; ++i) points.push_back(outer.lobe_point(0, (2 * pi - t_j) + (2 * t_j - 2 * pi) * i / samples_per_arc));
  for (std::size_t i = 0; i + 1 < root.size(); ++i) points.push_back(root[i]);
  points.push_back(outer.lobe_point(1, 2 * pi - t_j));
  return points;
}

double irregularity(const std::vector<double>& values) {
  if (values.empty()) return 0;
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  double mean = 0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  return mean != 0 ? (*high - *low) / mean : 0.0;
}

}  // namespace

double vena_contracta_flow_m3_s(double width_m, double gap_m, double contraction_coefficient, double pressure_drop_Pa,
                                double density_kg_m3) {
  // Eq. 4: Q_vc = A_vc·sqrt(2ΔP/ρ), A_vc = H·(jp − H_p) = H·Cc·jp; the paper leaves H_p open, here
  // jp − H_p = Cc·jp (docs/flow-models.md §Leakage: the paper's model).
  return width_m * contraction_coefficient * gap_m * std::sqrt(2 * std::max(0.0, pressure_drop_Pa) / density_kg_m3);
}

TipGapLaw::TipGapLaw(double h0, double radius, double mu, double rho, double K, double c)
    : viscous(h0 > 0 ? 12 * mu * (3 * pi / 8) * std::sqrt(2 * radius) * std::pow(h0, -2.5) : 0.0),
      inertial(h0 > 0 ? K * rho / (2 * h0 * h0) : 0.0),
      reynolds_per_flow(h0 > 0 ? rho / mu * std::sqrt(h0 / (2 * radius)) : 0.0),
      transition_reynolds(c) {}

TipGapLaw::Flow TipGapLaw::flow(double dp, double guess) const {
  if (!(viscous > 0) || !(dp > 0)) return {0.0, viscous > 0 ? 1.0 / viscous : 0.0};
  // Δp_visc = a·q, Δp_in = b·q²·w with the weight w = Re*/(Re* + c), Re* = β·q.
  const double a = viscous, b = inertial, beta = reynolds_per_flow, c = transition_reynolds;
  auto residual = [&](double q) {
    const double weight = c > 0 ? beta * q / (beta * q + c) : 1.0;
    return a * q + b * q * q * weight - dp;
  };
  auto slope = [&](double q) {
    if (c <= 0) return a + 2 * b * q;
    const double d = beta * q + c;
    return a + b * beta * q * q * (2 * beta * q + 3 * c) / (d * d);
  };
  // residual is increasing on [0, Δp/a] from −Δp to ≥ 0: safeguarded Newton.
  double low = 0, high = dp / a;
  double q = guess > 0 && guess < high ? guess : std::min(high, b > 0 ? std::sqrt(dp / b) : high);
  for (int i = 0; i < 100; ++i) {
    const double r = residual(q);
    if (r > 0) high = q; else low = q;
    double next = q - r / slope(q);
    if (!(next > low && next < high)) next = 0.5 * (low + high);
    if (std::abs(next - q) <= 1e-15 * q) return {next, 1.0 / slope(next)};
    q = next;
  }
  return {q, 1.0 / slope(q)};
}

double tip_gap_flow_per_width_m2_s(double h0, double radius, double dp, double mu, double rho, double K, double c) {
  return TipGapLaw(h0, radius, mu, rho, K, c).flow(dp).flow_per_width_m2_s;
}

double poiseuille_film_flow_m3_s(double film_width_m, double gap_m, double pressure_drop_Pa, double viscosity_Pa_s,
                                 double length_m) {
  // Eq. 6 (land "sup") and Eq. 7 (land "inf"): b·jc³·ΔP/(12·μ·l), plane Poiseuille flow.
  return film_width_m * gap_m * gap_m * gap_m * pressure_drop_Pa / (12 * viscosity_Pa_s * length_m);
}

Result<FlowGeometry> build_flow_geometry(const RotorPair& rotors, const PortSettings& settings,
                                         const RevolutionTable& revolution) {
  auto ports = build_ports(rotors, settings);
  if (!ports) return ports.diagnostics();
  auto table = port_table(rotors, *ports);
  if (!table) return table.diagnostics();
  FlowGeometry flow;
  const int Z = rotors.tooth_count();
  const RotorGeometry& g = rotors.geometry();
  flow.chamber_count = Z;
  flow.width_m = g.width_m;
  flow.ports = std::move(ports).value();
  flow.port_table = std::move(table).value();
  const PortTable& t = flow.port_table;
  flow.shaft_angle_rad = t.shaft_angle_rad;
  const double S = g.lobe_radius_m;
  const double radius_cap = 100 * g.lobe_centre_radius_m;  // conformal contact: a long, flat gap
  if (revolution.angle_count() != t.angle_count() || revolution.chamber_count != Z) {
    return Result<FlowGeometry>::failure(rule::internal_error, "revolution table and port table differ in size");
  }
  const std::size_t shift = t.angle_count() / static_cast<std::size_t>(Z - 1), cycle = shift * static_cast<std::size_t>(Z);
  std::vector<double> radius_by_phase(cycle, -1.0);  // a leak path's equivalent radius, by chamber-0 phase
  flow.outlet_area_rate_real_ports.reserve(t.angle_count());
  flow.outlet_area_rate_ideal_ports.reserve(t.angle_count());
  flow.leak_path_begin.reserve(t.angle_count() + 1);
  flow.leak_path_equivalent_radius_m.reserve(2 * t.angle_count());
  double trapped_area_sum = 0;  // Σ |dA/dφ| over sealed cells
  for (std::size_t j = 0; j < t.angle_count(); ++j) {
    const double phi = t.shaft_angle_rad[j];
    const double* rates = &revolution.chamber_area_rate_m2_per_rad[j * static_cast<std::size_t>(Z)];
    // Eq. 3: −dA/dφ over the chambers open to the outlet (real ports: a chamber still growing there
    // counts negatively) and over every shrinking chamber (ideal ports); × ω·H in evaluate_volumetric.
    double real = 0, ideal = 0;
    for (int k = 0; k < Z; ++k) {
      const double shrinking = -rates[k];
      ideal += std::max(0.0, shrinking);
      if (t.connection[t.index(j, k)] == PortSide::outlet) real += shrinking;
      if (t.connection[t.index(j, k)] == PortSide::none) trapped_area_sum += std::abs(shrinking);
    }
    flow.outlet_area_rate_real_ports.push_back(real);
    flow.outlet_area_rate_ideal_ports.push_back(ideal);
    // Contact k separates chamber k−1 (behind) from chamber k: a leak path where their sides differ.
    flow.leak_path_begin.push_back(flow.leak_path_equivalent_radius_m.size());
    for (int k = 0; k < Z; ++k) {
      const PortSide behind = t.pressure_side[t.index(j, k == 0 ? Z - 1 : k - 1)], ahead = t.pressure_side[t.index(j, k)];
      if (behind == ahead) continue;
      // Contact k at φ_j is chamber 0's first contact at phase j + k·shift, turned by whole teeth:
      // its curvature once per phase.
      const std::size_t unwrapped = j + static_cast<std::size_t>(k) * shift, m = unwrapped >= cycle ? unwrapped - cycle : unwrapped;
      if (radius_by_phase[m] < 0) {
        const double inverse = 1.0 / S + rotors.inner().curvature(rotors.contact_parameter_rad(k, phi));
        radius_by_phase[m] = inverse > 1.0 / radius_cap ? 1.0 / inverse : radius_cap;
      }
      flow.leak_path_equivalent_radius_m.push_back(radius_by_phase[m]);
    }
  }
  flow.leak_path_begin.push_back(flow.leak_path_equivalent_radius_m.size());
  flow.trapped_volume_per_rev_m3 = trapped_area_sum * (2 * pi / static_cast<double>(t.angle_count())) * g.width_m;
  // Distinct radii (relative tolerance 1e-9) and each path's index among them.
  std::vector<double> all;
  for (double r : radius_by_phase) {
    if (r >= 0) all.push_back(r);
  }
  std::sort(all.begin(), all.end());
  for (double r : all) {
    if (flow.distinct_leak_radius_m.empty() || r > flow.distinct_leak_radius_m.back() * (1 + 1e-9)) {
      flow.distinct_leak_radius_m.push_back(r);
    }
  }
  flow.leak_path_radius_index.reserve(flow.leak_path_equivalent_radius_m.size());
  for (double r : flow.leak_path_equivalent_radius_m) {
    auto it = std::upper_bound(flow.distinct_leak_radius_m.begin(), flow.distinct_leak_radius_m.end(), r * (1 + 1e-9));
    flow.leak_path_radius_index.push_back(static_cast<std::size_t>(it - flow.distinct_leak_radius_m.begin()) - 1);
  }
  // Z−1 inner teeth, Z outer lobes; the inner grid samples each tooth alike.
  flow.inner_profile_mean_radius_m = mean_polar_radius(rotors.inner_grid_points(), {0, 0}, static_cast<std::size_t>(Z - 1));
  flow.outer_profile_mean_radius_m = mean_polar_radius(outer_period_points(rotors.outer(), rotors.resolution().profile_samples_per_tooth),
                                                       {0, 0}, 0);
  return flow;
}

VolumetricResult evaluate_volumetric(const FlowGeometry& flow, const RotorGeometry& g, const OperatingPoint& op,
                                     const LeakageSettings& leakage, bool per_angle) {
  VolumetricResult result;
  result.headline = leakage.model;
  const double omega = op.speed_rad_s;
  const double dp = op.outlet_pressure_Pa - op.inlet_pressure_Pa;
  const double mu = op.viscosity_Pa_s, rho = op.density_kg_m3;
  const double jp = g.profile_clearance_m, jc = g.axial_clearance_m, H = g.width_m;
  const std::size_t n = flow.shaft_angle_rad.size();

  // Inter-face films (angle-independent). Paper: Eq. 5, Q_if = Q_1,sup + Q_1,inf + Q_2,sup + Q_2,inf,
  // two rotor sides (Q_1 = Q_2) × two lands: Eq. 6 at the land at the largest chamber ("sup"), Eq. 7 at
  // the smallest ("inf"); b from bore to OD.
  const PortGeometry& ports = flow.ports;
  const double l_largest = ports.land_length_at_largest_m, l_smallest = ports.land_length_at_smallest_m;
  result.paper.inter_face_m3_s = 2 * (poiseuille_film_flow_m3_s(ports.film_width_at_largest_m, jc, dp, mu, l_largest) +
                                      poiseuille_film_flow_m3_s(ports.film_width_at_smallest_m, jc, dp, mu, l_smallest));
  // Refined: the films lie over the rotor faces only — inner face from the bore to the inner profile,
  // outer face from the outer profile to the outside diameter (mean radii over a turn).
  const double r_bore = 0.5 * g.bore_diameter_m, r_outside = 0.5 * g.outer_diameter_m;
  const double r_inner = flow.inner_profile_mean_radius_m, r_outer = flow.outer_profile_mean_radius_m;
  const double face_width = std::max(0.0, r_inner - r_bore) + std::max(0.0, r_outside - r_outer);
  result.refined.inter_face_m3_s = 2 * (poiseuille_film_flow_m3_s(face_width, jc, dp, mu, l_largest) +
                                        poiseuille_film_flow_m3_s(face_width, jc, dp, mu, l_smallest));
  // Couette: each face drags jc/2·∫U dr across a land; U = ω·r about the rotor's own centre.
  const double omega_ext = omega * (g.tooth_count - 1) / g.tooth_count;
  const double dragged = 2 * 0.5 * jc *
                         (0.5 * omega * (r_inner * r_inner - r_bore * r_bore) +
                          0.5 * omega_ext * (r_outside * r_outside - r_outer * r_outer));
  result.refined.couette_at_largest_m3_s = -dragged;  // faces move from the inlet side into the outlet
  result.refined.couette_at_smallest_m3_s = +dragged;  // and out of it across the other land

  // Inter-profile: one vena contracta (paper, Eq. 4) or one tip-gap flow (refined) per leak path; with
  // the usual two paths this is the paper's Q_ip = 2·Q_vc (printed there as "Q_if = 2·Q_vc").
  const double vena_contracta = vena_contracta_flow_m3_s(H, jp, leakage.contraction_coefficient, dp, rho);
  std::vector<double> refined_by_radius;
  refined_by_radius.reserve(flow.distinct_leak_radius_m.size());
  for (double radius : flow.distinct_leak_radius_m) {
    refined_by_radius.push_back(H * tip_gap_flow_per_width_m2_s(jp, radius, dp, mu, rho, leakage.tip_inertial_loss,
                                                                 leakage.tip_transition_reynolds));
  }
  double paper_ip = 0, refined_ip = 0, paths = 0, radius_sum = 0, real_ports = 0, ideal_ports = 0;
  std::vector<double> ideal;
  if (per_angle) {
    result.theoretical_flow_real_ports_m3_s_per_angle.resize(n);
    result.real_flow_m3_s_per_angle.resize(n);
    ideal.resize(n);
  }
  for (std::size_t j = 0; j < n; ++j) {
    double refined_here = 0;
    for (std::size_t path = flow.leak_path_begin[j]; path < flow.leak_path_begin[j + 1]; ++path) {
      const std::size_t index = flow.leak_path_radius_index[path];
      refined_here += refined_by_radius[index];
      radius_sum += flow.distinct_leak_radius_m[index];
    }
    const double paths_here = static_cast<double>(flow.leak_path_count(j));
    const double paper_here = paths_here * vena_contracta;
    paths += paths_here;
    paper_ip += paper_here;
    refined_ip += refined_here;
    const double theoretical = omega * H * flow.outlet_area_rate_real_ports[j];
    real_ports += theoretical;
    ideal_ports += omega * H * flow.outlet_area_rate_ideal_ports[j];
    if (per_angle) {
      result.theoretical_flow_real_ports_m3_s_per_angle[j] = theoretical;
      ideal[j] = omega * H * flow.outlet_area_rate_ideal_ports[j];
      const double leak_here = leakage.model == LeakageModel::paper ? paper_here + result.paper.inter_face_m3_s
                                                                     : refined_here + result.refined.inter_face_m3_s;
      result.real_flow_m3_s_per_angle[j] = theoretical - leak_here;
    }
  }
  const double count = n > 0 ? static_cast<double>(n) : 1.0;
  result.paper.inter_profile_m3_s = paper_ip / count;
  result.refined.inter_profile_m3_s = refined_ip / count;
  result.mean_leak_paths = paths / count;
  result.mean_equivalent_radius_m = paths > 0 ? radius_sum / paths : 0.0;
  result.theoretical_flow_real_ports_m3_s = real_ports / count;
  result.theoretical_flow_ideal_ports_m3_s = ideal_ports / count;
  if (per_angle) {
    result.irregularity_real_ports = irregularity(result.theoretical_flow_real_ports_m3_s_per_angle);
    result.irregularity_ideal_ports = irregularity(ideal);
  }
  const double q_th = result.theoretical_flow_real_ports_m3_s;
  // Q_r = Q_th − Q_ip − Q_if and η_vol = Q_r/Q_th (the paper's wording inverts the ratio;
  // docs/flow-models.md).
  for (LeakageBreakdown* b : {&result.paper, &result.refined}) {
    b->real_flow_m3_s = q_th - b->inter_profile_m3_s - b->inter_face_m3_s;
    // Q_r itself may be negative (leakage above delivery, reported with a warning); η_vol stays in [0, 1].
    b->volumetric_efficiency = q_th > 0 ? std::clamp(b->real_flow_m3_s / q_th, 0.0, 1.0) : 0.0;
    b->inter_profile_share = q_th > 0 ? b->inter_profile_m3_s / q_th : 0.0;
    b->inter_face_share = q_th > 0 ? b->inter_face_m3_s / q_th : 0.0;
  }
  return result;
}

}  // namespace gerotor
