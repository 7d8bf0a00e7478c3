// Pressure torques per chamber (projected areas, Eqs. 16–18), viscous torques (equivalent ring,
// Eqs. 9–14; exact face integrals), mechanical and hydromechanical efficiencies.
#include "gerotor/torque.hpp"

#include <cmath>
#include <numbers>

#include "gerotor/angle_walk.hpp"
#include "gerotor/polygon.hpp"

namespace gerotor {
namespace {

constexpr double pi = std::numbers::pi;

double safe_ratio(double numerator, double denominator) { return denominator > 0 ? numerator / denominator : 0.0; }

}  // namespace

double polar_moment_m4(const std::vector<Vec2>& polygon, Vec2 centre) {
  double sum = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 a = polygon[i] - centre, b = polygon[(i + 1) % polygon.size()] - centre;
    sum += cross(a, b) * (a.x * a.x + a.x * b.x + b.x * b.x + a.y * a.y + a.y * b.y + b.y * b.y);
  }
  return sum / 12.0;
}

double equivalent_ring_radius_from_inside_m(double r_fixed, double area) { return std::sqrt(r_fixed * r_fixed + area / (2 * pi)); }
double equivalent_ring_radius_from_outside_m(double r_fixed, double area) { return std::sqrt(r_fixed * r_fixed - area / (2 * pi)); }

ProjectedForce projected_pressure_force(Vec2 a, Vec2 b, Vec2 centre, double pressure, double width, double side) {
  // Eq. 17: F = P·A_yz·i + P·A_xz·j with the signed projections of the wetted wall; Eq. 18: applied
  // at the mid-points of the projections; Eq. 16: M = r × F.
  ProjectedForce f;
  f.area_yz_m2 = side * width * -(b.y - a.y);
  f.area_xz_m2 = side * width * (b.x - a.x);
  f.force_N = {pressure * f.area_yz_m2, pressure * f.area_xz_m2};
  f.arm_m = 0.5 * (a + b) - centre;
  f.torque_ccw_Nm = cross(f.arm_m, f.force_N);
  return f;
}

TorqueTable torque_table(const RotorPair& rotors, const PortGeometry& ports, const OperatingPoint& op, double phi) {
  TorqueTable table;
  table.shaft_angle_rad = phi;
  const int Z = rotors.tooth_count();
  const double H = rotors.geometry().width_m;
  const MeshState state = rotors.mesh_state(phi);
  const double threshold = connection_threshold_m2(rotors);  // as in port_table, with its exact overlaps
  const ExactPortOverlap exact(rotors);
  const std::array<PortRegion, 2> regions = port_regions(ports);
  auto open_to = [&](int k, double angle) {
    double areas[2];  // inlet, outlet
    exact.overlaps_m2(k, angle, regions.data(), areas, 2);
    if (areas[1] > threshold) return PortSide::outlet;
    if (areas[0] > threshold) return PortSide::inlet;
    return PortSide::none;
  };
  // Sealed chambers: the rule of the port table, pressure_side(), walking chamber k back in time (it
  // stays chamber k) one angular step at a time over a whole cycle.
  const double step = rotors.resolution().angular_step_rad;
  const auto steps = static_cast<std::size_t>(std::ceil(2 * pi * Z / (Z - 1) / step));
  for (int k = 0; k < Z; ++k) {
    ChamberTorque c;
    c.chamber = k;
    c.port = open_to(k, phi);
    const PortSide side = pressure_side(
        [&](std::size_t back) { return back == 0 ? c.port : open_to(k, phi - static_cast<double>(back) * step); }, steps);
    c.assumed_side = c.port == PortSide::none ? side : PortSide::none;
    c.pressure_Pa = side == PortSide::outlet ? op.outlet_pressure_Pa : op.inlet_pressure_Pa;
    const Vec2 a = state.contact_points[static_cast<std::size_t>(k)];
    const Vec2 b = state.contact_points[static_cast<std::size_t>((k + 1) % Z)];
    c.inner = projected_pressure_force(a, b, rotors.inner_centre(), c.pressure_Pa, H, +1.0);  // fluid on the right
    c.outer = projected_pressure_force(a, b, rotors.outer_centre(), c.pressure_Pa, H, -1.0);  // fluid on the left
    c.inner_torque_Nm = -c.inner.torque_ccw_Nm;  // opposing the counterclockwise rotation
    c.outer_torque_Nm = -c.outer.torque_ccw_Nm;
    table.inner_sum_Nm += c.inner_torque_Nm;
    table.outer_sum_Nm += c.outer_torque_Nm;
    table.inner_force_N = table.inner_force_N + c.inner.force_N;
    table.outer_force_N = table.outer_force_N + c.outer.force_N;
    table.chambers.push_back(c);
  }
  table.shaft_pressure_torque_Nm = table.inner_sum_Nm + (Z - 1.0) / Z * table.outer_sum_Nm;
  return table;
}

