#include "reformat/curved_reformat.h"

#include <cmath>
#include <stdexcept>

#include "reformat/curve_frames.h"
#include "reformat/volume_sampler.h"

namespace reformat {

const char* cprModeName(CprMode mode) { return mode == CprMode::Straightened ? "straightened" : "stretched"; }

bool cprModeFromName(const std::string& name, CprMode& mode) {
  if (name == "straightened") mode = CprMode::Straightened;
  else if (name == "stretched") mode = CprMode::Stretched;
  else return false;
  return true;
}

Image curvedReformat(const picking::VolumeView& volume, const picking::Polyline& curve, const CprOptions& o) {
  if (!(o.widthMm > 0) || !std::isfinite(o.widthMm)) throw std::invalid_argument("the width must be positive");
  if (!(o.pixelMm > 0) || !std::isfinite(o.pixelMm)) throw std::invalid_argument("the pixel size must be positive");
  const VolumeSampler sample(volume);
  const std::vector<CurveFrame> frames = curveFrames(curve, o.pixelMm, o.rotationDeg);
  // An odd width puts the curve on the middle column exactly.
  const int half = static_cast<int>(std::floor(0.5 * o.widthMm / o.pixelMm));
  Image img;
  img.width = 2 * half + 1;
  img.height = static_cast<int>(frames.size());
  if (double(img.width) * img.height > 64.0 * 1024 * 1024) throw std::invalid_argument("the image would be too large");
  img.pixelXMm = img.pixelYMm = o.pixelMm;
  img.values.resize(static_cast<size_t>(img.width) * img.height);

  // Stretched: one direction for every row, the first frame's normal made perpendicular to
  // the chord from the curve's start to its end (rotated with it).
  picking::Vec3 fixed = frames.front().normal;
  if (o.mode == CprMode::Stretched) {
    const picking::Vec3 chord = core::normalized(frames.back().pointLps - frames.front().pointLps);
    const picking::Vec3 d = fixed - core::dot(fixed, chord) * chord;
    if (core::norm(d) > 1e-6) fixed = core::normalized(d);
  }
  for (int y = 0; y < img.height; ++y) {
    const CurveFrame& f = frames[y];
    const picking::Vec3 across = o.mode == CprMode::Straightened ? f.normal : fixed;
    for (int x = 0; x < img.width; ++x)
      img.values[static_cast<size_t>(y) * img.width + x] =
          static_cast<float>(sample(f.pointLps + ((x - half) * o.pixelMm) * across));
  }
  return img;
}

}  // namespace reformat
