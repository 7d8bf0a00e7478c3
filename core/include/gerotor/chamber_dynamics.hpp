// Chamber pressure dynamics (docs/chamber-dynamics.md; issue 14): each chamber's pressure over the
// revolution from the mass it holds, with the fluid compressible (fluid.hpp), the ports as orifices,
// tip leakage between neighbouring chambers, air release and vapour cavitation, solved to the
// periodic steady state by a stiff integrator (SUNDIALS CVODE, BDF, with an analytic Jacobian).
//
// State: the mass m_k in each of the Z chambers. Chamber k at shaft angle φ is chamber 0 at the phase
// φ/Δφ + k·s steps (s = N/(Z−1), the table's steps per flow period; ports.hpp, rotor_pair.hpp), so
// one table of chamber 0's cycle by phase (volume, its rate, both port overlaps, its contact's radius)
// serves every chamber. Over shaft angle φ (ω constant):
//   dm_k/dφ = (ṁ_in,k − ṁ_out,k + ṁ_tip,k − ṁ_tip,k+1)/ω,   p_k = p(m_k/V_k(φ))   (fluid.hpp),
// with V_k(φ) a cubic Hermite interpolant of the exact table volumes and their exact rates (so the
// volume change integrates exactly), ṁ through a port overlap A the orifice law
// ṁ = Cd·tanh(2λ/λ_crit)·A·sqrt(2ρ_up·|Δp|)·sign Δp (smooth and linear at Δp → 0), λ the flow number
// on the hydraulic diameter of a sliver A wide across the port, and ṁ_tip,k the refined tip-gap law
// (flow.hpp) through contact k at the two chambers' pressure difference, contact k's equivalent radius
// at its phase. The ports hold the operating point's pressures; the face films leak from the outlet
// port to the inlet port outside the chambers (the refined model's inter-face flow).
//
// Periodic steady state: one flow period 2π/(Z−1) moves every chamber into its neighbour's phase,
// m_k(φ + T) = m_{k+1}(φ); the integration runs period after period until that holds to the periodic
// tolerance, and the last period, relabelled, gives the whole revolution.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "gerotor/design.hpp"
#include "gerotor/flow.hpp"
#include "gerotor/fluid.hpp"
#include "gerotor/geometric_analysis.hpp"
#include "gerotor/result.hpp"
#include "gerotor/rotor_pair.hpp"

