// What runs on the GUI thread, and for how long (issue 24: nothing over 100 ms there that could
// run on a worker). In the real MainWindow, on the demo anatomy at a clinical matrix
// (512 x 512 x 140 by default, int16 HU): opening the series (histogram, panes, first 3D
// frame), the histogram alone, a new DVR pipeline's first frame (VTK's CPU ray caster builds
// its gradient and shading tables inside Render) beside its next frame, a preset change, and
// a segment grow from a seed in the liver (segment::grow alone, and the whole click in the
// window: it runs on the segment tool's worker, so beside its total time, until the frame with
// its surface, the GUI thread's longest stall while it runs, that thread's own CPU time in it,
// and its time in stalls over 100 ms, seen by a 10 ms timer), the same scene's next 3D frame
// (the surface drawn again, its buffers uploaded already), then the same for the undo of that
// grow, its redo, and the end of a brush stroke (an erase in the liver) on it, each until the
// frame with the surfaces it leaves. Medians of --repeats, a new window each. Needs an X display.
//   bench_gui_thread [--dims 512,512,140] [--repeats 3] [--renderer auto|gpu|cpu]
#include <QApplication>
#include <QSurfaceFormat>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTest>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include <QUndoStack>
#include <vtkOpenGLRenderWindow.h>

#include "bench/bench_args.h"
#include "bench/bench_timing.h"
#include "phantom/anatomy.h"
#include "render/renderer_choice.h"
#include "ui/document/study_document.h"
#include "segment/grow.h"
#include "ui/loading/demo_volume.h"
#include "ui/loading/open_series.h"
#include "ui/main_window.h"
#include "ui/rendering/rendering_panel.h"
#include "ui/rendering/tf_editor.h"
#include "ui/segment/segment_tool.h"
#include "ui/views/dvr_view.h"

