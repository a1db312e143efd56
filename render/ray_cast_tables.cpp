#include "render/ray_cast_tables.h"

#include <vtkMultiThreader.h>
#include <vtkSphericalDirectionEncoder.h>

#include <algorithm>

#include "render/shading_normals.h"

namespace render {
namespace {

// Slabs of about two million voxels: a few ms each, small enough to share the end evenly.
int slicesPerSlab(const RayCastVoxels& input) {
  const long long slice = static_cast<long long>(input.dims[0]) * input.dims[1];
  return static_cast<int>(std::max<long long>(1, (2LL << 20) / std::max<long long>(1, slice)));
}

}  // namespace

RayCastTablesJob::RayCastTablesJob(const RayCastVoxels& input, bool normals, bool minMax, int runs, int threads,
                                   std::shared_ptr<const void> keepAlive)
    : keepAlive_(std::move(keepAlive)),
      input_(input),
      runs_(std::max(1, runs)),
      withNormals_(normals),
      withMinMax_(minMax) {
  const int perSlab = slicesPerSlab(input);
  if (minMax) {
    // The min-max first: every frame needs it, shaded or not. Its layers are 4 slices each.
    minMax_.emplace(input);
    const int layers = std::max(1, perSlab / 4);
    for (int b = 0; b < minMax_->slabs(); b += layers) slabs_.push_back({b, std::min(b + layers, minMax_->slabs()), -1});
  }
  if (normals) {
    normals_.reset(new unsigned short[static_cast<size_t>(input.dims[0]) * input.dims[1] * input.dims[2]]);
    // The mapper's encoder is of this class; its encoding is a fixed function of the direction.
    encoder_ = vtkSmartPointer<vtkSphericalDirectionEncoder>::New();
    for (int run = 0; run < runs_; ++run) {
      const int end = shadingRunStart(run + 1, runs_, input.dims[2]);
      for (int z = shadingRunStart(run, runs_, input.dims[2]); z < end; z += perSlab)
        slabs_.push_back({z, std::min(z + perSlab, end), end});
    }
  }
  for (int t = 0; t < threads; ++t) threads_.emplace_back([this] { work(); });
}

RayCastTablesJob::~RayCastTablesJob() {
  stop_ = true;
  for (std::thread& t : threads_) t.join();
}

bool RayCastTablesJob::isFor(const RayCastVoxels& input, int runs) const {
  return !taken_ && runs == runs_ && input == input_;
}

bool RayCastTablesJob::runNext() {
  if (stop_) return false;
  const size_t i = next_++;
  if (i >= slabs_.size()) return false;
  const Slab& s = slabs_[i];
  if (s.runEnd < 0) minMax_->computeSlabs(s.begin, s.end);
  else shadingNormalsOfSlices(input_, s.begin, s.end, s.runEnd, *encoder_, normals_.get());
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
  }
  finished_.notify_all();
  return true;
}

void RayCastTablesJob::work() {
  while (runNext()) {
  }
}

std::optional<RayCastTables> RayCastTablesJob::take() {
  if (taken_.exchange(true)) return std::nullopt;
  work();
  std::unique_lock<std::mutex> lock(mutex_);
  finished_.wait(lock, [this] { return done_ == slabs_.size(); });
  RayCastTables tables;
  tables.normals = std::move(normals_);
  if (minMax_) tables.minMax = minMax_->take();
  minMax_.reset();
  return tables;
}

int defaultRayCastThreads() { return vtkMultiThreader::GetGlobalDefaultNumberOfThreads(); }

}  // namespace render
