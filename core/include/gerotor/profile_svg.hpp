// SVG drawing of the rotor pair at one shaft angle: both rotors (with bore and outside diameter), the
// chambers coloured by volume, contact points, centres, pitch point and a colour legend. Units: mm.
#pragma once

#include <string>
#include <vector>

#include "gerotor/design.hpp"
#include "gerotor/rotor_pair.hpp"

namespace gerotor {

struct ProfileSvgOptions {
  double shaft_angle_rad = 0;
  double volume_scale_min_m3 = 0;  ///< colour scale: least chamber volume (e.g. of the revolution)
  double volume_scale_max_m3 = 0;  ///< colour scale: largest chamber volume
  int pixel_width = 900;
  std::vector<Vec2> inlet_port;   ///< drawn under the rotors when given
  std::vector<Vec2> outlet_port;
};

std::string render_profile_svg(const Design& design, const RotorPair& rotors, const ProfileSvgOptions& options);

}  // namespace gerotor
