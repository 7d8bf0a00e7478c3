// Strict JSON parsing for every file the core reads (design files, study and shard files): one JSON
// value and nothing after it (a NUL byte included: nlohmann's lexer would take it as the end), no key
// twice in one object, nesting at most max_depth levels, and messages that quote at most a short,
// flat excerpt of the input. Private to the core (nlohmann is not part of the public interface).
#pragma once

#include <string_view>

#include <nlohmann/json.hpp>

#include "gerotor/design_io.hpp"  // rule::duplicate_key
#include "gerotor/result.hpp"

namespace gerotor {

/// Deepest nesting accepted in a file (a design file needs 3 levels, a study file 5).
inline constexpr int max_json_depth = 32;

/// Parses `text` strictly. Failures: `syntax_rule` (syntax, NUL byte, too deep) or rule::duplicate_key
/// (one diagnostic per repeated key, with its path, e.g. "geometry.eccentricity_mm").
Result<nlohmann::json> parse_strict_json(std::string_view text, const char* syntax_rule, int max_depth = max_json_depth);

/// A short one-line description of a JSON value for messages: numbers, booleans and null as written,
/// strings as a quoted excerpt, arrays and objects by their size ("an array of 3 values").
std::string describe_json_value(const nlohmann::json& value);

}  // namespace gerotor
