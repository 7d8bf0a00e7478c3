// Chamber pressure dynamics by CVODE (chamber_dynamics.hpp; docs/chamber-dynamics.md).
#include "gerotor/chamber_dynamics.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <string>

#include "gerotor/text.hpp"
#include "gerotor/units.hpp"

namespace gerotor {
namespace {

constexpr double pi = std::numbers::pi;

/// Chamber 0's cycle by phase: node u (u = 0 … C−1, C = Z·s) is chamber 0 at u table steps past φ = 0,
/// i.e. chamber k at φ_j whenever j + k·s = u (mod C).
struct PhaseTable {
  std::size_t cycle = 0;                // C
  std::vector<double> volume_m3;        // V(u)
  std::vector<double> volume_rate_m3;   // dV/du (per step)
  std::vector<double> inlet_area_m2, outlet_area_m2;
  std::vector<double> tip_viscous, tip_reynolds_per_flow;  // the tip-gap law of the chamber's first contact
  std::vector<PortSide> side;           // pressure side at the node (ports.hpp)
};

/// Orifice law ṁ = Cd·tanh(b·w)·A·sqrt(2ρ)·w·sign Δp, w = sqrt|Δp|, b = 2κ/λ_crit with the flow number
/// λ = κ·w, κ = (d_h/ν)·sqrt(2/ρ_0); and dṁ/dΔp.
struct OrificeFlow {
  double mass_flow = 0, slope = 0;
};
OrificeFlow orifice(double area, double dp, double upstream_density, double cd, double kappa_per_dh, double critical,
                    double sliver_length) {
  if (!(area > 0)) return {};
  const double dh = 2 * area * sliver_length / (sliver_length * sliver_length + area);  // 4A / 2(L + A/L)
  // The jet's transition is spread to at least orifice_smoothing_pressure (chamber_dynamics.hpp).
  const double b = std::min(2 * kappa_per_dh * dh / critical, 1 / std::sqrt(orifice_smoothing_pressure_Pa));
  const double w = std::sqrt(std::abs(dp));
  const double scale = cd * area * std::sqrt(2 * upstream_density);
  const double x = b * w;
  const double t = std::tanh(x);
  const double sech2 = 1 - t * t;
  // tanh(x)/w → b as w → 0: d/dΔp [tanh(b·w)·w] = (tanh(x)/w + b·sech²x)/2.
  const double t_over_w = x < 1e-8 ? b : t / w;
  const double flow = scale * t * w;
  return {dp >= 0 ? flow : -flow, 0.5 * scale * (t_over_w + b * sech2)};
}

/// The problem CVODE integrates, and what the RHS needs.
struct Network {
  int Z = 0;
  std::size_t s = 0;     // steps per flow period
  double step_rad = 0;   // Δφ
  double omega = 0;
  double width = 0;
  double mass_scale = 0, energy_scale = 0;
  double p_in = 0, p_out = 0, rho_in = 0, rho_out = 0, h_in = 0, h_out = 0;
  double cd = 0, kappa_per_dh = 0, critical = 0, sliver_length = 0;
  double tip_inertial = 0, tip_transition = 0;
  double pressure_tolerance = 0, smallest_mass = 0;  // scaled
  double mass_per_period = 1, energy_per_period = 1;  // scaled: what a flow period carries, for the tallies' error weights
  const FluidModel* fluid = nullptr;
  PhaseTable table;
  // Per chamber, refreshed by evaluate():
  std::vector<double> volume, volume_rate_per_rad, density, pressure, pressure_slope_per_mass, enthalpy;
  std::vector<OrificeFlow> inlet, outlet;
  std::vector<double> tip_flow, tip_slope;  // through contact k, from chamber k−1 into chamber k
  // The flows' derivatives through the upstream density ρ = m/V (ṁ ∝ sqrt(ρ_up) at a port, ∝ ρ_up in a
  // tip gap), with respect to the upstream chamber's scaled mass: inlet and outlet of chamber k, and
  // tip k with respect to the chamber behind (flow forward) or chamber k (flow backward).
  std::vector<double> inlet_density_term, outlet_density_term, tip_density_term;
  std::vector<double> tip_guess;
  std::vector<double> phase_fraction;  // per chamber: position within its cell
  std::vector<std::size_t> phase_node;
  std::vector<int> land;  // per contact: +1 outlet side behind, −1 outlet side ahead, 0 same side
  long rhs_calls = 0;

  static constexpr int tallies = 7;
  enum Tally { mass_in = 0, mass_out, land_leak, shaft_work, port_enthalpy, orifice_loss, tip_loss };
  [[nodiscard]] int size() const { return Z + tallies; }

