// The 3D view: OpenCASCADE rendering inside a QOpenGLWidget (STACK.md: Qt's GL context wrapped for
// OCCT, Qt's FBO wrapped in paintGL), showing the rotors, the port plate and the housing. The rotors
// turn with the shaft angle by their AIS local transformations (no solid is rebuilt to animate); the
// solids are rebuilt in a worker thread when the geometry changes, one build at a time: a result
// newer than the one on screen is shown (during a drag the view follows one build behind) and the
// newest geometry is built next (generation counter). While the design is invalid the solids are hidden and a label says so. Left
// drag orbits, middle drag pans, the wheel zooms (AIS_ViewController); a clip plane through
// the line of centres gives the section view.
#pragma once

#include <QOpenGLWidget>
#include <cstdint>
#include <memory>
#include <thread>

class QLabel;

namespace gerotor::gui {

class Controller;

class OcctView : public QOpenGLWidget {
  Q_OBJECT

 public:
  OcctView(Controller* controller, QWidget* parent = nullptr);
  ~OcctView() override;

  void setSectionEnabled(bool enabled);
  [[nodiscard]] bool sectionEnabled() const;
  /// True once solids of the controller's current geometry are displayed.
  [[nodiscard]] bool isUpToDate() const;
  [[nodiscard]] bool isBuilding() const { return building_; }
  void fitAll();
  /// Number of frames rendered so far (the benchmark waits for a real repaint).
  [[nodiscard]] std::uint64_t frameCount() const { return frame_count_; }
  /// Colours of the rotors in the 3D view (tests look for them).
  static QColor innerColour();
  static QColor outerColour();
  /// The default surface format the 3D view needs (depth 24, stencil 8); call before QApplication.
  static void setDefaultSurfaceFormat();

 signals:
  void solidsShown();
  void buildFailed(const QString& message);

 protected:
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  struct Occt;  // OCCT handles, kept out of this header (OpenGL headers of Qt and OCCT clash)
  void onAnalysisChanged();
  void showOrHideSolids();
  void requestRebuild();
  void applyAngle();
  void startWorker();

  Controller* controller_;
  std::unique_ptr<Occt> occt_;
  QLabel* invalid_label_ = nullptr;  ///< over the view while the design is invalid
  std::thread worker_;
  bool building_ = false;
  std::uint64_t shown_generation_ = 0;
  std::uint64_t building_generation_ = 0;
  std::uint64_t failed_generation_ = 0;  ///< a geometry whose solids OCCT could not build
  bool first_fit_done_ = false;
  double fitted_size_m_ = 0;  ///< outside diameter of the design the view was last fitted to
  std::uint64_t frame_count_ = 0;
};

}  // namespace gerotor::gui
