// What the DVR costs on the graphics side (issue 13): the largest 3D texture the OpenGL in use
// takes (llvmpipe under Xvfb in CI), and the texture VTK actually made for a volume, read back
// from OpenGL itself (internal format and bits per texel), not inferred from VTK's settings.
#include <gtest/gtest.h>

#include <memory>

#include <vtk_glew.h>
#include <vtkOpenGLRenderWindow.h>

#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include "render/dvr_config.h"
#include "render/texture_partitions.h"
#include "render/vtk_volume.h"

namespace {

struct Texture3d {
  int width = 0, height = 0, depth = 0, internalFormat = 0, redBits = 0;
};

// Every 3D texture of the current context, found by trying the names OpenGL hands out.
std::vector<Texture3d> textures3d() {
  std::vector<Texture3d> found;
  for (GLuint name = 1; name < 512; ++name) {
    if (!glIsTexture(name)) continue;
    while (glGetError() != GL_NO_ERROR) {
    }
    glBindTexture(GL_TEXTURE_3D, name);
    if (glGetError() != GL_NO_ERROR) continue;  // a texture of another target
    Texture3d t;
    glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_WIDTH, &t.width);
    glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_HEIGHT, &t.height);
    glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_DEPTH, &t.depth);
    glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_INTERNAL_FORMAT, &t.internalFormat);
    glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_RED_SIZE, &t.redBits);
    glBindTexture(GL_TEXTURE_3D, 0);
    found.push_back(t);
  }
  return found;
}

std::shared_ptr<io::Volume> rampVolume(io::VoxelType type, std::array<int64_t, 3> dims = {48, 40, 36}) {
  auto v = std::make_shared<io::Volume>();
  v->grid.dims = dims;
  v->type = type;
  const size_t n = size_t(v->voxelCount());
  if (type == io::VoxelType::Int16) {
    v->int16Voxels.resize(n);
    for (size_t i = 0; i < n; ++i) v->int16Voxels[i] = int16_t(i % 2000 - 1000);
  } else {
    v->floatVoxels.resize(n);
    for (size_t i = 0; i < n; ++i) v->floatVoxels[i] = float(i % 2000) * 0.5f - 1000;
  }
  return v;
}

picking::Scene sceneFor(const io::Volume& v) {
  picking::Scene s;
  s.volume = v.view();
  s.tf.scalarOpacity.points = {{-1000, 0}, {1000, 0.5}};
  s.tf.color = {{-1000, 1, 1, 1}, {1000, 1, 1, 1}};
  return s;
}

struct Drawn {
  std::vector<Texture3d> textures;  // every 3D texture of the context after one frame
  int max3dSize = 0;                // GL_MAX_3D_TEXTURE_SIZE, asked of OpenGL directly
  int limitTold = 0;                // what the pipeline was given as the limit
  int brightPixels = 0;             // pixels the volume lit (the background is black)
};

// One frame of the workstation's DVR pipeline; the texture limit it is told is the one
// render::max3dTextureSize reads from the context, unless `claimedLimit` overrides it.
Drawn drawVolume(const std::shared_ptr<io::Volume>& volume, int claimedLimit = 0) {
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  window->SetOffScreenRendering(1);
  window->SetSize(64, 64);
  window->AddRenderer(renderer);
  window->Render();  // a context, so that the limit can be read
  const int limit = claimedLimit > 0 ? claimedLimit : render::max3dTextureSize(window);
  const render::DvrPipeline dvr = render::makeDvr(render::wrapVolume(volume), sceneFor(*volume), limit);
  renderer->AddVolume(dvr.volume);
  renderer->ResetCamera();
  window->Render();
  Drawn d;
  d.limitTold = limit;
  auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
  window->GetPixelData(0, 0, 63, 63, 1, rgb);
  for (vtkIdType i = 0; i < rgb->GetNumberOfValues(); i += 3) d.brightPixels += rgb->GetValue(i) > 10;
  vtkOpenGLRenderWindow::SafeDownCast(window)->MakeCurrent();
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &d.max3dSize);
  d.textures = textures3d();
  return d;
}

