// Sweeps: axis parsing, parameter setters with units, parallel evaluation, outputs.
#include "gerotor/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <system_error>
#include <thread>

#include <nlohmann/json.hpp>

#include "gerotor/flow.hpp"
#include "gerotor/pump.hpp"
#include "gerotor/svg_plot.hpp"
#include "gerotor/text.hpp"
#include "gerotor/torque.hpp"
#include "gerotor/validation.hpp"

namespace gerotor {
namespace {

struct UnitFactor {
  const char* unit;
  double factor;
};

/// The units accepted for a parameter, by its default unit's family.
std::vector<UnitFactor> units_like(const std::string& default_unit) {
  if (default_unit == "um" || default_unit == "mm") return {{"um", units::um}, {"mm", units::mm}, {"m", 1.0}};
  if (default_unit == "bar") return {{"bar", units::bar}, {"kPa", 1e3}, {"MPa", 1e6}, {"Pa", 1.0}};
  if (default_unit == "rpm") return {{"rpm", units::rpm}, {"rad_s", 1.0}};
  if (default_unit == "mPa_s") return {{"mPa_s", units::mPa_s}, {"cP", units::mPa_s}, {"Pa_s", 1.0}};
  if (default_unit == "deg") return {{"deg", units::degree}, {"rad", 1.0}};
  if (default_unit == "kg_m3") return {{"kg_m3", 1.0}};
  return {{"", 1.0}};
}

/// Sets parameter `name` of the design to `si` (SI units).
void apply(Design& d, const std::string& name, double si) {
  RotorGeometry& g = d.geometry;
  OperatingPoint& o = d.operating;
  if (name == "jp") g.profile_clearance_m = si;
  else if (name == "jc") g.axial_clearance_m = si;
  else if (name == "speed") o.speed_rad_s = si;
  else if (name == "inlet_pressure") o.inlet_pressure_Pa = si;
  else if (name == "outlet_pressure") o.outlet_pressure_Pa = si;
  else if (name == "dp") o.outlet_pressure_Pa = o.inlet_pressure_Pa + si;
  else if (name == "viscosity") o.viscosity_Pa_s = si;
  else if (name == "density") o.density_kg_m3 = si;
  else if (name == "cc") d.leakage.contraction_coefficient = si;
  else if (name == "Z") g.tooth_count = static_cast<int>(std::lround(si));
  else if (name == "R2") g.lobe_centre_radius_m = si;
  else if (name == "e") g.eccentricity_m = si;
  else if (name == "S") g.lobe_radius_m = si;
  else if (name == "G") g.root_radius_m = si;
  else if (name == "H") g.width_m = si;
  else if (name == "bore") g.bore_diameter_m = si;
  else if (name == "od") g.outer_diameter_m = si;
  else if (name == "extra_land") d.ports.extra_land_rad = si;
}

std::vector<double> metrics_of(const VolumetricResult& v, const MechanicalResult& m, double displacement, double irregularity) {
  const auto& h = v.headline_breakdown();
  const double lpm = units::litre_per_min;
  return {h.volumetric_efficiency,       v.paper.volumetric_efficiency, v.refined.volumetric_efficiency,
          h.real_flow_m3_s / lpm,        v.theoretical_flow_real_ports_m3_s / lpm, h.inter_profile_m3_s / lpm,
          h.inter_face_m3_s / lpm,       displacement / units::cm3,     irregularity,
          m.paper_mechanical_efficiency, m.hydromechanical_efficiency_paper_viscous,
          m.hydromechanical_efficiency_refined_viscous, m.total_efficiency, m.shaft_power_W,
          m.mean_shaft_pressure_torque_Nm * 1e3};
}

}  // namespace

const std::vector<SweepParameter>& sweep_parameters() {
  static const std::vector<SweepParameter> parameters = {
      {"jp", "inter-profile clearance", "um", false},   {"jc", "axial clearance", "um", false},
      {"speed", "shaft speed", "rpm", false},           {"inlet_pressure", "inlet pressure", "bar", false},
      {"outlet_pressure", "outlet pressure", "bar", false}, {"dp", "pressure rise over the inlet", "bar", false},
      {"viscosity", "dynamic viscosity", "mPa_s", false}, {"density", "fluid density", "kg_m3", false},
      {"cc", "contraction coefficient (paper model)", "", false}, {"Z", "tooth count", "", true},
      {"R2", "lobe centre radius", "mm", true},         {"e", "eccentricity", "mm", true},
      {"S", "lobe radius", "mm", true},                 {"G", "root circle radius", "mm", true},
      {"H", "rotor width", "mm", true},                 {"bore", "bore diameter", "mm", true},
      {"od", "outer diameter", "mm", true},             {"extra_land", "extra sealing land", "deg", true},
  };
  return parameters;
}

const std::vector<SweepMetric>& sweep_metrics() {
  static const std::vector<SweepMetric> metrics = {
      {"eta_vol", "1", "volumetric efficiency, headline leakage model"},
      {"eta_vol_paper", "1", "volumetric efficiency, paper model"},
      {"eta_vol_refined", "1", "volumetric efficiency, refined model"},
      {"real_flow", "L/min", "real flow Q_r, headline model"},
      {"theoretical_flow", "L/min", "theoretical flow with the real ports"},
      {"leak_inter_profile", "L/min", "inter-profile leakage, headline model"},
      {"leak_inter_face", "L/min", "inter-face leakage, headline model"},
      {"displacement", "cm3/rev", "displacement per shaft revolution"},
      {"irregularity", "1", "flow irregularity with ideal ports"},
      {"eta_mec_paper", "1", "mechanical efficiency as the paper defines it"},
      {"eta_hm_paper_viscous", "1", "hydromechanical efficiency, energy-consistent, paper viscous model"},
      {"eta_hm", "1", "hydromechanical efficiency, energy-consistent, refined viscous model"},
      {"eta_total", "1", "total efficiency eta_vol x eta_hm"},
      {"shaft_power", "W", "shaft power (pressure + refined viscous)"},
      {"shaft_torque", "N.mm", "mean pressure torque at the shaft"},
  };
  return metrics;
}

Result<SweepAxis> parse_sweep_axis(const std::string& text) {
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0) {
    return Result<SweepAxis>::failure("sweep_axis", "expected NAME=START:STOP:STEP[UNIT] or NAME=V1,V2,...[UNIT], got '" + text + "'");
  }
  SweepAxis axis;
  axis.parameter = text.substr(0, equals);
  const auto known = std::find_if(sweep_parameters().begin(), sweep_parameters().end(),
                                  [&](const SweepParameter& p) { return axis.parameter == p.name; });
  if (known == sweep_parameters().end()) {
    std::string names;
    for (const auto& p : sweep_parameters()) names += (names.empty() ? "" : ", ") + std::string(p.name);
    return Result<SweepAxis>::failure("sweep_axis", "unknown parameter '" + axis.parameter + "' (known: " + names + ")");
  }
  std::string body = text.substr(equals + 1);
  // Unit: the longest accepted unit name the text ends with (none: the parameter's default unit).
  const auto accepted = units_like(known->default_unit);
  const UnitFactor* unit = nullptr;
  for (const auto& u : accepted) {
    const std::string name = u.unit;
    if (!name.empty() && body.size() > name.size() && body.compare(body.size() - name.size(), name.size(), name) == 0 &&
        (unit == nullptr || name.size() > std::string(unit->unit).size())) {
      unit = &u;
    }
  }
  auto ends_in_letter = [](const std::string& t) {
    return !t.empty() && (std::isalpha(static_cast<unsigned char>(t.back())) || t.back() == '_');
  };
  if (unit != nullptr && ends_in_letter(body.substr(0, body.size() - std::string(unit->unit).size()))) unit = nullptr;
  if (unit != nullptr) {
    body.resize(body.size() - std::string(unit->unit).size());
  } else if (!body.empty() && (std::isalpha(static_cast<unsigned char>(body.back())) || body.back() == '_')) {
    std::string names;
    for (const auto& u : accepted) names += (names.empty() ? "" : ", ") + std::string(*u.unit ? u.unit : "(none)");
    return Result<SweepAxis>::failure("sweep_axis", "the unit of '" + text + "' does not fit " + axis.parameter + " (use " + names + ")");
  } else {
    unit = &*std::find_if(accepted.begin(), accepted.end(), [&](const UnitFactor& u) { return std::string(u.unit) == known->default_unit; });
  }
  axis.unit = unit->unit;
  axis.unit_factor = unit->factor;
  auto number = [&](const std::string& s, double& out) {
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return !s.empty() && end == s.c_str() + s.size() && std::isfinite(out);
  };
  if (body.find(':') != std::string::npos) {
    const auto c1 = body.find(':'), c2 = body.find(':', c1 + 1);
    double start = 0, stop = 0, step = 0;
    if (c2 == std::string::npos || !number(body.substr(0, c1), start) || !number(body.substr(c1 + 1, c2 - c1 - 1), stop) ||
        !number(body.substr(c2 + 1), step) || !(step > 0) || stop < start) {
      return Result<SweepAxis>::failure("sweep_axis", "range '" + text + "' must be START:STOP:STEP with STEP > 0 and STOP >= START");
    }
    const double count = std::floor((stop - start) / step + 1e-9) + 1;
    if (count > 100000) return Result<SweepAxis>::failure("sweep_axis", "range '" + text + "' has more than 100000 values");
    for (int i = 0; i < static_cast<int>(count); ++i) axis.values.push_back(start + i * step);
  } else {
    std::size_t from = 0;
    while (from <= body.size()) {
      const auto comma = body.find(',', from);
      double v = 0;
      if (!number(body.substr(from, comma - from), v)) {
        return Result<SweepAxis>::failure("sweep_axis", "value list '" + text + "' must be numbers separated by commas");
      }
      axis.values.push_back(v);
      if (comma == std::string::npos) break;
      from = comma + 1;
    }
    std::sort(axis.values.begin(), axis.values.end());
    axis.values.erase(std::unique(axis.values.begin(), axis.values.end()), axis.values.end());
  }
  if (axis.parameter == "Z") {
    for (double v : axis.values) {
      if (v != std::round(v)) return Result<SweepAxis>::failure("sweep_axis", strprintf("tooth count Z = %g is not a whole number", v));
    }
  }
  return axis;
}

