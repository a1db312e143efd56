#include "render/dvr_config.h"

#include <string>

#include <vtkColorTransferFunction.h>
#include <vtkOpenGLGPUVolumeRayCastMapper.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkShaderProperty.h>

#include "render/resident_blocks.h"
#include "render/scissors_shader.h"

namespace render {
namespace {

vtkSmartPointer<vtkPiecewiseFunction> toVtk(const picking::PiecewiseLinear& f) {
  auto out = vtkSmartPointer<vtkPiecewiseFunction>::New();
  for (const auto& p : f.points) out->AddPoint(p[0], p[1]);
  return out;
}

vtkSmartPointer<vtkColorTransferFunction> colorToVtk(const std::vector<std::array<double, 4>>& color) {
  auto out = vtkSmartPointer<vtkColorTransferFunction>::New();
  for (const auto& c : color) out->AddRGBPoint(c[0], c[1], c[2], c[3]);
  if (color.empty()) out->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  return out;
}

// Replacements for VTK 9.1's //VTK::Cropping::Init and //VTK::Clipping::Init: the same code
// with ip_inverseTextureDataAdjusted (dataset -> voxel-centred texture), the matrix the ray
// origin and step are built with, instead of in_inverseTextureDatasetMatrix.
constexpr const char* kCroppingInit = R"glsl(
  for (int i = 0; i < 3; ++i) {
    vec4 lo = vec4(0.0, 0.0, 0.0, 1.0);
    vec4 hi = vec4(0.0, 0.0, 0.0, 1.0);
    lo[i] = in_croppingPlanes[2 * i];
    hi[i] = in_croppingPlanes[2 * i + 1];
    lo = ip_inverseTextureDataAdjusted * lo;
    hi = ip_inverseTextureDataAdjusted * hi;
    croppingPlanesTexture[2 * i] = lo[i] / lo.w;
    croppingPlanesTexture[2 * i + 1] = hi[i] / hi.w;
  }
)glsl";

constexpr const char* kClippingInit = R"glsl(
  clip_rayDirObj = normalize((in_volumeMatrix[0] * vec4(rayDir, 0.0)).xyz);
  clip_numPlanes = int(in_clippingPlanes[0]);
  clip_objToTexMat = ip_inverseTextureDataAdjusted * in_inverseVolumeMatrix[0];
  clip_texToObjMat = inverse(clip_objToTexMat);
  if (!AdjustSampleRangeForClipping(g_rayOrigin, g_rayTermination)) {
    discard;
  }
  g_dataPos = g_rayOrigin;
  g_terminatePos = g_rayTermination;
  g_terminatePointMax = length(g_terminatePos.xyz - g_dataPos.xyz) / length(g_dirStep);
)glsl";

// Blocks only when the volume exceeds the texture limit. Beyond it along the slices only (the
// long CTs), each block keeps its own texture (render/resident_blocks.h); wider or taller than
// the limit, VTK's partitions stream the blocks through one texture. SetPartitions only on a
// change: it makes the mapper reload the texture.
void applyPartitions(DvrPipeline& dvr, const render::VtkVolume& data) {
  auto* mapper = ResidentBlocksMapper::SafeDownCast(dvr.mapper);
  if (mapper == nullptr) return;
  const std::array<int, 3> parts = texturePartitions(data.volume->grid.dims, dvr.max3dTextureSize);
  const auto streamedOf = [](const std::array<int, 3>& p) {
    return p[0] == 1 && p[1] == 1 ? std::array<int, 3>{1, 1, 1} : p;
  };
  const std::array<int, 3> streamed = streamedOf(parts);
  mapper->setBlocks(data, streamed == parts ? 1 : parts[2]);  // a no-op when unchanged
  if (streamed != streamedOf(dvr.partitions))
    mapper->SetPartitions(static_cast<unsigned short>(streamed[0]), static_cast<unsigned short>(streamed[1]),
                          static_cast<unsigned short>(streamed[2]));
  dvr.partitions = parts;
}

}  // namespace

