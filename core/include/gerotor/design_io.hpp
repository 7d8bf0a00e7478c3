// The design file: JSON, versioned, engineering units in the key names (mm, um, bar, rpm, mPa_s, deg).
// Reading converts to SI and reports every problem (syntax, unknown or missing keys, wrong types, a
// newer version) as a Diagnostic; writing chooses, for each SI value, the shortest decimal in file
// units that converts back to exactly the same double, so read → write → read is exact and a file
// written by us is reproduced byte for byte. The format is documented in docs/design-file.md.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "gerotor/design.hpp"
#include "gerotor/result.hpp"

namespace gerotor {

inline constexpr const char* design_file_format = "gerotor-studio-design";
inline constexpr int design_file_version = 1;

namespace rule {
inline constexpr const char* file_syntax = "file_syntax";
inline constexpr const char* file_format = "file_format";
inline constexpr const char* file_version = "file_version";
inline constexpr const char* unknown_key = "unknown_key";
inline constexpr const char* missing_key = "missing_key";
inline constexpr const char* wrong_type = "wrong_type";
inline constexpr const char* file_too_large = "file_too_large";
inline constexpr const char* duplicate_key = "duplicate_key";
}  // namespace rule

/// Largest design file accepted (a design is a few kB; anything this big is not one).
inline constexpr std::size_t max_design_file_bytes = 16u << 20;

/// Parses a design from JSON text. Does not check validity (see validate()).
Result<Design> parse_design_json(std::string_view text);
/// Canonical JSON text of a design (2-space indent, trailing newline).
std::string design_to_json(const Design& design);

/// Reads a design file; I/O failures throw std::runtime_error (the caller's exit code 1), content
/// problems come back as diagnostics.
Result<Design> read_design_file(const std::filesystem::path& path);
/// Writes atomically: to a temporary file beside the target, then renames over it. Throws on I/O error.
void write_design_file(const std::filesystem::path& path, const Design& design);

/// The shortest decimal x (as a double) with x·factor == value_in_si exactly, searching a few ulps
/// around value_in_si/factor; falls back to value_in_si/factor.
double to_file_units(double value_in_si, double factor);

}  // namespace gerotor
