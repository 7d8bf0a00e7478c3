// A small XML reader for the SVG the core writes, strict enough to catch what a renderer would trip
// on: one <svg> root and nothing after it, balanced tags, quoted attributes given once, no raw '<' or
// bare '&' in text or attribute values (only the five XML entities and character references), no
// "nan" or "inf" anywhere, and every number of a coordinate or size attribute (x, y, width, …, the
// numbers of a path's d, viewBox and transform) finite.
#pragma once

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace gerotor::testing {

struct SvgElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  ///< character data directly inside the element
  int parent = -1;
  [[nodiscard]] std::string attribute(const std::string& key) const {
    const auto it = attributes.find(key);
    return it == attributes.end() ? std::string() : it->second;
  }
  [[nodiscard]] bool has(const std::string& key) const { return attributes.count(key) != 0; }
};

struct SvgDocument {
  std::vector<SvgElement> elements;  ///< in document order; elements[0] is the root
  std::vector<std::string> errors;   ///< empty when the text is well formed and its numbers finite

  [[nodiscard]] std::vector<const SvgElement*> all(const std::string& name) const {
    std::vector<const SvgElement*> found;
    for (const auto& e : elements) {
      if (e.name == name) found.push_back(&e);
    }
    return found;
  }
  [[nodiscard]] std::size_t count(const std::string& name) const { return all(name).size(); }
  /// Elements named `name` whose attribute `key` is `value`.
  [[nodiscard]] std::vector<const SvgElement*> with(const std::string& name, const std::string& key, const std::string& value) const {
    std::vector<const SvgElement*> found;
    for (const auto* e : all(name)) {
      if (e->attribute(key) == value) found.push_back(e);
    }
    return found;
  }
  /// Character data of every <text> element, unescaped.
  [[nodiscard]] std::vector<std::string> texts() const;
};

/// "&lt;" → "<" and the other four entities (character references are kept as written).
inline std::string xml_unescape(const std::string& text) {
  static const std::vector<std::pair<std::string, std::string>> entities = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}};
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    bool replaced = false;
    for (const auto& [entity, character] : entities) {
      if (text.compare(i, entity.size(), entity) == 0) {
        out += character;
        i += entity.size();
        replaced = true;
        break;
      }
    }
    if (!replaced) out += text[i++];
  }
  return out;
}

inline std::vector<std::string> SvgDocument::texts() const {
  std::vector<std::string> found;
  for (const auto* e : all("text")) found.push_back(xml_unescape(e->text));
  return found;
}

/// Every number in a path's d, a viewBox or a transform ("1e-3", "-.5", "2,3"; "nan" and "inf" too).
inline std::vector<double> numbers_in(const std::string& text) {
  std::vector<double> values;
  const char* p = text.c_str();
  while (*p != '\0') {
    const char c = *p;
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' || c == 'n' || c == 'N' || c == 'i' || c == 'I') {
      char* end = nullptr;
      const double v = std::strtod(p, &end);
      if (end != p) {
        values.push_back(v);
        p = end;
        continue;
      }
    }
    ++p;
  }
  return values;
}

/// Whether "nan" or "inf" (any case) stands in the text as a word of its own ("dominant" does not count).
inline bool has_non_finite_word(const std::string& text) {
  auto letter = [&](std::size_t i) { return std::isalpha(static_cast<unsigned char>(text[i])) != 0; };
  for (std::size_t i = 0; i + 3 <= text.size(); ++i) {
    std::string word = text.substr(i, 3);
    for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if ((word == "nan" || word == "inf") && (i == 0 || !letter(i - 1)) && (i + 3 == text.size() || !letter(i + 3) ||
                                                                             text.compare(i, 8, "infinity") == 0)) {
      return true;
    }
  }
  return false;
}

namespace svg_detail {

inline bool valid_references(const std::string& text) {
  for (std::size_t at = text.find('&'); at != std::string::npos; at = text.find('&', at + 1)) {
    static const std::regex reference(R"(&(lt|gt|amp|quot|apos|#[0-9]+|#x[0-9A-Fa-f]+);)");
    std::smatch m;
    const std::string rest = text.substr(at, 12);
    if (!std::regex_search(rest, m, reference, std::regex_constants::match_continuous)) return false;
  }
  return true;
}

inline bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' || c == '.'; }

}  // namespace svg_detail

