// The heaviest study end to end (issue 13): a long CT series (default 512 x 512 x 2000, 1 GiB
// stored; 512 x 512 x 2100 goes beyond llvmpipe's 2048-texel 3D texture limit) loaded through
// io, drawn by the workstation's DVR pipeline offscreen, picked on the same scene, and resliced
// on the three MPR planes. Reports the time of each step, the peak RSS after each, the DVR's
// texture blocks, and how far the picker's composited opacity is from the drawn pixels on a
// grid of pixels (see = pick). Figures go to docs/performance.md ("Loading").
//
//   bench_big_volume [--dims X,Y,Z] [--root DIR] [--size PX] [--frames N] [--png FRAME.png]
//   bench_big_volume --smoke          (ctest: 48 x 48 x 2100 in the build tree, 96 px)
// The series (a body-like cylinder with a spine rod and vessels, int16 with intercept -1024)
// is written once under --root (default $TMPDIR/sightline-bench-big), by a child process so
// that the writer's memory does not count. Needs an X display (Xvfb).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkPNGWriter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/bench_args.h"
#include "bench/bench_timing.h"
#include "bench/body_phantom.h"
#include "core/voxel_type.h"
#include "io/series.h"
#include "phantom/dicom_writer.h"
#include "picking/pick.h"
#include "render/dvr_config.h"
#include "render/pick_camera.h"
#include "render/plane_reslice.h"
#include "render/texture_partitions.h"
#include "render/vtk_volume.h"

namespace {

using bench::Clock;
using bench::secondsSince;

namespace fs = std::filesystem;
double peakMiB() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

double cpuSeconds() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

struct Options {
  std::array<int64_t, 3> dims{512, 512, 2000};
  std::string root = (fs::temp_directory_path() / "sightline-bench-big").string();
  int sizePx = 512;
  std::string png;  // the drawn frame, to look at
  int frames = 3;    // next frames timed after the first (the median is reported)
};

Options parse(int argc, char** argv) {
  Options o;
  for (bench::Args args(argc, argv); args.next();) {
    if (args.is("--smoke")) {
      o.dims = {48, 48, 2100};
      o.root = "bench-big-smoke";
      o.sizePx = 96;
      o.frames = 1;
    } else if (args.is("--dims")) {
      const std::string v = args.value();
      if (std::sscanf(v.c_str(), "%ld,%ld,%ld", &o.dims[0], &o.dims[1], &o.dims[2]) != 3)
        throw std::runtime_error("--dims needs X,Y,Z");
    } else if (args.is("--root")) {
      o.root = args.value();
    } else if (args.is("--png")) {
      o.png = args.value();
    } else if (args.is("--frames")) {
      o.frames = std::stoi(args.value());
    } else if (args.is("--size")) {
      o.sizePx = std::stoi(args.value());
    } else {
      args.unknown();
    }
  }
  if (o.dims[0] < 8 || o.dims[1] < 8 || o.dims[2] < 8 || o.sizePx < 16 || o.frames < 1) throw std::runtime_error("bad --dims/--size");
  return o;
}

void writeSeriesIfMissing(const Options& o, const std::string& dir) {
  if (fs::exists(dir) && int64_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator())) == o.dims[2]) return;
  fs::remove_all(dir);
  std::fprintf(stderr, "writing %ldx%ldx%ld into %s\n", o.dims[0], o.dims[1], o.dims[2], dir.c_str());
  const pid_t pid = ::fork();
  if (pid == 0) {
    phantom::Voxels v;
    v.grid.dims = o.dims;
    v.grid.spacingMm = {0.7, 0.7, 0.5};
    v.int16Voxels.resize(size_t(v.grid.voxelCount()));
    size_t n = 0;
    for (int64_t k = 0; k < o.dims[2]; ++k)
      for (int64_t j = 0; j < o.dims[1]; ++j)
        for (int64_t i = 0; i < o.dims[0]; ++i)
          v.int16Voxels[n++] = int16_t(bench::bodyHuAt(double(i), double(j), double(k), double(o.dims[0]), double(o.dims[1])));
    phantom::SeriesOptions so;  // the writer stores HU - intercept
    so.rescaleIntercept = -1024;
    so.signedPixels = false;  // 24..1724 stored, as many CTs write them
    phantom::writeSeries(v, so, dir);
    std::_Exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("writing the series failed");
}

picking::TransferFunction whiteTf() {
  picking::TransferFunction tf;
  tf.name = "big-volume";
  tf.scalarOpacity.points = {{-1000, 0}, {-300, 0}, {60, 0.0005}, {300, 0.03}, {700, 0.2}};
  tf.color = {{-1000, 1, 1, 1}, {3000, 1, 1, 1}};  // grey level = accumulated opacity
  tf.shade = false;
  return tf;
}