void fixVtkPlaneConversion(vtkVolume* volume, bool cropping, bool clipping, bool scissors) {
  vtkShaderProperty* shaders = volume->GetShaderProperty();
  // Unchanged replacements keep the compiled shader (a TF edit must not recompile it).
  bool hasCropping = false, hasClipping = false, hasScissors = false;
  for (int i = 0; i < shaders->GetNumberOfShaderReplacements(); ++i) {
    std::string name, value;
    bool first = false, all = false;
    shaders->GetNthShaderReplacement(i, name, first, value, all);
    hasCropping |= name == "//VTK::Cropping::Init";
    hasClipping |= name == "//VTK::Clipping::Init";
    hasScissors |= name == "//VTK::BinaryMask::Impl";
  }
  if (hasCropping == cropping && hasClipping == clipping && hasScissors == scissors) return;
  shaders->ClearAllFragmentShaderReplacements();
  // Only while the feature is on: the replaced code uses its declarations.
  if (cropping) shaders->AddFragmentShaderReplacement("//VTK::Cropping::Init", true, kCroppingInit, false);
  if (clipping) shaders->AddFragmentShaderReplacement("//VTK::Clipping::Init", true, kClippingInit, false);
  if (scissors) addScissorsReplacements(shaders);  // render/scissors_shader.h
}

vtkSmartPointer<vtkVolumeProperty> volumePropertyFor(const picking::Scene& scene) {
  const picking::TransferFunction& tf = scene.tf;
  // The texture holds the voxels (stored integers), so the TF goes to VTK in voxel units,
  // as the picker classifies its samples (picking/transfer_function.h).
  const picking::Rescale& r = scene.volume.rescale;
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetIndependentComponents(true);
  property->SetScalarOpacity(toVtk(picking::scalarInVoxelUnits(tf.scalarOpacity, r)));
  property->SetColor(colorToVtk(picking::colorInVoxelUnits(tf.color, r)));
  property->SetScalarOpacityUnitDistance(tf.opacityUnitDistanceMm);
  const bool useGradientOpacity = scene.gradientOpacity && !tf.gradientOpacity.points.empty();
  if (useGradientOpacity) property->SetGradientOpacity(toVtk(picking::gradientInVoxelUnits(tf.gradientOpacity, r)));
  property->SetDisableGradientOpacity(!useGradientOpacity);
  property->SetInterpolationType(scene.interpolation == picking::Interpolation::Linear
                                     ? VTK_LINEAR_INTERPOLATION
                                     : VTK_NEAREST_INTERPOLATION);
  // Shading changes colour only, never opacity: on only when the TF asks for it.
  property->SetShade(tf.shade && scene.blend == picking::BlendMode::Composite);
  return property;
}

namespace {

void configureGpu(DvrPipeline& dvr, const render::VtkVolume& data, const picking::Scene& scene) {
  vtkGPUVolumeRayCastMapper& mapper = *dvr.mapper;
  mapper.SetInputData(data.image);
  mapper.SetBlendMode(scene.blend == picking::BlendMode::MaximumIntensity
                          ? vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND
                          : vtkVolumeMapper::COMPOSITE_BLEND);
  // Sample distance is measured along the ray in model coordinates (before M); with an
  // orthonormal direction matrix that is LPS mm.
  mapper.SetAutoAdjustSampleDistances(false);
  mapper.SetLockSampleDistanceToInputSpacing(false);
  mapper.SetSampleDistance(static_cast<float>(scene.sampleDistanceMm));
  mapper.SetImageSampleDistance(1.0f);
  mapper.SetUseJittering(false);
  applyPartitions(dvr, data);
}

// vtkFixedPointVolumeRayCastMapper: the same sample distance (in model coordinates, as the
// GPU one), one ray per pixel, all cores. Its sampling is what picking simulates for
// Renderer::Cpu (docs/picking.md); it has no 3D texture limit, so no blocks.
void configureCpu(DvrPipeline& dvr, const render::VtkVolume& data, const picking::Scene& scene) {
  CpuRayCaster& mapper = *dvr.cpuMapper;
  mapper.SetInputData(data.image);
  mapper.SetBlendMode(scene.blend == picking::BlendMode::MaximumIntensity
                          ? vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND
                          : vtkVolumeMapper::COMPOSITE_BLEND);
  mapper.SetAutoAdjustSampleDistances(false);
  mapper.SetLockSampleDistanceToInputSpacing(false);
  mapper.SetSampleDistance(static_cast<float>(scene.sampleDistanceMm));
  mapper.SetInteractiveSampleDistance(static_cast<float>(2.0 * scene.sampleDistanceMm));
  mapper.SetImageSampleDistance(1.0f);
  mapper.SetMinimumImageSampleDistance(1.0f);
  mapper.SetMaximumImageSampleDistance(4.0f);
  mapper.SetIntermixIntersectingGeometry(1);  // the view-aligned slice and overlays end rays
  // Its tables (space leaping; the shading normals where it shades): those started when the
  // voxels were read, or started on workers now; the first frame takes what is left.
  mapper.adoptTables(data.rayCastTables);
  mapper.prepareTables(scene.tf.shade && scene.blend == picking::BlendMode::Composite);
}

}  // namespace