FaceGeometry build_face_geometry(const RotorPair& rotors, const FlowGeometry& flow, const RevolutionTable& revolution) {
  const RotorGeometry& g = rotors.geometry();
  FaceGeometry faces;
  const double r_bore = 0.5 * g.bore_diameter_m;
  faces.outside_radius_m = 0.5 * g.outer_diameter_m;
  const double R_o = faces.outside_radius_m;
  faces.face_area_inner_m2 = rotors.inner().enclosed_area_m2() - pi * r_bore * r_bore;
  faces.face_area_outer_m2 = pi * R_o * R_o - rotors.outer().enclosed_area_m2();
  faces.polar_moment_inner_m4 = rotors.inner().polar_moment_m4() - 0.5 * pi * std::pow(r_bore, 4);
  faces.polar_moment_outer_m4 = 0.5 * pi * std::pow(R_o, 4) - rotors.outer().polar_moment_m4();
  // Equivalent rings (Sect. 3.3.1): half the face area, inner radius fixed for the inner rotor, outer
  // radius fixed for the outer rotor.
  faces.ring_radius_inner_m = equivalent_ring_radius_from_inside_m(r_bore, faces.face_area_inner_m2);
  faces.ring_radius_outer_m = equivalent_ring_radius_from_outside_m(R_o, faces.face_area_outer_m2);
  faces.gradient_length_m = 0.5 * (flow.ports.land_length_at_largest_m + flow.ports.land_length_at_smallest_m);
  // Eq. 16 with Eqs. 17–18 in closed form (each wall's projected-area torque is P·H·(ρ_B² − ρ_A²)/2;
  // docs/torque-models.md §Pressure forces and torques).
  // Outlet-side wall moments per angle, from the contact points only (the revolution table's, in the
  // inner frame; distances do not depend on the frame): |Q_k|² about the inner centre, |Q_k − c|²
  // about the outer one.
  const PortTable& t = flow.port_table;
  const int Z = rotors.tooth_count();
  const auto z = static_cast<std::size_t>(Z);
  std::vector<double> to_inner(z + 1), to_outer(z + 1);
  const bool same_angles = revolution.contact_point_inner_frame_m.size() == t.angle_count() * z;  // else evaluated
  faces.inner_outlet_moment_m2.reserve(t.angle_count());
  faces.outer_outlet_moment_m2.reserve(t.angle_count());
  const std::size_t n = t.angle_count(), shift = n / (z - 1), cycle = shift * z;
  if (same_angles && shift * (z - 1) == n) {
    // Chamber k at φ_j is chamber 0 at phase m = j + k·shift, the same shape in the fixed frame: its
    // walls' moments by phase, from the table's contacts (chamber 0 at m < N is cell (m, 0); at
    // m ≥ N it is chamber 1 one period earlier, cell (m − shift, 1)).
    std::vector<double> inner_by_phase(cycle), outer_by_phase(cycle);
    AngleWalk turn_back(0, -2 * pi / static_cast<double>(n));  // e^{−iφ_j}
    for (std::size_t m = 0; m < cycle; ++m) {
      const std::size_t j = m < n ? m : m - shift, k = m < n ? 0 : 1;
      const Vec2 back = m < n ? turn_back.next() : rotate(Vec2{1, 0}, -t.shaft_angle_rad[j]);
      const Vec2 c = rotors.geometry().eccentricity_m * back;  // the outer centre, inner frame at φ_j
      const Vec2 a = revolution.contact_point_inner_frame_m[j * z + k], b = revolution.contact_point_inner_frame_m[j * z + k + 1];
      inner_by_phase[m] = 0.5 * (norm_squared(b) - norm_squared(a));
      outer_by_phase[m] = -0.5 * (norm_squared(b - c) - norm_squared(a - c));
    }
    for (std::size_t j = 0; j < n; ++j) {
      double inner_moment = 0, outer_moment = 0;
      for (std::size_t k = 0; k < z; ++k) {
        if (t.pressure_side[j * z + k] != PortSide::outlet) continue;
        const std::size_t unwrapped = j + k * shift, m = unwrapped >= cycle ? unwrapped - cycle : unwrapped;
        inner_moment += inner_by_phase[m];
        outer_moment += outer_by_phase[m];
      }
      faces.inner_outlet_moment_m2.push_back(inner_moment);
      faces.outer_outlet_moment_m2.push_back(outer_moment);
    }
    return faces;
  }
  for (std::size_t j = 0; j < t.angle_count(); ++j) {
    const double phi = t.shaft_angle_rad[j];
    const Vec2 c = rotate(rotors.outer_centre(), -phi);
    for (std::size_t k = 0; k <= z; ++k) {
      const Vec2 q = same_angles ? revolution.contact_point_inner_frame_m[j * z + k % z]
                                 : rotors.inner().point(rotors.contact_parameter_rad(static_cast<int>(k % z), phi));
      to_inner[k] = norm_squared(q);
      to_outer[k] = norm_squared(q - c);
    }
    double inner_moment = 0, outer_moment = 0;
    for (int k = 0; k < Z; ++k) {
      if (t.pressure_side[t.index(j, k)] != PortSide::outlet) continue;
      const auto a = static_cast<std::size_t>(k), b = a + 1;
      inner_moment += 0.5 * (to_inner[b] - to_inner[a]);
      outer_moment -= 0.5 * (to_outer[b] - to_outer[a]);
    }
    faces.inner_outlet_moment_m2.push_back(inner_moment);
    faces.outer_outlet_moment_m2.push_back(outer_moment);
  }
  return faces;
}

