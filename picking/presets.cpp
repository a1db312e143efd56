// Built-in transfer functions shared by the CLI and the GUI (values in HU for CT).
#include <stdexcept>

#include "picking/transfer_function.h"

namespace picking {
namespace {

TransferFunction make(std::string name, std::vector<std::array<double, 2>> opacity,
                      std::vector<std::array<double, 4>> color, bool shade) {
  TransferFunction tf;
  tf.name = std::move(name);
  tf.scalarOpacity.points = std::move(opacity);
  tf.color = std::move(color);
  tf.shade = shade;
  return tf;
}

std::vector<TransferFunction> allPresets() {
  return {
      make("ct-bone", {{-1000, 0.0}, {150, 0.0}, {400, 0.6}, {3000, 0.9}},
           {{-1000, 0, 0, 0}, {150, 0.55, 0.25, 0.15}, {400, 0.9, 0.8, 0.6}, {3000, 1, 1, 1}}, true),
      make("ct-soft-tissue", {{-1000, 0.0}, {-100, 0.0}, {40, 0.15}, {150, 0.3}, {400, 0.8}, {3000, 0.9}},
           {{-1000, 0, 0, 0}, {-100, 0.6, 0.3, 0.2}, {40, 0.85, 0.45, 0.35}, {400, 1, 0.95, 0.85},
            {3000, 1, 1, 1}},
           true),
      // Contrast-filled vessels (about 200-400 HU) opaque, bone a little less so.
      make("ct-angio", {{-1000, 0.0}, {120, 0.0}, {200, 0.5}, {400, 0.8}, {1000, 0.5}, {3000, 0.5}},
           {{-1000, 0, 0, 0}, {120, 0.6, 0.1, 0.1}, {250, 0.9, 0.25, 0.2}, {1000, 1, 0.95, 0.9},
            {3000, 1, 1, 1}},
           true),
      // A little opacity everywhere (air included): the case where first hit lands on the box.
      make("ct-foggy", {{-1000, 0.002}, {100, 0.004}, {300, 0.5}, {3000, 0.8}},
           {{-1000, 0.3, 0.3, 0.4}, {100, 0.6, 0.5, 0.5}, {300, 0.95, 0.9, 0.8}, {3000, 1, 1, 1}}, false),
      make("ct-lung", {{-1000, 0.0}, {-900, 0.0}, {-600, 0.3}, {-400, 0.0}, {3000, 0.0}},
           {{-1000, 0, 0, 0}, {-900, 0.5, 0.6, 0.8}, {-600, 0.8, 0.85, 1}, {3000, 1, 1, 1}}, true),
      // MR intensities are not calibrated: a ramp over a typical 12-bit range.
      make("mr-default", {{0, 0.0}, {100, 0.0}, {600, 0.5}, {4095, 0.8}},
           {{0, 0, 0, 0}, {100, 0.4, 0.3, 0.3}, {600, 0.9, 0.85, 0.8}, {4095, 1, 1, 1}}, true),
  };
}

}  // namespace

std::vector<std::string> presetNames() {
  std::vector<std::string> names;
  for (const auto& tf : allPresets()) names.push_back(tf.name);
  return names;
}

TransferFunction preset(const std::string& name) {
  for (auto& tf : allPresets())
    if (tf.name == name) return tf;
  std::string known;
  for (const auto& n : presetNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown preset '" + name + "' (known: " + known + ")");
}

}  // namespace picking
