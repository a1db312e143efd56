#include "render/shading_normals.h"

#include <vtkDataArray.h>
#include <vtkDirectionEncoder.h>
#include <vtkImageData.h>
#include <vtkMultiThreader.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkSphericalDirectionEncoder.h>

#include <algorithm>
#include <cmath>
#include <thread>
#include <utility>
#include <vector>

namespace render {

namespace {

// One run of slices [zStart, zLimit), VTK 9.1's arithmetic step by step (types included), so
// that every encoded direction is the one VTK would store.
template <class T>
void normalsOfRun(const T* data, const int dim[3], const double spacing[3], int zStart, int zLimit,
                  vtkDirectionEncoder& encoder, unsigned short* out) {
  const double avgSpacing = (spacing[0] + spacing[1] + spacing[2]) / 3.0;
  const double aspect[3] = {spacing[0] * 2.0 / avgSpacing, spacing[1] * 2.0 / avgSpacing,
                            spacing[2] * 2.0 / avgSpacing};
  const vtkIdType yinc = dim[0];
  const vtkIdType zinc = yinc * dim[1];
  const int xhigh = dim[0];
  std::vector<int> dx(static_cast<size_t>(dim[0])), dy(dx.size()), dz(dx.size());
  // Uniform regions (air, padding outside the scanner's field of view) have no gradient: the
  // encoder's code for the zero vector, without its trigonometry.
  float zero[3] = {0, 0, 0};
  const auto zeroCode = static_cast<unsigned short>(encoder.GetEncodedDirection(zero));
  for (int z = zStart; z < zLimit; ++z) {
    // VTK bounds the slice after by the run, not the volume: one-sided at each run's end.
    const int zBefore = z > 0 ? z - 1 : z;
    const int zAfter = z < zLimit - 1 ? z + 1 : z;
    for (int y = 0; y < dim[1]; ++y) {
      const T* row = data + z * zinc + y * yinc;
      dx[0] = row[0];
      for (int x = 1; x < xhigh; ++x) dx[x] = row[x - 1];
      for (int x = 0; x < xhigh - 1; ++x) dx[x] -= row[x + 1];
      dx[xhigh - 1] -= row[xhigh - 1];
      const T* before = data + z * zinc + (y > 0 ? y - 1 : y) * yinc;
      const T* after = data + z * zinc + (y < dim[1] - 1 ? y + 1 : y) * yinc;
      for (int x = 0; x < xhigh; ++x) dy[x] = before[x] - after[x];
      const T* below = data + zBefore * zinc + y * yinc;
      const T* above = data + zAfter * zinc + y * yinc;
      for (int x = 0; x < xhigh; ++x) dz[x] = below[x] - above[x];
      unsigned short* dir = out + z * zinc + y * yinc;
      for (int x = 0; x < xhigh; ++x) {
        if (dx[x] == 0 && dy[x] == 0 && dz[x] == 0) {
          dir[x] = zeroCode;
          continue;
        }
        float n[3] = {static_cast<float>(dx[x]), static_cast<float>(dy[x]), static_cast<float>(dz[x])};
        n[0] /= aspect[0];
        n[1] /= aspect[1];
        n[2] /= aspect[2];
        const float t = std::sqrt(static_cast<double>(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]));
        if (t > 0.0) {
          n[0] /= t;
          n[1] /= t;
          n[2] /= t;
        } else {
          n[0] = n[1] = n[2] = 0.0;
        }
        dir[x] = static_cast<unsigned short>(encoder.GetEncodedDirection(n));
      }
    }
  }
}

template <class T>
void normalsOf(const T* data, const int dim[3], const double spacing[3], int runs, int threadCount,
               vtkDirectionEncoder& encoder, unsigned short* out) {
  const auto run = [=, &encoder](int id) {
    // VTK's split (in float, as it computes it).
    const int zStart = static_cast<int>((static_cast<float>(id) / static_cast<float>(runs)) * dim[2]);
    const int zLimit = static_cast<int>((static_cast<float>(id + 1) / static_cast<float>(runs)) * dim[2]);
    normalsOfRun(data, dim, spacing, zStart, zLimit, encoder, out);
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < threadCount; ++t)
    threads.emplace_back([=] {
      for (int id = t; id < runs; id += threadCount) run(id);
    });
  for (std::thread& t : threads) t.join();
}

}  // namespace

