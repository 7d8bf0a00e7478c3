// Expected failures travel as values: a Diagnostic names the rule that failed and says why with the
// values involved; Result<T> holds either a value or the diagnostics that prevented it.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace gerotor {

struct Diagnostic {
  std::string rule;     ///< stable machine name of the rule, e.g. "outer_arcs_overlap"
  std::string message;  ///< one line for a human, naming the values involved
};

using Diagnostics = std::vector<Diagnostic>;

namespace rule {
/// Not the input's fault: an exception or an inconsistency inside the tool (a study goes on without
/// the variant it hit; the GUI shows it instead of a result).
inline constexpr const char* internal_error = "internal_error";
}  // namespace rule

/// One line per diagnostic: "rule: message".
std::string format_diagnostics(const Diagnostics& diagnostics);

template <class T>
class Result {
 public:
  Result(T value) : state_(std::move(value)) {}                   // NOLINT(implicit)
  Result(Diagnostics failures) : state_(std::move(failures)) {}   // NOLINT(implicit)
  static Result failure(std::string rule, std::string message) {
    return Result(Diagnostics{Diagnostic{std::move(rule), std::move(message)}});
  }

  [[nodiscard]] bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  const T& value() const& {
    if (!ok()) throw std::logic_error("Result::value() on a failure: " + format_diagnostics(diagnostics()));
    return std::get<T>(state_);
  }
  T&& value() && {
    if (!ok()) throw std::logic_error("Result::value() on a failure: " + format_diagnostics(diagnostics()));
    return std::get<T>(std::move(state_));
  }
  const T& operator*() const& { return value(); }
  const T* operator->() const { return &value(); }
  const Diagnostics& diagnostics() const {
    static const Diagnostics none;
    return ok() ? none : std::get<Diagnostics>(state_);
  }

 private:
  std::variant<T, Diagnostics> state_;
};

}  // namespace gerotor
