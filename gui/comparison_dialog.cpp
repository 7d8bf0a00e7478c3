// The data-comparison dialog (see comparison_dialog.hpp); parsing and metrics are core's.
#include "comparison_dialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <numbers>

#include "controller.hpp"
#include "gerotor/file_io.hpp"
#include "gerotor/comparison_model.hpp"
#include "gerotor/data_import.hpp"
#include "gerotor/units.hpp"
#include "map_view.hpp"
#include "plots_panel.hpp"

namespace gerotor::gui {

struct ComparisonDialog::Table {
  DataTable data;
};

namespace {

/// The plot a model quantity is drawn on.
PlotKind plot_of(QuantityFamily family) {
  switch (family) {
    case QuantityFamily::chamber_volume: return PlotKind::volumes;
    case QuantityFamily::port_area: return PlotKind::ports;
    case QuantityFamily::flow: return PlotKind::flow;
    case QuantityFamily::torque: return PlotKind::torque;
  }
  return PlotKind::flow;
}

}  // namespace

ComparisonDialog::ComparisonDialog(Controller* controller, PlotsPanel* plots, QWidget* parent)
    : QDialog(parent), controller_(controller), plots_(plots), table_(std::make_shared<Table>()) {
  setWindowTitle(QStringLiteral("Compare with measured or CFD data"));
  auto* layout = new QVBoxLayout(this);
  auto* file_row = new QHBoxLayout();
  path_ = new QLineEdit(this);
  path_->setReadOnly(true);
  auto* browse = new QPushButton(QStringLiteral("Browse…"), this);
  file_row->addWidget(new QLabel(QStringLiteral("CSV or JSON file"), this));
  file_row->addWidget(path_, 1);
  file_row->addWidget(browse);
  layout->addLayout(file_row);

  auto* form = new QFormLayout();
  quantity_ = new QComboBox(this);
  for (const ComparisonQuantity& q : comparison_quantities()) quantity_->addItem(QString::fromUtf8(q.label));
  angle_column_ = new QComboBox(this);
  angle_unit_ = new QComboBox(this);
  angle_unit_->addItem(QStringLiteral("deg"), units::degree);
  angle_unit_->addItem(QStringLiteral("rad"), 1.0);
  quantity_column_ = new QComboBox(this);
  quantity_factor_ = new QDoubleSpinBox(this);  // unused for display; kept for an explicit factor
  quantity_factor_->setVisible(false);
  auto* unit_box = new QComboBox(this);
  unit_box->setObjectName(QStringLiteral("quantityUnit"));
  form->addRow(QStringLiteral("compare with"), quantity_);
  auto* angle_row = new QHBoxLayout();
  angle_row->addWidget(angle_column_, 1);
  angle_row->addWidget(angle_unit_);
  form->addRow(QStringLiteral("shaft angle column (map: jp in µm)"), angle_row);
  auto* quantity_row = new QHBoxLayout();
  quantity_row->addWidget(quantity_column_, 1);
  quantity_row->addWidget(unit_box);
  form->addRow(QStringLiteral("quantity column (map: jc µm, value = next column)"), quantity_row);
  layout->addLayout(form);

  preview_ = new QTableWidget(this);
  preview_->setMinimumHeight(140);
  preview_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  layout->addWidget(preview_, 1);
  metrics_ = new QLabel(this);
  metrics_->setObjectName(QStringLiteral("comparisonMetrics"));
  metrics_->setWordWrap(true);
  metrics_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(metrics_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Apply | QDialogButtonBox::Close, this);
  layout->addWidget(buttons);

  const auto fill_units = [this, unit_box] {
    unit_box->clear();
    for (const QuantityUnit& u : comparison_quantities()[static_cast<std::size_t>(quantity_->currentIndex())].units) {
      unit_box->addItem(QString::fromUtf8(u.name), u.factor);
    }
  };
  fill_units();
  connect(quantity_, &QComboBox::currentIndexChanged, this, fill_units);
  connect(unit_box, &QComboBox::currentIndexChanged, this, [this, unit_box] {
    quantity_factor_->setValue(unit_box->currentData().toDouble());
  });
  quantity_factor_->setDecimals(15);
  quantity_factor_->setRange(0, 1e12);
  quantity_factor_->setValue(unit_box->currentData().toDouble());
  connect(browse, &QPushButton::clicked, this, &ComparisonDialog::browse);
  connect(buttons->button(QDialogButtonBox::Apply), &QPushButton::clicked, this, [this] { apply(); });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  resize(640, 480);
}

void ComparisonDialog::browse() {
  const QString path = QFileDialog::getOpenFileName(this, QStringLiteral("Import data"), QString(),
                                                    QStringLiteral("Data (*.csv *.json *.txt);;All files (*)"));
  if (path.isEmpty()) return;
  const QString error = loadFile(path);
  if (!error.isEmpty()) metrics_->setText(QStringLiteral("<span style='color:#a40000'>%1</span>").arg(error.toHtmlEscaped()));
}

QString ComparisonDialog::loadFile(const QString& path) {
  // Bounded on what is read (a device or an endless pipe ends with a message, never a hang).
  std::string bytes;
  try {
    bytes = read_file_bounded(path.toStdString(), max_import_bytes, "data file");
  } catch (const FileError& error) {
    return QStringLiteral("%1%2").arg(error.kind() == FileError::Kind::too_large ? QStringLiteral("import_too_large: ") : QString(),
                                      QString::fromUtf8(error.what()));
  }
  auto parsed = parse_data_table(bytes);
  if (!parsed) return QString::fromStdString(format_diagnostics(parsed.diagnostics()));
  table_->data = std::move(parsed).value();
  path_->setText(path);
  fillColumns();
  return {};
}

void ComparisonDialog::fillColumns() {
  const DataTable& imported = table_->data;
  angle_column_->clear();
  quantity_column_->clear();
  for (const DataColumn& c : imported.columns) {
    angle_column_->addItem(QString::fromStdString(c.name));
    quantity_column_->addItem(QString::fromStdString(c.name));
  }
  if (imported.columns.size() > 1) quantity_column_->setCurrentIndex(1);
  const int rows = static_cast<int>(std::min<std::size_t>(imported.row_count(), 50));
  preview_->setColumnCount(static_cast<int>(imported.columns.size()));
  preview_->setRowCount(rows);
  QStringList headers;
  for (const DataColumn& c : imported.columns) headers << QString::fromStdString(c.name);
  preview_->setHorizontalHeaderLabels(headers);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < static_cast<int>(imported.columns.size()); ++c) {
      preview_->setItem(r, c, new QTableWidgetItem(QString::number(imported.columns[static_cast<std::size_t>(c)].values[static_cast<std::size_t>(r)], 'g', 8)));
    }
  }
  metrics_->setText(QStringLiteral("%1 rows, %2 columns").arg(imported.row_count()).arg(imported.columns.size()));
}

