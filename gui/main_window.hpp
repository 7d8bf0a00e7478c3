// The main window: design panel (left), 2D and 3D views (top), plots (bottom), results (right);
// toolbar with play/pause and the angle scrubber; File, Edit, View, Export and Data menus.
#pragma once

#include <QMainWindow>
#include <atomic>
#include <memory>
#include <thread>

class QAction;
class QDockWidget;
class QLabel;
class QSlider;
class QTimer;

namespace gerotor::gui {

class Controller;
class DesignPanel;
class MapView;
class OcctView;
class PlotsPanel;
class ProfileView;
class ResultPanel;

enum class ExportKind { step, iges, stl, dxf, svg_profiles, results_csv, results_json, map_csv, plot_png, plot_svg, view2d_png, view2d_svg };

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  [[nodiscard]] Controller* controller() const { return controller_; }
  [[nodiscard]] DesignPanel* designPanel() const { return design_panel_; }
  [[nodiscard]] ProfileView* profileView() const { return profile_view_; }
  [[nodiscard]] OcctView* occtView() const { return occt_view_; }
  [[nodiscard]] PlotsPanel* plotsPanel() const { return plots_; }
  [[nodiscard]] ResultPanel* resultPanel() const { return results_; }
  [[nodiscard]] QSlider* angleSlider() const { return angle_slider_; }
  [[nodiscard]] QAction* playAction() const { return play_action_; }

  /// Writes one export to `path`. Fast ones finish before returning; the CAD ones run in a worker with
  /// a progress dialog and Cancel (wait = true blocks until done, for tests and scripts). Returns an
  /// error text, empty on success.
  QString exportTo(ExportKind kind, const QString& path, bool wait = false);
  /// The widget currently shown in the plots area (the one "Export plot" writes).
  [[nodiscard]] QWidget* currentPlotWidget() const;

 private:
  void buildMenus();
  void openDesign();
  bool saveDesign(bool ask_path);
  void exportInteractive(ExportKind kind);
  void importData();
  void updateTitle();
  void onTick();

  Controller* controller_;
  DesignPanel* design_panel_;
  ProfileView* profile_view_;
  OcctView* occt_view_;
  PlotsPanel* plots_;
  ResultPanel* results_;
  QSlider* angle_slider_ = nullptr;
  QLabel* angle_label_ = nullptr;
  QAction* play_action_ = nullptr;
  QTimer* timer_ = nullptr;
  QDockWidget* design_dock_ = nullptr;
  QDockWidget* result_dock_ = nullptr;
  std::thread export_worker_;
  bool export_running_ = false;  ///< exportTo's event loop must not start a second CAD export
  std::shared_ptr<std::atomic<bool>> export_cancel_;
};

}  // namespace gerotor::gui
