// Data comparison: import a CSV or JSON table of measured or CFD data, map its columns (which one is
// the shaft angle, which the quantity, with unit factors to SI), overlay it on the matching plot and
// show the error metrics against the model curve (max, RMS, % of the model's range; like Fig. 16c/f).
// Parsing, mapping and metrics live in core (gerotor/data_import.hpp); this is only the dialog.
#pragma once

#include <QDialog>
#include <memory>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QTableWidget;

namespace gerotor::gui {

class Controller;
class PlotsPanel;

class ComparisonDialog : public QDialog {
  Q_OBJECT

 public:
  ComparisonDialog(Controller* controller, PlotsPanel* plots, QWidget* parent = nullptr);

  /// Loads a file (no dialog), for tests. Returns an error text, empty on success.
  QString loadFile(const QString& path);
  /// Maps, overlays and computes the metrics with the current choices; returns the metrics text or
  /// an error (prefixed "error:").
  QString apply();
  void setQuantity(int index);
  void setColumns(int angle_column, int quantity_column);
  [[nodiscard]] QLabel* metricsLabel() const { return metrics_; }

 private:
  void browse();
  void fillColumns();

  Controller* controller_;
  PlotsPanel* plots_;
  QLineEdit* path_;
  QComboBox* angle_column_;
  QComboBox* angle_unit_;
  QComboBox* quantity_;
  QComboBox* quantity_column_;
  QDoubleSpinBox* quantity_factor_;
  QTableWidget* preview_;
  QLabel* metrics_;
  struct Table;
  std::shared_ptr<Table> table_;
};

}  // namespace gerotor::gui
