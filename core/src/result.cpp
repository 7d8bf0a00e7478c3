// Formatting of diagnostics for people.
#include "gerotor/result.hpp"

#include "gerotor/design.hpp"

namespace gerotor {

std::string format_diagnostics(const Diagnostics& diagnostics) {
  std::string text;
  for (const auto& diagnostic : diagnostics) {
    text += diagnostic.rule;
    text += ": ";
    text += diagnostic.message;
    text += '\n';
  }
  return text;
}

const char* to_string(OuterRotorKind kind) {
  switch (kind) {
    case OuterRotorKind::circular_arc: return "circular_arc";
    case OuterRotorKind::conjugate: return "conjugate";
  }
  return "unknown";
}

const char* to_string(ToleranceDistribution distribution) {
  switch (distribution) {
    case ToleranceDistribution::normal: return "normal";
    case ToleranceDistribution::uniform: return "uniform";
  }
  return "unknown";
}

const char* to_string(LeakageModel model) {
  switch (model) {
    case LeakageModel::paper: return "paper";
    case LeakageModel::refined: return "refined";
  }
  return "unknown";
}

}  // namespace gerotor
