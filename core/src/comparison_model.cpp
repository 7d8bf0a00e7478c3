// Model quantities of the data comparison (see comparison_model.hpp).
#include "gerotor/comparison_model.hpp"

#include <stdexcept>

#include "gerotor/units.hpp"

namespace gerotor {

const std::vector<ComparisonQuantity>& comparison_quantities() {
  static const std::vector<QuantityUnit> flow_units = {{"L/min", units::litre_per_min}, {"m³/s", 1}, {"cm³/s", 1e-6}};
  static const std::vector<ComparisonQuantity> list = {
      {"real flow over the angle", QuantityFamily::flow, false, flow_units},
      {"theoretical flow (real ports) over the angle", QuantityFamily::flow, false, flow_units},
      {"chamber 1 volume over the angle", QuantityFamily::chamber_volume, false, {{"mm³", units::mm3}, {"cm³", units::cm3}, {"m³", 1}}},
      {"shaft pressure torque over the angle", QuantityFamily::torque, false, {{"N·mm", units::N_mm}, {"N·m", 1}}},
      {"chamber 1 inlet overlap over the angle", QuantityFamily::port_area, false, {{"mm²", units::mm2}, {"m²", 1}}},
      {"efficiency map value over jp, jc (µm)", QuantityFamily::flow, true, {{"fraction (0–1)", 1}, {"%", 0.01}}},
  };
  return list;
}

ModelCurve model_curve(const Analysis& a, std::size_t quantity) {
  if (comparison_quantities().at(quantity).is_map) throw std::out_of_range("model_curve: the map value has no curve over the angle");
  const RevolutionTable& rev = a.geometry().revolution;
  ModelCurve curve;
  curve.angle_rad = rev.shaft_angle_rad;
  curve.values.resize(curve.angle_rad.size());
  for (std::size_t j = 0; j < curve.angle_rad.size(); ++j) {
    switch (quantity) {
      case 0: curve.values[j] = a.volumetric().real_flow_m3_s_per_angle[j]; break;
      case 1: curve.values[j] = a.volumetric().theoretical_flow_real_ports_m3_s_per_angle[j]; break;
      case 2: curve.values[j] = rev.volume(j, 0); break;
      case 3: curve.values[j] = a.mechanical().shaft_pressure_torque_Nm_per_angle[j]; break;
      default: curve.values[j] = a.flow().port_table.inlet_overlap_m2[a.flow().port_table.index(j, 0)]; break;
    }
  }
  return curve;
}

double display_factor(QuantityFamily family) {
  switch (family) {
    case QuantityFamily::chamber_volume: return units::mm3;
    case QuantityFamily::port_area: return units::mm2;
    case QuantityFamily::flow: return units::litre_per_min;
    case QuantityFamily::torque: return gerotor::display_unit(QuantityKind::torque).si_per_unit;
  }
  return 1;
}

const char* display_unit(QuantityFamily family) {
  switch (family) {
    case QuantityFamily::chamber_volume: return "mm³";
    case QuantityFamily::port_area: return "mm²";
    case QuantityFamily::flow: return "L/min";
    case QuantityFamily::torque: return gerotor::display_unit(QuantityKind::torque).symbol;
  }
  return "";
}

}  // namespace gerotor