// The 3D texture holding the volume while the workstation's DVR pipeline draws it.
Texture3d volumeTextureAfterRender(io::VoxelType type, int& max3dSize) {
  const Drawn d = drawVolume(rampVolume(type));
  max3dSize = d.max3dSize;
  for (const Texture3d& t : d.textures)
    if (t.width == 48 && t.height == 40 && t.depth == 36) return t;
  return {};
}

TEST(TextureMemory, SixteenBitVoxelsAreSixteenBitTexelsAndFloatThirtyTwo) {
  int max3d = 0;
  const Texture3d int16 = volumeTextureAfterRender(io::VoxelType::Int16, max3d);
  const Texture3d float32 = volumeTextureAfterRender(io::VoxelType::Float32, max3d);
  RecordProperty("max_3d_texture_size", max3d);
  RecordProperty("int16_internal_format", int16.internalFormat);
  std::printf("GL_MAX_3D_TEXTURE_SIZE %d; int16 volume: internal format 0x%x, %d red bits; float: 0x%x, %d\n", max3d,
              unsigned(int16.internalFormat), int16.redBits, unsigned(float32.internalFormat), float32.redBits);
  ASSERT_GT(int16.width, 0) << "no 3D texture of the volume's size after rendering it";
  EXPECT_EQ(int16.redBits, 16);
  EXPECT_EQ(float32.redBits, 32) << "the control: a float volume takes 4 bytes a voxel";
  EXPECT_GE(max3d, 256);
}

// A volume longer than the limit along its slices: drawn at full resolution in blocks that each
// fit, each block in a texture of its own that stays after the frame (render/resident_blocks.h;
// VTK's own partitions refill one texture per block and frame), still 16 bits a texel. The
// control: told the limit is not there, VTK refuses the texture and draws nothing.
TEST(TextureMemory, VolumeBeyondTheLimitIsDrawnInBlocksThatFit) {
  int max3d = 0;
  volumeTextureAfterRender(io::VoxelType::Int16, max3d);
  const int64_t length = max3d + 52;  // 2100 under llvmpipe
  const auto volume = rampVolume(io::VoxelType::Int16, {24, 20, length});
  volume->grid.spacingMm = {1, 1, 24.0 / double(length)};  // a cube on screen, not a needle
  const Drawn blocks = drawVolume(volume);
  std::vector<Texture3d> volumeTextures;
  for (const Texture3d& t : blocks.textures)
    if (t.width == 24 && t.height == 20) volumeTextures.push_back(t);
  EXPECT_EQ(blocks.limitTold, blocks.max3dSize) << "render::max3dTextureSize reads the context's limit";
  ASSERT_FALSE(volumeTextures.empty()) << "no 3D texture of the volume's cross-section";
  const std::array<int, 3> parts = render::texturePartitions(volume->grid.dims, max3d);
  EXPECT_EQ(parts[2], 2);
  EXPECT_EQ(volumeTextures.size(), size_t(parts[2])) << "one resident texture per block";
  for (const Texture3d& t : volumeTextures) {
    std::printf("beyond the limit (%lld slices): block texture %dx%dx%d, %d red bits\n",
                static_cast<long long>(length), t.width, t.height, t.depth, t.redBits);
    EXPECT_LE(t.depth, max3d);
    EXPECT_GE(t.depth, (length + 1) / 2) << "a block holds half the slices at full resolution";
    EXPECT_EQ(t.redBits, 16);
  }
  EXPECT_GT(blocks.brightPixels, 100) << "the blocks drew nothing";

  const Drawn whole = drawVolume(volume, 1 << 20);
  EXPECT_EQ(whole.brightPixels, 0) << "the control: one texture beyond the limit must not draw";
}

}  // namespace
