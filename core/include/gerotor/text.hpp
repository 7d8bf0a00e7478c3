// printf-style formatting into a std::string (GCC 12 has no <format>).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace gerotor {

[[gnu::format(printf, 1, 2)]] std::string strprintf(const char* format, ...);

/// A short, flat, one-line excerpt of untrusted text for messages: control characters and quotes
/// escaped (\n, \t, \", \xNN), cut after max_bytes (never inside a UTF-8 sequence) with "..." after.
/// Messages must never echo unbounded input.
std::string one_line_excerpt(std::string_view text, std::size_t max_bytes = 60);

/// Text made safe for XML/SVG content and attribute values (&, <, >, ").
std::string xml_escape(const std::string& text);

}  // namespace gerotor
