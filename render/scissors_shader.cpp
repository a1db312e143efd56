#include "render/scissors_shader.h"

#include <vtkShaderProperty.h>
#include <vtkUniforms.h>
#include <vtkVolume.h>

#include <algorithm>
#include <array>
#include <string>

namespace render {
namespace {

// Declarations: the polygon test in texture coordinates g_dataPos, mapped to LPS with the
// voxel-centred texture matrix the samples are placed with (see dvr_config.cpp).
const std::string kDeclarations = R"glsl(
bool sc_ready = false;
mat4 sc_texToWorld;
bool sc_insidePolygon(int c, vec2 p) {
  bool inside = false;
  int first = int(sc_first[c]);
  int n = int(sc_count[c]);
  vec2 b = sc_polygon[first + n - 1];
  for (int i = 0; i < n; ++i) {
    vec2 a = sc_polygon[first + i];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
    b = a;
  }
  return inside;
}
bool sc_cutAway(vec3 texPos) {
  if (!sc_ready) {
    sc_texToWorld = in_volumeMatrix[0] * inverse(ip_inverseTextureDataAdjusted);
    sc_ready = true;
  }
  vec4 p4 = sc_texToWorld * vec4(texPos, 1.0);
  vec3 p = p4.xyz / p4.w;
  for (int c = 0; c < sc_cuts; ++c) {
    vec3 w = cross(sc_u[c], sc_v[c]);
    vec3 q = p;
    bool projected = true;
    if (sc_eye[c].w > 0.5) {
      vec3 d = p - sc_eye[c].xyz;
      float along = dot(d, w);
      if (along > 0.0) q = sc_eye[c].xyz + (dot(sc_origin[c] - sc_eye[c].xyz, w) / along) * d;
      else projected = false;
    }
    vec3 r = q - sc_origin[c];
    bool inside = projected && sc_insidePolygon(c, vec2(dot(r, sc_u[c]), dot(r, sc_v[c])));
    if (inside == (sc_cutInside[c] > 0.5)) return true;
  }
  return false;
}
)glsl";

const std::string kImplementation = R"glsl(
    if (!g_skip && sc_cutAway(g_dataPos)) g_skip = true;
)glsl";

}  // namespace

bool scissorsFit(const std::vector<picking::ScissorsCut>& cuts) {
  if (static_cast<int>(cuts.size()) > kMaxScissorsCuts) return false;
  std::size_t vertices = 0;
  for (const auto& c : cuts) vertices += c.polygonMm.size();
  return vertices <= static_cast<std::size_t>(kMaxScissorsVertices);
}

void addScissorsReplacements(vtkShaderProperty* shaders) {
  shaders->AddFragmentShaderReplacement("//VTK::BinaryMask::Dec", true, kDeclarations, false);
  shaders->AddFragmentShaderReplacement("//VTK::BinaryMask::Impl", true, kImplementation, false);
}

void setScissorsUniforms(vtkVolume* volume, const std::vector<picking::ScissorsCut>& cuts) {
  vtkUniforms* u = volume->GetShaderProperty()->GetFragmentCustomUniforms();
  // Fixed-size arrays: the declarations (and so the compiled shader) never change.
  std::array<float[3], kMaxScissorsCuts> origin{}, ua{}, va{};
  std::array<float[4], kMaxScissorsCuts> eye{};
  std::array<float, kMaxScissorsCuts> first{}, count{}, inside{};
  std::array<float[2], kMaxScissorsVertices> polygon{};
  int used = 0, vertex = 0;
  for (const picking::ScissorsCut& c : cuts) {
    const int n = static_cast<int>(c.polygonMm.size());
    if (used == kMaxScissorsCuts || vertex + n > kMaxScissorsVertices || n < 3) continue;
    const auto put = [](float* out, const core::Vec3& v) {
      out[0] = static_cast<float>(v.x), out[1] = static_cast<float>(v.y), out[2] = static_cast<float>(v.z);
    };
    put(origin[used], c.originLps);
    put(ua[used], c.uAxis);
    put(va[used], c.vAxis);
    if (c.eyeLps) put(eye[used], *c.eyeLps);
    eye[used][3] = c.eyeLps ? 1.0f : 0.0f;
    first[used] = static_cast<float>(vertex);
    count[used] = static_cast<float>(n);
    inside[used] = c.cutInside ? 1.0f : 0.0f;
    for (const auto& p : c.polygonMm) {
      polygon[vertex][0] = static_cast<float>(p[0]);
      polygon[vertex][1] = static_cast<float>(p[1]);
      ++vertex;
    }
    ++used;
  }
  u->SetUniformi("sc_cuts", used);
  u->SetUniform3fv("sc_origin", kMaxScissorsCuts, origin.data());
  u->SetUniform3fv("sc_u", kMaxScissorsCuts, ua.data());
  u->SetUniform3fv("sc_v", kMaxScissorsCuts, va.data());
  u->SetUniform4fv("sc_eye", kMaxScissorsCuts, eye.data());
  u->SetUniform1fv("sc_first", kMaxScissorsCuts, first.data());
  u->SetUniform1fv("sc_count", kMaxScissorsCuts, count.data());
  u->SetUniform1fv("sc_cutInside", kMaxScissorsCuts, inside.data());
  u->SetUniform2fv("sc_polygon", kMaxScissorsVertices, polygon.data());
}

}  // namespace render
