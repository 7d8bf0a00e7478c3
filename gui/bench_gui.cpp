// Google Benchmark of gerotor-studio's update path, run under Xvfb:
//   xvfb-run -a -s "-screen 0 1280x800x24" build/release/gui/gerotor_gui_bench
// One iteration = one full update of the main window (1280×800) for the default example design:
// set a parameter through the controller (validate + analyze()), then synchronously repaint the
// whole window (design panel, 2D view, the visible plot, results, 3D view) and flush the events.
// Each benchmark runs single updates repeatedly and reports their median (and mean, max).
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QTest>
#include <algorithm>
#include <memory>
#include <vector>

#include "controller.hpp"
#include "gerotor/units.hpp"
#include "main_window.hpp"
#include "occt_view.hpp"
#include "parameters.hpp"
#include "profile_view.hpp"
#include "plots_panel.hpp"

namespace {

gerotor::gui::MainWindow* window = nullptr;

/// What the app does after a change: the changed widgets have called update(); process the events
/// until the 2D view (and, with with_3d, the 3D view) has really painted a new frame, then once more
/// for the remaining queued paints (plots, results, panel).
void redraw(bool with_3d = false) {
  const auto paints_2d = window->profileView()->paintCount();
  const auto frames_3d = window->occtView()->frameCount();
  QElapsedTimer clock;
  clock.start();
  while ((window->profileView()->paintCount() == paints_2d || (with_3d && window->occtView()->frameCount() == frames_3d)) &&
         clock.elapsed() < 5000) {
    QApplication::processEvents();
  }
  QApplication::processEvents();
}

void wait_for_3d() {
  QElapsedTimer clock;
  clock.start();
  while (!window->occtView()->isUpToDate() && clock.elapsed() < 30000) QApplication::processEvents(QEventLoop::AllEvents, 5);
}

double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

/// A slider drag of one parameter: each iteration moves it by `relative_step` × (1 … period) of its
/// value, then `after()` does the redraw that is timed; the value is restored at the end.
template <class After>
void drag(benchmark::State& state, const char* key, double relative_step, int period, After after) {
  auto* controller = window->controller();
  const int index = gerotor::gui::parameter_index(key);
  const auto& parameter = gerotor::gui::parameters()[static_cast<std::size_t>(index)];
  const double base = parameter.get(controller->design());
  int step = 0;
  for (auto _ : state) {
    controller->setParameter(index, base * (1.0 + relative_step * (++step % period)), true);
    after(state);
  }
  controller->setParameter(index, base);
  wait_for_3d();
}

/// A slider drag of a clearance: recompute + redraw; the solids stay (clearances do not change them).
void BM_FullUpdate_ClearanceDrag(benchmark::State& state) {
  drag(state, "jp", 0.01, 20, [](benchmark::State&) { redraw(); });
}

/// A slider drag of a geometric parameter (R2): recompute + redraw of 2D and plots, then the solids
/// are rebuilt in the worker and shown in the 3D view; the time runs until the 3D view has drawn them.
void BM_FullUpdate_GeometryWith3DRebuild(benchmark::State& state) {
  // The frame count when the new solids were put on screen: the update ends at the next frame.
  std::uint64_t frames_at_shown = 0;
  const auto connection = QObject::connect(window->occtView(), &gerotor::gui::OcctView::solidsShown,
                                           [&] { frames_at_shown = window->occtView()->frameCount(); });
  drag(state, "R2", 0.002, 10, [&](benchmark::State&) {
    redraw();
    wait_for_3d();
    QElapsedTimer clock;
    clock.start();
    while (window->occtView()->frameCount() <= frames_at_shown && clock.elapsed() < 5000) QApplication::processEvents();
  });
  QObject::disconnect(connection);
}

/// Same drag, but the time stops when 2D, plots and results are redrawn (the 3D solids follow later).
void BM_FullUpdate_GeometryWithout3DWait(benchmark::State& state) {
  drag(state, "R2", 0.002, 10, [](benchmark::State& s) {
    redraw();
    s.PauseTiming();
    wait_for_3d();  // keep the worker from overlapping the next measurement
    s.ResumeTiming();
  });
}

/// One animation frame: a new shaft angle, 2D and 3D rotated, crosshairs and torque table moved.
void BM_AnimationFrame(benchmark::State& state) {
  auto* controller = window->controller();
  for (auto _ : state) {
    controller->setShaftAngle(controller->shaftAngle() + 4 * gerotor::units::degree);
    redraw(true);
  }
}

/// Pessimistic bound: one clearance change followed by a synchronous repaint of every widget of the
/// window, changed or not.
void BM_FullUpdate_ClearanceRepaintAll(benchmark::State& state) {
  drag(state, "jp", 0.01, 20, [](benchmark::State&) {
    window->repaint();
    QApplication::processEvents();
  });
}

/// The parts: the 2D view alone, the 3D view alone (rotated each time).
void BM_Paint_2DView(benchmark::State& state) {
  for (auto _ : state) {
    window->profileView()->update();
    redraw();
  }
}
void BM_Paint_3DViewRotated(benchmark::State& state) {
  auto* controller = window->controller();
  for (auto _ : state) {
    const auto frames = window->occtView()->frameCount();
    controller->setShaftAngle(controller->shaftAngle() + 4 * gerotor::units::degree);
    while (window->occtView()->frameCount() == frames) QApplication::processEvents();
  }
}

void configure(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->Iterations(1)
      ->Repetitions(41)
      ->ReportAggregatesOnly(true)
      ->ComputeStatistics("max", max_of);
}

}  // namespace

BENCHMARK(BM_FullUpdate_ClearanceDrag)->Apply(configure);
BENCHMARK(BM_FullUpdate_GeometryWithout3DWait)->Apply(configure);
BENCHMARK(BM_FullUpdate_GeometryWith3DRebuild)->Apply(configure);
BENCHMARK(BM_AnimationFrame)->Apply(configure);
BENCHMARK(BM_FullUpdate_ClearanceRepaintAll)->Apply(configure);
BENCHMARK(BM_Paint_2DView)->Apply(configure);
BENCHMARK(BM_Paint_3DViewRotated)->Apply(configure);

int main(int argc, char** argv) {
  gerotor::gui::OcctView::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  auto main_window = std::make_unique<gerotor::gui::MainWindow>();
  window = main_window.get();
  window->resize(1280, 800);
  window->show();
  if (!QTest::qWaitForWindowExposed(window)) return 1;
  wait_for_3d();
  redraw();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