Result<SweepResult> run_sweep(const Design& base, const std::vector<SweepAxis>& axes, const SweepOptions& options) {
  const auto start_time = std::chrono::steady_clock::now();
  SweepResult sweep;
  sweep.axes = axes;
  std::size_t total = 1;
  for (const auto& axis : axes) {
    if (axis.values.empty()) return Result<SweepResult>::failure("sweep_axis", "axis '" + axis.parameter + "' has no values");
    total *= axis.values.size();
    if (total > max_sweep_points) {
      return Result<SweepResult>::failure("sweep_axis", strprintf("the sweep would have more than %zu points", max_sweep_points));
    }
  }
  for (std::size_t a = 0; a < axes.size(); ++a) {
    for (std::size_t b = a + 1; b < axes.size(); ++b) {
      const bool same = axes[a].parameter == axes[b].parameter;
      const bool conflict = (axes[a].parameter == "dp" && axes[b].parameter == "outlet_pressure") ||
                            (axes[a].parameter == "outlet_pressure" && axes[b].parameter == "dp");
      if (same || conflict) {
        return Result<SweepResult>::failure("sweep_axis", "axes '" + axes[a].parameter + "' and '" + axes[b].parameter +
                                                              "' set the same quantity");
      }
    }
  }
  bool geometry_changes = false;
  for (const auto& axis : axes) {
    for (const auto& p : sweep_parameters()) {
      if (axis.parameter == p.name && p.changes_geometry) geometry_changes = true;
    }
  }
  sweep.shared_geometry = !geometry_changes;
  // Shared geometry: built once. It does not depend on the clearances, the operating point or the
  // leakage settings, so it is built from the base with those reset to valid defaults: a base whose
  // swept value is out of range still sweeps, and every point is validated with its own values.
  std::optional<RotorPair> rotors;
  std::optional<FlowGeometry> flow;
  std::optional<FaceGeometry> faces;
  double displacement = 0, irregularity = 0;
  if (sweep.shared_geometry) {
    Design geometry_base = base;
    geometry_base.operating = OperatingPoint{};
    geometry_base.leakage = LeakageSettings{};
    geometry_base.geometry.profile_clearance_m = 0;
    geometry_base.geometry.axial_clearance_m = 1e-3 * base.geometry.lobe_centre_radius_m;
    geometry_base.geometry.outer_diameter_clearance_m = 0;
    auto built = RotorPair::build(geometry_base);
    if (!built) return built.diagnostics();
    const GeometricAnalysis geometric = analyze_geometry(*built, geometry_base.operating);
    auto flow_built = build_flow_geometry(*built, base.ports, geometric.revolution);
    if (!flow_built) return flow_built.diagnostics();
    displacement = geometric.summary.displacement_m3_per_rev;
    irregularity = geometric.summary.flow_irregularity;
    faces = build_face_geometry(*built, *flow_built);
    rotors = std::move(built).value();
    flow = std::move(flow_built).value();
  }
  sweep.points.resize(total);
  for (auto& point : sweep.points) point.rule = "not_evaluated";
  auto evaluate = [&](std::size_t index) {
    SweepPoint& point = sweep.points[index];
    point.rule.clear();
    Design d = base;
    std::size_t rest = index;
    point.axis_values.resize(axes.size());
    for (std::size_t a = axes.size(); a-- > 0;) {
      const std::size_t i = rest % axes[a].values.size();
      rest /= axes[a].values.size();
      point.axis_values[a] = axes[a].values[i];
    }
    // dp is relative to the inlet pressure: set it after every other axis.
    for (int pass = 0; pass < 2; ++pass) {
      for (std::size_t a = 0; a < axes.size(); ++a) {
        if ((axes[a].parameter == "dp") == (pass == 1)) apply(d, axes[a].parameter, point.axis_values[a] * axes[a].unit_factor);
      }
    }
    try {
      if (sweep.shared_geometry) {
        Diagnostics problems = validate_geometry(d.geometry);
        for (auto& p : validate_operating_point(d.operating)) problems.push_back(std::move(p));
        for (auto& p : validate_leakage(d.leakage)) problems.push_back(std::move(p));
        if (!problems.empty()) {
          point.rule = problems.front().rule;
          point.message = problems.front().message;
          return;
        }
        const VolumetricResult v = evaluate_volumetric(*flow, d.geometry, d.operating, d.leakage, false);
        const MechanicalResult m = evaluate_mechanical(*faces, d.geometry, d.operating, v, displacement, false);
        point.metrics = metrics_of(v, m, displacement, irregularity);
        point.valid = true;
        return;
      }
      auto pump = analyze_pump(d);
      if (!pump) {
        point.rule = pump.diagnostics().front().rule;
        point.message = pump.diagnostics().front().message;
        return;
      }
      point.metrics = metrics_of(pump->volumetric, pump->mechanical, pump->geometry.summary.displacement_m3_per_rev,
                                 pump->geometry.summary.flow_irregularity);
      point.valid = true;
    } catch (const std::exception& error) {  // never lose the sweep to one point
      point.valid = false;
      point.metrics.clear();
      point.rule = "internal_error";
      point.message = error.what();
    }
  };
  std::atomic<std::size_t> next{0}, done{0};
  const unsigned hardware = std::max(1U, std::thread::hardware_concurrency());
  const unsigned wanted = options.threads > 0 ? static_cast<unsigned>(std::min(options.threads, max_sweep_threads)) : hardware;
  const unsigned threads = std::min<unsigned>(wanted, static_cast<unsigned>(std::max<std::size_t>(1, total)));
  auto cancelled = [&] { return options.cancel != nullptr && options.cancel->load(); };
  auto worker = [&] {
    for (std::size_t i; !cancelled() && (i = next.fetch_add(1)) < total;) {
      evaluate(i);
      done.fetch_add(1);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // fewer threads than asked: the others share the work
    }
  }
  if (options.progress && total > 1) {
    // Progress from this thread while one more worker runs beside it.
    std::thread last;
    try {
      last = std::thread(worker);
    } catch (const std::system_error&) {
      worker();
    }
    auto reported = std::chrono::steady_clock::now();
    while (done.load() < total && !cancelled()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      if (std::chrono::steady_clock::now() - reported > std::chrono::milliseconds(100)) {
        options.progress(done.load(), total);
        reported = std::chrono::steady_clock::now();
      }
    }
    if (last.joinable()) last.join();
  } else {
    worker();
  }
  for (auto& t : pool) t.join();
  sweep.cancelled = done.load() < total;
  sweep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return sweep;
}

