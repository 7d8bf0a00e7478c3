// A plain 2-D vector for the planar geometry of the rotors (metres unless stated otherwise).
#pragma once

#include <cmath>

namespace gerotor {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend constexpr Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend constexpr Vec2 operator*(Vec2 a, double s) { return {s * a.x, s * a.y}; }
  friend constexpr bool operator==(Vec2 a, Vec2 b) = default;
};

constexpr double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
/// z-component of the 3-D cross product: positive when b is counterclockwise of a.
constexpr double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
/// Euclidean length. sqrt(x²+y²) rather than std::hypot (3x slower): validated sizes (1e-7 m to 10 m)
/// can neither overflow nor underflow the squares.
inline double norm(Vec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }
constexpr double norm_squared(Vec2 a) { return a.x * a.x + a.y * a.y; }
inline Vec2 polar(double radius, double angle_rad) {
  return {radius * std::cos(angle_rad), radius * std::sin(angle_rad)};
}
/// Rotation of a counterclockwise by angle (given its cosine and sine).
constexpr Vec2 rotate(Vec2 a, double cos_angle, double sin_angle) {
  return {cos_angle * a.x - sin_angle * a.y, sin_angle * a.x + cos_angle * a.y};
}
inline Vec2 rotate(Vec2 a, double angle_rad) { return rotate(a, std::cos(angle_rad), std::sin(angle_rad)); }

}  // namespace gerotor
