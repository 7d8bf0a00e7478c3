// The entry points: check() and analyze().
#include "gerotor/analyze.hpp"

#include <mutex>
#include <optional>

namespace gerotor {

struct Analysis::State {
  Design design;
  RotorPair rotors;
  GeometricAnalysis geometry;
  FlowGeometry flow;
  VolumetricResult volumetric;
  FaceGeometry faces;
  MechanicalResult mechanical;
  /// The contact analysis, computed when first asked for (analyze() does not pay for it).
  struct LazyContact {
    std::once_flag once;
    ContactGeometry geometry;
    ContactResult result;
  };
  std::unique_ptr<LazyContact> contact = std::make_unique<LazyContact>();
  const LazyContact& contact_analysis() const {
    std::call_once(contact->once, [this] {
      contact->geometry = build_contact_geometry(design.geometry, flow, faces);
      contact->result = evaluate_contact(contact->geometry, design.geometry, design.operating, design.contact, mechanical);
    });
    return *contact;
  }
  /// The face films (2-D Reynolds), likewise computed when first asked for.
  struct LazyFilms {
    std::once_flag once;
    std::optional<Result<FaceFilmResult>> result;
  };
  std::unique_ptr<LazyFilms> films = std::make_unique<LazyFilms>();
  const Result<FaceFilmResult>& face_film_analysis() const {
    std::call_once(films->once, [this] { films->result = evaluate_face_films(rotors, flow, design.operating, design.face_films); });
    return *films->result;
  }
  /// The chamber pressure dynamics, likewise.
  struct LazyDynamics {
    std::once_flag once;
    std::optional<Result<ChamberDynamicsResult>> result;
  };
  std::unique_ptr<LazyDynamics> dynamics = std::make_unique<LazyDynamics>();
  const Result<ChamberDynamicsResult>& dynamics_analysis() const {
    std::call_once(dynamics->once, [this] {
      dynamics->result = evaluate_chamber_dynamics(rotors, geometry.revolution, flow, design.operating, design.leakage, design.dynamics,
                                                   volumetric.refined.inter_face_m3_s);
    });
    return *dynamics->result;
  }
  /// The outer rotor's journal in its housing under the housing's reaction, likewise.
  struct LazyJournal {
    std::once_flag once;
    std::optional<Result<JournalBearingCycle>> result;
  };
  std::unique_ptr<LazyJournal> journal = std::make_unique<LazyJournal>();
  const Result<JournalBearingCycle>& journal_analysis() const {
    std::call_once(journal->once, [this] {
      const RotorGeometry& g = design.geometry;
      if (g.outer_diameter_clearance_m == 0) {
        journal->result = Result<JournalBearingCycle>::failure(
            rule::journal_bearing, "the outer rotor's outside-diameter clearance is 0: its film in the housing is not modelled");
        return;
      }
      // The housing's reaction on the outer rotor balances its pressure force and the contacts' force
      // on it: it equals the shaft load (the pressures' forces on the two rotors cancel), and the
      // housing itself carries the opposite.
      std::vector<Vec2> reaction;
      for (const ContactAngle& a : contact_analysis().result.angles) reaction.push_back(a.shaft_load_N);
      JournalBearingInput input;
      input.radius_m = 0.5 * g.outer_diameter_m;
      input.length_m = g.width_m;
      input.radial_clearance_m = g.outer_diameter_clearance_m;
      input.viscosity_Pa_s = design.operating.viscosity_Pa_s;
      input.speed_rad_s = design.operating.speed_rad_s * (g.tooth_count - 1) / g.tooth_count;
      input.roughness_m = design.face_films.journal_roughness_m;
      input.boundary_friction = design.face_films.journal_boundary_friction;
      journal->result = solve_journal_bearing_cycle(input, reaction);
    });
    return *journal->result;
  }
};

const Design& Analysis::design() const { return state_->design; }
const RotorPair& Analysis::rotors() const { return state_->rotors; }
std::shared_ptr<const RotorPair> Analysis::shared_rotors() const { return {state_, &state_->rotors}; }
const GeometricAnalysis& Analysis::geometry() const { return state_->geometry; }
const FlowGeometry& Analysis::flow() const { return state_->flow; }
const VolumetricResult& Analysis::volumetric() const { return state_->volumetric; }
const FaceGeometry& Analysis::faces() const { return state_->faces; }
const MechanicalResult& Analysis::mechanical() const { return state_->mechanical; }
const ContactResult& Analysis::contact() const { return state_->contact_analysis().result; }
const ContactGeometry& Analysis::contact_geometry() const { return state_->contact_analysis().geometry; }
const Result<FaceFilmResult>& Analysis::face_films() const { return state_->face_film_analysis(); }
const Result<JournalBearingCycle>& Analysis::journal_bearing() const { return state_->journal_analysis(); }
const Result<ChamberDynamicsResult>& Analysis::dynamics() const { return state_->dynamics_analysis(); }

Diagnostics check(const Design& design) {
  auto rotors = RotorPair::build(design);  // validate(): every design rule; then outer_profile
  if (!rotors) return rotors.diagnostics();
  auto ports = build_ports(*rotors, design.ports);  // port_geometry, ports_overlap
  if (!ports) return ports.diagnostics();
  auto table = port_table(*rotors, *ports);  // port_cross_connection
  if (!table) return table.diagnostics();
  return {};
}

Result<Analysis> analyze(const Design& design) {
  auto rotors = RotorPair::build(design);
  if (!rotors) return rotors.diagnostics();
  GeometricAnalysis geometry = analyze_geometry(*rotors, design.operating);
  auto flow = build_flow_geometry(*rotors, design.ports, geometry.revolution);
  if (!flow) return flow.diagnostics();
  VolumetricResult volumetric = evaluate_volumetric(*flow, design.geometry, design.operating, design.leakage);
  FaceGeometry faces = build_face_geometry(*rotors, *flow, geometry.revolution);
  MechanicalResult mechanical = evaluate_mechanical(faces, design.geometry, design.operating, volumetric,
                                                    geometry.summary.displacement_m3_per_rev);
  auto state = std::make_shared<const Analysis::State>(Analysis::State{design, std::move(rotors).value(), std::move(geometry),
                                                   std::move(flow).value(), std::move(volumetric), std::move(faces),
                                                   std::move(mechanical)});
  return Analysis(std::move(state));
}

TorqueTable torque_table(const Analysis& analysis, double shaft_angle_rad) {
  return torque_table(analysis.rotors(), analysis.ports(), analysis.design().operating, shaft_angle_rad);
}

}  // namespace gerotor