inline SvgDocument parse_svg(const std::string& text) {
  SvgDocument doc;
  auto error = [&](const std::string& what) { doc.errors.push_back(what); };
  if (has_non_finite_word(text)) error("\"nan\" or \"inf\" in the text");
  std::vector<int> open;
  bool root_closed = false;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t lt = text.find('<', i);
    const std::string data = text.substr(i, lt == std::string::npos ? std::string::npos : lt - i);
    if (!data.empty()) {
      if (open.empty()) {
        if (data.find_first_not_of(" \t\r\n") != std::string::npos) error("text outside the root: " + data.substr(0, 40));
      } else {
        if (!svg_detail::valid_references(data)) error("a bare '&' in text: " + data.substr(0, 40));
        doc.elements[static_cast<std::size_t>(open.back())].text += data;
      }
    }
    if (lt == std::string::npos) break;
    const std::size_t gt = text.find('>', lt);
    if (gt == std::string::npos) {
      error("a tag that does not end");
      break;
    }
    std::string tag = text.substr(lt + 1, gt - lt - 1);
    i = gt + 1;
    if (tag.rfind("?xml", 0) == 0 && doc.elements.empty()) continue;
    if (tag.rfind("!--", 0) == 0) continue;
    if (!tag.empty() && tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || doc.elements[static_cast<std::size_t>(open.back())].name != name) {
        error("closing </" + name + "> does not match the open element");
        break;
      }
      open.pop_back();
      if (open.empty()) root_closed = true;
      continue;
    }
    const bool self_closing = !tag.empty() && tag.back() == '/';
    if (self_closing) tag.pop_back();
    SvgElement element;
    std::size_t p = 0;
    while (p < tag.size() && svg_detail::is_name_char(tag[p])) element.name += tag[p++];
    if (element.name.empty()) {
      error("a tag without a name: <" + tag.substr(0, 40) + ">");
      break;
    }
    for (;;) {
      const std::size_t start = p;
      while (p < tag.size() && std::isspace(static_cast<unsigned char>(tag[p]))) ++p;
      if (p >= tag.size()) break;
      if (p == start) {
        error("attributes not separated in <" + element.name + ">");
        break;
      }
      std::string key;
      while (p < tag.size() && svg_detail::is_name_char(tag[p])) key += tag[p++];
      if (key.empty() || p + 1 >= tag.size() || tag[p] != '=' || tag[p + 1] != '"') {
        error("an attribute that is not name=\"value\" in <" + element.name + ">");
        break;
      }
      const std::size_t close = tag.find('"', p + 2);
      if (close == std::string::npos) {
        error("an unterminated attribute value in <" + element.name + ">");
        break;
      }
      const std::string value = tag.substr(p + 2, close - p - 2);
      if (value.find('<') != std::string::npos || !svg_detail::valid_references(value)) {
        error("a raw '<' or bare '&' in " + key + " of <" + element.name + ">");
      }
      if (!element.attributes.emplace(key, value).second) error("attribute " + key + " twice in <" + element.name + ">");
      p = close + 1;
    }
    if (root_closed || (open.empty() && !doc.elements.empty())) error("a second root element <" + element.name + ">");
    element.parent = open.empty() ? -1 : open.back();
    doc.elements.push_back(std::move(element));
    if (!self_closing) open.push_back(static_cast<int>(doc.elements.size()) - 1);
    else if (open.empty()) root_closed = true;
  }
  if (!open.empty()) error("unclosed element <" + doc.elements[static_cast<std::size_t>(open.back())].name + ">");
  if (doc.elements.empty() || doc.elements[0].name != "svg") error("the root is not <svg>");
  // Numbers of coordinates and sizes: finite.
  static const std::vector<std::string> numeric = {"x", "y", "cx", "cy", "r", "x1", "y1", "x2", "y2", "width", "height",
                                                   "font-size", "stroke-width"};
  for (const auto& e : doc.elements) {
    for (const auto& key : numeric) {
      if (!e.has(key)) continue;
      const std::string value = e.attribute(key);
      if (!value.empty() && value.back() == '%') continue;
      char* end = nullptr;
      const double v = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !std::isfinite(v)) error(key + "=\"" + value + "\" of <" + e.name + "> is not a finite number");
    }
    for (const char* key : {"d", "viewBox", "transform", "points"}) {
      for (double v : numbers_in(e.attribute(key))) {
        if (!std::isfinite(v)) error(std::string(key) + " of <" + e.name + "> holds a number that is not finite");
      }
    }
  }
  return doc;
}

/// All errors on one line each, for a failure message.
inline std::string joined(const std::vector<std::string>& errors) {
  std::string text;
  for (const auto& e : errors) text += e + "\n";
  return text;
}

}  // namespace gerotor::testing
