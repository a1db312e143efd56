// What was derived from a shared, immutable object, kept while the object lives: the pick's
// BVH of a mesh (picking/surface_bvh.cpp), the 3D view's smooth polydata of a mesh
// (render/surface_actor.cpp), the quantities and surface of a segment's mask
// (ui/segment/segment_tool.cpp, found again at undo and redo). Entries of objects that have
// gone are dropped as the cache is used, and an address reused by a new object never finds
// the old one's value (its weak pointer has expired). capacity: at most that many entries,
// the least recently kept or found dropped first (a value may be large). Thread-safe.
#pragma once
#include <cstddef>
#include <iterator>
#include <limits>
#include <list>
#include <memory>
#include <mutex>

namespace core {

template <class Key, class Value>  // Value: copyable, default-constructed (null) where nothing is kept
class WeakKeyedCache {
 public:
  explicit WeakKeyedCache(size_t capacity = std::numeric_limits<size_t>::max()) : capacity_(capacity) {}

  Value find(const std::shared_ptr<const Key>& key) {
    const std::lock_guard<std::mutex> lock(mutex_);
    dropExpired();
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
      if (it->key.lock() == key) {
        entries_.splice(entries_.end(), entries_, it);  // the most recently used last
        return entries_.back().value;
      }
    return Value();
  }
  void keep(const std::shared_ptr<const Key>& key, Value value) {
    const std::lock_guard<std::mutex> lock(mutex_);
    dropExpired();
    entries_.push_back({key, std::move(value)});
    while (entries_.size() > capacity_) entries_.pop_front();
  }
  void clear() {
    const std::lock_guard<std::mutex> lock(mutex_);
    entries_.clear();
  }

 private:
  void dropExpired() {
    for (auto it = entries_.begin(); it != entries_.end();) it = it->key.expired() ? entries_.erase(it) : std::next(it);
  }
  struct Entry {
    std::weak_ptr<const Key> key;
    Value value;
  };
  const size_t capacity_;
  std::mutex mutex_;
  std::list<Entry> entries_;
};

}  // namespace core
