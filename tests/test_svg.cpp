// The SVG writers themselves (core/src/svg_plot.cpp, core/src/profile_svg.cpp), read back with a small
// XML reader (svg_check.hpp): well formed, one <svg> root with its size, no "nan" or "inf", the
// expected number of cells, points, bars and chambers, labels escaped, and degenerate input (no data,
// one point, equal values, NaN among the values) drawn plainly with finite coordinates only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "gerotor/ports.hpp"
#include "gerotor/profile_svg.hpp"
#include "gerotor/rotor_pair.hpp"
#include "gerotor/random.hpp"
#include "gerotor/svg_plot.hpp"
#include "svg_check.hpp"
#include "test_designs.hpp"

namespace gerotor {
namespace {

using testing::parse_svg;
using testing::SvgDocument;
using testing::SvgElement;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
/// A label with every character XML reserves.
const std::string hostile = "Q <in> & \"out\"";
const std::string hostile_escaped = "Q &lt;in&gt; &amp; &quot;out&quot;";

PlotLabels labels() { return {hostile + " title", hostile + " x", hostile + " y", hostile + " value"}; }

/// Parsed, checked for well-formedness and finite numbers, with a root that has a positive size.
SvgDocument checked(const std::string& svg) {
  SvgDocument doc = parse_svg(svg);
  EXPECT_TRUE(doc.errors.empty()) << testing::joined(doc.errors) << svg.substr(0, 3000);
  if (doc.elements.empty()) return doc;
  const SvgElement& root = doc.elements[0];
  EXPECT_EQ(root.attribute("xmlns"), "http://www.w3.org/2000/svg");
  EXPECT_GT(std::strtod(root.attribute("width").c_str(), nullptr), 0.0) << root.attribute("width");
  EXPECT_GT(std::strtod(root.attribute("height").c_str(), nullptr), 0.0) << root.attribute("height");
  if (root.has("viewBox")) {
    const auto box = testing::numbers_in(root.attribute("viewBox"));
    EXPECT_EQ(box.size(), 4u);
    if (box.size() == 4) {
      EXPECT_GT(box[2], 0.0);
      EXPECT_GT(box[3], 0.0);
    }
  }
  return doc;
}

/// The labels appear escaped, never raw, and read back as given.
void expect_escaped(const std::string& svg, const SvgDocument& doc, const std::vector<std::string>& expected) {
  EXPECT_EQ(svg.find(hostile), std::string::npos) << "a label written unescaped";
  EXPECT_NE(svg.find(hostile_escaped), std::string::npos);
  const auto texts = doc.texts();
  for (const auto& label : expected) {
    EXPECT_NE(std::find(texts.begin(), texts.end(), label), texts.end()) << "no <text> reads '" << label << "'";
  }
}

/// Elements with a <title> child: the cells of a map.
std::vector<const SvgElement*> cells(const SvgDocument& doc) {
  std::vector<const SvgElement*> found;
  for (const auto* title : doc.all("title")) found.push_back(&doc.elements[static_cast<std::size_t>(title->parent)]);
  return found;
}

TEST(SvgHeatMap, OneCellPerPointInvalidOnesHatchedAndLabelsEscaped) {
  const std::vector<double> x = {1, 2, 3, 4}, y = {10, 20, 30};
  std::vector<double> values = {0.1, 0.2, 0.3, 0.4, 0.5, nan, 0.7, 0.8, 0.9, 1.0, nan, 1.2};
  const std::string svg = heat_map_svg(x, y, values, labels());
  const SvgDocument doc = checked(svg);
  expect_escaped(svg, doc, {hostile + " title", hostile + " x", hostile + " y", hostile + " value"});
  const auto grid = cells(doc);
  ASSERT_EQ(grid.size(), x.size() * y.size());
  std::size_t hatched = 0;
  for (const auto* cell : grid) {
    EXPECT_EQ(cell->name, "rect");
    hatched += cell->attribute("fill") == "url(#invalid)" ? 1 : 0;
  }
  EXPECT_EQ(hatched, 2u);
  const auto texts = doc.texts();
  EXPECT_NE(std::find(texts.begin(), texts.end(), "invalid design"), texts.end()) << "the legend names the hatching";
  // The lowest and the highest value get the two ends of the colour map.
  EXPECT_EQ(grid[0]->attribute("fill"), viridis(0.0));
  EXPECT_EQ(grid[11]->attribute("fill"), viridis(1.0));
  // Cells tile the plot: each row of cells is as wide as the others and no two cells coincide.
  std::vector<std::pair<std::string, std::string>> corners;
  for (const auto* cell : grid) corners.emplace_back(cell->attribute("x"), cell->attribute("y"));
  std::sort(corners.begin(), corners.end());
  EXPECT_EQ(std::adjacent_find(corners.begin(), corners.end()), corners.end());
}

TEST(SvgHeatMap, DegenerateGridsGiveAPlainPicture) {
  // No cells at all.
  EXPECT_TRUE(cells(checked(heat_map_svg({}, {}, {}, labels()))).empty());
  // One cell, equal values, no valid value: the colour is defined, nothing is NaN.
  const SvgDocument one = checked(heat_map_svg({5}, {7}, {3.5}, labels()));
  ASSERT_EQ(cells(one).size(), 1u);
  EXPECT_EQ(cells(one)[0]->attribute("fill").size(), 7u) << "#rrggbb";
  const SvgDocument flat = checked(heat_map_svg({1, 2}, {1, 2}, {2, 2, 2, 2}, labels()));
  for (const auto* cell : cells(flat)) EXPECT_EQ(cell->attribute("fill"), cells(flat)[0]->attribute("fill"));
  const std::string none = heat_map_svg({1, 2}, {1, 2}, {nan, nan, nan, nan}, labels());
  const SvgDocument invalid = checked(none);
  for (const auto* cell : cells(invalid)) EXPECT_EQ(cell->attribute("fill"), "url(#invalid)");
}

TEST(SvgLinePlot, OneMarkerPerFinitePointAndACrossPerMissingOne) {
  const std::vector<double> x = {0, 1, 2, 3, 4, 5, 6};
  const std::vector<double> v = {1, 4, nan, 9, 16, nan, 36};
  const std::string svg = line_plot_svg(x, v, labels());
  const SvgDocument doc = checked(svg);
  expect_escaped(svg, doc, {hostile + " title", hostile + " x", hostile + " y"});
  EXPECT_EQ(doc.count("circle"), 5u);
  const auto texts = doc.texts();
  EXPECT_EQ(std::count(texts.begin(), texts.end(), "x"), 2) << "each missing point is marked";
  const auto paths = doc.all("path");
  ASSERT_EQ(paths.size(), 1u);
  const std::string d = paths[0]->attribute("d");
  EXPECT_EQ(std::count(d.begin(), d.end(), 'M'), 3) << "the line breaks at each missing point: " << d;
  EXPECT_EQ(std::count(d.begin(), d.end(), 'L'), 2) << d;
  // Points keep their order along x and higher values are drawn higher (smaller y).
  const auto circles = doc.all("circle");
  for (std::size_t i = 1; i < circles.size(); ++i) {
    EXPECT_LT(std::stod(circles[i - 1]->attribute("cx")), std::stod(circles[i]->attribute("cx")));
    EXPECT_GT(std::stod(circles[i - 1]->attribute("cy")), std::stod(circles[i]->attribute("cy")));
  }
}

TEST(SvgLinePlot, DegenerateSeriesGiveAPlainPicture) {
  EXPECT_EQ(checked(line_plot_svg({}, {}, labels())).count("circle"), 0u);
  EXPECT_EQ(checked(line_plot_svg({2}, {3}, labels())).count("circle"), 1u);
  const SvgDocument flat = checked(line_plot_svg({1, 2, 3}, {5, 5, 5}, labels()));
  ASSERT_EQ(flat.count("circle"), 3u);
  for (const auto* c : flat.all("circle")) EXPECT_EQ(c->attribute("cy"), flat.all("circle")[0]->attribute("cy"));
  const SvgDocument same_x = checked(line_plot_svg({4, 4}, {1, 2}, labels()));
  EXPECT_EQ(same_x.count("circle"), 2u);
  const SvgDocument all_missing = checked(line_plot_svg({1, 2, 3}, {nan, nan, nan}, labels()));
  EXPECT_EQ(all_missing.count("circle"), 0u);
  const auto texts = all_missing.texts();
  EXPECT_EQ(std::count(texts.begin(), texts.end(), "x"), 3);
}

TEST(SvgFeasibilityMap, CellsByRuleWithTheirCountsAndTheEdgeOfTheValidRegion) {
  const std::vector<double> x = {1, 2, 3}, y = {1, 2, 3};
  const std::vector<double> values = {nan, 0.5, 0.6, nan, 0.7, 0.8, nan, nan, 0.9};
  const std::vector<std::string> rules = {"inner_undercut", "", "", "inner_undercut", "", "", "<odd & rule>", "", ""};
  const std::string svg = feasibility_map_svg(x, y, values, rules, labels());
  const SvgDocument doc = checked(svg);
  expect_escaped(svg, doc, {hostile + " title", hostile + " x", hostile + " y", hostile + " value"});
  EXPECT_EQ(cells(doc).size(), 9u);
  const auto texts = doc.texts();
  // Invalid cells: two of inner_undercut, one of the odd rule, one with no rule named (counted as "invalid").
  for (const char* legend : {"inner_undercut (2 cells)", "<odd & rule> (1 cells)", "invalid (1 cells)"}) {
    EXPECT_NE(std::find(texts.begin(), texts.end(), legend), texts.end()) << legend;
  }
  EXPECT_EQ(svg.find("<odd & rule>"), std::string::npos);
  // The valid region's edge is drawn (a path of cell edges).
  std::size_t edges = 0;
  for (const auto* p : doc.all("path")) edges += p->attribute("stroke-width") == "2.5" ? 1 : 0;
  EXPECT_EQ(edges, 1u);
  // A map without an invalid cell says so and draws no edge.
  const std::string all_valid = feasibility_map_svg(x, y, std::vector<double>(9, 1.0), std::vector<std::string>(9), labels());
  const SvgDocument valid = checked(all_valid);
  const auto valid_texts = valid.texts();
  EXPECT_NE(std::find(valid_texts.begin(), valid_texts.end(), "every design in the map is valid"), valid_texts.end());
  EXPECT_EQ(valid.count("path"), 0u);
  // Nothing valid and nothing at all: still well formed.
  checked(feasibility_map_svg(x, y, std::vector<double>(9, nan), std::vector<std::string>(9, "clearance_range"), labels()));
  checked(feasibility_map_svg({}, {}, {}, {}, labels()));
}

/// The bars of a histogram picture (fill #2a788e), in drawing order.
std::vector<double> bar_heights(const SvgDocument& doc) {
  std::vector<double> heights;
  for (const auto* bar : doc.with("rect", "fill", "#2a788e")) heights.push_back(std::stod(bar->attribute("height")));
  return heights;
}

TEST(SvgHistograms, BarsFollowTheCountsOfEqualWidthBins) {
  // Values 0, 1, 1, 1, 2 in three bins over [0, 2]: counts 1, 3, 1 → heights ⅓, 1, ⅓ of the tallest.
  HistogramPanel panel{hostile, {0, 1, 1, 1, 2}, 1.0, 0.5, 1.5};
  const std::string svg = histograms_svg({panel}, hostile, 3);
  const SvgDocument doc = checked(svg);
  expect_escaped(svg, doc, {hostile});
  const auto heights = bar_heights(doc);
  ASSERT_EQ(heights.size(), 3u);
  EXPECT_GT(heights[1], 0.0);
  EXPECT_NEAR(heights[0] / heights[1], 1.0 / 3, 1e-3);
  EXPECT_NEAR(heights[2] / heights[1], 1.0 / 3, 1e-3);
  EXPECT_EQ(doc.with("line", "stroke", "#c00").size(), 1u) << "the nominal";
  EXPECT_EQ(doc.with("line", "stroke-dasharray", "4 3").size(), 2u) << "the two percentiles";
  // Four panels: three in the first row, one in the second; each with its bins.
  const std::vector<HistogramPanel> four(4, panel);
  const SvgDocument grid = checked(histograms_svg(four, "four", 7));
  EXPECT_EQ(bar_heights(grid).size(), 28u);
  std::vector<std::string> columns, rows;
  for (const auto* frame : grid.with("rect", "fill", "none")) columns.push_back(frame->attribute("x")), rows.push_back(frame->attribute("y"));
  std::sort(columns.begin(), columns.end());
  std::sort(rows.begin(), rows.end());
  EXPECT_EQ(std::unique(columns.begin(), columns.end()) - columns.begin(), 3);
  EXPECT_EQ(std::unique(rows.begin(), rows.end()) - rows.begin(), 2);
}

TEST(SvgHistograms, DegenerateSamplesGiveAPlainPicture) {
  // All samples equal (and equal to the nominal): one full bar, the others empty.
  const SvgDocument flat = checked(histograms_svg({HistogramPanel{"flat", std::vector<double>(50, 3.0), 3.0, 3.0, 3.0}}, "t", 10));
  const auto heights = bar_heights(flat);
  ASSERT_EQ(heights.size(), 10u);
  EXPECT_EQ(std::count_if(heights.begin(), heights.end(), [](double h) { return h > 0; }), 1);
  // No sample, a NaN and an infinity among the samples (left out), no panel at all.
  checked(histograms_svg({HistogramPanel{"empty", {}, 1.0, 0.5, 1.5}}, "t"));
  const SvgDocument with_nan = checked(histograms_svg({HistogramPanel{"some missing", {1, nan, 2, INFINITY, 2}, 1.5, nan, nan}}, "t", 2));
  const auto counted = bar_heights(with_nan);
  ASSERT_EQ(counted.size(), 2u);
  EXPECT_NEAR(counted[0] / counted[1], 0.5, 1e-3) << "1 | 2, 2: the NaN and the infinity are not counted";
  EXPECT_EQ(with_nan.with("line", "stroke-dasharray", "4 3").size(), 0u) << "NaN percentiles are not drawn";
  checked(histograms_svg({}, "no panels"));
}

TEST(SvgHistograms, ANominalWithoutAValueIsNotDrawnAtNaN) {
  // A study whose nominal design is invalid has no nominal value: no nominal line (it would have NaN
  // coordinates), the samples and percentiles as usual.
  const SvgDocument doc = checked(histograms_svg({HistogramPanel{"eta", {0.8, 0.9}, nan, 0.8, 0.9}}, "t"));
  EXPECT_EQ(doc.with("line", "stroke", "#c00").size(), 0u);
  EXPECT_EQ(doc.with("line", "stroke-dasharray", "4 3").size(), 2u);
  EXPECT_EQ(bar_heights(doc).size(), 30u) << "the default bin count";
}

/// The numbers beside the marked points of a scatter plot (text in the marks' colour), in drawing order.
std::vector<std::string> mark_numbers(const SvgDocument& doc) {
  std::vector<std::string> numbers;
  for (const auto* text : doc.with("text", "fill", "#e8590c")) numbers.push_back(text->text);
  return numbers;
}

TEST(SvgScatter, BackgroundFrontAndNumberedMarks) {
  const std::vector<std::pair<double, double>> background = {{0.5, 1}, {0.6, 2}, {nan, 3}, {0.7, INFINITY}, {0.8, 4}};
  const std::vector<std::pair<double, double>> front = {{0.9, 5}, {0.7, 3}, {0.8, 4}};
  const std::string svg = scatter_svg(background, front, {2, 0, 99}, labels());
  const SvgDocument doc = checked(svg);
  expect_escaped(svg, doc, {hostile + " title", hostile + " x", hostile + " y"});
  EXPECT_EQ(doc.with("circle", "r", "1.6").size(), 3u) << "the finite background points";
  EXPECT_EQ(doc.with("circle", "r", "3.5").size(), 3u);
  const auto marks = doc.with("circle", "r", "7");
  EXPECT_EQ(marks.size(), 2u) << "an index beyond the front is not marked";
  EXPECT_EQ(mark_numbers(doc), (std::vector<std::string>{"1", "2"}));
  // The front is joined in x order: its path's x coordinates ascend.
  const auto lines = doc.with("path", "stroke", "#440154");
  ASSERT_EQ(lines.size(), 1u);
  const auto numbers = testing::numbers_in(lines[0]->attribute("d"));
  ASSERT_EQ(numbers.size(), 6u);
  EXPECT_LT(numbers[0], numbers[2]);
  EXPECT_LT(numbers[2], numbers[4]);
  // Nothing at all, one point.
  checked(scatter_svg({}, {}, {}, labels()));
  EXPECT_EQ(checked(scatter_svg({}, {{1, 1}}, {0}, labels())).with("circle", "r", "7").size(), 1u);
}

TEST(SvgScatter, AFrontPointWithoutAValueIsLeftOutLikeABackgroundOne) {
  // Front points 0 and 2 are drawn and joined; point 1 (NaN) is neither drawn, joined nor marked.
  const SvgDocument doc = checked(scatter_svg({}, {{0.5, 1}, {nan, 2}, {0.7, 3}, {0.6, INFINITY}}, {1, 2}, labels()));
  EXPECT_EQ(doc.with("circle", "r", "3.5").size(), 2u);
  const auto lines = doc.with("path", "stroke", "#440154");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(testing::numbers_in(lines[0]->attribute("d")).size(), 4u) << lines[0]->attribute("d");
  EXPECT_EQ(doc.with("circle", "r", "7").size(), 1u);
  EXPECT_EQ(mark_numbers(doc), std::vector<std::string>{"2"}) << "the second mark keeps its number";
}

TEST(SvgProfile, EveryChamberContactAndPortOnceInsideTheViewBox) {
  for (const auto& file : testing::example_file_names()) {
    Design d = testing::example_design(file);
    d.name = hostile;
    const Analysis analysis = analyze(d).value();
    const RotorPair& rotors = analysis.rotors();
    ProfileSvgOptions options;
    options.shaft_angle_rad = 12 * units::degree;
    const std::string svg = render_profile_svg(analysis, options);
    const SvgDocument doc = checked(svg);
    EXPECT_EQ(svg.find(hostile), std::string::npos) << file;
    EXPECT_NE(svg.find(hostile_escaped + "  |  Z = " + std::to_string(d.geometry.tooth_count)), std::string::npos) << file;
    const SvgElement& root = doc.elements[0];
    EXPECT_EQ(root.attribute("width"), std::to_string(options.pixel_width));
    const auto box = testing::numbers_in(root.attribute("viewBox"));
    ASSERT_EQ(box.size(), 4u);
    // Height in pixels follows the viewBox' aspect ratio.
    EXPECT_NEAR(std::stod(root.attribute("height")), options.pixel_width * box[3] / box[2], 1.0) << file;
    const std::size_t Z = static_cast<std::size_t>(d.geometry.tooth_count);
    const auto chambers = doc.with("path", "fill-opacity", "0.85");
    ASSERT_EQ(chambers.size(), Z) << file;
    EXPECT_EQ(doc.with("circle", "fill", "#d62828").size(), rotors.mesh_state(options.shaft_angle_rad).contact_points.size()) << file;
    EXPECT_EQ(doc.with("circle", "fill", "#d62828").size(), Z) << file;
    std::size_t dashed_ports = 0;
    for (const auto* p : doc.all("path")) dashed_ports += p->has("stroke-dasharray") && p->attribute("fill") == "none" ? 1 : 0;
    EXPECT_EQ(dashed_ports, 2u) << file;
    // Chamber numbers 1 … Z, once each.
    const auto texts = doc.texts();
    for (std::size_t k = 1; k <= Z; ++k) EXPECT_EQ(std::count(texts.begin(), texts.end(), std::to_string(k)), 1) << file << " chamber " << k;
    // Every chamber vertex (drawn in a y-flipped group, in mm) lies inside the viewBox.
    for (const auto* chamber : chambers) {
      const auto xy = testing::numbers_in(chamber->attribute("d"));
      ASSERT_EQ(xy.size() % 2, 0u);
      for (std::size_t i = 0; i + 1 < xy.size(); i += 2) {
        ASSERT_GE(xy[i], box[0]) << file;
        ASSERT_LE(xy[i], box[0] + box[2]) << file;
        ASSERT_GE(-xy[i + 1], box[1]) << file;
        ASSERT_LE(-xy[i + 1], box[1] + box[3]) << file;
      }
    }
  }
}

// The chambers take their colours from the revolution's least and largest volume: at the angle
// where chamber 1 is largest it has the top colour of the scale, and any angle (negative, beyond a
// turn) draws a valid picture.
TEST(SvgProfile, ChambersAreColouredOnTheRevolutionsVolumeScale) {
  const Design d = testing::example_design("automotive-lube-pump.json");
  const Analysis analysis = analyze(d).value();
  const int Z = d.geometry.tooth_count;
  ProfileSvgOptions options;
  options.shaft_angle_rad = -std::numbers::pi / (Z - 1);  // chamber 1 (index 0) at its largest
  const SvgDocument doc = checked(render_profile_svg(analysis, options));
  const auto chambers = doc.with("path", "fill-opacity", "0.85");
  ASSERT_EQ(chambers.size(), static_cast<std::size_t>(Z));
  EXPECT_EQ(chambers[0]->attribute("fill"), viridis(1.0)) << "the largest chamber has the top colour";
  options.shaft_angle_rad = -7.5 - 4 * std::numbers::pi;
  EXPECT_EQ(checked(render_profile_svg(analysis, options)).with("path", "fill-opacity", "0.85").size(), static_cast<std::size_t>(Z));
}

TEST(SvgCheck, TheReaderCatchesWhatItIsFor) {
  // The checker itself: it must not be a test that cannot fail.
  EXPECT_TRUE(parse_svg("<svg width=\"1\" height=\"1\"><rect x=\"1\"/><text>a &amp; b</text></svg>\n").errors.empty());
  for (const char* bad : {"<svg><rect></svg>", "<svg></svg><svg></svg>", "<svg><text>a & b</text></svg>", "<svg x=\"nan\"></svg>",
                          "<svg><path d=\"M1,2 L-inf,3\"/></svg>", "<svg><rect x=1/></svg>", "<g></g>", "<svg>", "text<svg></svg>",
                          "<svg><rect x=\"1\" x=\"2\"/></svg>", "<svg><text>a</text></g></svg>", "<svg><rect width=\"\"/></svg>"}) {
    EXPECT_FALSE(parse_svg(bad).errors.empty()) << bad;
  }
  EXPECT_EQ(testing::numbers_in("M1,-2.5 L.5e1 3"), (std::vector<double>{1, -2.5, 5, 3}));
  EXPECT_EQ(testing::xml_unescape("&lt;a&gt; &amp;amp; &quot;"), "<a> &amp; \"");
}

TEST(NiceAxis, RoundTicksThatCoverTheDataAndRespectZero) {
  auto is_round = [](double step) {
    const double magnitude = std::pow(10.0, std::floor(std::log10(step) + 1e-12));
    const double mantissa = step / magnitude;
    return std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 2.5) < 1e-9 ||
           std::abs(mantissa - 5) < 1e-9 || std::abs(mantissa - 10) < 1e-9;
  };
  Random random(7);
  for (int i = 0; i < 20000; ++i) {
    const double scale = std::pow(10.0, 12 * random.uniform() - 6);
    double a = scale * (2 * random.uniform() - 1), b = scale * (2 * random.uniform() - 1);
    if (i % 3 == 0) a = std::abs(a), b = std::abs(b);  // positive data
    if (i % 7 == 0) b = a;                             // a constant
    const double low = std::min(a, b), high = std::max(a, b);
    const NiceAxis axis = nice_axis(low, high, 6);
    ASSERT_LE(axis.low, low) << low << " " << high;
    ASSERT_GE(axis.high, high) << low << " " << high;
    ASSERT_GT(axis.high, axis.low);
    ASSERT_TRUE(is_round(axis.step)) << axis.step;
    ASSERT_LE(axis.intervals, 6);
    ASSERT_NEAR(axis.low / axis.step, std::round(axis.low / axis.step), 1e-6);
    ASSERT_NEAR(axis.intervals, (axis.high - axis.low) / axis.step, 1e-6);
    if (low >= 0) {
      ASSERT_GE(axis.low, 0.0) << low << " " << high;
    }
    if (high <= 0) {
      ASSERT_LE(axis.high, 0.0) << low << " " << high;
    }
    ASSERT_FALSE(std::signbit(axis.low) && axis.low == 0);
    ASSERT_FALSE(std::signbit(axis.high) && axis.high == 0);
    // The decimals show every tick exactly: step × 10^decimals is a whole number.
    const double scaled = axis.step * std::pow(10.0, axis.decimals);
    ASSERT_NEAR(scaled, std::round(scaled), 1e-6 * scaled) << axis.step << " " << axis.decimals;
    // The step is the least round one: the next smaller would need more intervals.
    if (low != high) {
      const double magnitude = std::pow(10.0, std::floor(std::log10(axis.step) + 1e-12));
      const double mantissa = std::round(axis.step / magnitude * 10) / 10;
      const double smaller = mantissa == 1 ? 0.5 * axis.step : mantissa == 2 ? 0.5 * axis.step : mantissa == 2.5 ? 0.8 * axis.step : 0.5 * axis.step;
      ASSERT_GT(std::ceil(high / smaller - 1e-9) - std::floor(low / smaller + 1e-9), 6) << low << " " << high << " step " << axis.step;
    }
  }
  const NiceAxis volumes = nice_axis(29.08, 233.5, 6);  // the aerospace example's chamber volumes, mm³
  EXPECT_EQ(volumes.low, 0);
  EXPECT_EQ(volumes.high, 250);
  EXPECT_EQ(volumes.step, 50);
  EXPECT_EQ(volumes.decimals, 0);
  const NiceAxis small = nice_axis(-0.013, 0.0371, 5);
  EXPECT_DOUBLE_EQ(small.step, 0.02);  // 0.01 would need 6 intervals
  EXPECT_DOUBLE_EQ(small.low, -0.02);
  EXPECT_DOUBLE_EQ(small.high, 0.04);
  EXPECT_EQ(small.decimals, 2);
}

TEST(NiceAxis, TicksWithinAFixedRange) {
  int decimals = -1;
  const std::vector<double> jp = nice_ticks_within(10, 150, 5, &decimals);  // the map's jp axis, µm
  EXPECT_EQ(jp, (std::vector<double>{25, 50, 75, 100, 125, 150}));
  EXPECT_EQ(decimals, 0);
  const std::vector<double> jc = nice_ticks_within(6, 90, 5, &decimals);
  EXPECT_EQ(jc, (std::vector<double>{20, 40, 60, 80}));
  for (const double v : nice_ticks_within(-3.7, 4.1, 6)) EXPECT_FALSE(std::signbit(v) && v == 0);
  EXPECT_TRUE(nice_ticks_within(1, 1, 5).empty());
}

}  // namespace
}  // namespace gerotor
