// render::RayCastTablesJob against VTK 9.1: the shading normals and the space-leaping min-max
// volume the CPU ray caster builds inside its first frame, bit for bit, whatever threads and
// slabs do the work. No display: tables only (the pixels are cpu_ray_caster_test's). Label
// threads: scripts/test runs it under ThreadSanitizer.
#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkSphericalDirectionEncoder.h>
#include <vtkVolumeRayCastSpaceLeapingImageFilter.h>

#include <algorithm>
#include <memory>
#include <utility>
#include <vector>

#include "render/ray_cast_tables.h"
#include "render/shading_normals.h"
#include "tests/render/ray_cast_phantom.h"

namespace {

// The whole table on one thread, run by run as VTK splits it: the reference for the job's slabs.
std::unique_ptr<unsigned short[]> normalsByRuns(const render::RayCastVoxels& input, int runs, vtkDirectionEncoder& encoder) {
  const int* dim = input.dims;
  std::unique_ptr<unsigned short[]> out(new unsigned short[static_cast<size_t>(dim[0]) * dim[1] * dim[2]]);
  for (int run = 0; run < runs; ++run) {
    const int begin = render::shadingRunStart(run, runs, dim[2]), end = render::shadingRunStart(run + 1, runs, dim[2]);
    render::shadingNormalsOfSlices(input, begin, end, end, encoder, out.get());
  }
  return out;
}

// The split matters: the last slice of every thread's run is one-sided in VTK's tables.
TEST(RayCastTables, NormalsDependOnTheThreadSplitAsVtksDo) {
  vtkSmartPointer<vtkImageData> image = phantom<short>(VTK_SHORT, -1024, 1500);
  auto encoder = vtkSmartPointer<vtkSphericalDirectionEncoder>::New();
  const auto input = render::rayCastVoxels(*image);
  ASSERT_TRUE(input);
  const auto one = normalsByRuns(*input, 1, *encoder);
  const auto two = normalsByRuns(*input, 2, *encoder);
  const size_t slice = 41 * 33, total = slice * 23;
  size_t differing = 0, outsideTheSeam = 0;
  for (size_t i = 0; i < total; ++i) {
    if (one[i] == two[i]) continue;
    ++differing;
    outsideTheSeam += i / slice != 10;  // thread 0 of 2 runs over slices 0-10
  }
  EXPECT_GT(differing, 0u);
  EXPECT_EQ(outsideTheSeam, 0u);
  // The split is VTK's whatever threads do the work, in whatever slabs: the job's own, or the
  // caller of take alone.
  const auto threeRuns = normalsByRuns(*input, 3, *encoder);
  for (int threads : {0, 1, 3}) {
    EXPECT_TRUE(std::equal(two.get(), two.get() + total, render::RayCastTablesJob(*input, true, false, 2, threads).take()->normals.get()))
        << threads << " threads";
    EXPECT_TRUE(
        std::equal(threeRuns.get(), threeRuns.get() + total, render::RayCastTablesJob(*input, true, false, 3, threads).take()->normals.get()))
        << threads << " threads";
  }
}

// VTK's own filter, as the mapper drives it for a first frame (UpdateMinMaxVolume), with the
// table shift and scale its UpdateColorTable takes from the data's range.
std::vector<unsigned short> vtksMinMax(vtkImageData* image, int blocks[3]) {
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  double range[2];
  scalars->GetRange(range);
  const bool scaled = range[1] - range[0] > 32767;
  int size[4] = {scaled ? 32768 : int(range[1] - range[0] + 1), 1, 1, 1};
  float shift[4] = {float(-range[0]), 0, 0, 0};
  float scale[4] = {scaled ? float(32767.0 / (range[1] - range[0])) : 1.0f, 1, 1, 1};
  const std::vector<unsigned short> transparent(static_cast<size_t>(size[0]), 0);
  auto filter = vtkSmartPointer<vtkVolumeRayCastSpaceLeapingImageFilter>::New();
  filter->SetInputData(image);
  filter->SetCurrentScalars(scalars);
  filter->SetIndependentComponents(1);
  filter->SetComputeMinMax(1);
  filter->SetTableSize(size);
  filter->SetTableShift(shift);
  filter->SetTableScale(scale);
  for (int c = 0; c < 4; ++c) {
    filter->SetScalarOpacityTable(c, const_cast<unsigned short*>(transparent.data()));
    filter->SetGradientOpacityTable(c, const_cast<unsigned short*>(transparent.data()));
  }
  filter->Update();
  int dims[4];
  const unsigned short* v = filter->GetMinMaxVolume(dims);
  std::copy(dims, dims + 3, blocks);
  return std::vector<unsigned short>(v, v + 3 * size_t(dims[0]) * dims[1] * dims[2]);
}

template <class T>
void expectMinMaxAsVtks(int scalarType, double lo, double hi, int nx, int ny, int nz) {
  vtkSmartPointer<vtkImageData> image = phantom<T>(scalarType, lo, hi, nx, ny, nz);
  int blocks[3];
  const std::vector<unsigned short> reference = vtksMinMax(image, blocks);
  const auto input = render::rayCastVoxels(*image);
  ASSERT_TRUE(input);
  const render::SpaceLeapTable table = std::move(*render::RayCastTablesJob(*input, false, true, 2, 1).take()->minMax);
  ASSERT_TRUE(std::equal(blocks, blocks + 3, table.dims)) << nx << "x" << ny << "x" << nz;
  size_t differing = 0, spread = 0;
  for (size_t b = 0; b < reference.size() / 3; ++b) {
    differing += reference[3 * b] != table.values[3 * b] || reference[3 * b + 1] != table.values[3 * b + 1];
    spread += reference[3 * b] != reference[3 * b + 1];
  }
  EXPECT_EQ(differing, 0u) << "of " << reference.size() / 3 << " blocks, " << nx << "x" << ny << "x" << nz;
  EXPECT_GT(spread, 0u) << "the blocks should not all be uniform";
}

// Block counts and the voxels blocks share at their faces, on sizes that are and are not a
// multiple of four cells, down to one voxel; every scalar type, a scaled range included.
TEST(RayCastTables, SpaceLeapMinMaxEqualsVtksFilter) {
  expectMinMaxAsVtks<short>(VTK_SHORT, -1024, 1500, 41, 33, 23);
  expectMinMaxAsVtks<short>(VTK_SHORT, -1024, 1500, 40, 6, 5);
  expectMinMaxAsVtks<short>(VTK_SHORT, -1024, 1500, 9, 2, 1);
  expectMinMaxAsVtks<unsigned short>(VTK_UNSIGNED_SHORT, 0, 60000, 37, 21, 17);
  expectMinMaxAsVtks<unsigned char>(VTK_UNSIGNED_CHAR, 0, 255, 41, 33, 23);
  expectMinMaxAsVtks<char>(VTK_CHAR, -120, 120, 13, 29, 8);
}

// Dropped before it is taken, with its threads still at work: it stops and joins.
TEST(RayCastTables, AJobDroppedUnderWayStopsCleanly) {
  vtkSmartPointer<vtkImageData> image = phantom<short>(VTK_SHORT, -1024, 1500, 96, 96, 64);
  const auto input = render::rayCastVoxels(*image);
  ASSERT_TRUE(input);
  for (int i = 0; i < 5; ++i) render::RayCastTablesJob(*input, true, true, 2, 2);
  render::RayCastTablesJob taken(*input, true, true, 2, 2);
  ASSERT_TRUE(taken.take());
  EXPECT_FALSE(taken.take()) << "once";
  EXPECT_FALSE(taken.isFor(*input, 2));
}

}  // namespace
