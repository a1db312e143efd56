#include "render/texture_partitions.h"

#include <stdexcept>

#include <vtkOpenGLRenderWindow.h>
#include <vtkTextureObject.h>

namespace render {

std::array<int, 3> texturePartitions(const std::array<int64_t, 3>& dims, int max3dTextureSize) {
  if (max3dTextureSize < 3) throw std::invalid_argument("3D texture limit below 3 texels");
  std::array<int, 3> blocks{1, 1, 1};
  for (int a = 0; a < 3; ++a) {
    if (dims[a] < 1) throw std::invalid_argument("volume dimension below 1");
    if (dims[a] <= max3dTextureSize) continue;
    // VTK splits the n - 1 cells into b runs of at most ceil((n - 1) / b) cells; a block holds
    // one point more than its cells (the point it shares with the next block).
    int64_t b = 2;
    while ((dims[a] - 1 + b - 1) / b + 1 > max3dTextureSize) ++b;
    blocks[a] = static_cast<int>(b);
  }
  return blocks;
}

int max3dTextureSize(vtkRenderWindow* window) {
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (gl == nullptr) return kGuaranteed3dTextureSize;
  gl->MakeCurrent();
  if (!gl->IsCurrent()) return kGuaranteed3dTextureSize;  // no context yet (never rendered)
  const int size = vtkTextureObject::GetMaximumTextureSize3D(gl);
  return size > 0 ? size : kGuaranteed3dTextureSize;
}

}  // namespace render
