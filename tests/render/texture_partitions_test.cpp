// The block counts for volumes beyond GL_MAX_3D_TEXTURE_SIZE, against VTK 9.1's own split
// (vtkVolumeTexture::SplitVolume: block i spans points floor(i * d) .. floor((i + 1) * d),
// d = (n - 1) / blocks): every block fits, and one block fewer would not.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "render/texture_partitions.h"

namespace {

// The largest block, in points, VTK makes when it splits n points into `blocks`.
int64_t largestVtkBlock(int64_t n, int blocks) {
  const double delta = double(n - 1) / blocks;
  int64_t largest = 0;
  for (int i = 0; i < blocks; ++i)
    largest = std::max(largest, int64_t(int(i * delta + delta)) - int64_t(int(i * delta)) + 1);
  return largest;
}

TEST(TexturePartitions, WithinTheLimitIsOneBlock) {
  EXPECT_EQ(render::texturePartitions({512, 512, 2000}, 2048), (std::array<int, 3>{1, 1, 1}));
  EXPECT_EQ(render::texturePartitions({2048, 1, 2048}, 2048), (std::array<int, 3>{1, 1, 1}));
}

TEST(TexturePartitions, EveryBlockFitsAndOneFewerWouldNot) {
  for (int limit : {256, 2048, 16384}) {
    for (int64_t n : {int64_t(limit) + 1, int64_t(limit) + 52, 2 * int64_t(limit) - 1, 2 * int64_t(limit),
                      2 * int64_t(limit) + 1, 5 * int64_t(limit) + 7}) {
      const std::array<int, 3> p = render::texturePartitions({n, 48, 48}, limit);
      EXPECT_EQ(p[1], 1);
      EXPECT_EQ(p[2], 1);
      EXPECT_LE(largestVtkBlock(n, p[0]), limit) << "n " << n << " limit " << limit;
      EXPECT_GT(largestVtkBlock(n, p[0] - 1), limit) << "n " << n << " limit " << limit << ": more blocks than needed";
    }
  }
}

TEST(TexturePartitions, EachAxisOnItsOwn) {
  // 512 x 512 x 2100 on llvmpipe's 2048: two blocks of slices; a huge limit: none.
  EXPECT_EQ(render::texturePartitions({512, 512, 2100}, 2048), (std::array<int, 3>{1, 1, 2}));
  EXPECT_EQ(render::texturePartitions({4100, 30, 2100}, 2048), (std::array<int, 3>{3, 1, 2}));
  EXPECT_EQ(render::texturePartitions({512, 512, 2100}, 16384), (std::array<int, 3>{1, 1, 1}));
}

TEST(TexturePartitions, RejectsNonsense) {
  EXPECT_THROW(render::texturePartitions({0, 4, 4}, 2048), std::invalid_argument);
  EXPECT_THROW(render::texturePartitions({4, 4, 4}, 2), std::invalid_argument);
}

}  // namespace
