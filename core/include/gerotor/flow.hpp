// Theoretical and real flow, leakages and volumetric efficiency (paper Sect. 3.2, Eqs. 3–7;
// docs/flow-models.md).
//
// FlowGeometry holds everything the clearances, operating point and leakage settings do not change
// (chamber rates, port connections, the transition contacts and their curvature, lands and film
// widths); evaluate_volumetric() then costs microseconds, so clearance maps reuse one FlowGeometry.
//
// Leakage models (docs/flow-models.md):
//  - "paper": inter-profile Eq. 4, Q_vc = H·Cc·jp·sqrt(2ΔP/ρ) per transition contact;
//    inter-face Eq. 5 (four films, each Eq. 6 or Eq. 7), 2·b·jc³·ΔP/(12μ·l) per land (two rotor
//    sides), b from the bore to the outer rotor's outside circle along the line of centres, l the least
//    distance between the ports.
//  - "refined": inter-profile: lubrication flow through the gap between the lobe arc and the inner
//    flank (equivalent radius 1/R = 1/S + κ_flank) plus an inertial loss K·½ρ(q/jp)² weighted by
//    Re*/(Re* + c), fitted to the CFD of tests/data/tip-gap-cfd-R6mm.csv (±8.1 % over its 20 cases);
//    inter-face: Couette–Poiseuille films over the rotor faces only (not the chamber zone), with the
//    Couette drag of each face reported per land (it cancels between the two lands for rigid rotors).
#pragma once

#include <vector>

#include "gerotor/geometric_analysis.hpp"
#include "gerotor/design.hpp"
#include "gerotor/ports.hpp"
#include "gerotor/result.hpp"
#include "gerotor/rotor_pair.hpp"

