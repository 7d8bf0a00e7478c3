// The results panel's list (see result_list.hpp).
#include "gerotor/result_list.hpp"

#include "gerotor/units.hpp"

namespace gerotor {

std::vector<ResultItem> result_list(const Analysis& a) {
  const GeometricSummary& s = a.geometry().summary;
  const LeakageBreakdown& leak = a.volumetric().headline_breakdown();
  const MechanicalResult& m = a.mechanical();
  const DisplayUnit& torque = display_unit(QuantityKind::torque);
  return {
      {"displacement", s.displacement_m3_per_rev / units::cm3, "cm³/rev", 4},
      {"dead volume", s.minimum.volume_m3 / units::mm3, "mm³", 2},
      {"max chamber volume", s.maximum.volume_m3 / units::mm3, "mm³", 2},
      {"theoretical flow (D·n)", s.mean_theoretical_flow_m3_s / units::litre_per_min, "L/min", 4},
      {"irregularity, ideal ports", s.flow_irregularity * 100, "%", 3},
      {"inter-profile leakage", leak.inter_profile_m3_s / units::litre_per_min, "L/min", 4},
      {"inter-face leakage", leak.inter_face_m3_s / units::litre_per_min, "L/min", 4},
      {std::string("real flow Q_r (") + to_string(a.volumetric().headline) + ")", leak.real_flow_m3_s / units::litre_per_min, "L/min", 4},
      {"volumetric efficiency η_vol", leak.volumetric_efficiency * 100, "%", 3},
      {"mean shaft pressure torque", m.mean_shaft_pressure_torque_Nm / torque.si_per_unit, torque.symbol, 3},
      {"hydromechanical efficiency η_hm", m.hydromechanical_efficiency_refined_viscous * 100, "%", 3},
      {"total efficiency η", m.total_efficiency * 100, "%", 3},
      {"shaft power", m.shaft_power_W, "W", 1},
      {"trapped volume / rev", a.flow().trapped_volume_per_rev_m3 / units::mm3, "mm³", 3},
  };
}

}  // namespace gerotor