void ComparisonDialog::setQuantity(int index) { quantity_->setCurrentIndex(index); }

void ComparisonDialog::setColumns(int angle_column, int quantity_column) {
  angle_column_->setCurrentIndex(angle_column);
  quantity_column_->setCurrentIndex(quantity_column);
}

QString ComparisonDialog::apply() {
  const auto fail = [this](const QString& message) {
    metrics_->setText(QStringLiteral("<span style='color:#a40000'>%1</span>").arg(message.toHtmlEscaped()));
    return QStringLiteral("error: ") + message;
  };
  const Analysis* analysis = controller_->analysis();
  if (analysis == nullptr) return fail(QStringLiteral("the design is invalid: no model to compare with"));
  if (table_->data.columns.empty()) return fail(QStringLiteral("no data loaded"));
  const int q = quantity_->currentIndex();
  const ComparisonQuantity& choice = comparison_quantities()[static_cast<std::size_t>(q)];
  const PlotKind plot = plot_of(choice.family);
  const double factor = quantity_factor_->value();
  if (choice.is_map) {
    // Columns: jp (µm) = the angle column, jc (µm) = the quantity column, value = the column after it.
    const int jp = angle_column_->currentIndex(), jc = quantity_column_->currentIndex();
    const int value_column = jc + 1;
    const DataTable& imported = table_->data;
    if (jp < 0 || jc < 0 || value_column >= static_cast<int>(imported.columns.size())) {
      return fail(QStringLiteral("a map needs three columns: jp, jc and the value right after jc"));
    }
    const MapView* map = plots_->mapView();
    if (map->result() == nullptr) return fail(QStringLiteral("no efficiency map computed yet (Efficiency map tab)"));
    std::vector<double> values = imported.columns[static_cast<std::size_t>(value_column)].values;
    for (double& v : values) v *= factor;
    auto compared = compare_to_map(imported.columns[static_cast<std::size_t>(jp)].values, imported.columns[static_cast<std::size_t>(jc)].values,
                                   values, map->result()->axes[0].values, map->result()->axes[1].values, map->metricValues());
    if (!compared) return fail(QString::fromStdString(format_diagnostics(compared.diagnostics())));
    std::vector<QPointF> points;
    for (std::size_t i = 0; i < values.size(); ++i) {
      points.emplace_back(imported.columns[static_cast<std::size_t>(jp)].values[i], imported.columns[static_cast<std::size_t>(jc)].values[i]);
    }
    map->canvas()->setOverlay(points);
    const ErrorMetrics& m = compared->metrics;
    const QString text = QStringLiteral("%1 points on the map (%2 outside or on invalid cells) against %3: max |error| %4 (%5 % of the map's range), "
                                        "RMS %6 (%7 %), bias %8")
                             .arg(m.count)
                             .arg(compared->skipped)
                             .arg(map->metric())
                             .arg(m.max_abs_error, 0, 'g', 4)
                             .arg(m.max_abs_error_percent, 0, 'f', 2)
                             .arg(m.rms_error, 0, 'g', 4)
                             .arg(m.rms_error_percent, 0, 'f', 2)
                             .arg(m.mean_error, 0, 'g', 4);
    metrics_->setText(text);
    return text;
  }
  ColumnMapping mapping;
  mapping.abscissa_column = angle_column_->currentText().toStdString();
  mapping.abscissa_factor = angle_unit_->currentData().toDouble();
  mapping.quantity_column = quantity_column_->currentText().toStdString();
  mapping.quantity_factor = factor;
  auto curve = map_columns(table_->data, mapping);
  if (!curve) return fail(QString::fromStdString(format_diagnostics(curve.diagnostics())));
  const ModelCurve model = model_curve(*analysis, static_cast<std::size_t>(q));
  auto metrics = compare_to_model(*curve, model.angle_rad, model.values, 2 * std::numbers::pi);
  if (!metrics) return fail(QString::fromStdString(format_diagnostics(metrics.diagnostics())));
  const double shown = display_factor(choice.family);
  QList<QPointF> points;
  for (std::size_t i = 0; i < curve->x.size(); ++i) {
    double deg = std::fmod(curve->x[i] / units::degree, 360.0);
    if (deg < 0) deg += 360;
    points.append(QPointF(deg, curve->y[i] / shown));
  }
  const QString name = QStringLiteral("data: ") + QFileInfo(path_->text()).fileName();
  plots_->setOverlay(plot, name, points);
  plots_->setCurrentIndex(static_cast<int>(plot));
  const ErrorMetrics& m = metrics.value();
  const QString unit = QString::fromUtf8(display_unit(choice.family));
  const QString text = QStringLiteral("%1 points against the model's %2: max |error| %3 %4 (%5 % of the model's range, at %6°), "
                                      "RMS %7 %4 (%8 %), bias %9 %4")
                           .arg(m.count)
                           .arg(QString::fromUtf8(choice.label))
                           .arg(m.max_abs_error / shown, 0, 'g', 4)
                           .arg(unit)
                           .arg(m.max_abs_error_percent, 0, 'f', 2)
                           .arg(m.abscissa_of_max_error / units::degree, 0, 'f', 1)
                           .arg(m.rms_error / shown, 0, 'g', 4)
                           .arg(m.rms_error_percent, 0, 'f', 2)
                           .arg(m.mean_error / shown, 0, 'g', 4);
  metrics_->setText(text);
  return text;
}

}  // namespace gerotor::gui
