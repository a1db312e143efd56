// Rendering quality: the DVR's (and the picker's) sample distance along each ray as a
// multiple of the volume's smallest voxel spacing.
#pragma once
#include <array>
#include <optional>

namespace render {

enum class Quality { Fast, Normal, High };
constexpr std::array<Quality, 3> kQualities{Quality::Fast, Quality::Normal, Quality::High};

double sampleDistanceFactor(Quality quality);  // 2, 1, 0.5
double sampleDistanceMm(Quality quality, double minSpacingMm);

// The quality whose sample distance this is, or none (a transfer function's own distance).
// Compared within a relative 1e-9, not by ==: the same distance read back from a file or
// computed in another order may differ in its last bits.
std::optional<Quality> qualityOf(double sampleDistanceMm, double minSpacingMm);

}  // namespace render
