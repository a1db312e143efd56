// Scissors (picking/scissors.h) in VTK's GPU ray caster: a per-sample point-in-polygon test
// in the fragment shader (VTK's binary-mask slot, which the pipeline does not otherwise use),
// the same test the picker applies to each of its samples, so a sample is skipped by both or
// by neither. Polygons go in as uniforms (at most kMaxScissorsCuts cuts with
// kMaxScissorsVertices vertices in all); changing them never recompiles the shader.
#pragma once
#include <vector>

#include "picking/scissors.h"

class vtkShaderProperty;
class vtkVolume;

namespace render {

constexpr int kMaxScissorsCuts = 8;
constexpr int kMaxScissorsVertices = 512;

// Whether the renderer can take these cuts (count and vertex limits above).
bool scissorsFit(const std::vector<picking::ScissorsCut>& cuts);

// The shader replacements (declarations and the per-sample test); added by
// fixVtkPlaneConversion (dvr_config.h) alongside its own while any cut is on.
void addScissorsReplacements(vtkShaderProperty* shaders);

// The cuts as the uniforms the replacements read (cuts beyond the limits are dropped).
void setScissorsUniforms(vtkVolume* volume, const std::vector<picking::ScissorsCut>& cuts);

}  // namespace render