MechanicalResult evaluate_mechanical(const FaceGeometry& faces, const RotorGeometry& g, const OperatingPoint& op,
                                     const VolumetricResult& volumetric, double displacement_m3, bool per_angle) {
  MechanicalResult m;
  const int Z = g.tooth_count;
  const double omega = op.speed_rad_s, omega_ext = omega * (Z - 1.0) / Z;
  const double dp = op.outlet_pressure_Pa - op.inlet_pressure_Pa;
  const double mu = op.viscosity_Pa_s, jc = g.axial_clearance_m, H = g.width_m;

  // Pressure torques (opposing the rotation, Eq. 16 in closed form): −H·ΔP·moment, averaged over the
  // revolution.
  const std::size_t n = faces.inner_outlet_moment_m2.size();
  double inner = 0, outer = 0;
  if (per_angle) {
    m.shaft_pressure_torque_Nm_per_angle.resize(n);
    m.inner_pressure_torque_Nm_per_angle.resize(n);
    m.outer_pressure_torque_Nm_per_angle.resize(n);
  }
  for (std::size_t j = 0; j < n; ++j) {
    const double mi = -H * dp * faces.inner_outlet_moment_m2[j], mo = -H * dp * faces.outer_outlet_moment_m2[j];
    inner += mi;
    outer += mo;
    if (per_angle) {
      m.shaft_pressure_torque_Nm_per_angle[j] = mi + (Z - 1.0) / Z * mo;
      m.inner_pressure_torque_Nm_per_angle[j] = mi;
      m.outer_pressure_torque_Nm_per_angle[j] = mo;
    }
  }
  const double count = n > 0 ? static_cast<double>(n) : 1.0;
  m.mean_inner_pressure_torque_Nm = inner / count;
  m.mean_outer_pressure_torque_Nm = outer / count;
  m.mean_shaft_pressure_torque_Nm = m.mean_inner_pressure_torque_Nm + (Z - 1.0) / Z * m.mean_outer_pressure_torque_Nm;
  m.ideal_shaft_pressure_torque_Nm = dp * displacement_m3 / (2 * pi);
  // Eq. 15: W_pt = M_p,int·ω_int + M_p,ext·ω_ext.
  m.pressure_power_W = m.mean_inner_pressure_torque_Nm * omega + m.mean_outer_pressure_torque_Nm * omega_ext;

  // Viscous, paper model (Eqs. 9–14): equivalent ring, both faces of each rotor.
  ViscousResult& v = m.viscous;
  v.ring_radius_inner_m = faces.ring_radius_inner_m;
  v.ring_radius_outer_m = faces.ring_radius_outer_m;
  v.face_area_inner_m2 = faces.face_area_inner_m2;
  v.face_area_outer_m2 = faces.face_area_outer_m2;
  v.polar_moment_inner_m4 = faces.polar_moment_inner_m4;
  v.polar_moment_outer_m4 = faces.polar_moment_outer_m4;
  v.gradient_length_m = faces.gradient_length_m;
  // Eq. 13 with h = jc and V = ω·r_er is Eq. 14; Eq. 14 of the paper, corrected: it writes ΔP where
  // Eq. 13 needs the gradient dp/dx, here ΔP/L with L the mean land length (docs/torque-models.md
  // §Viscous torques). At y = 0: |dv/dy| = ΔP/L·jc/(2μ) + ω·r_er/jc; Eq. 12: F = A·μ·|dv/dy|, for two
  // faces.
  auto paper_force = [&](double area, double w, double r) {
    return 2 * area * (mu * w * r / jc + 0.5 * safe_ratio(dp, faces.gradient_length_m) * jc);
  };
  v.paper_force_inner_N = paper_force(faces.face_area_inner_m2, omega, faces.ring_radius_inner_m);
  v.paper_force_outer_N = paper_force(faces.face_area_outer_m2, omega_ext, faces.ring_radius_outer_m);
  v.paper_torque_inner_Nm = v.paper_force_inner_N * faces.ring_radius_inner_m;  // Eq. 10
  v.paper_torque_outer_Nm = v.paper_force_outer_N * faces.ring_radius_outer_m;  // Eq. 11
  v.paper_power_W = v.paper_torque_inner_Nm * omega + v.paper_torque_outer_Nm * omega_ext;  // Eq. 9
  // Refined: Couette on both faces, ∫ μ·ω·r/jc · r dA = μ·ω·J/jc, and the outside-diameter film.
  v.refined_torque_inner_Nm = 2 * mu * omega * faces.polar_moment_inner_m4 / jc;
  v.refined_torque_outer_faces_Nm = 2 * mu * omega_ext * faces.polar_moment_outer_m4 / jc;
  const double R = faces.outside_radius_m, c = g.outer_diameter_clearance_m;
  v.refined_torque_outer_diameter_Nm = c > 0 ? 2 * pi * mu * omega_ext * R * R * R * H / c : 0.0;
  v.refined_power_W = v.refined_torque_inner_Nm * omega +
                      (v.refined_torque_outer_faces_Nm + v.refined_torque_outer_diameter_Nm) * omega_ext;

  // Efficiencies.
  // A pump whose leakage exceeds its delivery delivers nothing: no hydraulic power, efficiencies 0
  // (the negative Q_r itself is reported, with a warning, by the volumetric result).
  const double q_r = std::max(0.0, volumetric.headline_breakdown().real_flow_m3_s);
  m.hydraulic_power_W = q_r * dp;  // Eq. 8
  // η_mec as the paper defines it (Sect. 3.3): W_hyd/(W_hyd + W_loss), W_loss = W_vt (Eq. 9) + W_pt
  // (Eq. 15); beside it the energy-consistent η_hm (docs/torque-models.md §Efficiencies, side by side).
  m.paper_mechanical_efficiency = safe_ratio(m.hydraulic_power_W, m.hydraulic_power_W + v.paper_power_W + m.pressure_power_W);
  m.hydromechanical_efficiency_paper_viscous = safe_ratio(m.pressure_power_W, m.pressure_power_W + v.paper_power_W);
  m.hydromechanical_efficiency_refined_viscous = safe_ratio(m.pressure_power_W, m.pressure_power_W + v.refined_power_W);
  m.total_efficiency = std::max(0.0, volumetric.headline_breakdown().volumetric_efficiency) *
                       m.hydromechanical_efficiency_refined_viscous;
  m.shaft_power_W = m.pressure_power_W + v.refined_power_W;
  return m;
}

}  // namespace gerotor
