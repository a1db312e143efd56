#include "ui/study.h"

#include <algorithm>

#include "picking/transfer_function.h"
#include "ui/volume_scene.h"

namespace ui {

double sampleDistanceFactor(Quality quality) {
  switch (quality) {
    case Quality::Fast: return 2.0;
    case Quality::Normal: return 1.0;
    case Quality::High: return 0.5;
  }
  return 1.0;
}

std::string defaultPresetName(const io::Volume& volume) {
  return volume.modality == "MR" ? "mr-default" : "ct-soft-tissue";
}

void applyPreset(picking::Scene& scene, const std::string& presetName) {
  scene.tf = picking::preset(presetName);
}

std::shared_ptr<Study> makeStudy(std::shared_ptr<const io::Volume> volume, const QString& label) {
  auto study = std::make_shared<Study>();
  study->data = render::wrapVolume(volume);
  study->label = label;
  study->histogram = computeHistogram(*volume);
  const auto& s = volume->grid.spacingMm;
  study->minSpacingMm = std::max(1e-3, std::min({s[0], s[1], s[2]}));
  study->scene.volume = volumeView(*volume);
  applyPreset(study->scene, defaultPresetName(*volume));
  study->scene.sampleDistanceMm = study->minSpacingMm * sampleDistanceFactor(Quality::Normal);
  return study;
}

}  // namespace ui