int run(const Options& o) {
  const std::string dir = o.root + "/ct" + std::to_string(o.dims[0]) + "x" + std::to_string(o.dims[1]) + "x" +
                          std::to_string(o.dims[2]);
  writeSeriesIfMissing(o, dir);
  const double storedMiB = double(o.dims[0] * o.dims[1] * o.dims[2]) * 2 / (1024.0 * 1024.0);
  std::printf("series %s: %.1f MiB stored\n", dir.c_str(), storedMiB);

  auto t0 = Clock::now();
  const auto series = io::scanFolder(dir);
  std::shared_ptr<const io::Volume> volume = io::loadSeries(series.at(0));
  std::printf("%-28s %9.3f s   peak %8.1f MiB   (%s, value = voxel * %g %+g)\n", "load", secondsSince(t0), peakMiB(),
              core::voxelTypeName(volume->type), volume->rescale.slope, volume->rescale.intercept);

  const render::VtkVolume data = render::wrapVolume(volume);
  picking::Scene scene;
  scene.volume = volume->view();
  scene.tf = whiteTf();
  scene.sampleDistanceMm = 0.5;

  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(o.sizePx, o.sizePx);
  window->AddRenderer(renderer);
  renderer->SetBackground(0, 0, 0);
  window->Render();  // a context, for the texture limit
  const int limit = render::max3dTextureSize(window);
  render::DvrPipeline dvr = render::makeDvr(data, scene, limit);
  renderer->AddVolume(dvr.volume);
  const auto& p = dvr.partitions;
  const int64_t blockSlices = (o.dims[2] - 1 + p[2] - 1) / p[2] + 1;
  std::printf("GL_MAX_3D_TEXTURE_SIZE %d: %d x %d x %d texture block(s), the largest %.1f MiB at 2 bytes a texel\n", limit,
              p[0], p[1], p[2],
              double((o.dims[0] - 1 + p[0] - 1) / p[0] + 1) * double((o.dims[1] - 1 + p[1] - 1) / p[1] + 1) *
                  double(blockSlices) * 2 / (1024.0 * 1024.0));

  // From the patient's left-anterior side, the whole series in view.
  const core::Vec3 c = volume->grid.centreLps();
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(c.x, c.y, c.z);
  camera->SetPosition(c.x + 600, c.y - 800, c.z + 200);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  const std::array<double, 6> bounds = volume->grid.boundsLps();
  renderer->ResetCamera(bounds.data());
  camera->Dolly(1.6);
  renderer->ResetCameraClippingRange(bounds.data());
  t0 = Clock::now();
  window->Render();
  std::printf("%-28s %9.3f s   peak %8.1f MiB\n", "DVR first frame (upload)", secondsSince(t0), peakMiB());
  // Wall and CPU (every thread of the process: llvmpipe draws on its own) per frame; on a shared
  // machine the CPU time is the steadier figure.
  std::vector<double> next, nextCpu;
  for (int f = 0; f < o.frames; ++f) {
    const double cpu0 = cpuSeconds();
    t0 = Clock::now();
    window->Render();
    next.push_back(secondsSince(t0));
    nextCpu.push_back(cpuSeconds() - cpu0);
  }
  std::printf("%-28s %9.3f s   peak %8.1f MiB   (median of %d; CPU %.3f s)\n", "DVR next frame", bench::median(next),
              peakMiB(), o.frames, bench::median(nextCpu));

  if (!o.png.empty()) {
    auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
    grab->SetInput(window);
    auto writer = vtkSmartPointer<vtkPNGWriter>::New();
    writer->SetFileName(o.png.c_str());
    writer->SetInputConnection(grab->GetOutputPort());
    writer->Write();
  }
  auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
  window->GetPixelData(0, 0, o.sizePx - 1, o.sizePx - 1, 1, rgb);
  // See = pick on a grid of pixels: the drawn grey level against the picker's compositing.
  std::vector<double> errors;
  int hits = 0;
  double pickSeconds = 0;
  const int grid = 12;
  for (int gj = 1; gj < grid; ++gj) {
    for (int gi = 1; gi < grid; ++gi) {
      const int i = gi * o.sizePx / grid, j = gj * o.sizePx / grid;  // j: rows from the top
      const picking::Ray ray = render::rayThroughViewportPixel(renderer, i, j);
      t0 = Clock::now();
      const picking::PickResult r = picking::pick(scene, ray);
      pickSeconds += secondsSince(t0);
      hits += r.hit;
      const int drawn = rgb->GetValue(3 * (vtkIdType(o.sizePx - 1 - j) * o.sizePx + i));
      errors.push_back(std::abs(drawn - 255.0 * r.finalOpacity));
    }
  }
  std::sort(errors.begin(), errors.end());
  std::printf("%-28s %9.3f ms  peak %8.1f MiB   %d of %zu rays hit; |drawn - picked| median %.2f, max %.2f of 255\n",
              "pick (WYSIWYP, per ray)", 1e3 * pickSeconds / double(errors.size()), peakMiB(), hits, errors.size(),
              errors[errors.size() / 2], errors.back());

  render::PlaneReslice reslice;
  reslice.setVolume(data);
  const char* names[] = {"MPR axial", "MPR coronal", "MPR sagittal"};
  const core::Vec3 normals[] = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
  const double extentMm = std::max({bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]});
  for (int n = 0; n < 3; ++n) {
    render::SlicePlane plane;
    plane.centreLps = c;
    plane.normalLps = normals[n];
    plane.upLps = render::defaultUp(normals[n]);
    plane.rightLps = core::normalized(core::cross(plane.upLps, plane.normalLps));
    plane.pixelMm = extentMm / 512;
    plane.width = plane.height = 512;
    reslice.setPlane(plane);
    t0 = Clock::now();
    const render::SliceImage image = reslice.image();
    const double s = secondsSince(t0);
    const auto [lo, hi] = std::minmax_element(image.values.begin(), image.values.end());
    std::printf("%-28s %9.3f s   peak %8.1f MiB   values %.0f..%.0f\n", names[n], s, peakMiB(), *lo, *hi);
  }
  std::printf("peak RSS %.1f MiB = %.2f x stored\n", peakMiB(), peakMiB() / storedMiB);
  if (hits == 0) throw std::runtime_error("no ray hit the volume");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
