// Revolution table, extremes (refined by root finding on the contact-point rate formula), displacement
// and ideal-porting flow ripple.
#include "gerotor/geometric_analysis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>

#include "gerotor/angle_walk.hpp"
#include "gerotor/validation.hpp"

namespace gerotor {
namespace {
constexpr double pi = std::numbers::pi;

/// ∫_a^b f by composite 10-point Gauss–Legendre over `panels` panels.
double integrate(const std::function<double(double)>& f, double a, double b, int panels) {
  static constexpr std::array<double, 5> nodes = {0.1488743389816312, 0.4333953941292472, 0.6794095682990244,
                                                  0.8650633666889845, 0.9739065285171717};
  static constexpr std::array<double, 5> weights = {0.2955242247147529, 0.2692667193099963, 0.2190863625159820,
                                                    0.1494513491505806, 0.0666713443086881};
  const double h = (b - a) / panels;
  double sum = 0;
  for (int p = 0; p < panels; ++p) {
    const double mid = a + (p + 0.5) * h;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      sum += weights[i] * (f(mid - 0.5 * h * nodes[i]) + f(mid + 0.5 * h * nodes[i]));
    }
  }
  return 0.5 * h * sum;
}

/// Angle in [0, 2π); values within 1e-9 rad below 2π become 0 so that 0° never prints as 360°.
double wrap_two_pi(double angle) {
  double wrapped = std::fmod(angle, 2 * pi);
  if (wrapped < 0) wrapped += 2 * pi;
  if (wrapped > 2 * pi - 1e-9) wrapped = 0;
  return wrapped;
}

/// Argument of the maximum of a unimodal f on [a, b] by golden-section search.
double golden_max(const std::function<double(double)>& f, double a, double b) {
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - ratio * (b - a), x2 = a + ratio * (b - a);
  double f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < 100 && b - a > 1e-13; ++i) {
    if (f1 < f2) {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + ratio * (b - a);
      f2 = f(x2);
    } else {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - ratio * (b - a);
      f1 = f(x1);
    }
  }
  return 0.5 * (a + b);
}

/// Root of f on [a, b] with f(a)·f(b) < 0 by the Illinois method (modified regula falsi), to rounding.
template <typename F>
double illinois(F&& f, double a, double fa, double b, double fb) {
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double x = (a * fb - b * fa) / (fb - fa);
    const double fx = f(x);
    if (fx == 0 || std::abs(b - a) <= 4e-16 * std::max(1.0, std::abs(x))) return x;
    if ((fx > 0) != (fb > 0)) {
      a = b, fa = fb;
    } else {
      fa *= 0.5;
    }
    b = x, fb = fx;
  }
  return b;
}

/// Argument of the maximum of f on [a, b] by Brent's method (parabolic steps, golden-section ones
/// when they do not make progress), to 1e-12 of the bracket's scale.
template <typename F>
double brent_max(F&& f, double a, double b) {
  const double golden = 0.5 * (3 - std::sqrt(5.0));
  double x = a + golden * (b - a), w = x, v = x;
  double fx = -f(x), fw = fx, fv = fx;
  double d = 0, e = 0;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double m = 0.5 * (a + b), tol = 1e-12 * (1 + std::abs(x)), tol2 = 2 * tol;
    if (std::abs(x - m) <= tol2 - 0.5 * (b - a)) break;
    bool parabolic = false;
    if (std::abs(e) > tol) {
      double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw), p = (x - v) * q - (x - w) * r;
      q = 2 * (q - r);
      if (q > 0) p = -p;
      q = std::abs(q);
      if (std::abs(p) < std::abs(0.5 * q * e) && p > q * (a - x) && p < q * (b - x)) {
        e = d;
        d = p / q;
        const double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = x < m ? tol : -tol;
        parabolic = true;
      }
    }
    if (!parabolic) {
      e = (x < m ? b : a) - x;
      d = golden * e;
    }
    const double u = std::abs(d) >= tol ? x + d : x + (d > 0 ? tol : -tol);
    const double fu = -f(u);
    if (fu <= fx) {
      (u < x ? b : a) = x;
      v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw, w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  return x;
}

