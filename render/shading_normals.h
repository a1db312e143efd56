// The encoded gradient normals VTK's CPU ray caster shades with, computed as VTK 9.1 does.
//
// vtkFixedPointVolumeRayCastMapper builds, whenever shading is on, a 2-byte encoded normal
// and a 1-byte gradient magnitude per voxel (1.5x the voxels of a 16-bit volume). Only
// gradient opacity reads the magnitudes, and the CPU path refuses gradient opacity, so
// render/cpu_ray_caster hands the mapper these normals alone (1.0x). They are bit-equal to
// VTK's own (vtkFixedPointVolumeRayCastMapperComputeCS1CGradients for one-component integer
// data), including its split of the slices into one run per thread, where the last slice of
// each run takes its z difference one-sided: tests/render compare with VTK's tables.
#pragma once
#include <future>
#include <memory>
#include <optional>

#include "io/volume.h"

class vtkDirectionEncoder;
class vtkImageData;

namespace render {

// What the normals are computed from, read from the image on the caller's thread.
struct ShadingNormalsInput {
  const void* voxels = nullptr;
  int scalarType = 0;  // VTK_SHORT, ...
  int dims[3] = {0, 0, 0};
  double spacing[3] = {0, 0, 0};
};

// Null unless VTK computes `image`'s normals this way: one component of (unsigned) char or short.
std::optional<ShadingNormalsInput> shadingNormalsInput(vtkImageData& image);

// The same for a volume before it is wrapped (render::wrapVolume gives an image with this key).
std::optional<ShadingNormalsInput> shadingNormalsInput(const io::Volume& volume);

// One encoded direction per voxel, x fastest. `runs` is the mapper's thread count, which
// decides VTK's split of the slices; the work runs on `threads` threads (0: one per run),
// with the same result. `encoder` must be the mapper's (its encoding is a pure function,
// safe to call from several threads).
std::unique_ptr<unsigned short[]> computeShadingNormals(const ShadingNormalsInput& input, int runs,
                                                        vtkDirectionEncoder& encoder, int threads = 0);

// Those normals computed on a thread of their own, for one set of voxels (which must stay
// unchanged and alive until take) and one split into runs, with VTK's spherical encoding.
class ShadingNormalsJob {
 public:
  // threads as computeShadingNormals'; keepAlive: what owns the voxels, held while the job lives.
  ShadingNormalsJob(const ShadingNormalsInput& input, int runs, int threads = 0,
                    std::shared_ptr<const void> keepAlive = nullptr);
  ~ShadingNormalsJob();  // waits for the thread
  ShadingNormalsJob(const ShadingNormalsJob&) = delete;
  ShadingNormalsJob& operator=(const ShadingNormalsJob&) = delete;

  bool isFor(const ShadingNormalsInput& input, int runs) const;
  // The table, waiting for it; once (null afterwards).
  std::unique_ptr<unsigned short[]> take();

 private:
  std::shared_ptr<const void> keepAlive_;  // first: released after the thread has ended
  ShadingNormalsInput input_;
  int runs_;
  std::future<std::unique_ptr<unsigned short[]>> table_;
};

// VTK's default thread count, which the CPU ray caster splits the slices by.
int defaultShadingRuns();

}  // namespace render
