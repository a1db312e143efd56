#include "ui/demo_volume.h"

#include "phantom/anatomy.h"

namespace ui {

std::shared_ptr<const io::Volume> volumeFromVoxels(phantom::Voxels voxels, const std::string& modality,
                                                   const std::string& description) {
  auto volume = std::make_shared<io::Volume>();
  io::Geometry& g = volume->geometry;
  for (int a = 0; a < 3; ++a) {
    g.dims[a] = voxels.grid.dims[a];
    g.spacing[a] = voxels.grid.spacingMm[a];
    g.origin[a] = voxels.grid.originLps[a];
  }
  g.direction = voxels.grid.direction;
  if (voxels.type == phantom::SampleType::Int16) {
    volume->type = io::VoxelType::Int16;
    volume->int16Voxels.assign(voxels.int16Voxels.begin(), voxels.int16Voxels.end());
  } else {
    volume->type = io::VoxelType::Float32;
    volume->floatVoxels.assign(voxels.floatVoxels.begin(), voxels.floatVoxels.end());
  }
  volume->modality = modality;
  volume->description = description;
  volume->seriesUid = "demo";
  return volume;
}

std::shared_ptr<const io::Volume> demoVolume() {
  return volumeFromVoxels(phantom::demoStudy(), "CT", "Sightline demo: abdominal CT phantom");
}

}  // namespace ui