/// Refines a sampled extreme of chamber k near φ0: the rate dA_k/dφ changes sign there.
ChamberExtreme refine_extreme(const RotorPair& rotors, int chamber, double phi0, double step, bool is_minimum) {
  auto rate = [&](double phi) { return rotors.chamber_area_rate(chamber, phi); };
  double a = phi0 - step, b = phi0 + step;
  double phi = phi0;
  const double ra = rate(a), rb = rate(b);
  const bool bracketed = is_minimum ? (ra <= 0 && rb >= 0) : (ra >= 0 && rb <= 0);
  if (bracketed) {  // the rate's root by the Illinois method (superlinear; bisection took ~50 halvings)
    phi = ra == 0 ? a : (rb == 0 ? b : illinois(rate, a, ra, b, rb));
  } else {
    const double sign = is_minimum ? -1.0 : 1.0;
    phi = golden_max([&](double x) { return sign * rotors.chamber_area(chamber, x); }, a, b);
  }
  ChamberExtreme extreme;
  extreme.chamber = chamber;
  extreme.shaft_angle_rad = wrap_two_pi(phi);
  extreme.volume_m3 = rotors.geometry().width_m * rotors.chamber_area(chamber, phi);
  extreme.gap_centre_angle_rad = wrap_two_pi(rotors.outer_angle_rad(phi) + 2 * pi * (chamber + 0.5) / rotors.tooth_count());
  return extreme;
}

}  // namespace

double closed_form_displacement_m3(const RotorGeometry& g) {
  // D = H·[4·R2·r2·sin(π/Z) − S·∫_{−π/Z}^{π/Z} (sqrt(R2²+r2²+2R2r2·cos u) − sqrt(R2²+r2²−2R2r2·cos u)) du]
  // (docs/geometry.md §Displacement): neither G nor the outer rotor's kind enters.
  const double Z = g.tooth_count;
  const double R2 = g.lobe_centre_radius_m;
  const double r2 = g.outer_pitch_radius_m();
  const double S = g.lobe_radius_m;
  auto integrand = [&](double u) {
    return std::sqrt(R2 * R2 + r2 * r2 + 2 * R2 * r2 * std::cos(u)) -
           std::sqrt(R2 * R2 + r2 * r2 - 2 * R2 * r2 * std::cos(u));
  };
  const double integral = 2 * integrate(integrand, 0, pi / Z, 8);  // the integrand is even: the same 16 panels' nodes
  return g.width_m * (4 * R2 * r2 * std::sin(pi / Z) - S * integral);
}

double ideal_theoretical_flow_m3_s(const RotorPair& rotors, double speed_rad_s, double shaft_angle_rad) {
  // Eq. 3 with ideal ports: Σ_k max(0, −dA_k/dφ) with dA_k/dφ = (|Q_{k+1} − I|² − |Q_k − I|²)/(2Z):
  // Z profile points, each shared by two chambers (inner frame).
  const int Z = rotors.tooth_count();
  const Vec2 pitch = rotate(rotors.pitch_point(), -shaft_angle_rad);
  std::array<Vec2, max_tooth_count> contacts{};
  rotors.contact_points_inner_frame(shaft_angle_rad, contacts.data());
  const double first = norm_squared(contacts[0] - pitch);
  double previous = first, shrinking = 0;
  for (int k = 1; k <= Z; ++k) {
    const double current = k < Z ? norm_squared(contacts[static_cast<std::size_t>(k)] - pitch) : first;
    shrinking += std::max(0.0, (previous - current) / (2.0 * Z));
    previous = current;
  }
  return speed_rad_s * rotors.geometry().width_m * shrinking;
}

