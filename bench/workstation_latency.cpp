// Workstation responsiveness: click-to-slice-shown latency and 3D frame time in the real
// MainWindow (DVR + three MPR panes), for a CT-like cube of N^3 voxels. Runs under an X
// display (Xvfb + Mesa llvmpipe on the CI VM: software OpenGL, no GPU).
//   bench_workstation [--sizes 256,512] [--clicks N] [--renderer auto|gpu|cpu] [--json] [--smoke]
// Click latency = the click handler (every method's pick along the ray, profile, status)
// plus showing the slice and re-rendering all four panes, until OpenGL has finished.
// The frame time of the 3D view alone, measured in the same run, is the baseline; and VTK's CPU
// ray caster alone (the same mapper and property in a bare window of the 3D view's size, no
// panes) is the baseline the issue-24 targets compare with. Drag frames: a left-button drag
// across the 3D view (VTK's trackball style, the view's level of detail on), per move.
// TF drag frames: the most opaque opacity point of the preset dragged in the TF editor, per
// move (the 3D view at its level of detail), beside the same edits applied as still changes.
// --json prints {"sizes": {"N": {frame_ms, drag_frame_ms, click_to_slice_ms, tf_change_ms,
// tf_drag_frame_ms, tf_edit_still_ms, renderer, cpu_mapper_frame_ms, cpu_mapper_drag_frame_ms}}}
// (medians).
#include <QApplication>
#include <QSurfaceFormat>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <QMouseEvent>
#include <vtkCamera.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "bench/bench_args.h"
#include "bench/bench_timing.h"
#include "io/volume.h"
#include "render/dvr_config.h"
#include "render/renderer_choice.h"
#include "render/vtk_volume.h"
#include "ui/loading/open_series.h"
#include "ui/main_window.h"
#include "ui/pick/pick_report.h"
#include "ui/rendering/rendering_panel.h"
#include "ui/rendering/tf_editor.h"
#include "ui/views/dvr_view.h"
#include "ui/views/mpr_view.h"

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

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// VTK's CPU ray caster alone: the scene's mapper and property (render::makeDvr, Renderer::Cpu)
// in a bare window of the 3D view's size with its camera; still frames, then frames while the
// camera turns with the interactive level of detail VTK's interactor would ask for.
struct Baseline {
  double frameMs = 0, dragFrameMs = 0;
};
Baseline cpuMapperAlone(const ui::OpenSeries& series, vtkRenderer* viewRenderer, int w, int h, int frames) {
  picking::Scene scene = series.scene;
  scene.renderer = picking::Renderer::Cpu;
  render::DvrPipeline dvr = render::makeDvr(series.data, scene);
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  window->SetSize(w, h);
  window->AddRenderer(renderer);
  renderer->AddVolume(dvr.volume);
  renderer->GetActiveCamera()->DeepCopy(viewRenderer->GetActiveCamera());
  renderer->ResetCameraClippingRange();
  window->Render();  // first frame: gradients and tables
  Baseline b;
  std::vector<double> still, drag;
  for (int f = 0; f < frames; ++f) {
    const auto t0 = Clock::now();
    window->Render();
    still.push_back(msSince(t0));
  }
  render::setInteractiveLod(dvr, true);
  window->SetDesiredUpdateRate(15.0);  // vtkRenderWindowInteractor's default while interacting
  for (int f = 0; f < 3 * frames; ++f) {
    renderer->GetActiveCamera()->Azimuth(2.0);
    const auto t0 = Clock::now();
    window->Render();
    drag.push_back(msSince(t0));
  }
  b.frameMs = median(still);
  b.dragFrameMs = median(drag);
  return b;
}

// A left-button drag across the view in `moves` steps; the time of each move's render.
std::vector<double> dragFrames(QVTKOpenGLNativeWidget* gl, int moves) {
  std::vector<double> out;
  const QPointF start(gl->width() * 0.3, gl->height() * 0.5);
  auto send = [gl](QEvent::Type type, QPointF at, Qt::MouseButtons buttons) {
    QMouseEvent e(type, at, gl->mapToGlobal(at.toPoint()), Qt::LeftButton, buttons, Qt::NoModifier);
    QApplication::sendEvent(gl, &e);
  };
  send(QEvent::MouseButtonPress, start, Qt::LeftButton);
  for (int m = 1; m <= moves; ++m) {
    const QPointF at = start + QPointF(m * gl->width() * 0.4 / moves, m * 2.0);
    const auto t0 = Clock::now();
    send(QEvent::MouseMove, at, Qt::LeftButton);
    finish(gl);
    out.push_back(msSince(t0));
  }
  send(QEvent::MouseButtonRelease, start + QPointF(gl->width() * 0.4, moves * 2.0), Qt::NoButton);
  finish(gl);
  return out;
}