  /// Chamber volumes, pressures and every flow at shaft angle φ and masses y (scaled).
  void evaluate(double phi, const double* y) {
    const double base = phi / step_rad;
    const auto C = static_cast<double>(table.cycle);
    for (int k = 0; k < Z; ++k) {
      double u = base + static_cast<double>(k) * static_cast<double>(s);
      u -= C * std::floor(u / C);
      auto i = static_cast<std::size_t>(u);
      if (i >= table.cycle) i = table.cycle - 1;
      const double t = u - static_cast<double>(i);
      const std::size_t i1 = i + 1 == table.cycle ? 0 : i + 1;
      phase_node[k] = i;
      phase_fraction[k] = t;
      // Cubic Hermite on the exact volumes and rates.
      const double v0 = table.volume_m3[i], v1 = table.volume_m3[i1];
      const double m0 = table.volume_rate_m3[i], m1 = table.volume_rate_m3[i1];
      const double t2 = t * t, t3 = t2 * t;
      volume[k] = (2 * t3 - 3 * t2 + 1) * v0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * v1 + (t3 - t2) * m1;
      const double dv = (6 * t2 - 6 * t) * v0 + (3 * t2 - 4 * t + 1) * m0 + (-6 * t2 + 6 * t) * v1 + (3 * t2 - 2 * t) * m1;
      volume_rate_per_rad[k] = dv / step_rad;
      const double mass = y[k] * mass_scale;
      density[k] = mass / volume[k];
      const FluidModel::State fluid_state = fluid->state(density[k], pressure[k]);
      pressure[k] = fluid_state.pressure_Pa;
      pressure_slope_per_mass[k] = fluid_state.pressure_density_slope / volume[k] * mass_scale;
      enthalpy[k] = fluid_state.enthalpy_J_kg;
      const double a_in = (1 - t) * table.inlet_area_m2[i] + t * table.inlet_area_m2[i1];
      const double a_out = (1 - t) * table.outlet_area_m2[i] + t * table.outlet_area_m2[i1];
      const double dp_in = p_in - pressure[k], dp_out = pressure[k] - p_out;
      inlet[k] = orifice(a_in, dp_in, dp_in >= 0 ? rho_in : density[k], cd, kappa_per_dh, critical, sliver_length);
      outlet[k] = orifice(a_out, dp_out, dp_out >= 0 ? density[k] : rho_out, cd, kappa_per_dh, critical, sliver_length);
      const double density_per_mass = mass_scale / volume[k];  // ∂ρ_k/∂y_k
      inlet_density_term[k] = dp_in < 0 ? inlet[k].mass_flow / (2 * density[k]) * density_per_mass : 0.0;
      outlet_density_term[k] = dp_out >= 0 ? outlet[k].mass_flow / (2 * density[k]) * density_per_mass : 0.0;
    }
    for (int k = 0; k < Z; ++k) {
      const int behind = k == 0 ? Z - 1 : k - 1;
      const std::size_t i = phase_node[k];
      const double t = phase_fraction[k];
      const std::size_t i1 = i + 1 == table.cycle ? 0 : i + 1;
      TipGapLaw law;
      law.viscous = (1 - t) * table.tip_viscous[i] + t * table.tip_viscous[i1];
      law.reynolds_per_flow = (1 - t) * table.tip_reynolds_per_flow[i] + t * table.tip_reynolds_per_flow[i1];
      law.inertial = tip_inertial;
      law.transition_reynolds = tip_transition;
      const double dp = pressure[behind] - pressure[k];
      const TipGapLaw::Flow q = law.flow(std::abs(dp), tip_guess[k]);
      tip_guess[k] = q.flow_per_width_m2_s;
      const double rho_up = dp >= 0 ? density[behind] : density[k];
      tip_flow[k] = (dp >= 0 ? 1 : -1) * rho_up * width * q.flow_per_width_m2_s;
      tip_slope[k] = rho_up * width * q.slope_m3_per_Pa_s;
      const int upstream = dp >= 0 ? behind : k;
      tip_density_term[k] = tip_flow[k] / rho_up * mass_scale / volume[upstream];
      const PortSide side_behind = table.side[phase_node[behind]], side_ahead = table.side[i];
      land[k] = side_behind == side_ahead ? 0 : (side_behind == PortSide::outlet ? 1 : -1);
    }
  }

  void rates(const double* y, double* dy) const {
    (void)y;
    const double per = 1.0 / (omega * mass_scale);
    double in = 0, out = 0, leak = 0, shaft = 0, ports = 0, orifices = 0, tips = 0;
    for (int k = 0; k < Z; ++k) {
      const int ahead = k + 1 == Z ? 0 : k + 1, behind = k == 0 ? Z - 1 : k - 1;
      dy[k] = (inlet[k].mass_flow - outlet[k].mass_flow + tip_flow[k] - tip_flow[ahead]) * per;
      in += inlet[k].mass_flow;
      out += outlet[k].mass_flow;
      leak += land[k] * tip_flow[k];
      shaft -= pressure[k] * volume_rate_per_rad[k];
      ports += outlet[k].mass_flow * h_out - inlet[k].mass_flow * h_in;
      orifices += inlet[k].mass_flow * (h_in - enthalpy[k]) + outlet[k].mass_flow * (enthalpy[k] - h_out);
      tips += tip_flow[k] * (enthalpy[behind] - enthalpy[k]);
    }
    dy[Z + mass_in] = in * per;
    dy[Z + mass_out] = out * per;
    dy[Z + land_leak] = leak * per;
    dy[Z + shaft_work] = shaft / energy_scale;  // dW/dφ
    const double per_energy = 1.0 / (omega * energy_scale);
    dy[Z + port_enthalpy] = ports * per_energy;
    dy[Z + orifice_loss] = orifices * per_energy;
    dy[Z + tip_loss] = tips * per_energy;
  }

