// What was derived from a shared, immutable mesh, kept while the mesh lives: the pick's BVH
// (picking/surface_bvh.cpp) and the 3D view's smooth polydata (render/surface_actor.cpp).
#pragma once
#include "core/weak_keyed_cache.h"
#include "picking/surface.h"

namespace picking {

template <class Value>
using MeshKeyedCache = core::WeakKeyedCache<TriangleMesh, Value>;

}  // namespace picking
