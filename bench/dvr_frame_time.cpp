// DVR frame time at the sample distances of the cost-of-accuracy sweep (docs/accuracy.md):
// the workstation's own renderer configuration (render::makeDvr) rendering the demo series
// offscreen (Xvfb on the CI VM: Mesa's software OpenGL, no GPU).
//   bench_dvr [--factors 2,1,0.5,0.25,0.125] [--frames N] [--size PX] [--json] [--smoke]
// Factors are sample distances in voxels (multiples of the smallest voxel spacing).
#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/bench_args.h"
#include "bench/bench_timing.h"
#include "phantom/voxelize.h"
#include "picking/transfer_function.h"
#include "render/dvr_config.h"
#include "render/vtk_volume.h"
#include "ui/loading/demo_volume.h"

namespace {

using bench::median;

struct Options {
  std::vector<double> factors{2, 1, 0.5, 0.25, 0.125};
  int frames = 9;
  int sizePx = 512;
  bool json = false;
  bool smoke = false;
};

Options parse(int argc, char** argv) {
  Options o;
  for (bench::Args args(argc, argv); args.next();) {
    if (args.is("--factors")) o.factors = bench::numberList(args.value());
    else if (args.is("--frames")) o.frames = std::stoi(args.value());
    else if (args.is("--size")) o.sizePx = std::stoi(args.value());
    else if (args.is("--json")) o.json = true;
    else if (args.is("--smoke")) o.smoke = true;
    else args.unknown();
  }
  if (o.factors.empty() || o.frames < 1 || o.sizePx < 16) throw std::runtime_error("bad --factors/--frames/--size");
  return o;
}

// A 48^3 sphere phantom: enough for the smoke test to exercise the whole path quickly.
std::shared_ptr<const io::Volume> smokeVolume() {
  phantom::Phantom p;
  p.backgroundValue = -1000;
  p.add(phantom::Sphere{{0, 0, 0}, 20}, 700, "sphere");
  core::Grid g;
  g.dims = {48, 48, 48};
  g.originLps = {-23.5, -23.5, -23.5};
  return ui::volumeFromVoxels(phantom::voxelize(p, g), "CT", "smoke sphere");
}

// The "OpenGL renderer string" line of VTK's capability report (llvmpipe on the CI VM).
QString openGlRenderer(vtkRenderWindow& window) {
  for (const QString& line : QString::fromStdString(window.ReportCapabilities()).split('\n'))
    if (line.contains("renderer string")) return line.section(':', 1).trimmed();
  return "unknown";
}

}  // namespace

int main(int argc, char** argv) {
  try {
    Options o = parse(argc, argv);
    if (o.smoke) {
      o.frames = 2;
      o.sizePx = 64;
      o.factors = {1};
    }
    const auto volume = o.smoke ? smokeVolume() : ui::demoVolume();
    const render::VtkVolume data = render::wrapVolume(volume);
    const auto& g = volume->grid;
    const double voxelMm = std::min({g.spacingMm[0], g.spacingMm[1], g.spacingMm[2]});
    double centre[3], radiusMm = 0;
    for (int a = 0; a < 3; ++a) {
      const double extent = g.spacingMm[a] * (g.dims[a] - 1);
      centre[a] = g.originLps[a] + 0.5 * extent;  // identity direction for both volumes
      radiusMm += 0.25 * extent * extent;
    }
    radiusMm = std::sqrt(radiusMm);

    auto window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(o.sizePx, o.sizePx);
    auto renderer = vtkSmartPointer<vtkRenderer>::New();
    window->AddRenderer(renderer);

    QJsonArray results;
    for (double f : o.factors) {
      picking::Scene scene;
      scene.tf = picking::preset("ct-bone");
      scene.volume = volume->view();
      scene.sampleDistanceMm = f * voxelMm;
      renderer->RemoveAllViewProps();
      render::DvrPipeline dvr = render::makeDvr(data, scene);
      renderer->AddVolume(dvr.volume);
      std::vector<double> ms;
      for (int frame = 0; frame <= o.frames; ++frame) {  // frame 0 uploads the texture: not timed
        const double az = 2 * 3.14159265358979 * frame / (o.frames + 1);
        vtkCamera* c = renderer->GetActiveCamera();
        c->SetFocalPoint(centre);
        c->SetPosition(centre[0] + 3 * radiusMm * std::sin(az), centre[1] - 3 * radiusMm * std::cos(az), centre[2]);
        c->SetViewUp(0, 0, 1);
        c->SetViewAngle(30);
        renderer->ResetCameraClippingRange();
        const auto t0 = std::chrono::steady_clock::now();
        window->Render();
        window->WaitForCompletion();
        const double t = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        if (frame > 0) ms.push_back(t);
      }
      results.append(QJsonObject{{"sample_distance_voxels", f},
                                 {"sample_distance_mm", scene.sampleDistanceMm},
                                 {"median_frame_ms", median(ms)}});
      if (!o.json) std::printf("sample distance %.3f voxel (%.3f mm): median frame %.1f ms over %d frames\n", f,
                               scene.sampleDistanceMm, median(ms), o.frames);
    }
    const QJsonObject out{{"volume", QString::fromStdString(volume->description)},
                          {"dimensions", QJsonArray{int(g.dims[0]), int(g.dims[1]), int(g.dims[2])}},
                          {"viewport_px", o.sizePx},
                          {"preset", "ct-bone"},
                          {"renderer", openGlRenderer(*window)},
                          {"results", results}};
    if (o.json) std::printf("%s", QJsonDocument(out).toJson(QJsonDocument::Indented).constData());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
