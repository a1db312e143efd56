// The built-in demo series (the phantom's abdominal CT, in memory) and the conversion of any
// voxelized phantom into an io::Volume, which the GUI tests use for analytic scenes.
#pragma once
#include <memory>
#include <string>

#include "io/volume.h"
#include "phantom/voxelize.h"

namespace ui {

std::shared_ptr<const io::Volume> volumeFromVoxels(phantom::Voxels voxels, const std::string& modality,
                                                   const std::string& description);

// phantom::demoStudy() as a CT volume (256 x 256 x 160, HU).
std::shared_ptr<const io::Volume> demoVolume();

}  // namespace ui
