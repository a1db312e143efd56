// What was derived from a shared, immutable mesh, kept while the mesh lives: the pick's BVH
// (picking/surface_bvh.cpp) and the 3D view's smooth polydata (render/surface_actor.cpp).
// Entries of meshes that have gone are dropped as the cache is used, and an address reused by
// a new mesh never finds the old one's value (its weak pointer has expired). Thread-safe.
#pragma once
#include <iterator>
#include <list>
#include <memory>
#include <mutex>

#include "picking/surface.h"

namespace picking {

template <class Value>  // copyable, default-constructed (null) where nothing is kept
class MeshKeyedCache {
 public:
  Value find(const std::shared_ptr<const TriangleMesh>& mesh) {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = entries_.begin(); it != entries_.end();)
      it = it->mesh.expired() ? entries_.erase(it) : std::next(it);
    for (const Entry& e : entries_)
      if (e.mesh.lock() == mesh) return e.value;
    return Value();
  }
  void keep(const std::shared_ptr<const TriangleMesh>& mesh, Value value) {
    const std::lock_guard<std::mutex> lock(mutex_);
    entries_.push_back({mesh, std::move(value)});
  }

 private:
  struct Entry {
    std::weak_ptr<const TriangleMesh> mesh;
    Value value;
  };
  std::mutex mutex_;
  std::list<Entry> entries_;
};

}  // namespace picking
