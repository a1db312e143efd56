// render::CpuRayCaster against VTK's own CPU ray caster: the same normals bit for bit (the
// ones VTK builds inside its first shaded frame), the same pixels, and the gradient-magnitude
// table reduced to one slice; with gradient opacity asked for, VTK's own full tables again.
#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkSphericalDirectionEncoder.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "render/cpu_ray_caster.h"
#include "render/shading_normals.h"
#include "render/vtk_volume.h"

namespace {

// A ball and a slab in noise, beside a uniform band, on an anisotropic grid whose slice count splits unevenly
// between threads, in the scalar type T.
template <class T>
vtkSmartPointer<vtkImageData> phantom(int scalarType, double lo, double hi) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  const int nx = 41, ny = 33, nz = 23;
  image->SetDimensions(nx, ny, nz);
  image->SetSpacing(0.7, 0.9, 2.5);
  image->AllocateScalars(scalarType, 1);
  T* v = static_cast<T*>(image->GetScalarPointer());
  std::mt19937 noise(7);
  std::normal_distribution<double> n(0.0, 0.04 * (hi - lo));
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const double r = std::hypot((x - 20) * 0.7, (y - 15) * 0.9, (z - 11) * 2.5);
        double s = lo + (hi - lo) * (r < 9 ? 0.8 : (y > 26 ? 0.5 : 0.1)) + n(noise);
        s = std::min(hi, std::max(lo, s));
        if (x < 8) s = lo + 0.3 * (hi - lo);  // a uniform band: no gradient there
        v[(z * ny + y) * nx + x] = static_cast<T>(std::lround(s));
      }
  return image;
}

struct Shot {
  std::vector<unsigned char> rgb;
  std::vector<unsigned short> normals;  // the table the frame was drawn with
  bool oneMagnitudeSlice = false;
};

// One shaded frame of `image` by `mapper` in an offscreen window.
Shot draw(vtkFixedPointVolumeRayCastMapper* mapper, vtkImageData* image, double lo, double hi, bool gradientOpacity,
          int threads) {
  mapper->SetInputData(image);
  mapper->SetNumberOfThreads(threads);
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetSampleDistance(0.4f);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  auto colour = vtkSmartPointer<vtkColorTransferFunction>::New();
  colour->AddRGBPoint(lo, 0.2, 0.3, 0.9);
  colour->AddRGBPoint(hi, 1.0, 0.9, 0.7);
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  opacity->AddPoint(lo + 0.3 * (hi - lo), 0.0);
  opacity->AddPoint(lo + 0.7 * (hi - lo), 0.6);
  property->SetColor(colour);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();
  if (gradientOpacity) {
    auto g = vtkSmartPointer<vtkPiecewiseFunction>::New();
    g->AddPoint(0, 0.2);
    g->AddPoint(0.1 * (hi - lo), 1.0);
    property->SetGradientOpacity(g);
  }
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  // One window and renderer for every frame, drawn once empty first, as the consistency
  // tests do: a new renderer's first frame was drawn now and then at aspect 1 here, by VTK's
  // own mapper as by ours (valgrind: vtkViewport::ComputeAspect reads an uninitialised value).
  static vtkSmartPointer<vtkRenderWindow> window;
  static vtkSmartPointer<vtkRenderer> renderer;
  if (!window) {
    window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(160, 120);
    renderer = vtkSmartPointer<vtkRenderer>::New();
    window->AddRenderer(renderer);
    window->Render();
  }
  renderer->RemoveAllViewProps();
  renderer->AddVolume(volume);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(14, 14.4, 27.5);
  camera->SetPosition(14 + 70, 14.4 - 45, 27.5 + 60);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  renderer->ResetCameraClippingRange();
  window->Render();
  Shot shot;
  auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
  window->GetPixelData(0, 0, 159, 119, 0, rgb);
  shot.rgb.assign(rgb->GetPointer(0), rgb->GetPointer(0) + rgb->GetNumberOfValues());
  int dim[3];
  image->GetDimensions(dim);
  const size_t slice = static_cast<size_t>(dim[0]) * dim[1];
  if (!mapper->GetGradientNormal()) return shot;
  for (int z = 0; z < dim[2]; ++z)
    shot.normals.insert(shot.normals.end(), mapper->GetGradientNormal()[z], mapper->GetGradientNormal()[z] + slice);
  shot.oneMagnitudeSlice = mapper->GetGradientMagnitude()[0] == mapper->GetGradientMagnitude()[dim[2] - 1];
  return shot;
}