// The preset's most opaque opacity point moved up and down by a few editor pixels per move:
// dragged with the mouse (interactive, the level of detail), then the same values applied as
// still changes. Returns {drag frames, still edits}; the preset is restored.
std::array<std::vector<double>, 2> tfEdits(ui::MainWindow& window, QVTKOpenGLNativeWidget* gl, int moves) {
  auto* editor = window.findChild<ui::TfEditor*>();
  const auto& points = editor->opacity().points;
  size_t top = 0;
  for (size_t i = 1; i < points.size(); ++i)
    if (points[i][1] > points[top][1]) top = i;
  const QPointF grab = editor->opacityPointAt(top);
  const picking::TransferFunction before = window.series()->scene.tf;
  std::array<std::vector<double>, 2> out;
  std::vector<picking::TransferFunction> edits;
  QTest::mousePress(editor, Qt::LeftButton, Qt::NoModifier, grab.toPoint());
  for (int m = 1; m <= moves; ++m) {
    const QPointF at = grab + QPointF(0, m % 2 ? 6 : 2);
    QMouseEvent move(QEvent::MouseMove, at, editor->mapToGlobal(at.toPoint()), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    const auto t0 = Clock::now();
    QApplication::sendEvent(editor, &move);
    finish(gl);
    out[0].push_back(msSince(t0));
    edits.push_back(window.series()->scene.tf);
  }
  QTest::mouseRelease(editor, Qt::LeftButton, Qt::NoModifier, grab.toPoint());
  finish(gl);
  for (const picking::TransferFunction& tf : edits) {
    const auto t0 = Clock::now();
    window.setTransferFunction(tf);
    finish(gl);
    out[1].push_back(msSince(t0));
  }
  window.setTransferFunction(before);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes{256, 512};
  int clicks = 7;
  bool json = false;
  render::RendererChoice rendererChoice = render::RendererChoice::Auto;
  try {
    for (bench::Args args(argc, argv); args.next();) {
      if (args.is("--smoke")) {
        sizes = {48};
        clicks = 2;
      } else if (args.is("--sizes")) {
        sizes.clear();
        for (double size : bench::numberList(args.value())) sizes.push_back(static_cast<int>(size));
      } else if (args.is("--json")) {
        json = true;
      } else if (args.is("--renderer")) {
        const auto choice = render::parseRendererChoice(args.value());
        if (!choice) throw std::runtime_error("--renderer must be auto, gpu or cpu");
        rendererChoice = *choice;
      } else if (args.is("--clicks")) {
        clicks = std::max(1, std::stoi(args.value()));
      } else {
        args.unknown();
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\nusage: bench_workstation [--sizes 256,512] [--clicks N] [--renderer auto|gpu|cpu] [--json] [--smoke]\n", e.what());
    return 2;
  }
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    std::fprintf(stderr, "error: bench_workstation needs an X display (e.g. Xvfb)\n");
    return 2;
  }
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  ui::setRendererChoice(rendererChoice);
  const render::RendererDecision decision = ui::rendererDecision();
  const char* rendererKey = decision.renderer == picking::Renderer::Cpu ? "cpu" : "gpu";
  ui::MainWindow window;
  window.resize(1600, 1000);
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) {
    std::fprintf(stderr, "error: the window was never shown\n");
    return 1;
  }
  ui::DvrView* dvr = window.dvrView();
  QVTKOpenGLNativeWidget* gl = dvr->vtkWidget();
  if (!json) {
    std::printf("renderer: %s (%s)\n", render::rendererName(decision.renderer).c_str(), decision.reason.c_str());
    std::printf("| volume | 3D view px | frame (3D view) | drag frame | pick, all methods | click-to-slice shown | "
                "TF change | TF drag frame | same edit, still | CPU mapper alone: frame | drag frame |\n");
    std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  }
  std::string jsonSizes;
  for (int n : sizes) {
    window.openSeries(ctCube(n), QString("cube %1").arg(n));
    window.setPreset("ct-bone");
    QApplication::processEvents();
    window.renderAll();
    finish(gl);
    std::vector<double> frames, clicksMs, picksMs, tfMs;
    for (int f = 0; f < clicks; ++f) {
      const auto t0 = Clock::now();
      dvr->render();
      finish(gl);
      frames.push_back(msSince(t0));
    }
    const std::vector<double> drags = dragFrames(gl, 3 * clicks);
    dvr->resetCamera();  // the clicks below aim at the view's centre as before
    finish(gl);
    const QPointF centre(gl->width() / 2.0, gl->height() / 2.0);
    for (int c = 0; c < clicks; ++c) {
      // Alternate two spots: a click on the same spot would hide the DVR instead.
      const QPointF at = centre + QPointF(c % 2 ? 12 : -12, 0);
      picking::Ray ray;
      dvr->rayAt(at, ray);
      const auto p0 = Clock::now();
      const ui::PickReport report = ui::pickAllMethods(window.series()->scene, ray, picking::Method::Wysiwyp,
                                                       picking::Position::Centre);
      picksMs.push_back(msSince(p0));
      const auto t0 = Clock::now();
      window.clickDvr(at);
      window.renderAll();
      for (auto plane : {render::PatientPlane::Axial, render::PatientPlane::Coronal, render::PatientPlane::Sagittal})
        finish(window.mprView(plane)->vtkWidget());
      finish(gl);
      clicksMs.push_back(msSince(t0));
      if (!window.lastPick() || !window.lastPick()->result.hit) {
        std::fprintf(stderr, "error: the benchmark click found nothing (%s)\n", window.pickStatusText().toLocal8Bit().constData());
        return 1;
      }
    }
    // A preset change: the scene, the DVR's tables and every pane re-rendered.
    for (int c = 0; c < clicks; ++c) {
      const auto t0 = Clock::now();
      window.setPreset(c % 2 ? "ct-bone" : "ct-angio");
      window.renderAll();
      finish(gl);
      tfMs.push_back(msSince(t0));
    }
    window.setPreset("ct-bone");
    const std::array<std::vector<double>, 2> tfEdit = tfEdits(window, gl, 3 * clicks);
    const int w = qRound(gl->width() * gl->devicePixelRatioF()), h = qRound(gl->height() * gl->devicePixelRatioF());
    const Baseline base = cpuMapperAlone(*window.series(), dvr->renderer(), w, h, clicks);
    const double frame = median(frames), click = median(clicksMs), drag = median(drags), tf = median(tfMs);
    const double tfDrag = median(tfEdit[0]), tfStill = median(tfEdit[1]);
    if (json) {
      char entry[640];
      std::snprintf(entry, sizeof entry,
                    "%s\"%d\": {\"frame_ms\": %.1f, \"drag_frame_ms\": %.1f, \"click_to_slice_ms\": %.1f, "
                    "\"tf_change_ms\": %.1f, \"tf_drag_frame_ms\": %.1f, \"tf_edit_still_ms\": %.1f, "
                    "\"renderer\": \"%s\", \"pick_ms\": %.3f, \"view_px\": [%d, %d], "
                    "\"cpu_mapper_frame_ms\": %.1f, \"cpu_mapper_drag_frame_ms\": %.1f}",
                    jsonSizes.empty() ? "" : ", ", n, frame, drag, click, tf, tfDrag, tfStill, rendererKey,
                    median(picksMs), w, h, base.frameMs, base.dragFrameMs);
      jsonSizes += entry;
    } else {
      std::printf("| %d^3 int16 | %d x %d | %.0f ms | %.0f ms | %.2f ms | %.0f ms | %.0f ms | %.0f ms | %.0f ms | %.0f ms | %.0f ms |\n",
                  n, w, h, frame, drag, median(picksMs), click, tf, tfDrag, tfStill, base.frameMs, base.dragFrameMs);
      std::fflush(stdout);
    }
  }
  if (json) std::printf("{\"sizes\": {%s}}\n", jsonSizes.c_str());
  return 0;
}
