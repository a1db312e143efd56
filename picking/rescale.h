// picking's name for the one voxel -> value map (core/rescale.h).
#pragma once
#include "core/rescale.h"

namespace picking {

using Rescale = core::Rescale;

}  // namespace picking
