// Pressure and viscous torques, and mechanical efficiency (paper Sect. 3.3, Eqs. 8–18;
// docs/torque-models.md).
//
// Sign convention: torques about each rotor's own centre, positive when they OPPOSE the rotation
// (counterclockwise), i.e. what the drive has to supply. Chamber pressures: P_out for chambers open to
// the outlet, P_in for those open to the inlet; a sealed chamber (in a land) keeps the pressure of the
// port it last left — the inlet on the largest-chamber side, the outlet on the smallest-chamber side.
//
// Pressure torque per chamber (Eqs. 16–18): the pressure on a wall from A to B, projected on the yz
// and xz planes, gives F = P·(A_yz, A_xz), applied at the mid-points of the projections; this equals
// the exact torque P·H·(ρ_B² − ρ_A²)/2 about the rotor centre whatever the wall's shape (tests check
// both against quadrature). The outer rotor's torque reaches the shaft through the contact: the shaft
// pressure torque is M_int + (Z−1)/Z·M_ext = Σ_k p_k·(−dV_k/dφ) (virtual work).
//
// Viscous torque: "paper" model — equivalent ring of each rotor (Sect. 3.3.1), F_v = A·(μ·ω·r_er/jc +
// ΔP·jc/(2L)) on each of the two faces, L = the mean land length (the distance over which ΔP falls in
// the face film; the paper writes dp/dx = ΔP, which needs a length: Eq. 14 corrected, see
// docs/torque-models.md §Viscous torques), M_v = F_v·r_er (Eqs. 9–14).
// "refined" — exact Couette face integrals 2·μ·ω·J/jc with J the polar moment of each face about its
// rotor's centre (two faces), plus the outer rotor's outside-diameter film 2π·μ·ω_ext·R³·H/c (Petroff)
// when a radial clearance c is given; the pressure-driven shear cancels between the two lands.
#pragma once

#include <vector>

#include "gerotor/design.hpp"
#include "gerotor/flow.hpp"
#include "gerotor/rotor_pair.hpp"