void setInteractiveLod(DvrPipeline& dvr, bool on) {
  if (dvr.cpuMapper) {
    dvr.cpuMapper->SetAutoAdjustSampleDistances(on);
    if (!on) dvr.cpuMapper->SetImageSampleDistance(1.0f);
  } else if (dvr.mapper) {
    dvr.mapper->SetImageSampleDistance(on ? 2.0f : 1.0f);
  }
}

void configureDvr(DvrPipeline& dvr, const render::VtkVolume& data, const picking::Scene& scene) {
  const bool cpu = scene.renderer == picking::Renderer::Cpu;
  if (cpu && !dvr.cpuMapper) {
    dvr.cpuMapper = vtkSmartPointer<CpuRayCaster>::New();
    dvr.mapper = nullptr;  // releases the GPU textures with the mapper
    dvr.partitions = {1, 1, 1};
  } else if (!cpu && !dvr.mapper) {
    dvr.mapper = vtkSmartPointer<ResidentBlocksMapper>::New();
    dvr.cpuMapper = nullptr;
    dvr.partitions = {1, 1, 1};
  }
  dvr.renderer = scene.renderer;
  dvr.refused = picking::refusedEffects(scene);
  // A refused effect is not drawn (and the picker refuses the scene that asks for it).
  picking::Scene drawn = scene;
  if (!dvr.refused.empty()) drawn.gradientOpacity = false;
  if (cpu)
    configureCpu(dvr, data, drawn);
  else
    configureGpu(dvr, data, drawn);
  vtkVolumeMapper& mapper = *dvr.active();

  if (scene.croppingIndex) {
    // Cropping planes are in model coordinates: spacing .* continuous voxel index.
    const auto& c = *scene.croppingIndex;
    const auto& sp = data.volume->grid.spacingMm;
    mapper.SetCroppingRegionPlanes(c[0] * sp[0], c[1] * sp[0], c[2] * sp[1], c[3] * sp[1],
                                   c[4] * sp[2], c[5] * sp[2]);
    mapper.SetCroppingRegionFlagsToSubVolume();
    mapper.CroppingOn();
  } else {
    mapper.CroppingOff();
  }

  // Clip planes are in world (LPS) coordinates; VTK keeps dot(p - origin, normal) >= 0,
  // the same half-space as picking::ClipPlane.
  if (scene.clipPlanes.empty()) {
    mapper.SetClippingPlanes(static_cast<vtkPlaneCollection*>(nullptr));  // no clipping code at all
  } else {
    auto planes = vtkSmartPointer<vtkPlaneCollection>::New();
    for (const auto& cp : scene.clipPlanes) {
      auto plane = vtkSmartPointer<vtkPlane>::New();
      plane->SetOrigin(cp.pointLps.x, cp.pointLps.y, cp.pointLps.z);
      plane->SetNormal(cp.normal.x, cp.normal.y, cp.normal.z);
      planes->AddItem(plane);
    }
    mapper.SetClippingPlanes(planes);
  }

  dvr.property = volumePropertyFor(drawn);
  dvr.volume->SetMapper(&mapper);
  dvr.volume->SetProperty(dvr.property);
  dvr.volume->SetUserMatrix(data.modelToLps);
  // The shader fixes and the scissors' per-sample test are the GPU ray caster's; the CPU one
  // clips its rays in voxel space and refuses scissors (picking::refusedEffects).
  if (!cpu && !scene.scissors.empty()) setScissorsUniforms(dvr.volume, scene.scissors);
  fixVtkPlaneConversion(dvr.volume, !cpu && scene.croppingIndex.has_value(), !cpu && !scene.clipPlanes.empty(),
                        !cpu && !scene.scissors.empty());
}

DvrPipeline makeDvr(const render::VtkVolume& data, const picking::Scene& scene, int max3dTextureSize) {
  DvrPipeline dvr;
  dvr.max3dTextureSize = max3dTextureSize;
  dvr.volume = vtkSmartPointer<vtkVolume>::New();
  configureDvr(dvr, data, scene);
  return dvr;
}

}  // namespace render
