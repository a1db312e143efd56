// The cost of accuracy for bench-pick: per sample distance (in voxels, i.e. multiples of
// the smallest voxel spacing) and per neighbourhood size, the median time of one WYSIWYP
// pick and how far the pick lies from a very fine reference (1/32 voxel, single ray).
#pragma once
#include <QJsonObject>

#include <string>
#include <vector>

#include "picking/scene.h"

namespace cli {

struct PickSweep {
  std::vector<double> sampleDistancesVoxels;  // --sample-distances 2,1,0.5,0.25,0.125
  std::vector<int> neighbourhoodSizes{1};     // --neighbourhood-sizes 1,3,5 (odd, k x k rays)
  bool requested() const { return !sampleDistancesVoxels.empty(); }
};

// Parses "2,1,0.5" (positive numbers) and "1,3,5" (odd whole numbers 1..9).
std::vector<double> parseDistanceList(const std::string& flag, const std::string& word);
std::vector<int> parseNeighbourhoodList(const std::string& flag, const std::string& word);

// Runs the sweep over `rays` reproducible oblique rays through the scene's volume.
QJsonObject runPickSweep(const picking::Scene& scene, const PickSweep& sweep, int rays);
void printPickSweep(const QJsonObject& sweep);

}  // namespace cli
