// core::WeakKeyedCache: a value is found for its living key only, never for an object that
// reuses a gone key's address, and at most `capacity` entries are kept (least recently used out).
#include <gtest/gtest.h>

#include <memory>

#include "core/weak_keyed_cache.h"

namespace {

TEST(WeakKeyedCache, FindsTheValueOfItsKeyOnlyWhileTheKeyLives) {
  core::WeakKeyedCache<int, int> cache;
  auto a = std::make_shared<const int>(1);
  auto b = std::make_shared<const int>(1);  // equal value, another object
  cache.keep(a, 10);
  EXPECT_EQ(cache.find(a), 10);
  EXPECT_EQ(cache.find(b), 0);
  std::weak_ptr<const int> gone = a;
  a.reset();
  EXPECT_TRUE(gone.expired());
  auto c = std::make_shared<const int>(3);  // may take a's address
  EXPECT_EQ(cache.find(c), 0);
  cache.keep(b, 20);
  cache.clear();
  EXPECT_EQ(cache.find(b), 0);
}

TEST(WeakKeyedCache, KeepsAtMostItsCapacityDroppingTheLeastRecentlyUsed) {
  core::WeakKeyedCache<int, int> cache(2);
  auto a = std::make_shared<const int>(1), b = std::make_shared<const int>(2), c = std::make_shared<const int>(3);
  cache.keep(a, 1);
  cache.keep(b, 2);
  EXPECT_EQ(cache.find(a), 1);  // a used after b: b is the least recent
  cache.keep(c, 3);
  EXPECT_EQ(cache.find(a), 1);
  EXPECT_EQ(cache.find(b), 0);
  EXPECT_EQ(cache.find(c), 3);
}

}  // namespace
