// VTK's CPU ray caster with its per-volume tables built ahead, off the GUI thread, and without
// the gradient-magnitude table it never reads here.
//
// Before its first frame of a volume vtkFixedPointVolumeRayCastMapper (9.1) builds, inside
// Render on the thread that owns the OpenGL context: the space-leaping min-max volume, and
// with shading on an encoded normal (2 bytes) and a gradient magnitude (1 byte) per voxel:
// 900 MiB beside a 600 MiB 512x512x1200 CT. The magnitudes serve gradient opacity only,
// which the CPU path refuses (picking::refusedEffects), so this mapper gives VTK the normals
// it shades with and its min-max volume, bit-equal to its own (render/ray_cast_tables), and
// one zero slice standing for every slice of magnitudes: the tables cost 1.0x the voxels
// instead of 1.5x. VTK then sees its tables up to date and builds none; it only sets the
// min-max volume's flags for the transfer function. With gradient opacity asked for, or
// data VTK's one-component integer path does not cover, it builds its own as before.
//
// The tables can be built ahead (prepareTables, or a job started when the volume was loaded:
// adoptTables), while the window still sets up; the first Render then takes the work left.
#pragma once
#include <vtkFixedPointVolumeRayCastMapper.h>

#include <memory>
#include <vector>

#include "render/ray_cast_tables.h"

namespace render {

class CpuRayCaster : public vtkFixedPointVolumeRayCastMapper {
 public:
  static CpuRayCaster* New();
  vtkTypeMacro(CpuRayCaster, vtkFixedPointVolumeRayCastMapper)

  // Starts building the current input's tables (the normals too where `shaded`) on worker
  // threads, once per input and modification. The voxels must not change until the next Render.
  void prepareTables(bool shaded);
  // Takes a job started elsewhere for these voxels (ignored when it is for others, or taken).
  void adoptTables(const std::shared_ptr<RayCastTablesJob>& job);
  // Installs the tables this frame needs (taking the work left of a prepared job, or
  // building them now on all threads) unless gradient opacity is on, then renders as VTK does.
  void Render(vtkRenderer* renderer, vtkVolume* volume) override;
  // Whether the tables in use are ours (tests; false before the first frame that needs them).
  bool drawsWithOwnNormals() const { return normalsFor_ != nullptr && GradientNormal != nullptr; }
  bool drawsWithOwnMinMax() const;

 protected:
  CpuRayCaster();
  ~CpuRayCaster() override = default;

 private:
  bool normalsCurrent(vtkImageData* input) const;  // our normals, made from it as it is
  bool minMaxCurrent(vtkImageData* input) const;   // VTK's test in UpdateMinMaxVolume
  bool ownTablesServe(vtkVolume* volume);
  // Starts a job for what the jobs under way for the input as it is do not build.
  void startJobs(vtkImageData* input, bool normals, bool minMax, int threads);
  void installTables(vtkImageData* input, bool normals, bool minMax);
  void installNormals(std::unique_ptr<unsigned short[]> normals);
  void installMinMax(SpaceLeapTable table);
  void freeGradientTables();

  std::vector<std::shared_ptr<RayCastTablesJob>> jobs_;
  vtkImageData* jobsFor_ = nullptr;  // the input jobs_ build for, at jobsTime_
  vtkMTimeType jobsTime_ = 0;
  vtkImageData* normalsFor_ = nullptr;  // the input the installed normals were made from
  vtkMTimeType normalsTime_ = 0;
  vtkMTimeType minMaxBuilt_ = 0;  // the space-leaping filter's build time when ours went in
};

}  // namespace render