  /// ∂(dy/dφ)/∂y: chambers couple through their pressures (dp_k/dy_k), to their neighbours by the tip
  /// gaps; the mass tallies' rows keep Σ m_k + M_out − M_in a linear invariant of the Jacobian too.
  void jacobian(SUNMatrix J) const {
    const double per = 1.0 / (omega * mass_scale);
    SUNMatZero(J);
    for (int k = 0; k < Z; ++k) {
      const int ahead = k + 1 == Z ? 0 : k + 1, behind = k == 0 ? Z - 1 : k - 1;
      const double dpk = pressure_slope_per_mass[k];
      // ṁ_in = f(p_in − p_k), ṁ_out = f(p_k − p_out).
      const double d_in = -inlet[k].slope * dpk, d_out = outlet[k].slope * dpk;
      SM_ELEMENT_D(J, k, k) += (d_in - d_out) * per;
      SM_ELEMENT_D(J, Z + mass_in, k) += d_in * per;
      SM_ELEMENT_D(J, Z + mass_out, k) += d_out * per;
      // tip k: from behind into k, ∝ p_behind − p_k; tip ahead: from k into ahead, ∝ p_k − p_ahead.
      SM_ELEMENT_D(J, k, behind) += tip_slope[k] * pressure_slope_per_mass[behind] * per;
      SM_ELEMENT_D(J, k, k) -= tip_slope[k] * dpk * per;
      SM_ELEMENT_D(J, k, k) -= tip_slope[ahead] * dpk * per;
      SM_ELEMENT_D(J, k, ahead) += tip_slope[ahead] * pressure_slope_per_mass[ahead] * per;
      // Through the upstream densities.
      const double d_in_rho = inlet_density_term[k], d_out_rho = outlet_density_term[k];
      SM_ELEMENT_D(J, k, k) += (d_in_rho - d_out_rho) * per;
      SM_ELEMENT_D(J, Z + mass_in, k) += d_in_rho * per;
      SM_ELEMENT_D(J, Z + mass_out, k) += d_out_rho * per;
      const int upstream_k = tip_flow[k] >= 0 ? behind : k, upstream_ahead = tip_flow[ahead] >= 0 ? k : ahead;
      SM_ELEMENT_D(J, k, upstream_k) += tip_density_term[k] * per;
      SM_ELEMENT_D(J, k, upstream_ahead) -= tip_density_term[ahead] * per;
    }
  }
};

int network_rhs(sunrealtype phi, N_Vector y, N_Vector dy, void* data) {
  auto* net = static_cast<Network*>(data);
  const double* state = N_VGetArrayPointer(y);
  for (int k = 0; k < net->Z; ++k) {
    if (!(state[k] > 0) || !std::isfinite(state[k])) return 1;  // recoverable: CVODE retries with a smaller step
  }
  net->evaluate(phi, state);
  for (int k = 0; k < net->Z; ++k) {
    if (!(net->volume[static_cast<std::size_t>(k)] > 0)) return 1;
  }
  net->rates(state, N_VGetArrayPointer(dy));
  ++net->rhs_calls;
  return 0;
}

int network_jacobian(sunrealtype phi, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector, N_Vector) {
  auto* net = static_cast<Network*>(data);
  net->evaluate(phi, N_VGetArrayPointer(y));
  net->jacobian(J);
  return 0;
}

/// At most this many integrator steps per flow period (normally a few hundred).
constexpr long max_steps_per_period = 200000;

/// The tallies' accuracy, relative to what a flow period carries.
constexpr double tally_tolerance = 1e-5;

/// Error weights: a chamber's mass to the relative accuracy p_tol/K_eff, K_eff its fluid's effective
/// bulk modulus at its latest pressure (at least the inlet's: a chamber holding vapour keeps the
/// accuracy it had there), so that every chamber's pressure error stays within p_tol whether it holds
/// liquid or air.
int error_weights(N_Vector y, N_Vector weights, void* data) {
  const auto* net = static_cast<const Network*>(data);
  const double* state = N_VGetArrayPointer(y);
  double* w = N_VGetArrayPointer(weights);
  for (int k = 0; k < net->Z; ++k) {
    const double modulus = net->fluid->effective_bulk_modulus(std::max(net->pressure[static_cast<std::size_t>(k)], net->p_in));
    const double relative = std::min(1e-3, net->pressure_tolerance / modulus);
    w[k] = 1.0 / (relative * std::abs(state[k]) + 1e-3 * relative * net->smallest_mass);
  }
  // The tallies to a share of what one flow period carries through the pump: the means they give
  // (delivered flow, powers) are then accurate to that share, whatever the chambers need.
  for (int i = net->Z; i < net->size(); ++i) {
    const double scale = i < net->Z + Network::shaft_work ? net->mass_per_period : net->energy_per_period;
    w[i] = 1.0 / (tally_tolerance * scale);
  }
  return 0;
}

void capture_error(int code, const char* module, const char* function, char* message, void* data) {
  auto* text = static_cast<std::string*>(data);
  *text = strprintf("%s %s (%d): %s", module, function, code, message);
}

/// Owns the SUNDIALS objects of one solve.
struct Cvode {
  SUNContext context = nullptr;
  N_Vector y = nullptr, scratch = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  void* memory = nullptr;
  ~Cvode() {
    if (memory != nullptr) CVodeFree(&memory);
    if (solver != nullptr) SUNLinSolFree(solver);
    if (matrix != nullptr) SUNMatDestroy(matrix);
    if (scratch != nullptr) N_VDestroy(scratch);
    if (y != nullptr) N_VDestroy(y);
    if (context != nullptr) SUNContext_Free(&context);
  }
};


/// The network of the design's chambers (its phase table and constants) for `fluid`.
Result<Network> build_network(const RotorPair& rotors, const RevolutionTable& revolution, const FlowGeometry& flow,
                              const OperatingPoint& op, const LeakageSettings& leakage, const DynamicsSettings& settings,
                              const FluidModel& fluid) {
  const PortTable& ports = flow.port_table;
  const int Z = rotors.tooth_count();
  const std::size_t N = revolution.angle_count();
  if (N == 0 || N % static_cast<std::size_t>(Z - 1) != 0 || ports.angle_count() != N) {
    return Result<Network>::failure(rule::internal_error, "revolution and port tables do not fit the flow period");
  }
  if (!(op.speed_rad_s > 0)) {
    return Result<Network>::failure(rule::dynamics_settings,
                                                  strprintf("speed %g rpm must be positive", op.speed_rad_s / units::rpm));
  }
  const RotorGeometry& g = rotors.geometry();
  Network net;
  net.Z = Z;
  net.s = N / static_cast<std::size_t>(Z - 1);
  net.step_rad = 2 * pi / static_cast<double>(N);
  net.omega = op.speed_rad_s;
  net.width = g.width_m;
  net.fluid = &fluid;
  net.pressure_tolerance = settings.pressure_tolerance_Pa;
  net.p_in = op.inlet_pressure_Pa;
  net.p_out = op.outlet_pressure_Pa;
  net.rho_in = fluid.density(net.p_in);
  net.rho_out = fluid.density(net.p_out);
  net.h_in = fluid.enthalpy(net.p_in);
  net.h_out = fluid.enthalpy(net.p_out);
  net.cd = settings.discharge_coefficient;
  net.critical = settings.critical_flow_number;
  const double nu = op.viscosity_Pa_s / op.density_kg_m3;
  net.kappa_per_dh = std::sqrt(2 / op.density_kg_m3) / nu;
  net.sliver_length = std::max(1e-6, flow.ports.outer_radius_m - flow.ports.inner_radius_m);
  const TipGapLaw constant_part(g.profile_clearance_m, 1.0, op.viscosity_Pa_s, op.density_kg_m3, leakage.tip_inertial_loss,
                                leakage.tip_transition_reynolds);
  net.tip_inertial = constant_part.inertial;
  net.tip_transition = leakage.tip_transition_reynolds;

  // Chamber 0's cycle by phase, from the tables (cell (j, k) is phase j + k·s, one wrap at most).
  PhaseTable& table = net.table;
  table.cycle = net.s * static_cast<std::size_t>(Z);
  const std::size_t C = table.cycle;
  table.volume_m3.assign(C, 0);
  table.volume_rate_m3.assign(C, 0);
  table.inlet_area_m2.assign(C, 0);
  table.outlet_area_m2.assign(C, 0);
  table.tip_viscous.assign(C, 0);
  table.tip_reynolds_per_flow.assign(C, 0);
  table.side.assign(C, PortSide::none);
  std::vector<bool> filled(C, false);
  const double radius_cap = 100 * g.lobe_centre_radius_m;
  for (std::size_t j = 0; j < N; ++j) {
    for (int k = 0; k < Z; ++k) {
      std::size_t u = j + static_cast<std::size_t>(k) * net.s;
      if (u >= C) u -= C;
      if (filled[u]) continue;
      filled[u] = true;
      const std::size_t cell = j * static_cast<std::size_t>(Z) + static_cast<std::size_t>(k);
      table.volume_m3[u] = revolution.chamber_volume_m3[cell];
      table.volume_rate_m3[u] = g.width_m * revolution.chamber_area_rate_m2_per_rad[cell] * net.step_rad;
      table.inlet_area_m2[u] = ports.inlet_overlap_m2[ports.index(j, k)];
      table.outlet_area_m2[u] = ports.outlet_overlap_m2[ports.index(j, k)];
      table.side[u] = ports.pressure_side[ports.index(j, k)];
      const double inverse = 1.0 / g.lobe_radius_m + rotors.inner().curvature(rotors.contact_parameter_rad(k, revolution.shaft_angle_rad[j]));
      const double radius = inverse > 1.0 / radius_cap ? 1.0 / inverse : radius_cap;
      const TipGapLaw law(g.profile_clearance_m, radius, op.viscosity_Pa_s, op.density_kg_m3, leakage.tip_inertial_loss,
                          leakage.tip_transition_reynolds);
      table.tip_viscous[u] = law.viscous;
      table.tip_reynolds_per_flow[u] = law.reynolds_per_flow;
    }
  }
  if (std::find(filled.begin(), filled.end(), false) != filled.end()) {
    return Result<Network>::failure(rule::internal_error, "a phase of the chamber cycle is not in the tables");
  }
  const double v_max = *std::max_element(table.volume_m3.begin(), table.volume_m3.end());
  if (!(*std::min_element(table.volume_m3.begin(), table.volume_m3.end()) > 0)) {
    return Result<Network>::failure(rule::dynamics_solver, "a chamber's volume in the revolution table is not positive: no chamber "
                                                           "pressure can be defined there");
  }
  net.mass_scale = op.density_kg_m3 * v_max;
  net.energy_scale = std::max(net.p_out, 1e5) * v_max;
  for (auto* v : {&net.volume, &net.volume_rate_per_rad, &net.density, &net.pressure, &net.pressure_slope_per_mass, &net.enthalpy,
                  &net.tip_flow, &net.tip_slope, &net.tip_guess, &net.phase_fraction, &net.inlet_density_term,
                  &net.outlet_density_term, &net.tip_density_term}) {
    v->assign(static_cast<std::size_t>(Z), 0.0);
  }
  net.inlet.assign(static_cast<std::size_t>(Z), {});
  net.outlet.assign(static_cast<std::size_t>(Z), {});
  net.phase_node.assign(static_cast<std::size_t>(Z), 0);
  net.land.assign(static_cast<std::size_t>(Z), 0);

  net.smallest_mass = op.density_kg_m3 * *std::min_element(table.volume_m3.begin(), table.volume_m3.end()) / net.mass_scale;
  // One flow period displaces (A_max − A_min)·H; the energy scale is that volume at the larger of Δp
  // and the outlet pressure.
  const auto [v_low, v_high] = std::minmax_element(table.volume_m3.begin(), table.volume_m3.end());
  const double displaced = *v_high - *v_low;
  net.mass_per_period = std::max(1e-12, op.density_kg_m3 * displaced / net.mass_scale);
  net.energy_per_period = std::max(1e-12, std::max(net.p_out - net.p_in, 0.1 * net.p_out) * displaced / net.energy_scale);
  return net;
}

/// The scaled masses of every chamber at φ = 0 full at its pressure side's port pressure (the start).
void starting_state(const Network& net, const PortTable& ports, const RevolutionTable& revolution, double* y, std::vector<double>& pressures) {
  for (int k = 0; k < net.Z; ++k) {
    const double p = ports.pressure_side[ports.index(0, k)] == PortSide::outlet ? net.p_out : net.p_in;
    y[k] = net.fluid->density(p) * revolution.chamber_volume_m3[static_cast<std::size_t>(k)] / net.mass_scale;
    pressures[static_cast<std::size_t>(k)] = p;
  }
  for (int i = net.Z; i < net.size(); ++i) y[i] = 0;
}

}  // namespace

double dynamics_jacobian_mismatch(const RotorPair& rotors, const RevolutionTable& revolution, const FlowGeometry& flow,
                                  const OperatingPoint& op, const LeakageSettings& leakage, const DynamicsSettings& settings,
                                  double shaft_angle_rad, const std::vector<double>& pressure_offsets_Pa) {
  auto properties = resolve_fluid(settings, op);
  if (!properties) return -1;
  const FluidModel fluid(*properties);
  auto built = build_network(rotors, revolution, flow, op, leakage, settings, fluid);
  if (!built) return -1;
  Network net = std::move(built).value();
  const int n = net.size();
  std::vector<double> y(static_cast<std::size_t>(n));
  starting_state(net, flow.port_table, revolution, y.data(), net.pressure);
  // Masses at the chambers' volumes at φ: the inlet pressure plus the offsets (tip gaps and orifices
  // all see a pressure difference).
  net.evaluate(shaft_angle_rad, y.data());
  for (int k = 0; k < net.Z; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const double p = std::max(fluid.floor_pressure_Pa() * 1.5, net.p_in + (i < pressure_offsets_Pa.size() ? pressure_offsets_Pa[i] : 0.0));
    y[i] = fluid.density(p) * net.volume[i] / net.mass_scale;
    net.pressure[i] = p;
  }
  SUNContext context = nullptr;
  SUNContext_Create(nullptr, &context);
  SUNMatrix J = SUNDenseMatrix(n, n, context);
  net.evaluate(shaft_angle_rad, y.data());
  net.jacobian(J);
  std::vector<double> up(static_cast<std::size_t>(n)), down(static_cast<std::size_t>(n));
  // Each row against its own largest entry: a chamber's small terms (its tip gaps' density terms)
  // are not hidden behind another chamber's stiff orifice.
  const int rows = net.Z + 2;  // the chambers and the two mass tallies (the others have no Jacobian rows)
  std::vector<double> row_scale(static_cast<std::size_t>(rows), 0.0), row_worst(static_cast<std::size_t>(rows), 0.0);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < n; ++j) row_scale[static_cast<std::size_t>(i)] = std::max(row_scale[static_cast<std::size_t>(i)], std::abs(SM_ELEMENT_D(J, i, j)));
  }
  for (int j = 0; j < net.Z; ++j) {
    std::vector<double> plus = y, minus = y;
    const double h = 1e-7 * y[static_cast<std::size_t>(j)];
    plus[static_cast<std::size_t>(j)] += h;
    minus[static_cast<std::size_t>(j)] -= h;
    net.evaluate(shaft_angle_rad, plus.data());
    net.rates(plus.data(), up.data());
    net.evaluate(shaft_angle_rad, minus.data());
    net.rates(minus.data(), down.data());
    for (int i = 0; i < rows; ++i) {
      const double numeric = (up[static_cast<std::size_t>(i)] - down[static_cast<std::size_t>(i)]) / (2 * h);
      row_worst[static_cast<std::size_t>(i)] = std::max(row_worst[static_cast<std::size_t>(i)], std::abs(numeric - SM_ELEMENT_D(J, i, j)));
    }
  }
  double worst = 0;
  for (int i = 0; i < rows; ++i) {
    if (row_scale[static_cast<std::size_t>(i)] > 0) worst = std::max(worst, row_worst[static_cast<std::size_t>(i)] / row_scale[static_cast<std::size_t>(i)]);
  }
  SUNMatDestroy(J);
  SUNContext_Free(&context);
  return worst;
}

