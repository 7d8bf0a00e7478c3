// Geometric analysis over a revolution: chamber volumes at every angle, their extremes, displacement
// and the ideal-porting theoretical flow and its ripple (docs/geometry.md §Displacement, §Ideal-porting
// flow and ripple; Eq. 3 with ideal ports).
#pragma once

#include <vector>

#include "gerotor/design.hpp"
#include "gerotor/result.hpp"
#include "gerotor/rotor_pair.hpp"

namespace gerotor {

/// Key radii and areas of the rotor pair (m, m²).
struct GeometricFigures {
  double inner_tip_radius_m = 0;         ///< R2 + e − S
  double inner_root_radius_m = 0;        ///< R2 − e − S
  double outer_lobe_tip_radius_m = 0;    ///< R2 − S
  double outer_root_radius_m = 0;        ///< G, or the conjugate envelope's deepest point
  double inner_pitch_radius_m = 0;       ///< r1 = (Z−1)e
  double outer_pitch_radius_m = 0;       ///< r2 = Z·e
  double min_curvature_radius_m = 0;     ///< ρ_min of the arc-centre path (undercut limit for S)
  double inner_profile_area_m2 = 0;      ///< area inside the inner profile (bore not subtracted)
  double outer_profile_area_m2 = 0;      ///< area inside the outer profile
  double chamber_area_sum_m2 = 0;        ///< sum of all chamber areas (constant)
};

/// Chamber volumes over one shaft revolution at the design's angular step.
struct RevolutionTable {
  int chamber_count = 0;
  std::vector<double> shaft_angle_rad;           ///< φ_j = j·Δφ, j = 0 … N−1
  std::vector<double> chamber_volume_m3;         ///< row-major [j][k], V_k(φ_j) = H·A_k(φ_j)
  std::vector<double> ideal_flow_m3_s;           ///< theoretical flow with ideal ports at φ_j
  std::vector<double> chamber_area_rate_m2_per_rad;  ///< row-major [j][k], dA_k/dφ at φ_j (rate formula)
  /// row-major [j][k], the contact point on lobe k at φ_j, Q_k = P(θ_k), in the inner rotor's frame
  std::vector<Vec2> contact_point_inner_frame_m;
  [[nodiscard]] double volume(std::size_t angle_index, int chamber) const {
    return chamber_volume_m3[angle_index * static_cast<std::size_t>(chamber_count) + static_cast<std::size_t>(chamber)];
  }
  [[nodiscard]] std::size_t angle_count() const { return shaft_angle_rad.size(); }
};

struct ChamberExtreme {
  double volume_m3 = 0;
  double shaft_angle_rad = 0;   ///< the smallest shaft angle in [0, 2π) at which a chamber takes this volume
  ///< (the extremes recur every 2π/(Z−1)·… by symmetry); `chamber` is the one that does
  int chamber = 0;
  double gap_centre_angle_rad = 0;  ///< where the chamber's gap centre then is, about O_ext (0 = +x)
};

struct GeometricSummary {
  double displacement_m3_per_rev = 0;              ///< D = (Z−1)·H·(A_max − A_min)
  double displacement_closed_form_m3_per_rev = 0;  ///< closed form (docs/geometry.md §Displacement), independent of G
  ChamberExtreme minimum;                          ///< least chamber volume (dead volume)
  ChamberExtreme maximum;
  double mean_theoretical_flow_m3_s = 0;           ///< D·n at the operating speed
  double ideal_flow_max_m3_s = 0;
  double ideal_flow_min_m3_s = 0;
  /// Flow irregularity index δ = (Q_max − Q_min)/Q_mean with ideal porting.
  double flow_irregularity = 0;
  double flow_period_rad = 0;                      ///< 2π/(Z−1): the flow pattern's period in shaft angle
};

struct GeometricAnalysis {
  GeometricFigures figures;
  RevolutionTable revolution;
  GeometricSummary summary;
};

/// D from its closed form (docs/geometry.md §Displacement; m³ per shaft revolution), by Gauss–Legendre
/// quadrature.
double closed_form_displacement_m3(const RotorGeometry& geometry);

/// Ideal-porting theoretical flow at φ: ω·H·Σ_k max(0, −dA_k/dφ) (Eq. 3 with ports switching at the
/// extreme volumes).
double ideal_theoretical_flow_m3_s(const RotorPair& rotors, double speed_rad_s, double shaft_angle_rad);

GeometricAnalysis analyze_geometry(const RotorPair& rotors, const OperatingPoint& operating);
/// Validates, builds and analyses.
Result<GeometricAnalysis> analyze_geometry(const Design& design);

}  // namespace gerotor
