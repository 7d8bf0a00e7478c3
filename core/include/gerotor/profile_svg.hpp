// SVG drawing of the rotor pair at one shaft angle: both rotors (with bore and outside diameter), the
// chambers coloured by volume, contact points, centres, pitch point and a colour legend. Units: mm.
#pragma once

#include <string>
#include "gerotor/analyze.hpp"

namespace gerotor {

struct ProfileSvgOptions {
  double shaft_angle_rad = 0;
  int pixel_width = 900;
};

/// The analysis' rotors at options.shaft_angle_rad, its ports under them, the chambers coloured on the
/// scale of the revolution's least and largest chamber volumes.
std::string render_profile_svg(const Analysis& analysis, const ProfileSvgOptions& options);

}  // namespace gerotor
