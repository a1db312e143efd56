#include "cli/pick_scene.h"

#include "cli/volume_loading.h"
#include "ui/tf_file.h"

namespace cli {

std::optional<picking::TransferFunction> chosenTransferFunction(const std::string& presetName,
                                                                const std::string& tfFile) {
  if (!tfFile.empty()) return ui::readTransferFunctionFile(tfFile);
  if (!presetName.empty()) return picking::preset(presetName);
  return std::nullopt;
}

picking::Scene pickScene(const io::Volume& volume, std::optional<picking::TransferFunction> tf,
                         double sampleDistanceMm) {
  if (!tf) tf = picking::preset(volume.modality == "MR" ? "mr-default" : "ct-soft-tissue");
  picking::Scene scene;
  scene.volume = volume.view();
  scene.sampleDistanceMm = sampleDistanceMm > 0    ? sampleDistanceMm
                           : tf->sampleDistanceMm > 0 ? tf->sampleDistanceMm
                                                      : defaultSampleDistanceMm(volume);
  scene.gradientOpacity = !tf->gradientOpacity.points.empty();
  scene.tf = std::move(*tf);
  return scene;
}

}  // namespace cli