GeometricAnalysis analyze_geometry(const RotorPair& rotors, const OperatingPoint& operating) {
  const RotorGeometry& g = rotors.geometry();
  const int Z = rotors.tooth_count();
  GeometricAnalysis analysis;

  GeometricFigures& fig = analysis.figures;
  fig.inner_tip_radius_m = rotors.inner().tip_radius_m();
  fig.inner_root_radius_m = rotors.inner().root_radius_m();
  fig.outer_lobe_tip_radius_m = g.lobe_centre_radius_m - g.lobe_radius_m;
  fig.outer_root_radius_m = rotors.outer().root_radius_m();
  fig.inner_pitch_radius_m = g.inner_pitch_radius_m();
  fig.outer_pitch_radius_m = g.outer_pitch_radius_m();
  fig.min_curvature_radius_m = minimum_convex_curvature_radius_m(g);
  fig.inner_profile_area_m2 = rotors.inner().enclosed_area_m2();
  fig.outer_profile_area_m2 = rotors.outer().enclosed_area_m2();
  fig.chamber_area_sum_m2 = rotors.chamber_area_sum_m2();

  // Revolution table: exact areas at every step; ideal flow from the rate formula.
  RevolutionTable& table = analysis.revolution;
  table.chamber_count = Z;
  const double step = rotors.resolution().angular_step_rad;
  const auto count = static_cast<std::size_t>(std::llround(2 * pi / step));
  table.shaft_angle_rad.resize(count);
  table.chamber_volume_m3.resize(count * static_cast<std::size_t>(Z));
  table.ideal_flow_m3_s.resize(count);
  table.chamber_area_rate_m2_per_rad.resize(count * static_cast<std::size_t>(Z));
  table.contact_point_inner_frame_m.resize(count * static_cast<std::size_t>(Z));
  // Chamber k at φ_j is chamber 0 at phase j + k·s steps, s = N/(Z−1) a whole number
  // (revolution_step_rad): chamber 0's areas and rates over its cycle of s·Z steps serve every cell.
  const auto z = static_cast<std::size_t>(Z);
  const std::size_t shift = count / (z - 1), cycle = shift * z;
  const ContactGrid& grid = rotors.contact_grid();  // one sample per inner-tooth phase
  std::vector<double> cycle_area(cycle), cycle_rate(cycle);
  std::vector<Vec2> cycle_contact(cycle);  // chamber 0's first contact, inner frame
  AngleWalk turn_back(0, -step);  // e^{−iφ_m}
  // Chamber 0 at phase m has its contacts at grid indices −m and N − m (θ_0 and θ_1).
  ContactGrid::Descent first_contacts(grid, rotors.inner(), grid.index(0, 0)), second_contacts(grid, rotors.inner(), grid.index(1, 0));
  for (std::size_t m = 0; m < cycle; ++m) {
    const Vec2 back = turn_back.next();
    const InnerProfile::ContactSample a = first_contacts.next(), b = second_contacts.next();
    cycle_contact[m] = a.point;
    cycle_area[m] = rotors.chamber_area_between(back, a, b);
    // Rate formula (docs/geometry.md §Rate formula): dA/dφ = (|Q_1 − I|² − |Q_0 − I|²)/(2Z), inner frame.
    const Vec2 pitch = -g.inner_pitch_radius_m() * back;
    cycle_rate[m] = (norm_squared(b.point - pitch) - norm_squared(a.point - pitch)) / (2.0 * Z);
  }
  // The contact on lobe k at φ_j is at θ = (2πk − φ_j)/Z, chamber 0's first contact at phase
  // m = j + k·s (θ = −φ_m/Z) plus 2πk/(Z−1): that point turned by 2πk/(Z−1) about the inner centre
  // (j + k·s < 2·cycle: at most one wrap).
  std::vector<Vec2> tooth_turn(z);
  for (std::size_t k = 0; k < z; ++k) tooth_turn[k] = polar(1, 2 * pi * static_cast<double>(k) / static_cast<double>(z - 1));
  for (std::size_t j = 0; j < count; ++j) {
    table.shaft_angle_rad[j] = 2 * pi * static_cast<double>(j) / static_cast<double>(count);
    double shrinking = 0;
    for (std::size_t k = 0; k < z; ++k) {
      const std::size_t index = j * z + k, unwrapped = j + k * shift;
      const bool wrapped = unwrapped >= cycle;  // a cycle later: one tooth further round (θ − 2π/(Z−1))
      const std::size_t m = wrapped ? unwrapped - cycle : unwrapped;
      const Vec2 turn = tooth_turn[wrapped ? k - 1 : k];
      table.contact_point_inner_frame_m[index] = rotate(cycle_contact[m], turn.x, turn.y);
      table.chamber_volume_m3[index] = g.width_m * cycle_area[m];
      table.chamber_area_rate_m2_per_rad[index] = cycle_rate[m];
      shrinking += std::max(0.0, -cycle_rate[m]);
    }
    // Eq. 3 with ideal ports: every shrinking chamber delivers (docs/flow-models.md §Theoretical flow).
    table.ideal_flow_m3_s[j] = operating.speed_rad_s * g.width_m * shrinking;
  }

  // Extremes recur by symmetry (every chamber, every 360°/(Z−1)): the extreme over chamber 0's cycle,
  // then the first cell (smallest shaft angle in [0, 2π), then lowest chamber) whose phase is within
  // rounding (1e-12 of the largest volume) of it.
  const auto [least, most] = std::minmax_element(cycle_area.begin(), cycle_area.end());
  const double tie = 1e-12 * std::abs(*most);
  auto first_cell = [&](auto&& near_extreme) {
    for (std::size_t j = 0; j < count; ++j) {
      for (std::size_t k = 0; k < z; ++k) {
        const std::size_t unwrapped = j + k * shift, m = unwrapped >= cycle ? unwrapped - cycle : unwrapped;
        if (near_extreme(cycle_area[m])) return j * z + k;
      }
    }
    return std::size_t{0};
  };
  const std::size_t min_index = first_cell([&, low = *least](double area) { return area <= low + tie; });
  const std::size_t max_index = first_cell([&, high = *most](double area) { return area >= high - tie; });

  GeometricSummary& sum = analysis.summary;
  sum.minimum = refine_extreme(rotors, static_cast<int>(min_index % z), table.shaft_angle_rad[min_index / z], step, true);
  sum.maximum = refine_extreme(rotors, static_cast<int>(max_index % z), table.shaft_angle_rad[max_index / z], step, false);
  // Z chambers, each (Z−1)/Z of a cycle per shaft turn (docs/geometry.md §Displacement).
  sum.displacement_m3_per_rev = (Z - 1) * (sum.maximum.volume_m3 - sum.minimum.volume_m3);
  sum.displacement_closed_form_m3_per_rev = closed_form_displacement_m3(g);
  sum.mean_theoretical_flow_m3_s = sum.displacement_m3_per_rev * operating.speed_rad_s / (2 * pi);
  sum.flow_period_rad = 2 * pi / (Z - 1);

  // Ripple: refine the sampled flow extremes. The maximum is smooth: Brent's parabolic steps. The
  // minimum sits at a kink, where a chamber's rate crosses zero and it stops (or starts) delivering:
  // that chamber's rate root (the rate formula, Illinois) near the sampled minimum, else golden search.
  const auto [low, high] = std::minmax_element(table.ideal_flow_m3_s.begin(), table.ideal_flow_m3_s.end());
  auto flow = [&](double phi) { return ideal_theoretical_flow_m3_s(rotors, operating.speed_rad_s, phi); };
  const double phi_high = table.shaft_angle_rad[static_cast<std::size_t>(high - table.ideal_flow_m3_s.begin())];
  const auto j_low = static_cast<std::size_t>(low - table.ideal_flow_m3_s.begin());
  const double phi_low = table.shaft_angle_rad[j_low];
  sum.ideal_flow_max_m3_s = std::max(*high, flow(brent_max(flow, phi_high - step, phi_high + step)));
  double kink_flow = *low;
  bool at_kink = false;
  // Every chamber's rate a step either side of the sampled minimum, from the two sets of contacts.
  std::array<double, max_tooth_count> rate_before{}, rate_after{};
  for (const auto& [phi, rates] : {std::pair{phi_low - step, &rate_before}, std::pair{phi_low + step, &rate_after}}) {
    std::array<Vec2, max_tooth_count + 1> q{};
    rotors.contact_points_inner_frame(phi, q.data());
    q[static_cast<std::size_t>(Z)] = q[0];
    const Vec2 pitch = rotate(rotors.pitch_point(), -phi);
    for (std::size_t k = 0; k < static_cast<std::size_t>(Z); ++k) {
      (*rates)[k] = (norm_squared(q[k + 1] - pitch) - norm_squared(q[k] - pitch)) / (2.0 * Z);  // rate formula
    }
  }
  for (int k = 0; k < Z; ++k) {  // every chamber whose rate changes sign near the sampled minimum
    auto rate = [&](double phi) { return rotors.chamber_area_rate(k, phi); };
    const double r0 = rate_before[static_cast<std::size_t>(k)], r1 = rate_after[static_cast<std::size_t>(k)];
    if ((r0 < 0) == (r1 < 0) || r0 == 0 || r1 == 0) continue;
    const double phi = illinois(rate, phi_low - step, r0, phi_low + step, r1);
    kink_flow = std::min(kink_flow, flow(phi));
    at_kink = true;
  }
  if (!at_kink) kink_flow = std::min(kink_flow, flow(golden_max([&](double x) { return -flow(x); }, phi_low - step, phi_low + step)));
  sum.ideal_flow_min_m3_s = kink_flow;
  sum.flow_irregularity = (sum.ideal_flow_max_m3_s - sum.ideal_flow_min_m3_s) / sum.mean_theoretical_flow_m3_s;
  return analysis;
}

Result<GeometricAnalysis> analyze_geometry(const Design& design) {
  auto rotors = RotorPair::build(design);
  if (!rotors) return rotors.diagnostics();
  return analyze_geometry(*rotors, design.operating);
}

}  // namespace gerotor
