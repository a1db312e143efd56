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

#include "render/dvr_config.h"
#include "ui/volume_scene.h"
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

std::shared_ptr<io::Volume> rampVolume(io::VoxelType type) {
  auto v = std::make_shared<io::Volume>();
  v->grid.dims = {48, 40, 36};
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
  s.volume = ui::volumeView(v);
  s.tf.scalarOpacity.points = {{-1000, 0}, {1000, 0.5}};
  s.tf.color = {{-1000, 1, 1, 1}, {1000, 1, 1, 1}};
  return s;
}

// The 3D texture holding the volume while the workstation's DVR pipeline draws it.
Texture3d volumeTextureAfterRender(io::VoxelType type, int& max3dSize) {
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  window->SetOffScreenRendering(1);
  window->SetSize(64, 64);
  window->AddRenderer(renderer);
  const auto volume = rampVolume(type);
  const render::DvrPipeline dvr = render::makeDvr(render::wrapVolume(volume), sceneFor(*volume));
  renderer->AddVolume(dvr.volume);
  renderer->ResetCamera();
  window->Render();
  vtkOpenGLRenderWindow::SafeDownCast(window)->MakeCurrent();
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3dSize);
  for (const Texture3d& t : textures3d())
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

}  // namespace
