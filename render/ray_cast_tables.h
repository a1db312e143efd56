// What VTK's CPU ray caster builds before its first frame, built ahead on threads of our own:
// the shading normals (render/shading_normals) and the space-leaping min-max volume
// (render/space_leap_min_max), bit-equal to VTK 9.1's. Built inside Render they would hold
// the GUI thread; here the work is cut into slabs of slices that the job's threads take in
// turn, and the caller of take() takes the slabs still left, so that a frame that must wait
// waits on all the cores, not one.
#pragma once
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "render/ray_cast_voxels.h"
#include "render/space_leap_min_max.h"

#include <vtkDirectionEncoder.h>
#include <vtkSmartPointer.h>

namespace render {

struct RayCastTables {
  std::unique_ptr<unsigned short[]> normals;  // null where not asked for
  std::optional<SpaceLeapTable> minMax;       // nullopt where not asked for
};

class RayCastTablesJob {
 public:
  // The tables asked for, of voxels that stay unchanged and alive until take (keepAlive: what
  // owns them, held while the job lives), for a mapper of `runs` threads (VTK's split of the
  // normals' slices); `threads`: threads of its own (0: all the work waits for take).
  RayCastTablesJob(const RayCastVoxels& input, bool normals, bool minMax, int runs, int threads,
                   std::shared_ptr<const void> keepAlive = nullptr);
  ~RayCastTablesJob();  // leaves what is left undone and joins its threads
  RayCastTablesJob(const RayCastTablesJob&) = delete;
  RayCastTablesJob& operator=(const RayCastTablesJob&) = delete;

  // Not yet taken, and for these voxels and split.
  bool isFor(const RayCastVoxels& input, int runs) const;
  bool hasNormals() const { return withNormals_; }  // asked for
  bool hasMinMax() const { return withMinMax_; }
  // The tables: takes what is left on the calling thread, then waits for the slabs under way;
  // once (nullopt afterwards).
  std::optional<RayCastTables> take();

 private:
  struct Slab {
    int begin, end;    // block layers of the min-max, or slices of the normals
    int runEnd;        // the normals' run it lies in ends before this slice; -1: a min-max slab
  };
  bool runNext();  // false: no slab left to start
  void work();

  std::shared_ptr<const void> keepAlive_;  // first: released after the threads have ended
  const RayCastVoxels input_;
  const int runs_;
  const bool withNormals_, withMinMax_;
  std::unique_ptr<unsigned short[]> normals_;
  std::optional<SpaceLeapMinMax> minMax_;  // its blocks' raw values, until take
  vtkSmartPointer<vtkDirectionEncoder> encoder_;  // VTK's spherical encoding, shared by the threads
  std::vector<Slab> slabs_;
  std::atomic<size_t> next_{0};
  std::atomic<bool> stop_{false}, taken_{false};
  std::mutex mutex_;
  std::condition_variable finished_;
  size_t done_ = 0;  // slabs finished, under mutex_
  std::vector<std::thread> threads_;  // last: start once the members above exist
};

// VTK's default thread count: the CPU ray caster's, which splits the normals' slices.
int defaultRayCastThreads();

}  // namespace render
