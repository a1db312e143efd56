// Volumes larger than the GPU's 3D texture limit (GL_MAX_3D_TEXTURE_SIZE): how many blocks
// VTK's ray caster splits the volume into along each axis so that every block's texture fits,
// at full resolution (vtkOpenGLGPUVolumeRayCastMapper::SetPartitions; docs/render.md).
#pragma once
#include <array>
#include <cstdint>

class vtkRenderWindow;

namespace render {

// OpenGL 4.x guarantees 3D textures of 2048 texels a side; llvmpipe reports exactly that.
constexpr int kGuaranteed3dTextureSize = 2048;

// The smallest block count per axis whose blocks (VTK's split: ceil((n - 1) / blocks) cells,
// each block sharing its last voxel with the next, for seamless interpolation) fit within
// `max3dTextureSize`; {1, 1, 1} when the whole volume fits. Throws std::invalid_argument for a
// limit below 3 or a non-positive dimension.
std::array<int, 3> texturePartitions(const std::array<int64_t, 3>& dims, int max3dTextureSize);

// GL_MAX_3D_TEXTURE_SIZE of the window's OpenGL context, or kGuaranteed3dTextureSize while
// the window has no context yet.
int max3dTextureSize(vtkRenderWindow* window);

}  // namespace render
