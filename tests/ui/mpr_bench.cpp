// MPR scrolling speed under Xvfb (llvmpipe on the CI VM): one slice step on a 256^3 and a
// 512^3 int16 volume, per plane, as reslice alone and as a whole frame, against a frame
// that repaints without changing the slice (the baseline); a crosshair rotation step
// (a handle dragged by 1 degree, three panes redrawn) and a slice step of a slab pane.
// Figures: docs/performance.md.
#include <QApplication>
#include <QKeyEvent>
#include <QSurfaceFormat>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <benchmark/benchmark.h>
#include <cstdio>
#include <cstdlib>
#include <map>

#include <QMouseEvent>
#include <cmath>
#include <memory>

#include "render/vtk_volume.h"
#include "ui/views/dvr_view.h"
#include "ui/views/mpr_view.h"
#include "ui/views/oblique_mpr.h"

namespace {

using ui::MprView;
using render::PatientPlane;

// Volumes built so far, owned by main() so that they die before Qt and VTK shut down.
std::map<int, render::VtkVolume>* volumeCache = nullptr;

// A CT-like int16 cube (spherical shells, -1000..1000), 0.7 mm voxels; built once per size.
const render::VtkVolume& cube(int n) {
  std::map<int, render::VtkVolume>& cache = *volumeCache;
  auto found = cache.find(n);
  if (found != cache.end()) return found->second;
  auto volume = std::make_shared<io::Volume>();
  volume->modality = "CT";
  volume->grid.dims = {n, n, n};
  volume->grid.spacingMm = {0.7, 0.7, 0.7};
  volume->int16Voxels.resize(static_cast<size_t>(n) * n * n);
  size_t index = 0;
  const int c = n / 2;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int r2 = (i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c);
        volume->int16Voxels[index++] = static_cast<int16_t>(r2 % 2001 - 1000);
      }
  return cache.emplace(n, render::wrapVolume(volume)).first->second;
}

struct Pane {
  explicit Pane(int n, PatientPlane plane) : view(plane) {
    const render::VtkVolume& v = cube(n);
    view.resize(512, 512);
    view.show();
    (void)QTest::qWaitForWindowExposed(&view);
    view.setVolume(v.image, v.modelToLps, v.volume);
    frame();
  }
  // Runs the pending render, then reads the frame back (synchronous, so it can be timed).
  void frame() {
    QApplication::processEvents();
    benchmark::DoNotOptimize(view.vtkWidget()->grabFramebuffer().constBits());
  }
  void step(bool up) {
    QKeyEvent press(QEvent::KeyPress, up ? Qt::Key_PageUp : Qt::Key_PageDown, Qt::NoModifier);
    QApplication::sendEvent(view.vtkWidget(), &press);
  }
  MprView view;
};

PatientPlane planeArg(const benchmark::State& state) { return static_cast<PatientPlane>(state.range(1)); }

// Baseline: a whole frame (VTK render + read back) with nothing changed.
void BM_FrameUnchanged(benchmark::State& state) {
  Pane pane(static_cast<int>(state.range(0)), planeArg(state));
  for (auto _ : state) {
    pane.view.vtkWidget()->renderWindow()->Render();
    pane.frame();
  }
}

// One slice step (PageUp/PageDown alternately) and the resliced image, without rendering.
void BM_StepReslice(benchmark::State& state) {
  Pane pane(static_cast<int>(state.range(0)), planeArg(state));
  bool up = true;
  for (auto _ : state) {
    pane.step(up = !up);
    benchmark::DoNotOptimize(pane.view.sliceImage()->GetScalarPointer());
  }
}

// One slice step and the whole frame it shows: what the user waits for per wheel notch.
void BM_StepFrame(benchmark::State& state) {
  Pane pane(static_cast<int>(state.range(0)), planeArg(state));
  bool up = true;
  for (auto _ : state) {
    pane.step(up = !up);
    pane.frame();
  }
}

// A crosshair rotation: the axial pane's handle dragged 1 degree further per iteration (a
// real mouse move through the event filter), then the three panes' frames (the coronal and
// sagittal planes turned and resliced, the axial pane's lines redrawn). Per iteration: one
// drag event's wait; divide by 3 for a pane's frame.
void BM_RotateFrame(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::array<std::unique_ptr<Pane>, 3> panes;
  for (int p = 0; p < 3; ++p) panes[static_cast<size_t>(p)] = std::make_unique<Pane>(n, static_cast<PatientPlane>(p));
  ui::DvrView dvr;
  ui::ObliqueMpr oblique({&panes[0]->view, &panes[1]->view, &panes[2]->view}, &dvr, nullptr);
  MprView& axial = panes[0]->view;
  for (auto& pane : panes) pane->frame();
  const QPointF centre = axial.lpsToWidget(axial.crosshair());
  const QPointF handle = oblique.handlePosition(render::MprPane::Axial, 0);
  const double radius = 120, start = std::atan2(-(handle.y() - centre.y()), handle.x() - centre.x());
  auto send = [&](QEvent::Type type, const QPointF& p, Qt::MouseButton button, Qt::MouseButtons buttons) {
    QMouseEvent event(type, p, axial.vtkWidget()->mapToGlobal(p.toPoint()), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(axial.vtkWidget(), &event);
  };
  send(QEvent::MouseButtonPress, handle, Qt::LeftButton, Qt::LeftButton);
  int step = 0;
  for (auto _ : state) {
    const double a = start + (++step % 60) * M_PI / 180;
    send(QEvent::MouseMove, centre + QPointF(radius * std::cos(a), -radius * std::sin(a)), Qt::NoButton, Qt::LeftButton);
    for (auto& pane : panes) pane->frame();
  }
  send(QEvent::MouseButtonRelease, handle, Qt::LeftButton, Qt::NoButton);
}

// One slice step of a coronal pane showing a MIP slab (args: size, thickness mm), whole frame.
void BM_SlabStepFrame(benchmark::State& state) {
  Pane pane(static_cast<int>(state.range(0)), PatientPlane::Coronal);
  pane.view.setSlab({static_cast<double>(state.range(1)), render::SlabMode::Mip});
  pane.frame();
  bool up = true;
  for (auto _ : state) {
    pane.step(up = !up);
    pane.frame();
  }
}

// args: volume size, plane (0 axial, 1 coronal, 2 sagittal)
#define MPR_BENCH_ARGS \
  ArgsProduct({{256, 512}, {0, 1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime()
BENCHMARK(BM_FrameUnchanged)->MPR_BENCH_ARGS;
BENCHMARK(BM_StepReslice)->MPR_BENCH_ARGS;
BENCHMARK(BM_StepFrame)->MPR_BENCH_ARGS;
BENCHMARK(BM_RotateFrame)->Arg(256)->Arg(512)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SlabStepFrame)->ArgsProduct({{256, 512}, {10, 20}})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    std::fprintf(stderr, "mpr_bench: skipped, needs an X display (run under Xvfb)\n");
    return 0;
  }
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  std::map<int, render::VtkVolume> volumes;
  volumeCache = &volumes;
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