/// A unit as it may stand in a column name: "L/min" → "L_min", "cm3/rev" → "cm3_per_rev".
std::string column_unit(const std::string& unit) {
  if (unit == "L/min") return "L_min";
  std::string out;
  for (char c : unit) out += c == '/' ? std::string("_per_") : std::string(1, c);
  return out;
}

std::string sweep_to_csv(const SweepResult& sweep) {
  std::string csv;
  for (const auto& axis : sweep.axes) csv += axis.parameter + (axis.unit.empty() ? "" : "_" + axis.unit) + ",";
  csv += "valid";
  for (const auto& m : sweep_metrics()) csv += std::string(",") + m.name + (std::string(m.unit) == "1" ? "" : "_" + column_unit(m.unit));
  csv += ",rule\n";
  for (const auto& p : sweep.points) {
    for (double v : p.axis_values) csv += strprintf("%.10g,", v);
    csv += p.valid ? "1" : "0";
    for (std::size_t i = 0; i < sweep_metrics().size(); ++i) csv += p.valid ? strprintf(",%.10g", p.metrics[i]) : ",";
    csv += "," + p.rule + "\n";
  }
  return csv;
}

std::string sweep_to_json(const SweepResult& sweep) {
  nlohmann::ordered_json root;
  root["format"] = "gerotor-studio-sweep";
  root["version"] = 1;
  root["shared_geometry"] = sweep.shared_geometry;
  root["cancelled"] = sweep.cancelled;
  nlohmann::ordered_json axes = nlohmann::ordered_json::array();
  for (const auto& a : sweep.axes) axes.push_back({{"parameter", a.parameter}, {"unit", a.unit}, {"values", a.values}});
  root["axes"] = axes;
  nlohmann::ordered_json metrics = nlohmann::ordered_json::array();
  for (const auto& m : sweep_metrics()) metrics.push_back({{"name", m.name}, {"unit", m.unit}, {"description", m.description}});
  root["metrics"] = metrics;
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (const auto& p : sweep.points) {
    nlohmann::ordered_json point;
    point["axis_values"] = p.axis_values;
    point["valid"] = p.valid;
    if (p.valid) {
      point["metrics"] = p.metrics;
    } else {
      point["rule"] = p.rule;
      point["message"] = p.message;
    }
    points.push_back(point);
  }
  root["points"] = points;
  return root.dump(1) + "\n";
}

