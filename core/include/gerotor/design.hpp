// The design of a gerotor pump as plain data, in SI units: rotor geometry, operating point and the
// numerical resolution of the analysis. Conventions (docs/geometry.md §Conventions):
//   - Z teeth (lobes) on the outer rotor, Z−1 on the inner rotor;
//   - fixed frame: inner-rotor centre at the origin, outer-rotor centre at (+e, 0), so the line of
//     centres is the x axis and the pitch point lies at (−(Z−1)e, 0);
//   - both rotors turn counterclockwise seen from +z (the port-plate side), ω_ext = (Z−1)/Z · ω_int.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "gerotor/units.hpp"

namespace gerotor {

enum class OuterRotorKind {
  circular_arc,  ///< Z arcs of radius S on the R2 circle, linked by the root circle G
  conjugate,     ///< exact envelope of the inner profile in the outer rotor's frame
};

struct RotorGeometry {
  int tooth_count = 0;               ///< Z, teeth of the outer rotor (inner rotor has Z−1)
  double lobe_centre_radius_m = 0;   ///< R2, radius of the circle of outer lobe-arc centres
  double eccentricity_m = 0;         ///< e, distance between the rotor centres
  double lobe_radius_m = 0;          ///< S, generating circle = outer lobe-arc radius
  OuterRotorKind outer_kind = OuterRotorKind::circular_arc;
  double root_radius_m = 0;          ///< G, outer root circle (circular-arc outer rotor only)
  double width_m = 0;                ///< H, axial thickness of both rotors
  double bore_diameter_m = 0;        ///< shaft bore of the inner rotor
  double outer_diameter_m = 0;       ///< outside diameter of the outer rotor
  double profile_clearance_m = 0;    ///< jp, inter-profile clearance
  double axial_clearance_m = 0;      ///< jc, axial clearance, rotor face to cover
  double outer_diameter_clearance_m = 0;  ///< radial clearance of the outer rotor in its housing (0: film not modelled)
  double keyway_width_m = 0;         ///< keyway in the inner rotor's bore, on its +x side (0: none; CAD only)
  double keyway_depth_m = 0;         ///< radial depth of the keyway beyond the bore