size_t differingPixels(const Shot& a, const Shot& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) n += a.rgb[i] != b.rgb[i];
  return n;
}

size_t litPixels(const Shot& a) {
  size_t n = 0;
  for (unsigned char c : a.rgb) n += c > 20;
  return n;
}

template <class T>
void expectSameAsVtk(int scalarType, double lo, double hi, int threads) {
  vtkSmartPointer<vtkImageData> image = phantom<T>(scalarType, lo, hi);
  auto vtkOwn = vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New();
  auto ours = vtkSmartPointer<render::CpuRayCaster>::New();
  const Shot reference = draw(vtkOwn, image, lo, hi, false, threads);
  const Shot shot = draw(ours, image, lo, hi, false, threads);
  ASSERT_GT(litPixels(reference), 500u) << "the phantom must show";
  EXPECT_TRUE(ours->drawsWithOwnNormals());
  EXPECT_EQ(shot.normals, reference.normals) << "normals differ from VTK's, " << threads << " threads";
  EXPECT_EQ(differingPixels(shot, reference), 0u);
  EXPECT_TRUE(shot.oneMagnitudeSlice) << "the magnitude table should be one shared slice";
  EXPECT_FALSE(reference.oneMagnitudeSlice);
}

TEST(CpuRayCaster, NormalsAndPixelsEqualVtksForShort) { expectSameAsVtk<short>(VTK_SHORT, -1024, 1500, 2); }
TEST(CpuRayCaster, NormalsAndPixelsEqualVtksForShortOnOneThread) { expectSameAsVtk<short>(VTK_SHORT, -1024, 1500, 1); }
TEST(CpuRayCaster, NormalsAndPixelsEqualVtksForUnsignedShortOnThreeThreads) {
  expectSameAsVtk<unsigned short>(VTK_UNSIGNED_SHORT, 0, 4000, 3);
}
// (Not on one thread: there VTK's own frames of this one differ between two fresh mappers.)
TEST(CpuRayCaster, NormalsAndPixelsEqualVtksForUnsignedChar) { expectSameAsVtk<unsigned char>(VTK_UNSIGNED_CHAR, 0, 255, 2); }

// The split matters: the last slice of every thread's run is one-sided in VTK's tables.
TEST(CpuRayCaster, NormalsDependOnTheThreadSplitAsVtksDo) {
  vtkSmartPointer<vtkImageData> image = phantom<short>(VTK_SHORT, -1024, 1500);
  auto encoder = vtkSmartPointer<vtkSphericalDirectionEncoder>::New();
  const auto input = render::shadingNormalsInput(*image);
  ASSERT_TRUE(input);
  const auto one = render::computeShadingNormals(*input, 1, *encoder);
  const auto two = render::computeShadingNormals(*input, 2, *encoder);
  const size_t slice = 41 * 33, total = slice * 23;
  size_t differing = 0, outsideTheSeam = 0;
  for (size_t i = 0; i < total; ++i) {
    if (one[i] == two[i]) continue;
    ++differing;
    outsideTheSeam += i / slice != 10;  // thread 0 of 2 runs over slices 0-10
  }
  EXPECT_GT(differing, 0u);
  EXPECT_EQ(outsideTheSeam, 0u);
  // The split is VTK's whatever number of threads does the work.
  const auto twoRunsOnOneThread = render::computeShadingNormals(*input, 2, *encoder, 1);
  const auto threeRuns = render::computeShadingNormals(*input, 3, *encoder);
  const auto threeRunsOnTwoThreads = render::computeShadingNormals(*input, 3, *encoder, 2);
  EXPECT_TRUE(std::equal(two.get(), two.get() + total, twoRunsOnOneThread.get()));
  EXPECT_TRUE(std::equal(threeRuns.get(), threeRuns.get() + total, threeRunsOnTwoThreads.get()));
}

TEST(CpuRayCaster, GradientOpacityGetsVtksFullTablesAndBackAgain) {
  vtkSmartPointer<vtkImageData> image = phantom<short>(VTK_SHORT, -1024, 1500);
  auto vtkOwn = vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New();
  auto ours = vtkSmartPointer<render::CpuRayCaster>::New();
  const Shot plain = draw(ours, image, -1024, 1500, false, 2);
  ASSERT_TRUE(ours->drawsWithOwnNormals());
  const Shot reference = draw(vtkOwn, image, -1024, 1500, true, 2);
  const Shot shot = draw(ours, image, -1024, 1500, true, 2);
  EXPECT_FALSE(ours->drawsWithOwnNormals());
  EXPECT_FALSE(shot.oneMagnitudeSlice);
  EXPECT_EQ(differingPixels(shot, reference), 0u);
  EXPECT_GT(differingPixels(shot, plain), 100u) << "gradient opacity must change the picture";
  const Shot again = draw(ours, image, -1024, 1500, false, 2);
  EXPECT_TRUE(ours->drawsWithOwnNormals());
  EXPECT_EQ(differingPixels(again, plain), 0u);
}

