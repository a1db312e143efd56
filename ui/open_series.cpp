#include "ui/open_series.h"

#include <algorithm>
#include <limits>

#include "picking/transfer_function.h"
#include "render/sample_quality.h"
#include "ui/volume_scene.h"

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
  const auto& s = volume->geometry.spacing;
  series->minSpacingMm = std::max(1e-3, std::min({s[0], s[1], s[2]}));
  series->scene.volume = volumeView(*volume);
  applyPreset(series->scene, defaultPresetName(*volume));
  series->scene.sampleDistanceMm = render::sampleDistanceMm(render::Quality::Normal, series->minSpacingMm);
  return series;
}

namespace {
picking::Vec3 cornerLps(const io::Geometry& g, int corner) {
  picking::Vec3 p{g.origin[0], g.origin[1], g.origin[2]};
  for (int axis = 0; axis < 3; ++axis) {
    const double t = (corner >> axis & 1) ? (g.dims[axis] - 1) * g.spacing[axis] : 0.0;
    for (int r = 0; r < 3; ++r) p[r] += g.direction[3 * r + axis] * t;
  }
  return p;
}
}  // namespace

picking::Vec3 centreLps(const io::Geometry& g) { return 0.5 * (cornerLps(g, 0) + cornerLps(g, 7)); }

std::array<double, 6> boundsLps(const io::Geometry& g) {
  std::array<double, 6> b{};
  for (int a = 0; a < 3; ++a) {
    b[2 * a] = std::numeric_limits<double>::max();
    b[2 * a + 1] = std::numeric_limits<double>::lowest();
  }
  for (int c = 0; c < 8; ++c) {
    const picking::Vec3 p = cornerLps(g, c);
    for (int a = 0; a < 3; ++a) {
      b[2 * a] = std::min(b[2 * a], p[a]);
      b[2 * a + 1] = std::max(b[2 * a + 1], p[a]);
    }
  }
  return b;
}

}  // namespace ui