namespace gerotor {

namespace rule {
/// The integrator failed or did not reach the periodic steady state (naming the periods and residual).
inline constexpr const char* dynamics_solver = "dynamics_solver";
}  // namespace rule

/// The orifice law's laminar–turbulent transition is spread over at least this pressure difference:
/// below it the law is close to linear (as Simscape's laminar pressure ratio does). Where the flow
/// number's own transition lies lower (a wide opening: a few Pa), the square-root law's curvature at
/// Δp → 0 would otherwise force the integrator to steps of 1e-6 rad at low speeds, where chambers sit
/// within a few hundred Pa of their port. 0.01 bar: far below any pressure the results report.
inline constexpr double orifice_smoothing_pressure_Pa = 1000;

/// A chamber pressure extreme of the periodic revolution.
struct ChamberPressureExtreme {
  double pressure_Pa = 0;
  double shaft_angle_rad = 0;  ///< in [0, 2π)
  int chamber = 0;             ///< the chamber (0-based) at that angle
};

struct ChamberDynamicsSummary {
  double theoretical_flow_m3_s = 0;  ///< real ports, incompressible (flow.hpp), mean
  double delivered_flow_m3_s = 0;    ///< into the outlet line at its pressure's density, less the face leakage
  double inlet_flow_m3_s = 0;        ///< out of the inlet line at its pressure's density, less the face leakage's return
  double volumetric_efficiency = 0;  ///< delivered / theoretical
  /// The losses as shares of the theoretical flow (they and η_vol add up to 1): leakage across the lands
  /// (tip gaps between chambers of the two sides) and the faces; filling (the mass a chamber lacks at
  /// inlet closing against one full of inlet fluid); compression (the rest: compressing the charge,
  /// backflow from the outlet into a chamber as it opens).
  double leakage_share = 0, filling_share = 0, compression_share = 0;
  double land_tip_leakage_m3_s = 0;  ///< mean, at the outlet's density
  double face_leakage_m3_s = 0;      ///< outlet port to inlet port (refined inter-face model)
  ChamberPressureExtreme peak, minimum;
  /// Delivered flow over the revolution: peak to peak, and the amplitudes of its first harmonics of the
  /// flow period (frequencies m·(Z−1)·n, m = 1, 2, 3).
  double delivered_flow_ripple_m3_s = 0;
  std::array<double, 3> delivered_flow_harmonics_m3_s{};
  double mean_shaft_torque_Nm = 0;     ///< from the chamber pressures, −Σ p_k·dV_k/dφ, opposing the rotation
  double shaft_torque_ripple_Nm = 0;   ///< peak to peak
  /// Share of the revolution in which some chamber is below the air saturation pressure, or at the
  /// vapour pressure (holding vapour); the largest void fraction (air and vapour) of any chamber.
  double below_saturation_share = 0, vapour_share = 0, max_void_fraction = 0;
  /// Powers over the periodic revolution (W): the pressure work on the shaft; the enthalpy carried
  /// out of the outlet port less that drawn from the inlet port (h(p) = ∫dp/ρ, fluid.hpp); dissipated in
  /// the port orifices and in the tip gaps. Shaft = hydraulic + dissipations + the change of the
  /// chambers' stored energy over the period (zero when periodic): `energy_residual_W` is what is left.
  double shaft_power_W = 0, hydraulic_power_W = 0, orifice_dissipation_W = 0, tip_dissipation_W = 0, energy_residual_W = 0;
  /// Mass per revolution (kg) drawn from the inlet port and delivered to the outlet port, and the
  /// relative residual of (in − out − the chambers' mass change) / in over the period.
  double mass_in_kg_per_rev = 0, mass_out_kg_per_rev = 0, mass_residual = 0;
};

struct ChamberDynamicsSolverStats {
  int periods = 0;                  ///< flow periods integrated
  double periodic_residual_Pa = 0;  ///< the last period's largest change of a chamber's state, in pressure terms
  long steps = 0, rhs_evaluations = 0, jacobian_evaluations = 0, newton_failures = 0, error_test_failures = 0;
};

struct ChamberDynamicsResult {
  int chamber_count = 0;
  FluidProperties fluid;
  std::vector<double> shaft_angle_rad;  ///< the revolution table's angles
  /// Row-major [angle j][chamber k]: pressure, void fraction (air and vapour), and the port flows as
  /// volumes at the port's pressure (into the chamber from the inlet, out of it into the outlet).
  std::vector<double> chamber_pressure_Pa, chamber_void_fraction, inlet_port_flow_m3_s, outlet_port_flow_m3_s;
  /// Per angle: delivered flow (outlet ports, less the face leakage), inlet flow, shaft torque.
  std::vector<double> delivered_flow_m3_s, inlet_flow_m3_s, shaft_torque_Nm;
  ChamberDynamicsSummary summary;
  ChamberDynamicsSolverStats solver;
  [[nodiscard]] std::size_t index(std::size_t angle, int chamber) const {
    return angle * static_cast<std::size_t>(chamber_count) + static_cast<std::size_t>(chamber);
  }
  [[nodiscard]] std::size_t angle_count() const { return shaft_angle_rad.size(); }
};

/// The periodic steady state of the chamber pressures at the design's operating point. `flow` and
/// `revolution` are the analysis' tables of the same rotors; `face_leakage_m3_s` the outlet-to-inlet
/// face leakage. Fails with dynamics_settings (resolve_fluid), dynamics_solver.
Result<ChamberDynamicsResult> evaluate_chamber_dynamics(const RotorPair& rotors, const RevolutionTable& revolution,
                                                        const FlowGeometry& flow, const OperatingPoint& operating,
                                                        const LeakageSettings& leakage, const DynamicsSettings& settings,
                                                        double face_leakage_m3_s);

/// For the tests: the largest difference between the solver's analytic Jacobian and central
/// differences of its right-hand side, each row relative to its own largest entry, at shaft angle φ with
/// every chamber at its starting pressure plus the given offsets (−1 if the settings fail).
double dynamics_jacobian_mismatch(const RotorPair& rotors, const RevolutionTable& revolution, const FlowGeometry& flow,
                                  const OperatingPoint& operating, const LeakageSettings& leakage, const DynamicsSettings& settings,
                                  double shaft_angle_rad, const std::vector<double>& pressure_offsets_Pa);

}  // namespace gerotor
