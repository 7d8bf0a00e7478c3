// The solids of a part set (see part_set.hpp).
#include "gerotor_cad/part_set.hpp"

#include <stdexcept>

namespace gerotor::cad {

std::vector<TopoDS_Shape> part_shapes(const PartSet& parts, const RotorSolids& solids, const HousingParts* housing) {
  if (parts.needs_housing_parts() && housing == nullptr) {
    throw std::logic_error("cad::part_shapes: the port plate or housing asked for without the housing parts");
  }
  std::vector<TopoDS_Shape> shapes;
  if (parts.inner) shapes.push_back(solids.inner);
  if (parts.outer) shapes.push_back(solids.outer);
  if (parts.ports) shapes.push_back(housing->port_plate);
  if (parts.housing) shapes.push_back(housing->housing);
  return shapes;
}

}  // namespace gerotor::cad
