// e^{i(start + j·step)} along a uniform grid of angles without a sine and cosine per step (the core's
// own; not installed).
#pragma once

#include "gerotor/vec2.hpp"

namespace gerotor {

/// e^{i(start + j·step)} for j = 0, 1, 2, …: one complex product per step, afresh from sin and cos
/// every 32 steps (the products' rounding, ~1e-16 each, stays below 4e-15).
class AngleWalk {
 public:
  AngleWalk(double start, double step) : start_(start), step_(step), turn_(polar(1, step)) {}
  Vec2 next() {
    value_ = j_ % 32 == 0 ? polar(1, start_ + step_ * static_cast<double>(j_)) : rotate(value_, turn_.x, turn_.y);
    ++j_;
    return value_;
  }

 private:
  double start_, step_;
  Vec2 turn_, value_{};
  long long j_ = 0;
};

}  // namespace gerotor
