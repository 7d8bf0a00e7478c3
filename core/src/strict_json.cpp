// Strict JSON parsing: depth bound, duplicate keys, nothing after the value.
#include "strict_json.hpp"

#include <string>
#include <unordered_set>
#include <vector>

#include "gerotor/text.hpp"

namespace gerotor {
namespace {

using nlohmann::json;

/// Thrown from the parser callback to stop at once when the nesting is too deep.
struct TooDeep {};

struct Container {
  bool is_object = false;
  std::string name;  ///< path of this container, e.g. "geometry" or "tolerances[]"
  std::string last_key;
  std::unordered_set<std::string> keys;
};

std::string child_name(const std::vector<Container>& open) {
  if (open.empty()) return "";
  const Container& parent = open.back();
  if (!parent.is_object) return parent.name + "[]";
  return parent.name.empty() ? parent.last_key : parent.name + "." + parent.last_key;
}

}  // namespace

Result<json> parse_strict_json(std::string_view text, const char* syntax_rule, int max_depth) {
  if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
    return Result<json>::failure(syntax_rule, strprintf("not valid JSON: a NUL byte at byte %zu (a JSON file is text)", nul + 1));
  }
  std::vector<Container> open;
  Diagnostics duplicates;
  const json::parser_callback_t callback = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start: {
        if (static_cast<int>(open.size()) >= max_depth) throw TooDeep{};
        Container container;
        container.is_object = event == json::parse_event_t::object_start;
        container.name = child_name(open);
        open.push_back(std::move(container));
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!open.empty()) open.pop_back();
        break;
      case json::parse_event_t::key: {
        Container& object = open.back();
        object.last_key = parsed.get<std::string>();
        if (!object.keys.insert(object.last_key).second && duplicates.size() < 20) {
          const std::string path = object.name.empty() ? object.last_key : object.name + "." + object.last_key;
          duplicates.push_back({rule::duplicate_key, strprintf("key '%s' appears more than once in its object "
                                                               "(which one is meant?)", one_line_excerpt(path).c_str())});
        }
        break;
      }
      case json::parse_event_t::value:
        break;
    }
    return true;
  };
  json root;
  try {
    root = json::parse(text.begin(), text.end(), callback);
  } catch (const TooDeep&) {
    return Result<json>::failure(syntax_rule, strprintf("not valid here: values nested deeper than %d levels", max_depth));
  } catch (const json::parse_error& error) {
    return Result<json>::failure(syntax_rule, strprintf("not valid JSON: syntax error at byte %zu (%s)", error.byte,
                                                        one_line_excerpt(error.what(), 160).c_str()));
  } catch (const json::exception& error) {  // bad UTF-8, numbers beyond double range
    return Result<json>::failure(syntax_rule, strprintf("not valid JSON: %s", one_line_excerpt(error.what(), 160).c_str()));
  }
  if (!duplicates.empty()) return duplicates;
  return root;
}

std::string describe_json_value(const json& value) {
  switch (value.type()) {
    case json::value_t::array: return strprintf("an array of %zu value(s)", value.size());
    case json::value_t::object: return strprintf("an object of %zu key(s)", value.size());
    case json::value_t::string: return "the string \"" + one_line_excerpt(value.get_ref<const std::string&>()) + "\"";
    default: return value.dump();  // a number, a boolean or null: short and flat
  }
}

}  // namespace gerotor
