// render::CpuRayCaster against VTK's own CPU ray caster: the same normals bit for bit (the
// tables VTK builds inside its first frame; the min-max volume's are compared in
// ray_cast_tables_test), the same pixels, and the gradient-magnitude table reduced to one
// slice; with gradient opacity asked for, VTK's own full tables again.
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
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "render/cpu_ray_caster.h"
#include "render/ray_cast_tables.h"
#include "render/vtk_volume.h"
#include "tests/render/ray_cast_phantom.h"

namespace {

struct Shot {
  std::vector<unsigned char> rgb;
  std::vector<unsigned short> normals;  // the table the frame was drawn with
  bool oneMagnitudeSlice = false;
};

// One shaded frame of `image` by `mapper` in an offscreen window.
Shot draw(vtkFixedPointVolumeRayCastMapper* mapper, vtkImageData* image, double lo, double hi, bool gradientOpacity,
          int threads, bool shade = true) {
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
  property->SetShade(shade);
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
  EXPECT_TRUE(ours->drawsWithOwnMinMax());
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
// Past 32,767 values VTK scales the values to its tables' indices: so do the min-max blocks.
TEST(CpuRayCaster, NormalsAndPixelsEqualVtksForAWideUnsignedShortRange) {
  expectSameAsVtk<unsigned short>(VTK_UNSIGNED_SHORT, 0, 60000, 2);
}
// (Not on one thread: there VTK's own frames of this one differ between two fresh mappers.)
TEST(CpuRayCaster, NormalsAndPixelsEqualVtksForUnsignedChar) { expectSameAsVtk<unsigned char>(VTK_UNSIGNED_CHAR, 0, 255, 2); }

// Unshaded, a frame needs no normals but still the min-max volume, and the picture is VTK's.
TEST(CpuRayCaster, UnshadedFramesDrawWithOwnMinMaxAndNoNormals) {
  vtkSmartPointer<vtkImageData> image = phantom<short>(VTK_SHORT, -1024, 1500);
  auto vtkOwn = vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New();
  auto ours = vtkSmartPointer<render::CpuRayCaster>::New();
  const Shot reference = draw(vtkOwn, image, -1024, 1500, false, 2, false);
  const Shot shot = draw(ours, image, -1024, 1500, false, 2, false);
  EXPECT_TRUE(ours->drawsWithOwnMinMax());
  EXPECT_FALSE(ours->drawsWithOwnNormals());
  EXPECT_EQ(differingPixels(shot, reference), 0u);
  ASSERT_GT(litPixels(reference), 500u);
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
  EXPECT_FALSE(ours->drawsWithOwnMinMax()) << "gradient opacity: VTK's own space leaping";
  EXPECT_FALSE(shot.oneMagnitudeSlice);
  EXPECT_EQ(differingPixels(shot, reference), 0u);
  EXPECT_GT(differingPixels(shot, plain), 100u) << "gradient opacity must change the picture";
  const Shot again = draw(ours, image, -1024, 1500, false, 2);
  EXPECT_TRUE(ours->drawsWithOwnNormals());
  EXPECT_EQ(differingPixels(again, plain), 0u);
}

// A job started on the loaded volume, before it is wrapped for VTK, is what the first frame
// draws with; a job for other voxels is passed over.
TEST(CpuRayCaster, TablesStartedOnTheLoadedVolumeAreTakenByTheFirstFrame) {
  vtkSmartPointer<vtkImageData> image = phantom<short>(VTK_SHORT, -1024, 1500);
  auto volume = std::make_shared<io::Volume>();
  volume->grid.dims = {41, 33, 23};
  volume->grid.spacingMm = {0.7, 0.9, 2.5};
  const short* v = static_cast<const short*>(image->GetScalarPointer());
  volume->int16Voxels.assign(v, v + 41 * 33 * 23);
  render::VtkVolume data = render::wrapVolume(volume);
  const auto key = render::rayCastVoxels(*volume);
  ASSERT_TRUE(key);
  auto job = std::make_shared<render::RayCastTablesJob>(*key, true, true, 2, 1);  // one thread, as the prefetch's
  auto other = std::make_shared<render::RayCastTablesJob>(*render::rayCastVoxels(*image), true, true, 2, 2);
  EXPECT_FALSE(other->isFor(*render::rayCastVoxels(*data.image), 2)) << "another copy of the voxels";
  EXPECT_TRUE(job->isFor(*render::rayCastVoxels(*data.image), 2));
  EXPECT_FALSE(job->isFor(*render::rayCastVoxels(*data.image), 3)) << "another split of the slices";

  auto ours = vtkSmartPointer<render::CpuRayCaster>::New();
  ours->SetInputData(data.image);
  ours->SetNumberOfThreads(2);
  ours->adoptTables(other);  // passed over
  ours->adoptTables(job);
  const Shot shot = draw(ours, data.image, -1024, 1500, false, 2);
  EXPECT_FALSE(job->isFor(*key, 2)) << "the frame did not take the job's table";
  EXPECT_TRUE(other->isFor(*render::rayCastVoxels(*image), 2)) << "the other job was taken";
  EXPECT_TRUE(ours->drawsWithOwnMinMax());
  auto vtkOwn = vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New();
  const Shot reference = draw(vtkOwn, data.image, -1024, 1500, false, 2);
  EXPECT_EQ(shot.normals, reference.normals);
  EXPECT_EQ(differingPixels(shot, reference), 0u);
}

TEST(CpuRayCaster, TablesPreparedAheadAndAfterAnEditMatchVtks) {
  vtkSmartPointer<vtkImageData> image = phantom<short>(VTK_SHORT, -1024, 1500);
  auto ours = vtkSmartPointer<render::CpuRayCaster>::New();
  auto vtkOwn = vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New();
  ours->SetInputData(image);
  ours->SetNumberOfThreads(2);
  ours->prepareTables(true);  // on workers, picked up by the first frame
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
  EXPECT_TRUE(ours->drawsWithOwnMinMax()) << "the edited voxels' min-max volume is ours too";
  EXPECT_GT(differingPixels(edited, ahead), 100u);
}

}  // namespace
