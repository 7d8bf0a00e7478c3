// The solids of a PartSet (gerotor/part_set.hpp): what `gerotor export --parts` and the GUI's CAD
// export write, in the one order inner rotor, outer rotor, port plate, housing.
#pragma once

#include <vector>

#include <TopoDS_Shape.hxx>

#include "gerotor/part_set.hpp"
#include "gerotor_cad/rotor_solids.hpp"

namespace gerotor::cad {

/// The chosen parts' shapes. `housing` is read only when parts.needs_housing_parts(), and must then
/// not be null.
std::vector<TopoDS_Shape> part_shapes(const PartSet& parts, const RotorSolids& solids, const HousingParts* housing);

}  // namespace gerotor::cad