std::optional<ShadingNormalsInput> shadingNormalsInput(vtkImageData& image) {
  vtkDataArray* scalars = image.GetPointData() ? image.GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfComponents() != 1) return std::nullopt;
  const int type = scalars->GetDataType();
  if (type != VTK_UNSIGNED_CHAR && type != VTK_CHAR && type != VTK_UNSIGNED_SHORT && type != VTK_SHORT)
    return std::nullopt;
  ShadingNormalsInput input;
  input.voxels = scalars->GetVoidPointer(0);
  input.scalarType = type;
  image.GetDimensions(input.dims);
  image.GetSpacing(input.spacing);
  return input;
}

std::optional<ShadingNormalsInput> shadingNormalsInput(const io::Volume& volume) {
  if (volume.type != core::VoxelType::Int16 || !volume.data()) return std::nullopt;  // float: VTK's own
  ShadingNormalsInput input;
  input.voxels = volume.data();
  input.scalarType = VTK_SHORT;
  for (int a = 0; a < 3; ++a) {
    input.dims[a] = static_cast<int>(volume.grid.dims[size_t(a)]);
    input.spacing[a] = volume.grid.spacingMm[size_t(a)];
  }
  return input;
}

std::unique_ptr<unsigned short[]> computeShadingNormals(const ShadingNormalsInput& input, int runs,
                                                        vtkDirectionEncoder& encoder, int threads) {
  const int* dim = input.dims;
  const double* spacing = input.spacing;
  std::unique_ptr<unsigned short[]> out(new unsigned short[static_cast<size_t>(dim[0]) * dim[1] * dim[2]]);
  const void* data = input.voxels;
  runs = runs < 1 ? 1 : runs;
  threads = threads < 1 || threads > runs ? runs : threads;
  switch (input.scalarType) {
    case VTK_UNSIGNED_CHAR:
      normalsOf(static_cast<const unsigned char*>(data), dim, spacing, runs, threads, encoder, out.get());
      break;
    case VTK_CHAR:
      normalsOf(static_cast<const char*>(data), dim, spacing, runs, threads, encoder, out.get());
      break;
    case VTK_UNSIGNED_SHORT:
      normalsOf(static_cast<const unsigned short*>(data), dim, spacing, runs, threads, encoder, out.get());
      break;
    default:
      normalsOf(static_cast<const short*>(data), dim, spacing, runs, threads, encoder, out.get());
      break;
  }
  return out;
}

ShadingNormalsJob::ShadingNormalsJob(const ShadingNormalsInput& input, int runs, int threads,
                                     std::shared_ptr<const void> keepAlive)
    : keepAlive_(std::move(keepAlive)), input_(input), runs_(runs) {
  table_ = std::async(std::launch::async, [input, runs, threads] {
    // The mapper's encoder is of this class; its encoding is a fixed function of the direction.
    auto encoder = vtkSmartPointer<vtkSphericalDirectionEncoder>::New();
    return computeShadingNormals(input, runs, *encoder, threads);
  });
}

ShadingNormalsJob::~ShadingNormalsJob() {
  if (table_.valid()) table_.wait();
}

bool ShadingNormalsJob::isFor(const ShadingNormalsInput& input, int runs) const {
  return table_.valid() && runs == runs_ && input.voxels == input_.voxels && input.scalarType == input_.scalarType &&
         std::equal(input.dims, input.dims + 3, input_.dims) && std::equal(input.spacing, input.spacing + 3, input_.spacing);
}

std::unique_ptr<unsigned short[]> ShadingNormalsJob::take() { return table_.valid() ? table_.get() : nullptr; }

int defaultShadingRuns() { return vtkMultiThreader::GetGlobalDefaultNumberOfThreads(); }

}  // namespace render