namespace gerotor {

/// Torque about `centre` of pressure p on a wall of width H from A to B, by the projected-area method
/// (Eqs. 16–18), counterclockwise positive, with the fluid on the right of A→B (side = +1: the inner
/// rotor's profile) or on its left (side = −1: the outer rotor's).
struct ProjectedForce {
  double area_yz_m2 = 0, area_xz_m2 = 0;  ///< signed projections H·Δy, H·Δx
  Vec2 force_N;                           ///< on the rotor
  Vec2 arm_m;                             ///< mid-points of the projections, from the centre
  double torque_ccw_Nm = 0;
};
ProjectedForce projected_pressure_force(Vec2 a, Vec2 b, Vec2 centre, double pressure_Pa, double width_m, double side);

struct ChamberTorque {
  int chamber = 0;
  PortSide port = PortSide::none;          ///< what the chamber is open to (none: sealed)
  PortSide assumed_side = PortSide::none;  ///< for a sealed chamber: the port it last left, whose pressure it keeps
  double pressure_Pa = 0;
  ProjectedForce inner;                    ///< on the inner rotor, about its centre
  ProjectedForce outer;                    ///< on the outer rotor, about its centre
  double inner_torque_Nm = 0;              ///< opposing the rotation
  double outer_torque_Nm = 0;
};

struct TorqueTable {
  double shaft_angle_rad = 0;
  std::vector<ChamberTorque> chambers;
  double inner_sum_Nm = 0, outer_sum_Nm = 0;
  double shaft_pressure_torque_Nm = 0;     ///< inner + (Z−1)/Z·outer
  Vec2 inner_force_N;                      ///< resultant pressure force on the inner rotor (bearing load)
  Vec2 outer_force_N;
};

/// The per-chamber pressure torques at any shaft angle (ports evaluated at that angle).
TorqueTable torque_table(const RotorPair& rotors, const PortGeometry& ports, const OperatingPoint& operating,
                         double shaft_angle_rad);

struct ViscousResult {
  double ring_radius_inner_m = 0, ring_radius_outer_m = 0;  ///< equivalent rings (paper)
  double face_area_inner_m2 = 0, face_area_outer_m2 = 0;     ///< one face of each rotor
  double polar_moment_inner_m4 = 0, polar_moment_outer_m4 = 0;
  double gradient_length_m = 0;                              ///< L of the paper model
  // paper model (two faces each)
  double paper_force_inner_N = 0, paper_force_outer_N = 0;
  double paper_torque_inner_Nm = 0, paper_torque_outer_Nm = 0;
  double paper_power_W = 0;                                  ///< Eq. 9
  // refined model
  double refined_torque_inner_Nm = 0, refined_torque_outer_faces_Nm = 0, refined_torque_outer_diameter_Nm = 0;
  double refined_power_W = 0;
};

struct MechanicalResult {
  ViscousResult viscous;
  /// Mean pressure torques over the revolution (real ports), opposing the rotation.
  double mean_inner_pressure_torque_Nm = 0, mean_outer_pressure_torque_Nm = 0;
  double mean_shaft_pressure_torque_Nm = 0;
  double ideal_shaft_pressure_torque_Nm = 0;                 ///< ΔP·D/(2π)
  double pressure_power_W = 0;                               ///< W_pt, Eq. 15 (mean)
  double hydraulic_power_W = 0;                              ///< W_hyd = Q_r·ΔP, Eq. 8 (headline Q_r)
  /// Paper: η_mec = W_hyd/(W_hyd + W_vt + W_pt), its pressure torque counted as a loss.
  double paper_mechanical_efficiency = 0;
  /// Energy-consistent: η_hm = ω·M_p/(ω·M_p + W_vt), pressure torque the useful load, only
  /// dissipation lost; total η = η_vol·η_hm = Q_r·ΔP / shaft power. With each viscous model.
  double hydromechanical_efficiency_paper_viscous = 0;
  double hydromechanical_efficiency_refined_viscous = 0;
  double total_efficiency = 0;                               ///< η_vol(headline)·η_hm(refined viscous)
  double shaft_power_W = 0;                                  ///< ω·M_p + W_vt(refined)
  std::vector<double> shaft_pressure_torque_Nm_per_angle;
  /// Per angle, the pressure torque on each rotor about its own centre (opposing the rotation).
  std::vector<double> inner_pressure_torque_Nm_per_angle, outer_pressure_torque_Nm_per_angle;
};

/// Geometry-only parts of the torque models, computed once per rotor pair and ports.
struct FaceGeometry {
  double face_area_inner_m2 = 0, face_area_outer_m2 = 0;       ///< one face of each rotor
  double polar_moment_inner_m4 = 0, polar_moment_outer_m4 = 0; ///< of one face, about its rotor's centre
  double ring_radius_inner_m = 0, ring_radius_outer_m = 0;     ///< equivalent rings (Sect. 3.3.1)
  double gradient_length_m = 0;                                ///< mean land length
  double outside_radius_m = 0;
  /// Per angle, Σ over outlet-side chambers of (ρ_B² − ρ_A²)/2 about the inner centre and of
  /// −(ρ_B² − ρ_A²)/2 about the outer centre (m²): the counterclockwise pressure torques are
  /// H·ΔP times these (the inlet pressure's part telescopes to zero around the closed chain of contacts).
  std::vector<double> inner_outlet_moment_m2;
  std::vector<double> outer_outlet_moment_m2;
};
FaceGeometry build_face_geometry(const RotorPair& rotors, const FlowGeometry& flow, const RevolutionTable& revolution);

/// Equivalent ring of a face (Sect. 3.3.1): the ring of half its area, from a fixed inner radius
/// outwards (inner rotor) or from a fixed outer radius inwards (outer rotor).
double equivalent_ring_radius_from_inside_m(double fixed_inner_radius_m, double face_area_m2);
double equivalent_ring_radius_from_outside_m(double fixed_outer_radius_m, double face_area_m2);
/// Polar moment ∫ r² dA of a counterclockwise polygon about `centre`.
double polar_moment_m4(const std::vector<Vec2>& polygon, Vec2 centre);

/// Torques, powers and efficiencies for the given clearances and operating point (microseconds).
/// `volumetric` supplies Q_r and η_vol; `displacement_m3` gives the ideal torque ΔP·D/(2π).
MechanicalResult evaluate_mechanical(const FaceGeometry& faces, const RotorGeometry& geometry, const OperatingPoint& operating,
                                     const VolumetricResult& volumetric, double displacement_m3, bool per_angle = true);

}  // namespace gerotor
