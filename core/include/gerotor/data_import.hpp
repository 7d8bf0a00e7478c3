// Imported comparison data (test bench, CFD): a table of named numeric columns read from CSV or JSON,
// a mapping of two columns to an abscissa and a quantity in SI, and the error of the data against a
// model curve interpolated at the data's abscissae (max |error|, RMS, and both as % of the model's
// range, like the paper's Fig. 16c/f). Every failure is a Diagnostic naming the rule and the values
// (line and column of a bad cell). No Qt: the GUI's comparison dialog and tests use it alike.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "gerotor/result.hpp"

namespace gerotor {

namespace rule {
inline constexpr const char* import_too_large = "import_too_large";
inline constexpr const char* import_syntax = "import_syntax";
inline constexpr const char* import_empty = "import_empty";
inline constexpr const char* import_bad_cell = "import_bad_cell";
inline constexpr const char* import_ragged_row = "import_ragged_row";
inline constexpr const char* import_duplicate_column = "import_duplicate_column";
inline constexpr const char* import_unknown_column = "import_unknown_column";
inline constexpr const char* import_unit_factor = "import_unit_factor";
inline constexpr const char* import_model_curve = "import_model_curve";
}  // namespace rule

/// Largest import accepted (bytes) and most rows/columns: bench logs are far smaller.
inline constexpr std::size_t max_import_bytes = 32u << 20;
inline constexpr std::size_t max_import_rows = 1000000;
inline constexpr std::size_t max_import_columns = 256;

struct DataColumn {
  std::string name;
  std::vector<double> values;
};

struct DataTable {
  std::vector<DataColumn> columns;  ///< all of the same length
  [[nodiscard]] std::size_t row_count() const { return columns.empty() ? 0 : columns.front().values.size(); }
  /// Index of the column with this name, or -1.
  [[nodiscard]] int find(std::string_view name) const;
};

/// CSV: a header row of names, then rows of numbers; delimiter ',' or ';' (detected from the header,
/// ';' allows a decimal comma), optional double quotes around names, blank lines and lines starting
/// with '#' skipped, CRLF accepted. Fails on a non-numeric or non-finite cell (import_bad_cell, with
/// line and column), a row with a different number of cells (import_ragged_row), no data rows
/// (import_empty), duplicate names, or a text beyond the caps (import_too_large).
Result<DataTable> parse_csv_table(std::string_view text);

/// JSON: an object of columns {"name": [numbers], ...}, optionally wrapped as {"columns": {...}}, or
/// an array of column objects [{"name": "...", "values": [...]}, ...]. All columns equally long.
Result<DataTable> parse_json_table(std::string_view text);

/// JSON when the first non-blank character is '{' or '[', CSV otherwise.
Result<DataTable> parse_data_table(std::string_view text);

/// Which columns hold the abscissa (e.g. the shaft angle) and the quantity, and the factors that turn
/// their values into SI (e.g. degree → rad = π/180, L/min → m³/s = 1/60000).
struct ColumnMapping {
  std::string abscissa_column;
  double abscissa_factor = 1;
  std::string quantity_column;
  double quantity_factor = 1;
};

struct Curve {
  std::vector<double> x;  ///< SI
  std::vector<double> y;  ///< SI
};

/// The mapped curve (SI), in file order. Fails on an unknown column or a factor that is zero or not
/// finite (import_unit_factor), or a scaled value that overflows.
Result<Curve> map_columns(const DataTable& table, const ColumnMapping& mapping);

struct ErrorMetrics {
  std::size_t count = 0;
  double max_abs_error = 0;      ///< max |data − model|, SI
  double rms_error = 0;          ///< sqrt(mean (data − model)²), SI
  double mean_error = 0;         ///< mean (data − model), SI (bias)
  double model_range = 0;        ///< max − min of the model curve, SI
  double max_abs_error_percent = 0;  ///< of the model's range (of its mean |value| if the range is 0)
  double rms_error_percent = 0;
  double abscissa_of_max_error = 0;
};

/// Error of `data` against the model curve (model_x ascending), linearly interpolated at each data
/// abscissa. With period > 0 the model is periodic (abscissae are reduced into [model_x[0],
/// model_x[0] + period) and the interpolation wraps); otherwise data outside the model's range fail
/// (import_model_curve). Fails also on an empty or non-ascending model, or mismatched sizes.
Result<ErrorMetrics> compare_to_model(const Curve& data, const std::vector<double>& model_x,
                                      const std::vector<double>& model_y, double period = 0);

/// Bilinear interpolation on a grid (x fastest: values[iy * x.size() + ix]); for maps (jp × jc).
/// Points outside the grid or in a cell with a NaN corner are skipped and counted in `skipped`.
struct MapComparison {
  ErrorMetrics metrics;
  std::size_t skipped = 0;
};
Result<MapComparison> compare_to_map(const std::vector<double>& data_x, const std::vector<double>& data_y,
                                     const std::vector<double>& data_value, const std::vector<double>& grid_x,
                                     const std::vector<double>& grid_y, const std::vector<double>& grid_values);

}  // namespace gerotor
