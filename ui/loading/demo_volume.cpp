#include "ui/loading/demo_volume.h"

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
  auto volume = std::const_pointer_cast<io::Volume>(
      volumeFromVoxels(phantom::demoStudy(), "CT", "Sightline demo: abdominal CT phantom"));
  // A study of its own, bound like any other: the demo's picks never reach a real patient.
  io::StudyIdentity& id = volume->identity;
  id.patientName = "DEMO^ABDOMEN";
  id.patientId = "SIGHTLINE-DEMO";
  id.patientSex = "O";
  id.studyDescription = "Sightline demo study (synthetic phantom)";
  id.studyUid = "2.25.316458071928744529174935162398402016";
  id.seriesNumber = "1";
  id.frameOfReferenceUid = "2.25.316458071928744529174935162398402017";
  id.institution = "Sightline";
  return volume;
}

}  // namespace ui
