// The library's entry point: check() a design against every rule, analyze() it in full.
//
// An Analysis is immutable and owns everything it was computed from: the design, the rotor pair and
// every result (geometry over a revolution, ports and port table, flows, leakages, η_vol, torques,
// efficiencies). Copies share one state (a shared pointer to const), so an Analysis is cheap to copy
// and can be handed to worker threads (CAD, drawings) while the caller keeps using it.
#pragma once

#include <memory>

#include "gerotor/chamber_dynamics.hpp"
#include "gerotor/contact.hpp"
#include "gerotor/design.hpp"
#include "gerotor/face_film.hpp"
#include "gerotor/journal_bearing.hpp"
#include "gerotor/flow.hpp"
#include "gerotor/geometric_analysis.hpp"
#include "gerotor/ports.hpp"
#include "gerotor/result.hpp"
#include "gerotor/rotor_pair.hpp"
#include "gerotor/torque.hpp"

namespace gerotor {

class Analysis {
 public:
  [[nodiscard]] const Design& design() const;
  [[nodiscard]] const RotorPair& rotors() const;
  /// The rotors, sharing ownership with this analysis (for a worker that outlives it).
  [[nodiscard]] std::shared_ptr<const RotorPair> shared_rotors() const;
  /// Revolution table, extremes, displacement, ideal-porting flow and ripple.
  [[nodiscard]] const GeometricAnalysis& geometry() const;
  /// Ports, port table (overlaps, connections, pressure sides), flow rates and leak paths.
  [[nodiscard]] const FlowGeometry& flow() const;
  [[nodiscard]] const PortGeometry& ports() const { return flow().ports; }
  [[nodiscard]] const PortTable& port_table() const { return flow().port_table; }
  /// Real-port flow, both leakage models, η_vol.
  [[nodiscard]] const VolumetricResult& volumetric() const;
  [[nodiscard]] const FaceGeometry& faces() const;
  /// Pressure and viscous torques, powers, η_mec, η_hm, total efficiency.
  [[nodiscard]] const MechanicalResult& mechanical() const;
  /// Contact forces, Hertz stress, sliding, wear indicator, friction power, torque reversal and bearing
  /// loads over the revolution (docs/contact-mechanics.md), computed on the first call (thread-safe).
  [[nodiscard]] const ContactResult& contact() const;
  [[nodiscard]] const ContactGeometry& contact_geometry() const;
  /// The four face films by the 2-D Reynolds equation (docs/face-films.md), computed on the first call
  /// (thread-safe); a failure (face_film_domain: a profile that no polar mesh can follow) is a value.
  [[nodiscard]] const Result<FaceFilmResult>& face_films() const;
  /// The outer rotor's film in its housing as a short journal bearing under the housing's reaction at
  /// every angle (journal_bearing.hpp; docs/face-films.md §The outer rotor's journal), on first call;
  /// a failure (journal_bearing: no outside-diameter clearance) is a value.
  [[nodiscard]] const Result<JournalBearingCycle>& journal_bearing() const;
  /// The chamber pressures over the revolution with the fluid compressible, the ports as orifices,
  /// air release and cavitation, to the periodic steady state (chamber_dynamics.hpp;
  /// docs/chamber-dynamics.md), on first call (thread-safe); a failure (dynamics_settings,
  /// dynamics_solver) is a value.
  [[nodiscard]] const Result<ChamberDynamicsResult>& dynamics() const;

 private:
  struct State;
  explicit Analysis(std::shared_ptr<const State> state) : state_(std::move(state)) {}
  std::shared_ptr<const State> state_;
  friend Result<Analysis> analyze(const Design& design);
};

/// Every rule (docs/geometry.md §Validity rules, docs/flow-models.md §Ports), empty when the design is
/// valid: validate(), then what is raised while building the rotors (outer_profile), the ports
/// (port_geometry, ports_overlap) and the chamber–port connections over a revolution
/// (port_cross_connection). Builds only what those rules need: no revolution table, flows or torques.
Diagnostics check(const Design& design);

/// Validates, builds the rotors and ports, and analyses. Fails with the diagnostics of any rule
/// (the same as check() gives).
Result<Analysis> analyze(const Design& design);

/// The per-chamber pressure torques at any shaft angle (torque_table of torque.hpp on the analysis'
/// rotors, ports and operating point).
TorqueTable torque_table(const Analysis& analysis, double shaft_angle_rad);

}  // namespace gerotor