namespace {

using bench::Clock;
using bench::median;

double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

void finish(ui::DvrView* view) {
  if (auto* gl = vtkOpenGLRenderWindow::SafeDownCast(view->vtkWidget()->renderWindow())) gl->WaitForCompletion();
}

// The GUI thread's stalls (the gaps between a 10 ms timer's ticks) from act() until sender's
// signal and the 3D frame after it: the time, the longest gap and the GUI thread's own CPU
// time in it (what the stall costs that thread, whatever else the machine runs), the time in
// gaps over 100 ms.
struct Stalls {
  double ms = 0, longest = 0, longestCpu = 0, over100 = 0;
};
template <class Signal>
Stalls stallsUntil(ui::SegmentTool* sender, Signal signal, const std::function<bool()>& act, ui::DvrView* dvr) {
  Stalls s;
  QElapsedTimer sinceTick;
  double cpuAtTick = threadCpuMs();
  const auto gap = [&s, &sinceTick, &cpuAtTick] {
    const double ms = double(sinceTick.restart()), cpu = threadCpuMs();
    if (ms > s.longest) {
      s.longest = ms;
      s.longestCpu = cpu - cpuAtTick;
    }
    cpuAtTick = cpu;
    if (ms > 100) s.over100 += ms;
  };
  QTimer ticker;
  QObject::connect(&ticker, &QTimer::timeout, gap);
  bool over = false;
  QEventLoop untilOver;  // blocks in the event loop (no spinning beside the worker)
  QObject::connect(sender, signal, &untilOver, [&] {
    over = true;
    untilOver.quit();
  });
  QTimer::singleShot(600000, &untilOver, &QEventLoop::quit);  // never hangs
  ticker.start(10);
  sinceTick.start();
  const auto t0 = Clock::now();
  if (act() && !over) untilOver.exec();
  finish(dvr);
  s.ms = msSince(t0);
  QApplication::processEvents();  // the frame's own events (a stall too)
  gap();
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::array<int, 3> dims{512, 512, 140};
  int repeats = 3;
  render::RendererChoice rendererChoice = render::RendererChoice::Auto;
  try {
    for (bench::Args args(argc, argv); args.next();) {
      if (args.is("--dims")) {
        const std::vector<double> d = bench::numberList(args.value());
        if (d.size() != 3) throw std::runtime_error("--dims takes three numbers");
        for (size_t i = 0; i < 3; ++i) dims[i] = static_cast<int>(d[i]);
      } else if (args.is("--repeats")) {
        repeats = std::max(1, std::stoi(args.value()));
      } else if (args.is("--renderer")) {
        const auto choice = render::parseRendererChoice(args.value());
        if (!choice) throw std::runtime_error("--renderer must be auto, gpu or cpu");
        rendererChoice = *choice;
      } else {
        args.unknown();
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\nusage: bench_gui_thread [--dims 512,512,140] [--repeats 3] [--renderer auto|gpu|cpu]\n",
                 e.what());
    return 2;
  }
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    std::fprintf(stderr, "error: bench_gui_thread needs an X display (e.g. Xvfb)\n");
    return 2;
  }
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  ui::setRendererChoice(rendererChoice);
  const render::RendererDecision decision = ui::rendererDecision();
  phantom::VoxelizeOptions options;
  options.noiseSigma = 8;
  std::fprintf(stderr, "voxelizing the demo anatomy at %d x %d x %d...\n", dims[0], dims[1], dims[2]);
  const auto volume = ui::volumeFromVoxels(
      phantom::voxelize(phantom::demoAnatomy(), phantom::demoFieldOfView(dims), options), "CT", "benchmark CT");
  std::vector<double> openMs, histogramMs, firstFrameMs, stillFrameMs, presetMs, growAloneMs, growMs, stallMs, stalledMs,
      stallCpuMs, surfaceFrameMs;
  const char* const stepNames[] = {"undo of the grow", "redo of the grow", "a brush stroke's end (erase) on it"};
  std::array<std::array<std::vector<double>, 4>, 3> stepStalls;  // [step][ms, longest, its CPU, over 100 ms]
  for (int r = 0; r < repeats; ++r) {
    // A new window each time: the study's document (and its grown segment) starts empty.
    ui::MainWindow window;
    window.resize(1600, 1000);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) {
      std::fprintf(stderr, "error: the window was never shown\n");
      return 1;
    }
    ui::DvrView* dvr = window.dvrView();
    auto t0 = Clock::now();
    window.openSeries(volume, "benchmark CT");  // ct-soft-tissue: shaded
    finish(dvr);
    openMs.push_back(msSince(t0));
    t0 = Clock::now();
    const ui::Histogram h = ui::computeHistogram(*volume);
    histogramMs.push_back(msSince(t0));
    if (h.counts.empty()) return 1;
    // A new pipeline's first shaded frame (VTK's gradient and shading tables, inside Render),
    // then the same pipeline's next frame (tables kept): the difference is the tables.
    dvr->setSeries(std::shared_ptr<const ui::OpenSeries>(window.series(), [](const ui::OpenSeries*) {}));  // the window owns it
    t0 = Clock::now();
    dvr->render();
    finish(dvr);
    firstFrameMs.push_back(msSince(t0));
    t0 = Clock::now();
    dvr->render();
    finish(dvr);
    stillFrameMs.push_back(msSince(t0));
    t0 = Clock::now();
    window.setPreset("ct-bone");
    finish(dvr);
    presetMs.push_back(msSince(t0));
    // Inside the liver (demoAnatomy: an ellipsoid about (-65, -10, 45), 60 HU), off its lesion.
    const core::Vec3 seed{-40, 10, 60};
    segment::GrowOptions options;
    options.tf = &window.series()->scene.tf;
    t0 = Clock::now();
    const segment::GrowResult alone = segment::grow(window.series()->scene.volume, seed, options);
    growAloneMs.push_back(msSince(t0));
    // The GUI thread's stalls from the click on.
    ui::SegmentTool* tool = window.segmentTool();
    bool started = false;
    const Stalls grow = stallsUntil(tool, &ui::SegmentTool::editFinished, [&] { return started = tool->growAtSeed(seed); }, dvr);
    growMs.push_back(grow.ms);
    stallMs.push_back(grow.longest);
    stallCpuMs.push_back(grow.longestCpu);
    stalledMs.push_back(grow.over100);
    if (!started || tool->count() != 1 || alone.voxels == 0) {
      std::fprintf(stderr, "error: the grow seed grew nothing\n");
      return 1;
    }
    // The same scene's next frame: the surface drawn again, its buffers uploaded already.
    t0 = Clock::now();
    dvr->renderStill();
    finish(dvr);
    surfaceFrameMs.push_back(msSince(t0));
    // Undo, redo, and a stroke's end: each until the 3D view has the surfaces it leaves.
    QUndoStack* history = window.document()->undoStack();
    const auto undo = [&] {
      history->undo();
      return true;
    };
    const auto redo = [&] {
      history->redo();
      return true;
    };
    const auto endStroke = [&] {
      tool->endStroke();
      return true;
    };
    const std::array<std::function<bool()>, 3> steps{undo, redo, endStroke};
    for (size_t n = 0; n < steps.size(); ++n) {
      if (n == 2) {  // the stroke up to its end, untimed
        tool->select(0);
        tool->setBrushRadiusMm(10);
        tool->beginStroke(true);
        tool->strokeTo(seed);
      }
      const Stalls st = stallsUntil(tool, &ui::SegmentTool::surfacesChanged, steps[n], dvr);
      stepStalls[n][0].push_back(st.ms);
      stepStalls[n][1].push_back(st.longest);
      stepStalls[n][2].push_back(st.longestCpu);
      stepStalls[n][3].push_back(st.over100);
    }
  }
  std::printf("renderer: %s (%s); volume %d x %d x %d int16\n", render::rendererName(decision.renderer).c_str(),
              decision.reason.c_str(), dims[0], dims[1], dims[2]);
  std::printf("| open series (all) | histogram | new pipeline's first frame | its next frame | preset change | "
              "segment::grow alone | segment grow in the window (surface, quantities, overlays, frame) | "
              "GUI thread's longest stall during it | the GUI thread's CPU time in it | its time in stalls over 100 ms | "
              "next 3D frame with the surface |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  std::printf("| %.0f ms | %.0f ms | %.0f ms | %.0f ms | %.0f ms | %.0f ms | %.0f ms | %.0f ms | %.0f ms | %.0f ms | %.0f ms |\n",
              median(openMs), median(histogramMs), median(firstFrameMs), median(stillFrameMs), median(presetMs),
              median(growAloneMs), median(growMs), median(stallMs), median(stallCpuMs), median(stalledMs),
              median(surfaceFrameMs));
  std::printf("\n| step on the grown segment | until the frame with its surfaces | GUI thread's longest stall | "
              "its CPU time in it | its time in stalls over 100 ms |\n");
  std::printf("| --- | --- | --- | --- | --- |\n");
  for (size_t n = 0; n < stepStalls.size(); ++n)
    std::printf("| %s | %.0f ms | %.0f ms | %.0f ms | %.0f ms |\n", stepNames[n], median(stepStalls[n][0]),
                median(stepStalls[n][1]), median(stepStalls[n][2]), median(stepStalls[n][3]));
  return 0;
}
