// Which of VTK's ray casters draws the 3D view: the renderer fits the machine.
//
// Where OpenGL is software (Mesa llvmpipe / softpipe, SwiftShader, a "Software Rasterizer"),
// the GPU ray caster's shader runs on the CPU at a fraction of the speed of VTK's own
// multi-threaded CPU ray caster (vtkFixedPointVolumeRayCastMapper, ~17x on 512^3 on the 2-core
// VMs here), so Auto takes the CPU one there and the GPU one on hardware OpenGL. The picker
// simulates whichever draws (picking::Scene::renderer). No Qt, no OpenGL: the caller reads GL_RENDERER (ui/rendering/rendering_panel.cpp).
#pragma once
#include <optional>
#include <string>

#include "picking/scene.h"

namespace render {

enum class RendererChoice { Auto, Gpu, Cpu };

struct RendererDecision {
  picking::Renderer renderer = picking::Renderer::Gpu;
  RendererChoice choice = RendererChoice::Auto;
  std::string glRenderer;  // GL_RENDERER, empty when unknown
  std::string reason;      // one sentence: why this renderer
};

// "auto", "gpu", "cpu" (case-sensitive, as the command lines take them); nullopt otherwise.
std::optional<RendererChoice> parseRendererChoice(const std::string& text);
const char* rendererChoiceName(RendererChoice choice);  // "auto", "gpu", "cpu"
// "GPU ray caster (vtkGPUVolumeRayCastMapper)" or "CPU ray caster (vtkFixedPointVolumeRayCastMapper)".
std::string rendererName(picking::Renderer renderer);

// True for the software rasterisers named above (case-insensitive substring match).
bool isSoftwareGl(const std::string& glRenderer);

// Auto: CPU where the GL renderer is software, GPU where it is hardware, GPU when unknown
// (no context: the default of the CLI, which has none; docs/picking.md). Gpu / Cpu: as asked.
RendererDecision decideRenderer(RendererChoice choice, const std::string& glRenderer);

}  // namespace render
