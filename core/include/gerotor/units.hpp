// Unit factors between the engineering units shown at the edges (files, CLI, GUI) and SI, which the
// core uses everywhere. A value in unit U times units::U is the SI value.
#pragma once

#include <numbers>

namespace gerotor::units {

inline constexpr double metre = 1.0;
inline constexpr double mm = 1e-3;
inline constexpr double um = 1e-6;
inline constexpr double bar = 1e5;                             // Pa
inline constexpr double rpm = 2.0 * std::numbers::pi / 60.0;  // rad/s
inline constexpr double degree = std::numbers::pi / 180.0;    // rad
inline constexpr double mPa_s = 1e-3;                          // Pa·s (= cP)
inline constexpr double mm2 = 1e-6;                            // m²
inline constexpr double mm3 = 1e-9;                            // m³
inline constexpr double cm3 = 1e-6;                            // m³
inline constexpr double litre_per_min = 1e-3 / 60.0;           // m³/s

}  // namespace gerotor::units
