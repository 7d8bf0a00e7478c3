// libFuzzer target for the comparison-data importer (CSV and JSON columns), the column mapping and
// the error metrics against a model curve. Built by the "fuzz" preset beside fuzz_inputs; ctest label
// "fuzz"; seeds in fuzz/import_corpus/.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <string_view>
#include <vector>

#include "gerotor/data_import.hpp"

namespace {
void check_finite(double value) {
  if (!std::isfinite(value)) __builtin_trap();  // never NaN or inf out of an accepted table
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto table = gerotor::parse_data_table(text);
  if (!table) {
    if (table.diagnostics().empty() || table.diagnostics().front().rule.empty()) __builtin_trap();
    return 0;
  }
  for (const auto& column : table->columns) {
    if (column.values.size() != table->row_count()) __builtin_trap();
    for (double v : column.values) check_finite(v);
  }
  if (table->columns.size() < 2) return 0;
  const auto curve = gerotor::map_columns(*table, {table->columns[0].name, std::numbers::pi / 180, table->columns[1].name, 1e-3});
  if (!curve) return 0;
  std::vector<double> model_x, model_y;
  for (int j = 0; j < 360; ++j) {
    model_x.push_back(j * std::numbers::pi / 180);
    model_y.push_back(std::sin(model_x.back()));
  }
  const auto metrics = gerotor::compare_to_model(*curve, model_x, model_y, 2 * std::numbers::pi);
  if (metrics) {
    check_finite(metrics->max_abs_error);
    check_finite(metrics->rms_error);
    check_finite(metrics->max_abs_error_percent);
    if (metrics->count != curve->x.size()) __builtin_trap();
  }
  return 0;
}