// A job started on the loaded volume, before it is wrapped for VTK, is what the first frame
// draws with; a job for other voxels is passed over.
TEST(CpuRayCaster, NormalsStartedOnTheLoadedVolumeAreTakenByTheFirstFrame) {
  vtkSmartPointer<vtkImageData> image = phantom<short>(VTK_SHORT, -1024, 1500);
  auto volume = std::make_shared<io::Volume>();
  volume->grid.dims = {41, 33, 23};
  volume->grid.spacingMm = {0.7, 0.9, 2.5};
  const short* v = static_cast<const short*>(image->GetScalarPointer());
  volume->int16Voxels.assign(v, v + 41 * 33 * 23);
  render::VtkVolume data = render::wrapVolume(volume);
  const auto key = render::shadingNormalsInput(*volume);
  ASSERT_TRUE(key);
  auto job = std::make_shared<render::ShadingNormalsJob>(*key, 2, 1);  // one thread, as the prefetch's
  auto other = std::make_shared<render::ShadingNormalsJob>(*render::shadingNormalsInput(*image), 2);
  EXPECT_FALSE(other->isFor(*render::shadingNormalsInput(*data.image), 2)) << "another copy of the voxels";
  EXPECT_TRUE(job->isFor(*render::shadingNormalsInput(*data.image), 2));
  EXPECT_FALSE(job->isFor(*render::shadingNormalsInput(*data.image), 3)) << "another split of the slices";

  auto ours = vtkSmartPointer<render::CpuRayCaster>::New();
  ours->SetInputData(data.image);
  ours->SetNumberOfThreads(2);
  ours->adoptNormals(other);  // passed over
  ours->adoptNormals(job);
  const Shot shot = draw(ours, data.image, -1024, 1500, false, 2);
  EXPECT_FALSE(job->isFor(*key, 2)) << "the frame did not take the job's table";
  EXPECT_TRUE(other->isFor(*render::shadingNormalsInput(*image), 2)) << "the other job was taken";
  auto vtkOwn = vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New();
  const Shot reference = draw(vtkOwn, data.image, -1024, 1500, false, 2);
  EXPECT_EQ(shot.normals, reference.normals);
  EXPECT_EQ(differingPixels(shot, reference), 0u);
}

TEST(CpuRayCaster, NormalsPreparedAheadAndAfterAnEditMatchVtks) {
  vtkSmartPointer<vtkImageData> image = phantom<short>(VTK_SHORT, -1024, 1500);
  auto ours = vtkSmartPointer<render::CpuRayCaster>::New();
  auto vtkOwn = vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New();
  ours->SetInputData(image);
  ours->SetNumberOfThreads(2);
  ours->prepareNormals();  // on a worker, picked up by the first frame
  const Shot ahead = draw(ours, image, -1024, 1500, false, 2);
  const Shot reference = draw(vtkOwn, image, -1024, 1500, false, 2);
  EXPECT_EQ(ahead.normals, reference.normals);
  EXPECT_EQ(differingPixels(ahead, reference), 0u);
  // New voxels: the next frame must not draw with the old normals. (Its pixels are not
  // compared: after an edit two of VTK's own mappers drew different second frames here now
  // and then -- valgrind: vtkVolumeRayCastSpaceLeapingImageFilter::FillScalarOpacityFlags
  // reads uninitialised flags -- so only the tables are.)
  short* v = static_cast<short*>(image->GetScalarPointer());
  for (int i = 0; i < 41 * 33 * 8; ++i) v[i] = 1400;
  image->Modified();
  const Shot edited = draw(ours, image, -1024, 1500, false, 2);
  const Shot editedReference = draw(vtkOwn, image, -1024, 1500, false, 2);
  EXPECT_EQ(edited.normals, editedReference.normals);
  EXPECT_NE(edited.normals, ahead.normals);
  EXPECT_TRUE(edited.oneMagnitudeSlice);
  EXPECT_GT(differingPixels(edited, ahead), 100u);
}

}  // namespace