  /// r1 = (Z−1)e, inner (fixed) pitch circle.
  [[nodiscard]] double inner_pitch_radius_m() const { return (tooth_count - 1) * eccentricity_m; }
  /// r2 = Z·e, outer (rolling) pitch circle.
  [[nodiscard]] double outer_pitch_radius_m() const { return tooth_count * eccentricity_m; }
};

struct OperatingPoint {
  double inlet_pressure_Pa = 1.2 * units::bar;
  double outlet_pressure_Pa = 6.5 * units::bar;
  double speed_rad_s = 11250 * units::rpm;  ///< ω_int, shaft (inner rotor) speed
  double viscosity_Pa_s = 1e-3;             ///< μ, dynamic viscosity
  double density_kg_m3 = 800;               ///< ρ
};

struct Resolution {
  double angular_step_rad = 1.0 * units::degree;  ///< shaft-angle step of the revolution table
  int profile_samples_per_tooth = 96;             ///< polyline samples per inner tooth (drawings, clipping)
  /// Conjugate root: touching points per outer gap, minus one (law of gearing, uniform in the inner
  /// tooth's parameter u over the part of the tooth that generates the root). Files written before the
  /// law of gearing also carry `envelope_positions`, read and ignored.
  int envelope_samples_per_tooth = 512;
};

/// Kidney ports in the port plate (fixed frame). Angular edges are rays from the outer centre; by
/// default each edge sits where the chamber at its extreme volume (largest at 0°, smallest at 180°)
/// just touches it, so that chamber is sealed exactly at the extreme ("minimal land"). Positive extra
/// land widens both lands; advance moves an opening edge earlier, delay moves a closing edge later.
/// Radial bounds: the inner rotor's root circle (about the inner centre) and the outer rotor's root
/// circle (about the outer centre), unless given (0 = from the rotors).
struct PortSettings {
  double extra_land_rad = 0;             ///< added to each of the two sealing lands (split evenly on its sides)
  double outlet_open_advance_rad = 0;    ///< outlet opens earlier (edge near 0° moves back)
  double outlet_close_delay_rad = 0;     ///< outlet closes later (edge near 180° moves on)
  double inlet_open_advance_rad = 0;     ///< inlet opens earlier (edge near 180° moves back)
  double inlet_close_delay_rad = 0;      ///< inlet closes later (edge near 360° moves on)
  double inner_radius_m = 0;             ///< inner radial bound about the inner centre (0: inner root circle)
  double outer_radius_m = 0;             ///< outer radial bound about the outer centre (0: outer root circle)
};

/// Leakage models: "paper" as in the paper's Sect. 3.2, "refined" beyond it (docs/flow-models.md §Leakage:
/// the paper's model, §Leakage: the refined model).
enum class LeakageModel {
  paper,    ///< Eq. 4 (inviscid vena contracta, contraction Cc) and Eqs. 5–7 (Poiseuille, land b from bore to OD)
  refined,  ///< beyond the paper: viscous + inertial tip-gap flow (fitted to CFD) and face films over the rotor faces
};

struct LeakageSettings {
  LeakageModel model = LeakageModel::paper;  ///< the model whose real flow and η_vol are headlined
  double contraction_coefficient = 0.61;     ///< Cc in A_vc = H·Cc·jp (jp − H_p = Cc·jp; sharp 2-D slot ≈ 0.61)
  double tip_inertial_loss = 0.9;            ///< K: share of the throat's dynamic head lost (refined tip gap)
  double tip_transition_reynolds = 3.0;      ///< c in the inertial weight Re*/(Re* + c) (refined tip gap)
};

/// Rotor materials of the contact model (docs/contact-mechanics.md §Materials): a small table of
/// Young's moduli and Poisson's ratios, or "custom" with both given in the design file.
enum class RotorMaterial {
  steel,           ///< wrought steel
  sintered_steel,  ///< powder-metallurgy Fe-Cu-C steel, the usual gerotor material
  aluminium,       ///< wrought aluminium alloy
  peek,            ///< polyether ether ketone
  pom,             ///< polyoxymethylene (acetal)
  custom,          ///< E and ν from the design file
};

/// Which contact model the headline contact results (summary maxima, study metrics) use.
enum class ContactLoadModel {
  load_sharing,    ///< the contacts whose gaps close share the load by their Hertz compliance
  single_contact,  ///< the one contact that closes first on the driving side carries it all
};

/// Contact mechanics settings (docs/contact-mechanics.md). The defaults leave existing design files as
/// they are: a file without a "contact" section reads as these, and they are not written.
struct ContactSettings {
  RotorMaterial inner_material = RotorMaterial::steel;
  RotorMaterial outer_material = RotorMaterial::steel;
  double inner_youngs_modulus_Pa = 0;  ///< custom material only (0 otherwise)
  double inner_poisson_ratio = 0;      ///< custom material only (0 otherwise)
  double outer_youngs_modulus_Pa = 0;
  double outer_poisson_ratio = 0;
  double friction_coefficient = 0.05;  ///< Coulomb friction at the lobe contacts (lubricated steel)
  ContactLoadModel load_model = ContactLoadModel::load_sharing;
  bool operator==(const ContactSettings&) const = default;
};

enum class BoreCondition {
  inlet,   ///< the bore is vented to the inlet (the usual case: a drilled shaft or a suction-side bore)
  drain,   ///< the bore drains to a case at drain_pressure_Pa
  sealed,  ///< the bore is closed: a floating cavity, no net flow into it
};

/// The face films' settings (docs/face-films.md): the bore's condition, and the mesh. The defaults
/// leave existing design files as they are: a file without a "face_films" section reads as these,
/// and they are not written.
struct FaceFilmSettings {
  int columns = 360;               ///< mesh nodes round each face (polar angle)
  int layers = 13;                 ///< mesh nodes across each face, profile to bore or outside diameter
  /// Layers graded towards both edges: the middle cells' width over the edge cells' (1: uniform). The
  /// film's gradients gather at the profile, next to the transition contacts.
  double edge_refinement = 8;
  int angles_per_period = 6;       ///< shaft angles solved over one period 2π/(Z−1)
  BoreCondition bore = BoreCondition::inlet;
  double drain_pressure_Pa = 1e5;  ///< bore pressure for BoreCondition::drain (absolute)
  /// The rotors' axial position in their end play, towards the port plate: the port-plate films' gap
  /// is jc − offset, the cover films' jc + offset (both rotors alike).
  double axial_offset_m = 0;
  /// The outer rotor's journal in its housing (journal_bearing.hpp): the composite RMS roughness of
  /// rotor and bore, and the asperities' friction coefficient in mixed and boundary lubrication.
  double journal_roughness_m = 0.4e-6;
  double journal_boundary_friction = 0.1;
  bool operator==(const FaceFilmSettings&) const = default;
};

/// The fluids of the chamber-dynamics model (docs/chamber-dynamics.md §Fluids): each preset gives the
/// compressibility, vapour pressure and air solubility of its fluid; "custom" takes them from the
/// design file. Density and viscosity always come from the operating point.
enum class FluidKind {
  hydraulic_oil_vg32,  ///< ISO VG 32 mineral hydraulic oil at 40 °C
  jet_fuel,            ///< Jet A / JP-8 kerosene at 40 °C
  hot_engine_oil,      ///< SAE 5W-30 engine oil at 110 °C
  water_glycol,        ///< 50/50 ethylene glycol–water coolant at 90 °C
  custom,              ///< every property from the design file
};

/// Chamber pressure dynamics (docs/chamber-dynamics.md): the fluid, the ports' orifice law and the
/// solver's controls. The defaults leave existing design files as they are: a file without a
/// "dynamics" section reads as these, and they are not written.
struct DynamicsSettings {
  FluidKind fluid = FluidKind::hydraulic_oil_vg32;
  /// Custom fluid only (0 otherwise): the liquid's tangent bulk modulus at 1 atm, its growth with
  /// pressure dK/dp, its vapour pressure and its air solubility (Ostwald coefficient: volume of air
  /// dissolved per volume of liquid at saturation).
  double bulk_modulus_Pa = 0;
  double bulk_modulus_pressure_slope = 0;
  double vapour_pressure_Pa = 0;
  double air_solubility = 0;
  /// Undissolved (entrained) air, as a volume fraction of the fluid at 1 atm.
  double free_air_fraction = 0;
  /// Polytropic index of the air's compression (1: isothermal, 1.4: adiabatic).
  double polytropic_index = 1;
  /// The pressure at which the liquid was saturated with air (a tank at 1 atm): below it, dissolved air
  /// comes out of solution at equilibrium (Henry's law). 0: no air release.
  double air_saturation_pressure_Pa = 101325;
  /// The ports' orifice law: the discharge coefficient of a fully turbulent jet, and the critical flow
  /// number λ = d_h·sqrt(2Δp/ρ)/ν at which the jet turns turbulent (the coefficient is Cd·tanh(2λ/λ_crit)).
  double discharge_coefficient = 0.7;
  double critical_flow_number = 1000;
  /// The solver: the pressure error allowed in each chamber (CVODE's local error test), and the
  /// greatest change of any chamber's state over a flow period that counts as periodic, in the same
  /// pressure terms; at most max_periods flow periods.
  double pressure_tolerance_Pa = 200;
  double periodic_tolerance_Pa = 2000;
  int max_periods = 60;
  bool operator==(const DynamicsSettings&) const = default;
};

enum class ToleranceDistribution {
  normal,   ///< Gaussian with σ = t/3: ±t is the ±3σ process spread (99.73 % of parts inside)
  uniform,  ///< uniform on [nominal − t, nominal + t]
};

/// A manufacturing (or operating) tolerance of one parameter, for Monte Carlo tolerance analysis.
struct Tolerance {
  std::string parameter;  ///< a study parameter (parameters.hpp), e.g. "e", "S", "jp", "jc"
  ToleranceDistribution distribution = ToleranceDistribution::normal;
  double plus_minus_si = 0;  ///< t, in SI (m, Pa, rad/s, …)
};

struct Design {
  std::string name;
  std::string description;
  RotorGeometry geometry;
  OperatingPoint operating;
  Resolution resolution;
  PortSettings ports;
  LeakageSettings leakage;
  ContactSettings contact;
  FaceFilmSettings face_films;
  DynamicsSettings dynamics;
  std::vector<Tolerance> tolerances;  ///< used by the tolerance analysis only
  /// Each number exactly as the design file gave it, in file units, by key path
  /// ("geometry.eccentricity_mm"). Several decimals can convert to the same SI double; the writer
  /// writes the one that was read while the SI value is still the one it gave, so that saving never
  /// changes what the user typed. Not a parameter: nothing else reads it.
  std::map<std::string, double> numbers_as_read;
};

const char* to_string(LeakageModel model);

const char* to_string(OuterRotorKind kind);

const char* to_string(ToleranceDistribution distribution);

const char* to_string(RotorMaterial material);

const char* to_string(ContactLoadModel model);

const char* to_string(FluidKind fluid);

}  // namespace gerotor
