// The rays file of sightline-cli trace: {"rays": [{"origin": [x,y,z], "direction": [dx,dy,dz]},
// ...]} in stroke order, LPS mm.
#pragma once
#include <string>
#include <vector>

#include "picking/ray.h"

namespace cli {

// Throws std::runtime_error with one line naming the file and the problem: not a readable
// regular file, over 64 MiB, not JSON, no "rays" array or an empty one, a ray without an
// origin and a direction of three finite numbers each, a zero direction.
std::vector<picking::Ray> readRaysFile(const std::string& path);

}  // namespace cli