Result<ChamberDynamicsResult> evaluate_chamber_dynamics(const RotorPair& rotors, const RevolutionTable& revolution,
                                                        const FlowGeometry& flow, const OperatingPoint& op,
                                                        const LeakageSettings& leakage, const DynamicsSettings& settings,
                                                        double face_leakage_m3_s) {
  auto properties = resolve_fluid(settings, op);
  if (!properties) return properties.diagnostics();
  const FluidModel fluid(*properties);
  auto built = build_network(rotors, revolution, flow, op, leakage, settings, fluid);
  if (!built) return built.diagnostics();
  Network net = std::move(built).value();
  const PortTable& ports = flow.port_table;
  const int Z = net.Z;
  const std::size_t N = revolution.angle_count();
  const std::size_t C = net.table.cycle;
  const PhaseTable& table = net.table;
  const RotorGeometry& g = rotors.geometry();

  // CVODE, BDF with a dense direct solver and the analytic Jacobian.
  Cvode cv;
  std::string solver_message;
  auto fail = [&](const char* what) {
    return Result<ChamberDynamicsResult>::failure(
        rule::dynamics_solver, strprintf("%s%s%s", what, solver_message.empty() ? "" : ": ", solver_message.c_str()));
  };
  if (SUNContext_Create(nullptr, &cv.context) != 0) return fail("SUNDIALS context");
  const int n = net.size();
  cv.y = N_VNew_Serial(n, cv.context);
  cv.scratch = N_VNew_Serial(n, cv.context);
  double* y = N_VGetArrayPointer(cv.y);
  // Start: every chamber at its pressure side's port pressure.
  starting_state(net, ports, revolution, y, net.pressure);
  cv.memory = CVodeCreate(CV_BDF, cv.context);
  if (cv.memory == nullptr) return fail("CVodeCreate");
  CVodeSetErrHandlerFn(cv.memory, capture_error, &solver_message);
  if (CVodeInit(cv.memory, network_rhs, 0.0, cv.y) != CV_SUCCESS) return fail("CVodeInit");
  if (CVodeWFtolerances(cv.memory, error_weights) != CV_SUCCESS) return fail("CVodeWFtolerances");
  CVodeSetUserData(cv.memory, &net);
  cv.matrix = SUNDenseMatrix(n, n, cv.context);
  cv.solver = SUNLinSol_Dense(cv.y, cv.matrix, cv.context);
  if (CVodeSetLinearSolver(cv.memory, cv.solver, cv.matrix) != CV_SUCCESS) return fail("CVodeSetLinearSolver");
  CVodeSetJacFn(cv.memory, network_jacobian);
  const double period = static_cast<double>(net.s) * net.step_rad;
  CVodeSetMaxStep(cv.memory, 0.25 * period);
  CVodeSetMaxNumSteps(cv.memory, 100000);
  // A fresh Jacobian and its factorisation at every step: the effective bulk modulus can change a
  // thousandfold within a step where air comes out of solution, and for a few chambers both are cheap
  // (measured: a third fewer steps and a quarter less time than CVODE's default reuse, with air).
  CVodeSetLSetupFrequency(cv.memory, 1);
  CVodeSetJacEvalFrequency(cv.memory, 1);

  // Periods until m_k(φ + T) = m_{k+1}(φ); each period's samples at the table's angles.
  const std::size_t s = net.s;
  std::vector<double> start(static_cast<std::size_t>(n)), samples(s * static_cast<std::size_t>(n));
  ChamberDynamicsResult result;
  result.chamber_count = Z;
  result.fluid = *properties;
  ChamberPressureExtreme period_peak, period_low;
  double residual = 0;
  bool periodic = false;
  int periods = 0;
  double t = 0;
  auto track = [&](double phi, const double* state, ChamberPressureExtreme& hi, ChamberPressureExtreme& lo) {
    net.evaluate(phi, state);
    for (int k = 0; k < Z; ++k) {
      const double p = net.pressure[static_cast<std::size_t>(k)];
      if (p > hi.pressure_Pa) hi = {p, phi, k};
      if (p < lo.pressure_Pa) lo = {p, phi, k};
    }
  };
  while (periods < settings.max_periods) {
    const double t0 = static_cast<double>(periods) * period, t1 = t0 + period;
    std::copy(y, y + n, start.begin());
    period_peak = {-1e300, 0, 0};
    period_low = {1e300, 0, 0};
    std::copy(y, y + n, samples.begin());
    track(t0, y, period_peak, period_low);
    std::size_t next_sample = 1;
    CVodeSetStopTime(cv.memory, t1);
    long steps_this_period = 0;
    for (;;) {
      const int flag = CVode(cv.memory, t1, cv.y, &t, CV_ONE_STEP);
      if (flag < 0) return fail("CVODE failed");
      if (++steps_this_period > max_steps_per_period) {
        return Result<ChamberDynamicsResult>::failure(
            rule::dynamics_solver, strprintf("more than %ld integrator steps in flow period %d (at %.4g deg): the chamber pressures "
                                             "change too abruptly to follow",
                                             max_steps_per_period, periods + 1, t / units::degree));
      }
      while (next_sample < s && t0 + static_cast<double>(next_sample) * net.step_rad <= t) {
        const double at = t0 + static_cast<double>(next_sample) * net.step_rad;
        if (CVodeGetDky(cv.memory, at, 0, cv.scratch) != CV_SUCCESS) return fail("CVodeGetDky");
        std::copy(N_VGetArrayPointer(cv.scratch), N_VGetArrayPointer(cv.scratch) + n, samples.begin() + static_cast<long>(next_sample * static_cast<std::size_t>(n)));
        ++next_sample;
      }
      track(t, y, period_peak, period_low);
      if (flag == CV_TSTOP_RETURN || t >= t1) break;
    }
    ++periods;
    // Chamber k now against chamber k + 1 a period ago (the same phase), as the pressure change its
    // mass change makes at the effective bulk modulus (at least the inlet's).
    residual = 0;
    net.evaluate(t1, y);
    for (int k = 0; k < Z; ++k) {
      const auto ahead = static_cast<std::size_t>(k + 1 == Z ? 0 : k + 1);
      const double modulus = fluid.effective_bulk_modulus(std::max(net.pressure[static_cast<std::size_t>(k)], net.p_in));
      residual = std::max(residual, std::abs(y[k] - start[ahead]) / start[ahead] * modulus);
    }
    if (periods >= 2 && residual <= settings.periodic_tolerance_Pa) {
      periodic = true;
      break;
    }
  }
  if (!periodic) {
    return Result<ChamberDynamicsResult>::failure(
        rule::dynamics_solver, strprintf("no periodic steady state after %d flow periods: chamber states still change by %.3g bar "
                                         "per period (periodic tolerance %.3g bar)",
                                         periods, residual / units::bar, settings.periodic_tolerance_Pa / units::bar));
  }
  // The last period, relabelled: base chamber k at φ_r (r < s) is recorded chamber (k − P) mod Z at
  // t0 + φ_r; chamber k at φ_{a·s + r} is base chamber (k + a) mod Z at φ_r.
  const int P = periods - 1;
  const double t0 = static_cast<double>(P) * period;
  auto recorded = [&](int base_chamber) { return ((base_chamber - P) % Z + Z) % Z; };
  result.shaft_angle_rad = revolution.shaft_angle_rad;
  const std::size_t cells = N * static_cast<std::size_t>(Z);
  result.chamber_pressure_Pa.assign(cells, 0);
  result.chamber_void_fraction.assign(cells, 0);
  result.inlet_port_flow_m3_s.assign(cells, 0);
  result.outlet_port_flow_m3_s.assign(cells, 0);
  result.delivered_flow_m3_s.assign(N, 0);
  result.inlet_flow_m3_s.assign(N, 0);
  result.shaft_torque_Nm.assign(N, 0);
  std::vector<double> base_delivered(s), base_torque(s);
  std::size_t below_saturation = 0, vapour = 0;
  double max_void = 0;
  const double p_sat = properties->air_saturation_pressure_Pa;
  for (std::size_t r = 0; r < s; ++r) {
    const double* state = &samples[r * static_cast<std::size_t>(n)];
    net.evaluate(t0 + static_cast<double>(r) * net.step_rad, state);
    double out = 0, in = 0, torque = 0;
    bool any_below = false, any_vapour = false;
    for (int kr = 0; kr < Z; ++kr) {
      const auto i = static_cast<std::size_t>(kr);
      out += net.outlet[i].mass_flow;
      in += net.inlet[i].mass_flow;
      torque -= net.pressure[i] * net.volume_rate_per_rad[i];
      any_below = any_below || net.pressure[i] < p_sat;
      any_vapour = any_vapour || !(net.density[i] > fluid.floor_density());
    }
    below_saturation += any_below && properties->air_solubility > 0 ? 1 : 0;
    vapour += any_vapour ? 1 : 0;
    base_delivered[r] = out / net.rho_out - face_leakage_m3_s;
    base_torque[r] = torque;
    for (std::size_t a = 0; a + 1 < static_cast<std::size_t>(Z); ++a) {
      const std::size_t j = a * s + r;
      result.delivered_flow_m3_s[j] = base_delivered[r];
      result.inlet_flow_m3_s[j] = in / net.rho_in - face_leakage_m3_s * net.rho_out / net.rho_in;
      result.shaft_torque_Nm[j] = torque;
      for (int k = 0; k < Z; ++k) {
        const auto kr = static_cast<std::size_t>(recorded(static_cast<int>((static_cast<std::size_t>(k) + a) % static_cast<std::size_t>(Z))));
        const std::size_t cell = result.index(j, k);
        result.chamber_pressure_Pa[cell] = net.pressure[kr];
        result.chamber_void_fraction[cell] = fluid.void_fraction(net.density[kr], net.pressure[kr]);
        result.inlet_port_flow_m3_s[cell] = net.inlet[kr].mass_flow / net.rho_in;
        result.outlet_port_flow_m3_s[cell] = net.outlet[kr].mass_flow / net.rho_out;
        max_void = std::max(max_void, result.chamber_void_fraction[cell]);
      }
    }
  }

  // Summary from the period's tallies (exact integrals of the ODE's own flows).
  ChamberDynamicsSummary& sum = result.summary;
  const double revs_per_period = 1.0 / static_cast<double>(Z - 1);
  const double period_time = period / net.omega;
  auto tally = [&](int which) { return y[Z + which] - start[static_cast<std::size_t>(Z + which)]; };
  const double mass_in = tally(Network::mass_in) * net.mass_scale, mass_out = tally(Network::mass_out) * net.mass_scale;
  const double land_leak = tally(Network::land_leak) * net.mass_scale;
  sum.mass_in_kg_per_rev = mass_in / revs_per_period;
  sum.mass_out_kg_per_rev = mass_out / revs_per_period;
  double chamber_change = 0, energy_change = 0;
  {
    // Stored energy Σ m·(h − p/ρ) at the period's start (chambers as they were) and end.
    auto energy_at = [&](double phi, const double* state) {
      net.evaluate(phi, state);
      double e = 0, m = 0;
      for (int k = 0; k < Z; ++k) {
        const auto i = static_cast<std::size_t>(k);
        const double mass = state[k] * net.mass_scale;
        m += mass;
        e += mass * (net.enthalpy[i] - net.pressure[i] / net.density[i]);
      }
      return std::pair{e, m};
    };
    const auto [e0, m0] = energy_at(t0, start.data());
    const auto [e1, m1] = energy_at(t0 + period, y);
    energy_change = e1 - e0;
    chamber_change = m1 - m0;
  }
  sum.mass_residual = mass_in > 0 ? (mass_in - mass_out - chamber_change) / mass_in : 0.0;
  sum.theoretical_flow_m3_s = 0;
  for (double rate : flow.outlet_area_rate_real_ports) sum.theoretical_flow_m3_s += rate;
  sum.theoretical_flow_m3_s *= net.omega * g.width_m / static_cast<double>(flow.outlet_area_rate_real_ports.size());
  sum.face_leakage_m3_s = face_leakage_m3_s;
  sum.delivered_flow_m3_s = mass_out / period_time / net.rho_out - face_leakage_m3_s;
  sum.inlet_flow_m3_s = mass_in / period_time / net.rho_in - face_leakage_m3_s * net.rho_out / net.rho_in;
  sum.land_tip_leakage_m3_s = land_leak / period_time / net.rho_out;
  const double q_th = sum.theoretical_flow_m3_s;
  sum.volumetric_efficiency = q_th > 0 ? sum.delivered_flow_m3_s / q_th : 0.0;
  sum.leakage_share = q_th > 0 ? (sum.land_tip_leakage_m3_s + face_leakage_m3_s) / q_th : 0.0;
  // Filling: the chamber at the node where its inlet overlap has just closed (the first zero after the
  // open run), against a chamber of that volume full of inlet fluid.
  {
    std::size_t close = C;
    for (std::size_t u = 0; u < C && close == C; ++u) {
      const std::size_t before = u == 0 ? C - 1 : u - 1;
      if (table.inlet_area_m2[before] > 0 && !(table.inlet_area_m2[u] > 0)) close = u;
    }
    if (close < C) {
      const auto k = static_cast<int>(close / s);
      const std::size_t r = close - static_cast<std::size_t>(k) * s;
      const double mass = samples[r * static_cast<std::size_t>(n) + static_cast<std::size_t>(recorded(k))] * net.mass_scale;
      const double deficit = net.rho_in * table.volume_m3[close] - mass;  // per chamber, per flow period
      sum.filling_share = q_th > 0 ? deficit / (net.rho_in * q_th * period_time) : 0.0;
    }
  }
  sum.compression_share = 1 - sum.volumetric_efficiency - sum.leakage_share - sum.filling_share;
  auto relabel = [&](ChamberPressureExtreme e) {
    const double angle = e.shaft_angle_rad - t0;
    return ChamberPressureExtreme{e.pressure_Pa, std::fmod(angle + 2 * pi, 2 * pi), ((e.chamber + P) % Z + Z) % Z};
  };
  sum.peak = relabel(period_peak);
  sum.minimum = relabel(period_low);
  const auto [q_low, q_high] = std::minmax_element(base_delivered.begin(), base_delivered.end());
  sum.delivered_flow_ripple_m3_s = *q_high - *q_low;
  for (std::size_t m = 0; m < sum.delivered_flow_harmonics_m3_s.size(); ++m) {
    if (2 * (m + 1) >= s) break;  // at or beyond the samples' Nyquist limit: left 0
    std::complex<double> c = 0;
    for (std::size_t r = 0; r < s; ++r) {
      c += base_delivered[r] * std::polar(1.0, -2 * pi * static_cast<double>((m + 1) * r) / static_cast<double>(s));
    }
    sum.delivered_flow_harmonics_m3_s[m] = 2 * std::abs(c) / static_cast<double>(s);
  }
  const auto [t_low, t_high] = std::minmax_element(base_torque.begin(), base_torque.end());
  sum.shaft_torque_ripple_Nm = *t_high - *t_low;
  sum.below_saturation_share = static_cast<double>(below_saturation) / static_cast<double>(s);
  sum.vapour_share = static_cast<double>(vapour) / static_cast<double>(s);
  sum.max_void_fraction = max_void;
  const double energy_per_time = net.energy_scale / period_time;
  sum.shaft_power_W = tally(Network::shaft_work) * energy_per_time;
  sum.mean_shaft_torque_Nm = sum.shaft_power_W / net.omega;
  sum.hydraulic_power_W = tally(Network::port_enthalpy) * energy_per_time;
  sum.orifice_dissipation_W = tally(Network::orifice_loss) * energy_per_time;
  sum.tip_dissipation_W = tally(Network::tip_loss) * energy_per_time;
  sum.energy_residual_W =
      sum.shaft_power_W - sum.hydraulic_power_W - sum.orifice_dissipation_W - sum.tip_dissipation_W - energy_change / period_time;

  ChamberDynamicsSolverStats& stats = result.solver;
  stats.periods = periods;
  stats.periodic_residual_Pa = residual;
  long value = 0;
  CVodeGetNumSteps(cv.memory, &value);
  stats.steps = value;
  stats.rhs_evaluations = net.rhs_calls;
  CVodeGetNumJacEvals(cv.memory, &value);
  stats.jacobian_evaluations = value;
  CVodeGetNumNonlinSolvConvFails(cv.memory, &value);
  stats.newton_failures = value;
  CVodeGetNumErrTestFails(cv.memory, &value);
  stats.error_test_failures = value;
  return result;
}

}  // namespace gerotor
