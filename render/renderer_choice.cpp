#include "render/renderer_choice.h"

#include <algorithm>
#include <cctype>


namespace render {

std::optional<RendererChoice> parseRendererChoice(const std::string& text) {
  if (text == "auto") return RendererChoice::Auto;
  if (text == "gpu") return RendererChoice::Gpu;
  if (text == "cpu") return RendererChoice::Cpu;
  return std::nullopt;
}

const char* rendererChoiceName(RendererChoice choice) {
  switch (choice) {
    case RendererChoice::Gpu: return "gpu";
    case RendererChoice::Cpu: return "cpu";
    case RendererChoice::Auto: break;
  }
  return "auto";
}

std::string rendererName(picking::Renderer renderer) {
  return renderer == picking::Renderer::Cpu ? "CPU ray caster (vtkFixedPointVolumeRayCastMapper)"
                                            : "GPU ray caster (vtkGPUVolumeRayCastMapper)";
}

bool isSoftwareGl(const std::string& glRenderer) {
  std::string lower = glRenderer;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* name : {"llvmpipe", "softpipe", "swiftshader", "software rasterizer"})
    if (lower.find(name) != std::string::npos) return true;
  return false;
}

RendererDecision decideRenderer(RendererChoice choice, const std::string& glRenderer) {
  RendererDecision d;
  d.choice = choice;
  d.glRenderer = glRenderer;
  const std::string gl = glRenderer.empty() ? std::string("unknown (no OpenGL context)") : glRenderer;
  switch (choice) {
    case RendererChoice::Gpu:
      d.renderer = picking::Renderer::Gpu;
      d.reason = "asked for (--renderer gpu or the Rendering dock); OpenGL renderer: " + gl;
      break;
    case RendererChoice::Cpu:
      d.renderer = picking::Renderer::Cpu;
      d.reason = "asked for (--renderer cpu or the Rendering dock); OpenGL renderer: " + gl;
      break;
    case RendererChoice::Auto:
      if (isSoftwareGl(glRenderer)) {
        d.renderer = picking::Renderer::Cpu;
        d.reason = "Auto: OpenGL is software (" + gl + "), where VTK's CPU ray caster is much faster";
      } else {
        d.renderer = picking::Renderer::Gpu;
        d.reason = glRenderer.empty() ? "Auto: OpenGL renderer unknown, GPU assumed"
                                      : "Auto: OpenGL is hardware (" + gl + ")";
      }
      break;
  }
  return d;
}

}  // namespace render
