// JSON reading and writing of design files with exact round trip.
#include "gerotor/design_io.hpp"

#include <charconv>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "gerotor/file_io.hpp"
#include "gerotor/parameters.hpp"
#include "gerotor/text.hpp"
#include "gerotor/validation.hpp"
#include "strict_json.hpp"

namespace gerotor {
namespace {

using nlohmann::json;

class Reader {
 public:
  Reader(Diagnostics& out, std::map<std::string, double>& numbers_as_read) : out_(out), numbers_as_read_(numbers_as_read) {}

  /// Reports keys of `object` not in `allowed`.
  void check_keys(const json& object, const std::string& path, std::initializer_list<const char*> allowed) {
    for (const auto& [key, value] : object.items()) {
      bool known = false;
      for (const char* name : allowed) known = known || key == name;
      if (!known) {
        out_.push_back({rule::unknown_key, strprintf("unknown key '%s%s' (misspelt? allowed here: %s)", path.c_str(),
                                                      one_line_excerpt(key).c_str(), join(allowed).c_str())});
      }
    }
  }

  const json* member(const json& object, const std::string& path, const char* key, bool required) {
    const auto it = object.find(key);
    if (it == object.end()) {
      if (required) out_.push_back({rule::missing_key, strprintf("missing key '%s%s'", path.c_str(), key)});
      return nullptr;
    }
    return &*it;
  }

  /// Reads a number in file units into an SI double (unchanged if absent and optional).
  void number(const json& object, const std::string& path, const char* key, double factor, double& target,
              bool required = true) {
    const json* value = member(object, path, key, required);
    if (value == nullptr) return;
    if (!value->is_number()) {
      out_.push_back({rule::wrong_type, strprintf("'%s%s' must be a number, found %s", path.c_str(), key,
                                                   describe_json_value(*value).c_str())});
      return;
    }
    const double as_read = value->get<double>();
    numbers_as_read_[path + key] = as_read;
    target = as_read * factor;
  }

  void integer(const json& object, const std::string& path, const char* key, int& target, bool required = true) {
    const json* value = member(object, path, key, required);
    if (value == nullptr) return;
    const double number = value->is_number() ? value->get<double>() : std::numeric_limits<double>::quiet_NaN();
    if (!value->is_number() || number != std::floor(number)) {
      out_.push_back({rule::wrong_type, strprintf("'%s%s' must be an integer, found %s", path.c_str(), key,
                                                   describe_json_value(*value).c_str())});
      return;
    }
    if (std::abs(number) > 1e9) {
      out_.push_back({rule::wrong_type, strprintf("'%s%s' = %s is out of range (at most 1e9 in magnitude)",
                                                   path.c_str(), key, describe_json_value(*value).c_str())});
      return;
    }
    target = static_cast<int>(number);
  }

  void text(const json& object, const std::string& path, const char* key, std::string& target, bool required) {
    const json* value = member(object, path, key, required);
    if (value == nullptr) return;
    if (!value->is_string()) {
      out_.push_back({rule::wrong_type, strprintf("'%s%s' must be a string, found %s", path.c_str(), key,
                                                   describe_json_value(*value).c_str())});
      return;
    }
    target = value->get<std::string>();
  }

  const json* object(const json& parent, const std::string& path, const char* key, bool required) {
    const json* value = member(parent, path, key, required);
    if (value != nullptr && !value->is_object()) {
      out_.push_back({rule::wrong_type, strprintf("'%s%s' must be an object, found %s", path.c_str(), key,
                                                   describe_json_value(*value).c_str())});
      return nullptr;
    }
    return value;
  }

