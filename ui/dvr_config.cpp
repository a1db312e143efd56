#include "ui/dvr_config.h"

#include <vtkColorTransferFunction.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>

namespace ui {
namespace {

vtkSmartPointer<vtkPiecewiseFunction> toVtk(const picking::PiecewiseLinear& f) {
  auto out = vtkSmartPointer<vtkPiecewiseFunction>::New();
  for (const auto& p : f.points) out->AddPoint(p[0], p[1]);
  return out;
}

vtkSmartPointer<vtkColorTransferFunction> colorToVtk(const picking::TransferFunction& tf) {
  auto out = vtkSmartPointer<vtkColorTransferFunction>::New();
  for (const auto& c : tf.color) out->AddRGBPoint(c[0], c[1], c[2], c[3]);
  if (tf.color.empty()) out->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  return out;
}

// Per axis, VTK evaluates a plane at scale * model + shift instead of at model
// (model = spacing .* index); a single-voxel axis has no extent to scale.
void textureMismatch(const io::Geometry& g, int a, double& scale, double& shift) {
  const double n = static_cast<double>(g.dims[a]);
  scale = n > 1 ? (n - 1) / n : 1.0;
  shift = n > 1 ? 0.5 * g.spacing[a] * scale : 0.0;
}

}  // namespace

std::array<double, 6> vtkCroppingPlanesFor(const std::array<double, 6>& croppingIndex,
                                           const io::Geometry& g) {
  std::array<double, 6> out{};
  for (int a = 0; a < 3; ++a) {
    double scale = 1, shift = 0;
    textureMismatch(g, a, scale, shift);
    for (int e = 0; e < 2; ++e) out[2 * a + e] = croppingIndex[2 * a + e] * g.spacing[a] * scale + shift;
  }
  return out;
}

picking::ClipPlane vtkClipPlaneFor(const picking::ClipPlane& plane, const io::Geometry& g) {
  // VTK keeps w when W(w) is on the kept side of its plane, W(w) = o + M (S M^-1 (w - o) + b).
  // Handing it W(plane) (point W(c), normal L^-T n with L = M S M^-1) keeps exactly the
  // scene's half-space.
  using picking::Mat3;
  using picking::Vec3;
  const Mat3& m = g.direction;
  Mat3 mInv;
  if (!picking::inverse(m, mInv)) return plane;
  Vec3 scale, shift;
  for (int a = 0; a < 3; ++a) textureMismatch(g, a, scale[a], shift[a]);
  const Vec3 origin{g.origin[0], g.origin[1], g.origin[2]};
  Vec3 model = picking::mul(mInv, plane.pointLps - origin);
  for (int a = 0; a < 3; ++a) model[a] = scale[a] * model[a] + shift[a];
  // L^-T n = M^-T S^-1 M^T n.
  const Mat3 mT{m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]};
  const Mat3 mInvT{mInv[0], mInv[3], mInv[6], mInv[1], mInv[4], mInv[7], mInv[2], mInv[5], mInv[8]};
  Vec3 n = picking::mul(mT, plane.normal);
  for (int a = 0; a < 3; ++a) n[a] /= scale[a];
  return {origin + picking::mul(m, model), picking::normalized(picking::mul(mInvT, n))};
}

vtkSmartPointer<vtkVolumeProperty> volumePropertyFor(const picking::Scene& scene) {
  const picking::TransferFunction& tf = scene.tf;
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetIndependentComponents(true);
  property->SetScalarOpacity(toVtk(tf.scalarOpacity));
  property->SetColor(colorToVtk(tf));
  property->SetScalarOpacityUnitDistance(tf.opacityUnitDistanceMm);
  const bool useGradientOpacity = scene.gradientOpacity && !tf.gradientOpacity.points.empty();
  if (useGradientOpacity) property->SetGradientOpacity(toVtk(tf.gradientOpacity));
  property->SetDisableGradientOpacity(!useGradientOpacity);
  property->SetInterpolationType(scene.interpolation == picking::Interpolation::Linear
                                     ? VTK_LINEAR_INTERPOLATION
                                     : VTK_NEAREST_INTERPOLATION);
  // Shading changes colour only, never opacity: on only when the TF asks for it.
  property->SetShade(tf.shade && scene.blend == picking::BlendMode::Composite);
  return property;
}

void configureDvr(DvrPipeline& dvr, const VtkVolume& data, const picking::Scene& scene) {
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

  if (scene.croppingIndex) {
    // Cropping planes are in model coordinates (spacing .* continuous voxel index).
    std::array<double, 6> planes = vtkCroppingPlanesFor(*scene.croppingIndex, data.volume->geometry);
    mapper.SetCroppingRegionPlanes(planes.data());
    mapper.SetCroppingRegionFlagsToSubVolume();
    mapper.CroppingOn();
  } else {
    mapper.CroppingOff();
  }

  // Clip planes are in world (LPS) coordinates; VTK keeps dot(p - origin, normal) >= 0,
  // the same half-space as picking::ClipPlane.
  if (scene.clipPlanes.empty()) {
    mapper.RemoveAllClippingPlanes();
  } else {
    auto planes = vtkSmartPointer<vtkPlaneCollection>::New();
    for (const auto& scenePlane : scene.clipPlanes) {
      const picking::ClipPlane cp = vtkClipPlaneFor(scenePlane, data.volume->geometry);
      auto plane = vtkSmartPointer<vtkPlane>::New();
      plane->SetOrigin(cp.pointLps.x, cp.pointLps.y, cp.pointLps.z);
      plane->SetNormal(cp.normal.x, cp.normal.y, cp.normal.z);
      planes->AddItem(plane);
    }
    mapper.SetClippingPlanes(planes);
  }

  dvr.property = volumePropertyFor(scene);
  dvr.volume->SetMapper(dvr.mapper);
  dvr.volume->SetProperty(dvr.property);
  dvr.volume->SetUserMatrix(data.modelToLps);
}

DvrPipeline makeDvr(const VtkVolume& data, const picking::Scene& scene) {
  DvrPipeline dvr;
  dvr.mapper = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
  dvr.volume = vtkSmartPointer<vtkVolume>::New();
  configureDvr(dvr, data, scene);
  return dvr;
}

}  // namespace ui
