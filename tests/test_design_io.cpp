// Design files: exact round trip, byte-for-byte canonical examples, atomic save, and a clear
// diagnostic for every kind of bad file.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <unistd.h>

#include "commands.hpp"
#include "gerotor/design_io.hpp"
#include "test_designs.hpp"

namespace gerotor {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_identical(const Design& a, const Design& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  const RotorGeometry &g = a.geometry, &h = b.geometry;
  EXPECT_EQ(g.tooth_count, h.tooth_count);
  EXPECT_EQ(g.outer_kind, h.outer_kind);
  for (auto member : {&RotorGeometry::lobe_centre_radius_m, &RotorGeometry::eccentricity_m, &RotorGeometry::lobe_radius_m,
                      &RotorGeometry::root_radius_m, &RotorGeometry::width_m, &RotorGeometry::bore_diameter_m,
                      &RotorGeometry::outer_diameter_m, &RotorGeometry::profile_clearance_m, &RotorGeometry::axial_clearance_m}) {
    EXPECT_TRUE(same_bits(g.*member, h.*member)) << g.*member << " vs " << h.*member;
  }
  for (auto member : {&OperatingPoint::inlet_pressure_Pa, &OperatingPoint::outlet_pressure_Pa, &OperatingPoint::speed_rad_s,
                      &OperatingPoint::viscosity_Pa_s, &OperatingPoint::density_kg_m3}) {
    EXPECT_TRUE(same_bits(a.operating.*member, b.operating.*member));
  }
  EXPECT_TRUE(same_bits(a.resolution.angular_step_rad, b.resolution.angular_step_rad));
  EXPECT_EQ(a.resolution.profile_samples_per_tooth, b.resolution.profile_samples_per_tooth);
  EXPECT_EQ(a.resolution.envelope_positions, b.resolution.envelope_positions);
  EXPECT_EQ(a.resolution.envelope_samples_per_tooth, b.resolution.envelope_samples_per_tooth);
}

TEST(DesignFile, ExamplesAreCanonicalAndRoundTripByteForByte) {
  for (const auto& name : testing::example_file_names()) {
    const std::string text = read_text(std::string(GEROTOR_EXAMPLES_DIR) + "/" + name);
    const Design design = parse_design_json(text).value();
    EXPECT_EQ(design_to_json(design), text) << name;
    expect_identical(parse_design_json(design_to_json(design)).value(), design);
  }
}

TEST(DesignFile, EmbeddedDefaultIsTheShippedExample) {
  EXPECT_EQ(std::string(cli::default_design_json()), read_text(std::string(GEROTOR_EXAMPLES_DIR) + "/aerospace-fuel-pump.json"));
}

TEST(DesignFile, RandomValuesTypedByAUserSurviveSaveAndLoad) {
  std::mt19937_64 random(20261213);
  std::uniform_real_distribution<double> mm(0.1, 80.0);
  std::uniform_int_distribution<int> digits(0, 4);
  auto typed = [&](double value) {  // a value as a user types it: a few decimals
    const double scale = std::pow(10.0, digits(random));
    return std::round(value * scale) / scale;
  };
  for (int i = 0; i < 2000; ++i) {
    Design d = testing::example_design("aerospace-fuel-pump.json");
    const double r2 = typed(mm(random)), e = typed(mm(random) / 20), bar = typed(mm(random) / 3), rpm = typed(mm(random) * 200);
    d.geometry.lobe_centre_radius_m = r2 * units::mm;
    d.geometry.eccentricity_m = e * units::mm;
    d.operating.outlet_pressure_Pa = bar * units::bar;
    d.operating.speed_rad_s = rpm * units::rpm;
    const std::string text = design_to_json(d);
    const Design back = parse_design_json(text).value();
    expect_identical(back, d);
    // What the user typed is what the file shows.
    EXPECT_NEAR(to_file_units(d.geometry.lobe_centre_radius_m, units::mm), r2, 0.0);
    EXPECT_NEAR(to_file_units(d.operating.speed_rad_s, units::rpm), rpm, 0.0);
    EXPECT_NEAR(to_file_units(d.operating.outlet_pressure_Pa, units::bar), bar, 0.0);
  }
}

TEST(DesignFile, SaveIsAtomicAndLeavesNoTemporary) {
  const auto directory = std::filesystem::temp_directory_path() / ("gerotor-save-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(directory);
  const auto path = directory / "design.json";
  const Design d = testing::example_design("automotive-lube-pump.json");
  write_design_file(path, d);
  write_design_file(path, d);  // replacing an existing file
  expect_identical(read_design_file(path).value(), d);
  EXPECT_FALSE(std::filesystem::exists(directory / "design.json.saving"));
  std::filesystem::remove_all(directory);
}

TEST(DesignFile, MissingFileOrADirectoryIsAnIoError) {
  EXPECT_THROW(read_design_file("/nonexistent/design.json"), std::runtime_error);
  EXPECT_THROW(read_design_file(std::filesystem::temp_directory_path()), std::runtime_error);
}

struct BadFile {
  const char* what;
  std::string text;
  const char* rule;
  const char* expected_in_message;
};

std::string example_with(const std::string& from, const std::string& to) {
  std::string text = read_text(std::string(GEROTOR_EXAMPLES_DIR) + "/aerospace-fuel-pump.json");
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test setup: '" + from + "' not in example");
  return text.replace(at, from.size(), to);
}

void PrintTo(const BadFile& bad_file, std::ostream* out) { *out << bad_file.what; }

class BadFiles : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadFiles, AreRejectedWithANamedRule) {
  const auto result = parse_design_json(GetParam().text);
  ASSERT_FALSE(result.ok()) << GetParam().what;
  const std::string text = format_diagnostics(result.diagnostics());
  EXPECT_NE(text.find(GetParam().rule), std::string::npos) << text;
  EXPECT_NE(text.find(GetParam().expected_in_message), std::string::npos) << text;
}

INSTANTIATE_TEST_SUITE_P(
    Files, BadFiles,
    ::testing::Values(
        BadFile{"empty", "", rule::file_syntax, "not valid JSON"},
        BadFile{"truncated", example_with("\"resolution\"", "\"resolution").substr(0, 200), rule::file_syntax, "JSON"},
        BadFile{"array", "[1, 2]", rule::file_format, "JSON object"},
        BadFile{"other format", example_with("gerotor-studio-design", "something-else"), rule::file_format, "something-else"},
        BadFile{"newer version", example_with("\"version\": 1", "\"version\": 7"), rule::file_version, "newer"},
        BadFile{"unknown key", example_with("\"width_mm\"", "\"widht_mm\""), rule::unknown_key, "geometry.widht_mm"},
        BadFile{"missing key", example_with("\"eccentricity_mm\": 1.2,", ""), rule::missing_key, "geometry.eccentricity_mm"},
        BadFile{"string for number", example_with("\"lobe_radius_mm\": 4.0", "\"lobe_radius_mm\": \"4 mm\""), rule::wrong_type, "lobe_radius_mm"},
        BadFile{"fractional teeth", example_with("\"tooth_count\": 9", "\"tooth_count\": 9.5"), rule::wrong_type, "tooth_count"},
        BadFile{"bad kind", example_with("\"circular_arc\"", "\"elliptic\""), rule::wrong_type, "elliptic"},
        BadFile{"missing root radius", example_with("\"root_radius_mm\": 14.5,", ""), rule::missing_key, "root_radius_mm"},
        BadFile{"number beyond double range", example_with("\"width_mm\": 10.0", "\"width_mm\": 1e400"), rule::file_syntax, "overflow"},
        BadFile{"huge integer", example_with("\"tooth_count\": 9", "\"tooth_count\": 100000000000"), rule::wrong_type, "out of range"},
        BadFile{"geometry not object", example_with("\"geometry\": {", "\"geometry\": 3, \"x\": {"), rule::wrong_type, "geometry"}),
    [](const ::testing::TestParamInfo<BadFile>& case_info) {
      std::string name = case_info.param.what;
      for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

TEST(DesignFile, HugeFilesAreRefusedWithoutReadingThem) {
  const auto path = std::filesystem::temp_directory_path() / ("gerotor-huge-" + std::to_string(::getpid()) + ".json");
  {
    std::ofstream out(path, std::ios::binary);
    out.seekp(static_cast<std::streamoff>(max_design_file_bytes) + 10);
    out.put(' ');  // a sparse file: large, nothing written
  }
  const auto result = read_design_file(path);
  std::filesystem::remove(path);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.diagnostics().front().rule, rule::file_too_large);
  EXPECT_EQ(parse_design_json(std::string(max_design_file_bytes + 1, ' ')).diagnostics().front().rule, rule::file_too_large);
}

TEST(DesignFile, NonUtf8TextIsASyntaxErrorNotACrash) {
  std::string text = read_text(std::string(GEROTOR_EXAMPLES_DIR) + "/aerospace-fuel-pump.json");
  text.replace(text.find("Aerospace"), 1, "\xff\xfe");
  const auto result = parse_design_json(text);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.diagnostics().front().rule, rule::file_syntax);
}

}  // namespace
}  // namespace gerotor
