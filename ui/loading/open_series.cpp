#include "ui/loading/open_series.h"

#include <algorithm>

#include "picking/transfer_function.h"
#include "render/sample_quality.h"

namespace ui {

std::string defaultPresetName(const io::Volume& volume) {
  return volume.modality == "MR" ? "mr-default" : "ct-soft-tissue";
}

void applyPreset(picking::Scene& scene, const std::string& presetName) {
  scene.tf = picking::preset(presetName);
}

std::shared_ptr<OpenSeries> makeOpenSeries(std::shared_ptr<const io::Volume> volume, const QString& label) {
  auto series = std::make_shared<OpenSeries>();
  series->data = render::wrapVolume(volume);
  series->label = label;
  series->histogram = computeHistogram(*volume);
  const auto& s = volume->grid.spacingMm;
  series->minSpacingMm = std::max(1e-3, std::min({s[0], s[1], s[2]}));
  series->scene.volume = volume->view();
  applyPreset(series->scene, defaultPresetName(*volume));
  series->scene.sampleDistanceMm = render::sampleDistanceMm(render::Quality::Normal, series->minSpacingMm);
  return series;
}

}  // namespace ui
