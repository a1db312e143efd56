// The open series: the loaded volume, its zero-copy VTK image, and the one picking::Scene that
// both the DVR (through render/dvr_config) and the picker read. Change the scene only through
// the main window, which re-applies it to the renderer, so the two never drift apart.
#pragma once
#include <QString>
#include <array>
#include <memory>
#include <string>

#include "io/volume.h"
#include "picking/scene.h"
#include "render/vtk_volume.h"
#include "ui/rendering/tf_editor.h"

namespace ui {

struct OpenSeries {
  render::VtkVolume data;
  picking::Scene scene;
  QString label;  // the folder it came from, or "Demo study"
  Histogram histogram;
  double minSpacingMm = 1;
};

// Throws std::invalid_argument for an empty volume.
std::shared_ptr<OpenSeries> makeOpenSeries(std::shared_ptr<const io::Volume> volume, const QString& label);

// The preset that shows a volume of this modality best: soft tissue for CT, else MR default.
std::string defaultPresetName(const io::Volume& volume);

// Sets the transfer function (keeping the scene's sampling) from a named preset.
void applyPreset(picking::Scene& scene, const std::string& presetName);

}  // namespace ui