Result<std::string> sweep_to_svg(const SweepResult& sweep, const std::string& metric, const std::string& title) {
  const auto& metrics = sweep_metrics();
  const auto it = std::find_if(metrics.begin(), metrics.end(), [&](const SweepMetric& m) { return metric == m.name; });
  if (it == metrics.end()) {
    std::string names;
    for (const auto& m : metrics) names += (names.empty() ? "" : ", ") + std::string(m.name);
    return Result<std::string>::failure("sweep_metric", "unknown metric '" + metric + "' (known: " + names + ")");
  }
  const auto column = static_cast<std::size_t>(it - metrics.begin());
  std::vector<double> values;
  for (const auto& p : sweep.points) values.push_back(p.valid ? p.metrics[column] : std::numeric_limits<double>::quiet_NaN());
  auto axis_label = [](const SweepAxis& a) { return a.parameter + (a.unit.empty() ? "" : " [" + a.unit + "]"); };
  PlotLabels labels;
  labels.title = title;
  labels.value_label = std::string(it->name) + (std::string(it->unit) == "1" ? "" : " [" + std::string(it->unit) + "]");
  if (sweep.axes.size() == 1) {
    labels.x_label = axis_label(sweep.axes[0]);
    labels.y_label = labels.value_label;
    return line_plot_svg(sweep.axes[0].values, values, labels);
  }
  if (sweep.axes.size() == 2) {
    // Points are row-major with the second axis fastest: x = second axis, y = first, as in the paper's maps.
    labels.x_label = axis_label(sweep.axes[1]);
    labels.y_label = axis_label(sweep.axes[0]);
    return heat_map_svg(sweep.axes[1].values, sweep.axes[0].values, values, labels);
  }
  return Result<std::string>::failure("sweep_axis", "an SVG plot needs one or two axes");
}

}  // namespace gerotor
