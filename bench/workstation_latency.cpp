// Workstation responsiveness: click-to-slice-shown latency and 3D frame time in the real
// MainWindow (DVR + three MPR panes), for a CT-like cube of N^3 voxels. Runs under an X
// display (Xvfb + Mesa llvmpipe on the CI VM: software OpenGL, no GPU).
//   bench_workstation [--sizes 256,512] [--clicks N] [--smoke]
// Click latency = the click handler (every method's pick along the ray, profile, status)
// plus showing the slice and re-rendering all four panes, until OpenGL has finished.
// The frame time of the 3D view alone, measured in the same run, is the baseline.
#include <QApplication>
#include <QSurfaceFormat>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <vtkOpenGLRenderWindow.h>

#include "bench/bench_timing.h"
#include "bench/bench_args.h"
#include "io/volume.h"
#include "ui/dvr_view.h"
#include "ui/main_window.h"
#include "ui/open_series.h"
#include "ui/mpr_view.h"
#include "ui/pick_report.h"

namespace {

using bench::Clock;
using bench::median;

// Air, an elliptic soft-tissue body (40 HU) with a spine-like bone column (700 HU) and a
// contrast vessel (300 HU), 0.8 mm voxels: what ct-bone and ct-angio were made for.
std::shared_ptr<const io::Volume> ctCube(int n) {
  auto v = std::make_shared<io::Volume>();
  v->grid.dims = {n, n, n};
  const double spacing = 400.0 / n;
  v->grid.spacingMm = {spacing, spacing, spacing};
  v->grid.originLps = {-200, -200, -200};
  v->modality = "CT";
  v->description = "benchmark cube";
  v->int16Voxels.resize(static_cast<size_t>(n) * n * n);
  size_t idx = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i, ++idx) {
        const double x = -200 + i * spacing, y = -200 + j * spacing;
        double hu = -1000;
        if ((x * x) / (170.0 * 170.0) + (y * y) / (120.0 * 120.0) <= 1) hu = 40;
        if (std::hypot(x, y - 70) < 25) hu = 700;
        if (std::hypot(x + 30, y + 10) < 12) hu = 300;
        v->int16Voxels[idx] = static_cast<int16_t>(hu);
      }
  return v;
}

void finish(QVTKOpenGLNativeWidget* w) {
  if (auto* gl = vtkOpenGLRenderWindow::SafeDownCast(w->renderWindow())) gl->WaitForCompletion();
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes{256, 512};
  int clicks = 7;
  try {
    for (bench::Args args(argc, argv); args.next();) {
      if (args.is("--smoke")) {
        sizes = {48};
        clicks = 2;
      } else if (args.is("--sizes")) {
        sizes.clear();
        for (double size : bench::numberList(args.value())) sizes.push_back(static_cast<int>(size));
      } else if (args.is("--clicks")) {
        clicks = std::max(1, std::stoi(args.value()));
      } else {
        args.unknown();
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\nusage: bench_workstation [--sizes 256,512] [--clicks N] [--smoke]\n", e.what());
    return 2;
  }
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    std::fprintf(stderr, "error: bench_workstation needs an X display (e.g. Xvfb)\n");
    return 2;
  }
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  ui::MainWindow window;
  window.resize(1600, 1000);
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) {
    std::fprintf(stderr, "error: the window was never shown\n");
    return 1;
  }
  ui::DvrView* dvr = window.dvrView();
  QVTKOpenGLNativeWidget* gl = dvr->vtkWidget();
  std::printf("| volume | 3D view px | frame (3D view) | pick, all methods | click-to-slice shown | ratio click/frame |\n");
  std::printf("| --- | --- | --- | --- | --- | --- |\n");
  for (int n : sizes) {
    window.openSeries(ctCube(n), QString("cube %1").arg(n));
    window.setPreset("ct-bone");
    QApplication::processEvents();
    window.renderAll();
    finish(gl);
    std::vector<double> frames, clicksMs, picksMs;
    for (int f = 0; f < clicks; ++f) {
      const auto t0 = Clock::now();
      dvr->render();
      finish(gl);
      frames.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    const QPointF centre(gl->width() / 2.0, gl->height() / 2.0);
    for (int c = 0; c < clicks; ++c) {
      // Alternate two spots: a click on the same spot would hide the DVR instead.
      const QPointF at = centre + QPointF(c % 2 ? 12 : -12, 0);
      picking::Ray ray;
      dvr->rayAt(at, ray);
      const auto p0 = Clock::now();
      const ui::PickReport report = ui::pickAllMethods(window.series()->scene, ray, picking::Method::Wysiwyp,
                                                       picking::Position::Centre);
      picksMs.push_back(std::chrono::duration<double, std::milli>(Clock::now() - p0).count());
      const auto t0 = Clock::now();
      window.clickDvr(at);
      window.renderAll();
      for (auto plane : {render::PatientPlane::Axial, render::PatientPlane::Coronal, render::PatientPlane::Sagittal})
        finish(window.mprView(plane)->vtkWidget());
      finish(gl);
      clicksMs.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      if (!window.lastPick() || !window.lastPick()->result.hit) {
        std::fprintf(stderr, "error: the benchmark click found nothing (%s)\n", window.pickStatusText().toLocal8Bit().constData());
        return 1;
      }
    }
    const double frame = median(frames), click = median(clicksMs);
    std::printf("| %d^3 int16 | %d x %d | %.0f ms | %.2f ms | %.0f ms | %.2f |\n", n,
                qRound(gl->width() * gl->devicePixelRatioF()), qRound(gl->height() * gl->devicePixelRatioF()), frame,
                median(picksMs), click, click / frame);
    std::fflush(stdout);
  }
  return 0;
}
