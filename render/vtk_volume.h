// io::Volume as VTK data, without copying the voxels.
//
// VTK world coordinates are LPS millimetres everywhere in the GUI. The image itself sits in
// "model" coordinates, spacing-scaled voxel indices with origin (0,0,0):
//   model = spacing .* ijk,   LPS = M * model,   M = [direction | origin].
// DVR gives M to vtkVolume as its UserMatrix; MPR reslices map LPS plane axes through M^-1.
// A non-orthogonal direction (gantry tilt as shear) is a general affine M and works the same.
#pragma once
#include <memory>

#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkSmartPointer.h>

#include "io/volume.h"
#include "core/vec3.h"

namespace render {

class RayCastTablesJob;  // render/ray_cast_tables.h

struct VtkVolume {
  std::shared_ptr<const io::Volume> volume;
  vtkSmartPointer<vtkImageData> image;       // shares volume's voxels; keeps it alive
  vtkSmartPointer<vtkMatrix4x4> modelToLps;  // M
  vtkSmartPointer<vtkMatrix4x4> lpsToModel;  // M^-1
  // The CPU ray caster's tables, started when the voxels were read (null: none); the mapper
  // takes them (render/cpu_ray_caster). Last: destroyed, joining its threads, before the voxels.
  std::shared_ptr<RayCastTablesJob> rayCastTables;
};

// Wraps the voxels as the image's point scalars (vtkShortArray / vtkFloatArray over the same
// memory). VTK's buffer holds a reference to the volume until the last array sharing it
// (shallow copies included) is gone, so the image stays valid on its own.
// VTK must only read these voxels. Throws std::invalid_argument for an empty volume.
VtkVolume wrapVolume(std::shared_ptr<const io::Volume> volume);

// M = [direction | origin] for a grid (row-major direction, columns = i, j, k axes).
vtkSmartPointer<vtkMatrix4x4> modelToLpsMatrix(const core::Grid& grid);

// vtkImageReslice's ResliceAxes for a plane given in LPS: columns are the plane's x axis,
// y axis and normal (unit vectors in LPS) and its origin, all mapped into model
// coordinates by M^-1. With a non-orthogonal M the axes are no longer orthonormal in model
// space, which is what keeps the output pixels square in LPS.
vtkSmartPointer<vtkMatrix4x4> resliceAxesInModel(const VtkVolume& v, core::Vec3 originLps,
                                                 core::Vec3 xAxisLps, core::Vec3 yAxisLps,
                                                 core::Vec3 normalLps);

}  // namespace render
