// Trace and curved-MPR speed in the real window under Xvfb (llvmpipe on the CI VM), on the
// demo study (ct-angio) with the aorta-into-left-iliac axis: the trace's time per mouse move
// through the GUI path (TraceTool: ray under the cursor + Tracer::add), the curved-MPR dock's
// update when the curve changes (CPR + cross-section + their frames), a whole control-point
// drag step (the MPR overlays and frames, the dock), one cross-section scroll step,
// and the dock's frame with nothing changed (the baseline). Figures: docs/performance.md.
#include <QApplication>
#include <QSurfaceFormat>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <benchmark/benchmark.h>
#include <vtkRenderer.h>
#include <cstdio>
#include <cstdlib>

#include "phantom/anatomy.h"
#include "picking/polyline.h"
#include "ui/main_window.h"
#include "ui/trace/cpr_view.h"
#include "ui/trace/curve_editor.h"
#include "ui/trace/trace_tool.h"
#include "ui/views/dvr_view.h"

namespace {

ui::MainWindow* window = nullptr;  // owned by main(), opened on the demo once

picking::Polyline aortaAxis() {
  const std::vector<core::Vec3> v = phantom::demoAortoIliacAxis(true);
  return picking::resample(picking::Polyline(v.begin(), v.end()), 1.0);
}

QPointF toWidget(const core::Vec3& p) {
  ui::DvrView& dvr = *window->dvrView();
  vtkRenderer* r = dvr.renderer();
  r->SetWorldPoint(p.x, p.y, p.z, 1);
  r->WorldToDisplay();
  const double* d = r->GetDisplayPoint();
  const double dpr = dvr.vtkWidget()->devicePixelRatioF();
  return {d[0] / dpr, dvr.vtkWidget()->height() - d[1] / dpr};
}

// A stroke down the aorta's projection, one mouse move every 2 mm of the axis (the curve is
// made at the release, outside the timing); per_move is the figure per mouse move.
void BM_TraceStroke(benchmark::State& state) {
  // From z = -45 mm (above it the superior mesenteric artery covers the aorta from the front,
  // as in the trace test) down into the left iliac, 15 mm short of its end.
  const picking::Polyline axis = aortaAxis();  // 1 mm points
  std::vector<QPointF> moves;
  for (size_t i = 445; i + 15 < axis.size(); i += 2) moves.push_back(toWidget(axis[i]));
  ui::TraceTool& tool = *window->traceTool();
  // The window would show each stroke's curve (a full-quality 3D frame, the dock): not per move.
  QObject::disconnect(&tool, &ui::TraceTool::traced, nullptr, nullptr);
  for (auto _ : state) {
    tool.begin();
    for (const QPointF& m : moves) tool.moveTo(m);
    state.PauseTiming();
    tool.end();
    state.ResumeTiming();
  }
  int onStructure = 0;
  for (const auto& p : tool.points()) onStructure += p.has_value();
  state.counters["moves"] = static_cast<double>(moves.size());
  state.counters["on_structure"] = static_cast<double>(onStructure);
  state.counters["per_move"] = benchmark::Counter(static_cast<double>(moves.size()),
                                                     benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}

void setAortaCurve() { window->curveEditor()->setTracedCurve(aortaAxis()); }

// The dock's frame alone: both images re-rendered, nothing recomputed (the baseline).
void BM_CprFrameUnchanged(benchmark::State& state) {
  setAortaCurve();
  for (auto _ : state) window->cprView()->render();
}

// The dock after the curve changed: CPR and cross-section recomputed and rendered.
void BM_CprUpdate(benchmark::State& state) {
  setAortaCurve();
  picking::Polyline curve = window->curveEditor()->controlPoints();
  ui::CprView& cpr = *window->cprView();
  int n = 0;
  for (auto _ : state) {
    curve[curve.size() / 2].x += (n++ % 2) ? 1.0 : -1.0;
    cpr.setCurve(curve);
  }
}

// A whole drag step: the control point moved, its overlays in the three MPR panes and their
// frames, and the dock (what the user waits for per mouse move of a drag; the 3D view is
// redrawn once, when the drag ends).
void BM_DragStep(benchmark::State& state) {
  setAortaCurve();
  ui::CurveEditor& editor = *window->curveEditor();
  const int k = static_cast<int>(editor.controlPoints().size() / 2);
  const core::Vec3 p = editor.controlPoints()[k];
  int n = 0;
  for (auto _ : state) editor.moveControlPoint(k, p + core::Vec3{(n++ % 2) ? 1.0 : -1.0, 0, 0});
}

// One cross-section scroll step (one CPR pixel along the curve), both images re-rendered.
void BM_CrossSectionStep(benchmark::State& state) {
  setAortaCurve();
  ui::CprView& cpr = *window->cprView();
  cpr.setPositionMm(0.5 * cpr.curveLengthMm());
  int n = 0;
  for (auto _ : state) cpr.stepPosition((n++ % 2) ? 1 : -1);
}

BENCHMARK(BM_TraceStroke)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CprFrameUnchanged)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CprUpdate)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DragStep)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CrossSectionStep)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    std::fprintf(stderr, "trace_bench: skipped, needs an X display (run under Xvfb)\n");
    return 0;
  }
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  {
    ui::MainWindow w;
    w.resize(1400, 900);
    w.show();
    (void)QTest::qWaitForWindowExposed(&w);
    w.openDemo();
    QApplication::processEvents();
    w.renderAll();
    window = &w;
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
  }
  return 0;
}