 private:
  static std::string join(std::initializer_list<const char*> names) {
    std::string text;
    for (const char* name : names) text += (text.empty() ? "" : ", ") + std::string(name);
    return text;
  }
  Diagnostics& out_;
  std::map<std::string, double>& numbers_as_read_;
};

std::string shortest_text(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace

double to_file_units(double value_in_si, double factor) {
  const double guess = value_in_si / factor;
  if (!std::isfinite(guess) || value_in_si == 0) return guess;  // ±0 stays itself
  double best = guess;
  std::size_t best_length = std::numeric_limits<std::size_t>::max();
  bool found = false;
  double candidate = guess;
  for (int i = 0; i < 4; ++i) candidate = std::nextafter(candidate, -std::numeric_limits<double>::infinity());
  for (int i = 0; i < 9; ++i) {
    if (candidate * factor == value_in_si) {
      const std::size_t length = shortest_text(candidate).size();
      if (!found || length < best_length || (length == best_length && candidate == guess)) {
        best = candidate;
        best_length = length;
        found = true;
      }
    }
    candidate = std::nextafter(candidate, std::numeric_limits<double>::infinity());
  }
  return best;
}

Result<Design> parse_design_json(std::string_view text) {
  if (text.size() > max_design_file_bytes) {
    return Result<Design>::failure(rule::file_too_large, strprintf("%zu bytes is not a design file (at most %zu bytes)",
                                                                   text.size(), max_design_file_bytes));
  }
  Result<json> parsed = parse_strict_json(text, rule::file_syntax);
  if (!parsed) return parsed.diagnostics();
  const json root = std::move(parsed).value();
  Diagnostics problems;
  if (!root.is_object()) {
    return Result<Design>::failure(rule::file_format, "a design file must be a JSON object, found " +
                                                          describe_json_value(root));
  }
  Design design;
  Reader reader(problems, design.numbers_as_read);
  std::string format;
  reader.text(root, "", "format", format, true);
  int version = 0;
  reader.integer(root, "", "version", version);
  if (!problems.empty()) return problems;
  if (format != design_file_format) {
    return Result<Design>::failure(rule::file_format, strprintf("'format' is \"%s\", expected \"%s\"",
                                                                one_line_excerpt(format).c_str(), design_file_format));
  }
  if (version > design_file_version || version < 1) {
    return Result<Design>::failure(
        rule::file_version, strprintf("file version %d is not supported (this build reads versions 1 to %d)%s",
                                      version, design_file_version,
                                      version > design_file_version ? "; it was written by a newer Gerotor Studio" : ""));
  }
  reader.check_keys(root, "", {"format", "version", "name", "description", "geometry", "operating_point", "resolution",
                               "ports", "leakage", "tolerances"});

  reader.text(root, "", "name", design.name, false);
  reader.text(root, "", "description", design.description, false);

  if (const json* g = reader.object(root, "", "geometry", true)) {
    const std::string path = "geometry.";
    reader.check_keys(*g, path, {"tooth_count", "lobe_centre_radius_mm", "eccentricity_mm", "lobe_radius_mm",
                                 "outer_rotor", "root_radius_mm", "width_mm", "bore_diameter_mm",
                                 "outer_diameter_mm", "profile_clearance_um", "axial_clearance_um",
                                 "outer_diameter_clearance_um", "keyway_width_mm", "keyway_depth_mm"});
    RotorGeometry& geometry = design.geometry;
    reader.integer(*g, path, "tooth_count", geometry.tooth_count);
    reader.number(*g, path, "lobe_centre_radius_mm", units::mm, geometry.lobe_centre_radius_m);
    reader.number(*g, path, "eccentricity_mm", units::mm, geometry.eccentricity_m);
    reader.number(*g, path, "lobe_radius_mm", units::mm, geometry.lobe_radius_m);
    std::string kind = "circular_arc";
    reader.text(*g, path, "outer_rotor", kind, true);
    if (kind == "circular_arc") {
      geometry.outer_kind = OuterRotorKind::circular_arc;
    } else if (kind == "conjugate") {
      geometry.outer_kind = OuterRotorKind::conjugate;
    } else {
      problems.push_back({rule::wrong_type, strprintf("'geometry.outer_rotor' is \"%s\"; it must be "
                                                      "\"circular_arc\" or \"conjugate\"", one_line_excerpt(kind).c_str())});
    }
    reader.number(*g, path, "root_radius_mm", units::mm, geometry.root_radius_m,
                  geometry.outer_kind == OuterRotorKind::circular_arc);
    reader.number(*g, path, "width_mm", units::mm, geometry.width_m);
    reader.number(*g, path, "bore_diameter_mm", units::mm, geometry.bore_diameter_m);
    reader.number(*g, path, "outer_diameter_mm", units::mm, geometry.outer_diameter_m);
    reader.number(*g, path, "profile_clearance_um", units::um, geometry.profile_clearance_m);
    reader.number(*g, path, "axial_clearance_um", units::um, geometry.axial_clearance_m);
    reader.number(*g, path, "outer_diameter_clearance_um", units::um, geometry.outer_diameter_clearance_m, false);
    reader.number(*g, path, "keyway_width_mm", units::mm, geometry.keyway_width_m, false);
    reader.number(*g, path, "keyway_depth_mm", units::mm, geometry.keyway_depth_m, false);
  }
  if (const json* op = reader.object(root, "", "operating_point", true)) {
    const std::string path = "operating_point.";
    reader.check_keys(*op, path, {"inlet_pressure_bar", "outlet_pressure_bar", "speed_rpm", "viscosity_mPa_s",
                                  "density_kg_m3"});
    OperatingPoint& o = design.operating;
    reader.number(*op, path, "inlet_pressure_bar", units::bar, o.inlet_pressure_Pa);
    reader.number(*op, path, "outlet_pressure_bar", units::bar, o.outlet_pressure_Pa);
    reader.number(*op, path, "speed_rpm", units::rpm, o.speed_rad_s);
    reader.number(*op, path, "viscosity_mPa_s", units::mPa_s, o.viscosity_Pa_s);
    reader.number(*op, path, "density_kg_m3", 1.0, o.density_kg_m3);
  }
  if (const json* r = reader.object(root, "", "resolution", false)) {
    const std::string path = "resolution.";
    reader.check_keys(*r, path, {"angular_step_deg", "profile_samples_per_tooth", "envelope_positions",
                                 "envelope_samples_per_tooth"});
    Resolution& res = design.resolution;
    reader.number(*r, path, "angular_step_deg", units::degree, res.angular_step_rad, false);
    reader.integer(*r, path, "profile_samples_per_tooth", res.profile_samples_per_tooth, false);
    reader.integer(*r, path, "envelope_positions", res.envelope_positions, false);
    reader.integer(*r, path, "envelope_samples_per_tooth", res.envelope_samples_per_tooth, false);
  }
  if (const json* p = reader.object(root, "", "ports", false)) {
    const std::string path = "ports.";
    reader.check_keys(*p, path, {"extra_land_deg", "outlet_open_advance_deg", "outlet_close_delay_deg",
                                 "inlet_open_advance_deg", "inlet_close_delay_deg", "inner_radius_mm", "outer_radius_mm"});
    PortSettings& ports = design.ports;
    reader.number(*p, path, "extra_land_deg", units::degree, ports.extra_land_rad, false);
    reader.number(*p, path, "outlet_open_advance_deg", units::degree, ports.outlet_open_advance_rad, false);
    reader.number(*p, path, "outlet_close_delay_deg", units::degree, ports.outlet_close_delay_rad, false);
    reader.number(*p, path, "inlet_open_advance_deg", units::degree, ports.inlet_open_advance_rad, false);
    reader.number(*p, path, "inlet_close_delay_deg", units::degree, ports.inlet_close_delay_rad, false);
    reader.number(*p, path, "inner_radius_mm", units::mm, ports.inner_radius_m, false);
    reader.number(*p, path, "outer_radius_mm", units::mm, ports.outer_radius_m, false);
  }
  if (const json* l = reader.object(root, "", "leakage", false)) {
    const std::string path = "leakage.";
    reader.check_keys(*l, path, {"model", "contraction_coefficient", "tip_inertial_loss", "tip_transition_reynolds"});
    LeakageSettings& leakage = design.leakage;
    std::string model = to_string(leakage.model);
    reader.text(*l, path, "model", model, false);
    if (model == "paper") {
      leakage.model = LeakageModel::paper;
    } else if (model == "refined") {
      leakage.model = LeakageModel::refined;
    } else {
      problems.push_back({rule::wrong_type, strprintf("'leakage.model' is \"%s\"; it must be \"paper\" or \"refined\"",
                                                      one_line_excerpt(model).c_str())});
    }
    reader.number(*l, path, "contraction_coefficient", 1.0, leakage.contraction_coefficient, false);
    reader.number(*l, path, "tip_inertial_loss", 1.0, leakage.tip_inertial_loss, false);
    reader.number(*l, path, "tip_transition_reynolds", 1.0, leakage.tip_transition_reynolds, false);
  }
  if (const json* list = reader.member(root, "", "tolerances", false)) {
    if (!list->is_array()) {
      problems.push_back({rule::wrong_type, strprintf("'tolerances' must be an array, found %s", describe_json_value(*list).c_str())});
    } else {
      for (std::size_t i = 0; i < list->size(); ++i) {
        const json& entry = (*list)[i];
        const std::string path = strprintf("tolerances[%zu].", i);
        if (!entry.is_object()) {
          problems.push_back({rule::wrong_type, strprintf("'tolerances[%zu]' must be an object, found %s", i, describe_json_value(entry).c_str())});
          continue;
        }
        Tolerance t;
        reader.text(entry, path, "parameter", t.parameter, true);
        const DesignParameter* parameter = find_design_parameter(t.parameter);
        if (parameter == nullptr || t.parameter == "Z") {
          if (!t.parameter.empty()) {
            problems.push_back({rule::tolerances, strprintf("'%sparameter' is \"%s\": not a parameter that can vary continuously (use one of: %s)",
                                                            path.c_str(), one_line_excerpt(t.parameter).c_str(), tolerable_parameter_names().c_str())});
          }
          continue;
        }
        const std::string unit = parameter->default_unit;
        const std::string amount_key = unit.empty() ? "plus_minus" : "plus_minus_" + unit;
        reader.check_keys(entry, path, {"parameter", "distribution", amount_key.c_str()});
        std::string distribution = "normal";
        reader.text(entry, path, "distribution", distribution, false);
        if (distribution == "normal") {
          t.distribution = ToleranceDistribution::normal;
        } else if (distribution == "uniform") {
          t.distribution = ToleranceDistribution::uniform;
        } else {
          problems.push_back({rule::wrong_type, strprintf("'%sdistribution' is \"%s\"; it must be \"normal\" or \"uniform\"",
                                                          path.c_str(), one_line_excerpt(distribution).c_str())});
        }
        reader.number(entry, path, amount_key.c_str(), default_unit_factor(*parameter), t.plus_minus_si, true);
        design.tolerances.push_back(std::move(t));
      }
    }
  }
  if (!problems.empty()) return problems;
  return design;
}

std::string design_to_json(const Design& design) {
  const RotorGeometry& g = design.geometry;
  const OperatingPoint& o = design.operating;
  const Resolution& r = design.resolution;
  // The number to write for `key`: the one read from the file if it still gives the same SI value,
  // else the shortest decimal that does.
  auto file_value = [&design](const std::string& key, double value_in_si, double factor) {
    const auto typed = design.numbers_as_read.find(key);
    if (typed != design.numbers_as_read.end()) {
      const double typed_si = typed->second * factor;
      if (std::memcmp(&typed_si, &value_in_si, sizeof typed_si) == 0) return typed->second;
    }
    return to_file_units(value_in_si, factor);
  };
  using ordered = nlohmann::ordered_json;
  // object[key] = the file value of an SI number; `section` is the object's key in the file.
  auto put = [&file_value](ordered& object, const char* section, const char* key, double value_in_si, double factor) {
    object[key] = file_value(std::string(section) + "." + key, value_in_si, factor);
  };
  ordered geometry = ordered::object();
  auto put_geometry = [&](const char* key, double value_in_si, double factor) {
    put(geometry, "geometry", key, value_in_si, factor);
  };
  geometry["tooth_count"] = g.tooth_count;
  put_geometry("lobe_centre_radius_mm", g.lobe_centre_radius_m, units::mm);
  put_geometry("eccentricity_mm", g.eccentricity_m, units::mm);
  put_geometry("lobe_radius_mm", g.lobe_radius_m, units::mm);
  geometry["outer_rotor"] = to_string(g.outer_kind);
  if (g.outer_kind == OuterRotorKind::circular_arc || g.root_radius_m != 0) {
    put_geometry("root_radius_mm", g.root_radius_m, units::mm);
  }
  put_geometry("width_mm", g.width_m, units::mm);
  put_geometry("bore_diameter_mm", g.bore_diameter_m, units::mm);
  put_geometry("outer_diameter_mm", g.outer_diameter_m, units::mm);
  put_geometry("profile_clearance_um", g.profile_clearance_m, units::um);
  put_geometry("axial_clearance_um", g.axial_clearance_m, units::um);
  put_geometry("outer_diameter_clearance_um", g.outer_diameter_clearance_m, units::um);
  if (g.keyway_width_m != 0 || g.keyway_depth_m != 0) {
    put_geometry("keyway_width_mm", g.keyway_width_m, units::mm);
    put_geometry("keyway_depth_mm", g.keyway_depth_m, units::mm);
  }

  ordered operating = ordered::object();
  put(operating, "operating_point", "inlet_pressure_bar", o.inlet_pressure_Pa, units::bar);
  put(operating, "operating_point", "outlet_pressure_bar", o.outlet_pressure_Pa, units::bar);
  put(operating, "operating_point", "speed_rpm", o.speed_rad_s, units::rpm);
  put(operating, "operating_point", "viscosity_mPa_s", o.viscosity_Pa_s, units::mPa_s);
  operating["density_kg_m3"] = o.density_kg_m3;

  ordered resolution = ordered::object();
  resolution["angular_step_deg"] = file_value("resolution.angular_step_deg", r.angular_step_rad, units::degree);
  resolution["profile_samples_per_tooth"] = r.profile_samples_per_tooth;
  resolution["envelope_positions"] = r.envelope_positions;
  resolution["envelope_samples_per_tooth"] = r.envelope_samples_per_tooth;

  ordered root;
  root["format"] = design_file_format;
  root["version"] = design_file_version;
  root["name"] = design.name;
  if (!design.description.empty()) root["description"] = design.description;
  root["geometry"] = geometry;
  root["operating_point"] = operating;
  root["resolution"] = resolution;
  const PortSettings& p = design.ports;
  ordered ports;
  auto put_port = [&](const char* key, double value_in_si, double factor) { put(ports, "ports", key, value_in_si, factor); };
  put_port("extra_land_deg", p.extra_land_rad, units::degree);
  put_port("outlet_open_advance_deg", p.outlet_open_advance_rad, units::degree);
  put_port("outlet_close_delay_deg", p.outlet_close_delay_rad, units::degree);
  put_port("inlet_open_advance_deg", p.inlet_open_advance_rad, units::degree);
  put_port("inlet_close_delay_deg", p.inlet_close_delay_rad, units::degree);
  put_port("inner_radius_mm", p.inner_radius_m, units::mm);
  put_port("outer_radius_mm", p.outer_radius_m, units::mm);
  root["ports"] = ports;
  const LeakageSettings& l = design.leakage;
  ordered leakage;
  leakage["model"] = to_string(l.model);
  leakage["contraction_coefficient"] = l.contraction_coefficient;
  leakage["tip_inertial_loss"] = l.tip_inertial_loss;
  leakage["tip_transition_reynolds"] = l.tip_transition_reynolds;
  root["leakage"] = leakage;
  if (!design.tolerances.empty()) {
    ordered tolerances = ordered::array();
    for (std::size_t i = 0; i < design.tolerances.size(); ++i) {
      const Tolerance& t = design.tolerances[i];
      const DesignParameter* parameter = find_design_parameter(t.parameter);
      const std::string unit = parameter != nullptr ? parameter->default_unit : "";
      const std::string amount_key = unit.empty() ? "plus_minus" : "plus_minus_" + unit;
      ordered entry;
      entry["parameter"] = t.parameter;
      entry["distribution"] = to_string(t.distribution);
      entry[amount_key] = file_value(strprintf("tolerances[%zu].", i) + amount_key, t.plus_minus_si,
                                     parameter != nullptr ? default_unit_factor(*parameter) : 1.0);
      tolerances.push_back(entry);
    }
    root["tolerances"] = tolerances;
  }
  return root.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

Result<Design> read_design_file(const std::filesystem::path& path) {
  std::string text;
  try {
    text = read_file_bounded(path, max_design_file_bytes, "design file");
  } catch (const FileError& error) {
    // Too large is a property of the content (a diagnostic); anything else is an I/O failure.
    if (error.kind() == FileError::Kind::too_large) {
      return Result<Design>::failure(rule::file_too_large, error.what());
    }
    throw;
  }
  return parse_design_json(text);
}

void write_design_file(const std::filesystem::path& path, const Design& design) {
  write_file_atomically(path, design_to_json(design));
}

}  // namespace gerotor
