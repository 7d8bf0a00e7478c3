// printf-style formatting into a std::string (GCC 12 has no <format>).
#pragma once

#include <string>

namespace gerotor {

[[gnu::format(printf, 1, 2)]] std::string strprintf(const char* format, ...);

/// Text made safe for XML/SVG content and attribute values (&, <, >, ").
std::string xml_escape(const std::string& text);

}  // namespace gerotor
