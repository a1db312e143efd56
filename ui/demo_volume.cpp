#include "ui/demo_volume.h"

#include "phantom/anatomy.h"

namespace ui {

std::shared_ptr<const io::Volume> volumeFromVoxels(phantom::Voxels voxels, const std::string& modality,
                                                   const std::string& description) {
  auto volume = std::make_shared<io::Volume>();
  volume->grid = voxels.grid;
  volume->type = voxels.type;
  if (voxels.type == core::VoxelType::Int16) {
    volume->int16Voxels.assign(voxels.int16Voxels.begin(), voxels.int16Voxels.end());
  } else {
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
