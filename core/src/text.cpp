// printf-style formatting into a std::string.
#include "gerotor/text.hpp"

#include <cstdarg>
#include <cstdio>

namespace gerotor {

std::string strprintf(const char* format, ...) {
  va_list args;
  va_start(args, format);
  va_list copy;
  va_copy(copy, args);
  const int length = std::vsnprintf(nullptr, 0, format, copy);
  va_end(copy);
  std::string text(length > 0 ? static_cast<std::size_t>(length) : 0U, '\0');
  if (length > 0) std::vsnprintf(text.data(), text.size() + 1, format, args);
  va_end(args);
  return text;
}

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string one_line_excerpt(std::string_view text, std::size_t max_bytes) {
  std::string out;
  std::size_t taken = 0;
  while (taken < text.size()) {
    const auto byte = static_cast<unsigned char>(text[taken]);
    // Length of this UTF-8 sequence (a stray continuation or invalid lead byte counts as one).
    std::size_t length = 1;
    if (byte >= 0xF0 && byte < 0xF8) length = 4;
    else if (byte >= 0xE0) length = byte < 0xF0 ? 3 : 1;
    else if (byte >= 0xC0) length = 2;
    if (taken + length > text.size()) length = 1;
    for (std::size_t k = 1; k < length; ++k) {
      if ((static_cast<unsigned char>(text[taken + k]) & 0xC0) != 0x80) length = 1;  // not a continuation byte
    }
    if (taken + length > max_bytes) break;
    if (length > 1) {
      out.append(text.substr(taken, length));
    } else if (byte == '\n') {
      out += "\\n";
    } else if (byte == '\t') {
      out += "\\t";
    } else if (byte == '\r') {
      out += "\\r";
    } else if (byte == '"') {
      out += "\\\"";
    } else if (byte == '\\') {
      out += "\\\\";
    } else if (byte < 0x20 || byte == 0x7F || byte >= 0x80) {
      out += strprintf("\\x%02X", static_cast<unsigned>(byte));
    } else {
      out += static_cast<char>(byte);
    }
    taken += length;
  }
  if (taken < text.size()) out += "...";
  return out;
}

}  // namespace gerotor