namespace gerotor {

/// Paper Eq. 4 for one transition contact (m³/s).
double vena_contracta_flow_m3_s(double width_m, double gap_m, double contraction_coefficient, double pressure_drop_Pa,
                                double density_kg_m3);
/// Flow per unit width (m²/s) through the gap between a flat wall and a cylinder of radius R at
/// least gap h0: Δp = 12μ·q·∫dx/h³ + K·½ρ(q/h0)²·Re*/(Re*+c), with ∫dx/h³ = (3π/8)·sqrt(2R)·h0^(−5/2)
/// and Re* = (q·ρ/μ)·sqrt(h0/(2R)). Exact lubrication limit for Re* → 0. Monotone in Δp; 0 for h0 = 0.
double tip_gap_flow_per_width_m2_s(double gap_m, double equivalent_radius_m, double pressure_drop_Pa,
                                   double viscosity_Pa_s, double density_kg_m3, double inertial_loss,
                                   double transition_reynolds);
/// The same law with its coefficients computed once (a contact's radius, the gap and the fluid), and
/// the flow's slope dq/dΔp = 1/(∂Δp/∂q) for a solver's Jacobian (finite at Δp → 0: 1/a, the viscous limit).
struct TipGapLaw {
  TipGapLaw() = default;
  TipGapLaw(double gap_m, double equivalent_radius_m, double viscosity_Pa_s, double density_kg_m3, double inertial_loss,
            double transition_reynolds);
  struct Flow {
    double flow_per_width_m2_s = 0;
    double slope_m3_per_Pa_s = 0;  ///< dq/dΔp per unit width
  };
  /// q(Δp) for Δp ≥ 0 (0 below); `guess` (a previous q) starts the Newton iteration.
  [[nodiscard]] Flow flow(double pressure_drop_Pa, double guess = 0) const;
  double viscous = 0;             ///< a = 12μ·(3π/8)·sqrt(2R)·h0^(−5/2)
  double inertial = 0;            ///< b = K·ρ/(2·h0²)
  double reynolds_per_flow = 0;   ///< β = (ρ/μ)·sqrt(h0/(2R))
  double transition_reynolds = 0; ///< c
};
/// Plane Poiseuille film: b·jc³·ΔP/(12μ·l) (m³/s), one film of Eq. 6 (land "sup") or Eq. 7 (land "inf").
double poiseuille_film_flow_m3_s(double film_width_m, double gap_m, double pressure_drop_Pa, double viscosity_Pa_s,
                                 double length_m);

struct FlowGeometry {
  int chamber_count = 0;
  double width_m = 0;
  std::vector<double> shaft_angle_rad;
  /// Σ over chambers open to the outlet of −dA/dφ (m²/rad): multiply by ω·H for the flow (Eq. 3).
  std::vector<double> outlet_area_rate_real_ports;
  std::vector<double> outlet_area_rate_ideal_ports;
  /// Leak paths: the contacts that separate chambers of different pressure sides (normally two per
  /// angle, one at each land; the paper counts each as one vena contracta). Those of angle j are
  /// entries leak_path_begin[j] … leak_path_begin[j+1] − 1 of the two arrays below (N + 1 offsets).
  std::vector<std::size_t> leak_path_begin;
  /// Each path's equivalent radius (m).
  std::vector<double> leak_path_equivalent_radius_m;
  /// The distinct values among those radii (the pattern repeats every 2π/(Z−1)) and each path's
  /// index in it: the refined model solves once per distinct radius.
  std::vector<double> distinct_leak_radius_m;
  std::vector<std::size_t> leak_path_radius_index;
  [[nodiscard]] std::size_t leak_path_count(std::size_t angle_index) const {
    return leak_path_begin[angle_index + 1] - leak_path_begin[angle_index];
  }
  PortGeometry ports;
  PortTable port_table;
  /// Σ over sealed chambers and angles of |dV| per shaft revolution (m³): volume squeezed or expanded
  /// while a chamber is open to neither port (trapped volume; pressure peaks or cavitation in reality).
  double trapped_volume_per_rev_m3 = 0;
  /// Mean polar radius of the inner profile about its centre and of the outer profile about its own.
  double inner_profile_mean_radius_m = 0, outer_profile_mean_radius_m = 0;
};

/// `revolution` is the geometric analysis' table of the same rotors (its chamber rates are reused).
Result<FlowGeometry> build_flow_geometry(const RotorPair& rotors, const PortSettings& ports, const RevolutionTable& revolution);

struct LeakageBreakdown {
  double inter_profile_m3_s = 0;   ///< mean over the revolution
  double inter_face_m3_s = 0;
  double real_flow_m3_s = 0;       ///< Q_r = Q_th − Q_ip − Q_if
  double volumetric_efficiency = 0;  ///< Q_r/Q_th, clamped to [0, 1] (0: the leakage exceeds the delivery)
  double inter_profile_share = 0;  ///< Q_ip/Q_th
  double inter_face_share = 0;     ///< Q_if/Q_th
  /// Couette flux carried by the rotor faces across the land at the largest chamber (into the outlet,
  /// counted negative) and at the smallest (out of it, positive); refined model only.
  double couette_at_largest_m3_s = 0, couette_at_smallest_m3_s = 0;
};

struct VolumetricResult {
  double theoretical_flow_ideal_ports_m3_s = 0;  ///< mean, = D·n
  double theoretical_flow_real_ports_m3_s = 0;   ///< mean of Eq. 3 with the real ports
  double irregularity_ideal_ports = 0;           ///< (Q_max − Q_min)/Q_mean on the table's angles
  double irregularity_real_ports = 0;
  double mean_leak_paths = 0;                    ///< transition contacts per angle, averaged (normally 2)
  double mean_equivalent_radius_m = 0;           ///< of the leak-path contacts
  LeakageBreakdown paper;
  LeakageBreakdown refined;
  LeakageModel headline = LeakageModel::paper;
  [[nodiscard]] const LeakageBreakdown& headline_breakdown() const { return headline == LeakageModel::paper ? paper : refined; }
  /// Per angle, real-port theoretical flow and the headline model's real flow (m³/s).
  std::vector<double> theoretical_flow_real_ports_m3_s_per_angle;
  std::vector<double> real_flow_m3_s_per_angle;
};

/// Leakages and efficiencies for the given clearances, operating point and settings (microseconds).
/// With per_angle = false the per-angle arrays are left empty (maps and sweeps need only the means).
VolumetricResult evaluate_volumetric(const FlowGeometry& flow, const RotorGeometry& geometry,
                                     const OperatingPoint& operating, const LeakageSettings& leakage,
                                     bool per_angle = true);

}  // namespace gerotor
