// Analytic phantom cases. Every volume is voxelized once and looked at along a few rays;
// each ray's truth comes from the exact model (case_builder.h), not from the voxels.
#include <cmath>

#include "accuracy/case_builder.h"
#include "accuracy/cases.h"

namespace accuracy {
namespace {

using phantom::Capsule;
using phantom::Cylinder;
using phantom::Ellipsoid;
using phantom::Sphere;
using phantom::SphericalShell;
using picking::Ray;
using core::Vec3;

// A ray through pointLps along direction, starting 80 mm before it (outside every volume).
Ray rayThrough(Vec3 pointLps, Vec3 direction) {
  const Vec3 d = core::normalized(direction);
  return {pointLps - 80.0 * d, d};
}
Ray alongZ(double x, double y) { return rayThrough({x, y, 0}, {0, 0, 1}); }

const core::Grid kCube1mm = centredGrid({64, 64, 64}, {1, 1, 1});

// Two shells on the ray: the front one faint, the back one opaque (the paper's Fig. 1).
phantom::Phantom twoShells(double frontZ, double backZ, double innerMm) {
  phantom::Phantom p;
  p.add(SphericalShell{{0, 0, frontZ}, innerMm, innerMm + 2}, 300, "front shell");
  p.add(SphericalShell{{0, 0, backZ}, innerMm, innerMm + 3}, 1000, "back shell");
  return p;
}
picking::TransferFunction faintShellTf(double frontOpacityPerMm) {
  return opacityTf("shells", {{0, 0}, {100, 0}, {200, frontOpacityPerMm}, {400, frontOpacityPerMm}, {600, 0.9},
                              {1100, 0.9}});
}

// A soft-tissue slab in front of contrast vessels along x at z = vesselZ.
phantom::Phantom tissueAndVessels(double slabFrontZ, double slabBackZ, double vesselZ) {
  phantom::Phantom p;
  p.add(phantom::Box{{-40, -40, slabFrontZ}, {40, 40, slabBackZ}}, 40, "soft tissue");
  p.add(Cylinder{{-40, -14, vesselZ}, {40, -14, vesselZ}, 1.5}, 300, "vessel r1.5");
  p.add(Cylinder{{-40, 0, vesselZ}, {40, 0, vesselZ}, 2.5}, 300, "vessel r2.5");
  p.add(Cylinder{{-40, 14, vesselZ}, {40, 14, vesselZ}, 3.5}, 300, "vessel r3.5");
  return p;
}
const picking::TransferFunction kFaintVesselTf =
    opacityTf("faint-vessel", {{0, 0}, {20, 0}, {40, 0.006}, {100, 0.006}, {300, 0.08}, {3000, 0.08}});

void addTransparentShells(std::vector<StudyCase>& out) {
  const PhantomVolume v = voxelizePhantom(twoShells(-16, 16, 9), kCube1mm);
  const char* what = "two spherical shells; the front one nearly transparent, the back one opaque";
  out.push_back(phantomCase("shells-faint-front-axis", "transparent-shells", what, v, faintShellTf(0.04),
                            alongZ(0, 0), "back shell"));
  out.push_back(phantomCase("shells-faint-front-offset", "transparent-shells", what, v, faintShellTf(0.04),
                            alongZ(3, 2), "back shell"));
  const char* visible = "two shells; the front one visible (0.1/mm, above the 0.05 isovalue), the back one opaque";
  out.push_back(phantomCase("shells-visible-front", "transparent-shells", visible, v, faintShellTf(0.1),
                            alongZ(-4, 1), "back shell"));
  out.push_back(phantomCase("shells-visible-front-grazing", "transparent-shells", visible, v, faintShellTf(0.1),
                            alongZ(5, -5), "back shell"));
}

// The paper's Fig. 12: the ray crosses the front ball's shell twice across (two short,
// steep rises) and the back ball's shell tangentially (a long, gentle one with the largest
// jump). Single samples of the front walls contribute most, so max-contribution and the
// per-sample rules land on the front ball; equal values make max-value take the front too.
void addTangentialShells(std::vector<StudyCase>& out) {
  phantom::Phantom p;
  p.add(SphericalShell{{0, 0, -9}, 5, 6.5}, 500, "front ball shell");
  p.add(SphericalShell{{5.5, 0, 8}, 4, 7}, 500, "back ball shell");
  const PhantomVolume v = voxelizePhantom(p, centredGrid({64, 64, 64}, {0.5, 0.5, 0.5}));
  const auto tf = opacityTf("two-balls", {{0, 0}, {300, 0}, {500, 0.2}, {3000, 0.2}});
  const char* what = "the paper's two balls: across the front shell, tangentially through the back shell";
  out.push_back(phantomCase("two-balls-tangential", "transparent-shells", what, v, tf, alongZ(0, 0),
                            "back ball shell"));
  out.push_back(phantomCase("two-balls-tangential-offset", "transparent-shells", what, v, tf, alongZ(0, 0.5),
                            "back ball shell"));
  out.push_back(phantomCase("two-balls-tangential-far", "transparent-shells", what, v, tf, alongZ(0.3, 1.0),
                            "back ball shell"));
}

// A TF that shows contrast vessels and hides what is brighter (bone): the maximum value
// along the ray is deliberately invisible. (A hidden object in front of the vessel is no
// fair case: its partial-volume rim passes through the visible range and shows.)
void addHiddenBright(std::vector<StudyCase>& out) {
  phantom::Phantom p;
  p.add(Cylinder{{-40, 0, -6}, {40, 0, -6}, 3}, 300, "vessel");
  p.add(phantom::Box{{-40, -40, 4}, {40, 40, 12}}, 1200, "bone");
  const PhantomVolume v = voxelizePhantom(p, kCube1mm);
  const auto tf = opacityTf("vessels-only", {{0, 0}, {120, 0}, {200, 0.5}, {400, 0.8}, {500, 0}, {3000, 0}});
  const char* what = "a vessel in front of bone; the TF hides everything above 500 HU";
  out.push_back(phantomCase("hidden-bone-behind-vessel", "hidden-bright", what, v, tf, alongZ(0, 0.5), "vessel"));
  out.push_back(phantomCase("hidden-bone-behind-vessel-edge", "hidden-bright", what, v, tf, alongZ(-7, 2), "vessel"));
}

void addFoggy(std::vector<StudyCase>& out) {
  phantom::Phantom sphere;
  sphere.add(Sphere{{0, 0, 0}, 10}, 1000, "sphere");
  const PhantomVolume v = voxelizePhantom(sphere, kCube1mm);
  const auto fog = opacityTf("fog", {{0, 0.003}, {400, 0.003}, {600, 0.8}, {1000, 0.8}});
  const char* what = "an opaque sphere in fog (0.003/mm everywhere)";
  out.push_back(phantomCase("fog-sphere-centre", "foggy-tf", what, v, fog, alongZ(0, 0), "sphere"));
  out.push_back(phantomCase("fog-sphere-offset", "foggy-tf", what, v, fog, alongZ(4, -3), "sphere"));

  phantom::Phantom body;
  body.backgroundValue = -1000;
  body.add(Sphere{{0, 0, 0}, 25}, 40, "soft tissue");
  body.add(Sphere{{0, 0, 4}, 8}, 700, "bone");
  const PhantomVolume b = voxelizePhantom(body, kCube1mm);
  const char* preset = "the ct-foggy preset: air and tissue slightly opaque, a bone inside soft tissue";
  out.push_back(phantomCase("fog-preset-bone-centre", "foggy-tf", preset, b, picking::preset("ct-foggy"),
                            alongZ(0, 0), "bone"));
  out.push_back(phantomCase("fog-preset-bone-offset", "foggy-tf", preset, b, picking::preset("ct-foggy"),
                            alongZ(3, 3), "bone"));
}

void addFaintVessels(std::vector<StudyCase>& out) {
  const PhantomVolume v = voxelizePhantom(tissueAndVessels(-30, -8, 4), kCube1mm);
  const char* what = "faint contrast vessels behind a 22 mm soft-tissue slab; the final opacity stays below 0.5";
  out.push_back(phantomCase("faint-vessel-r1.5", "faint-vessels", what, v, kFaintVesselTf, alongZ(5, -14.3),
                            "vessel r1.5"));
  out.push_back(phantomCase("faint-vessel-r2.5", "faint-vessels", what, v, kFaintVesselTf, alongZ(0, 0),
                            "vessel r2.5"));
  out.push_back(phantomCase("faint-vessel-r2.5-off-axis", "faint-vessels", what, v, kFaintVesselTf,
                            alongZ(-8, 1.2), "vessel r2.5"));
  out.push_back(phantomCase("faint-vessel-r3.5", "faint-vessels", what, v, kFaintVesselTf, alongZ(10, 14),
                            "vessel r3.5"));
}

void addCapillaries(std::vector<StudyCase>& out) {
  phantom::Phantom p;
  p.backgroundValue = 40;
  p.add(Ellipsoid{{{0, 0, 8}, core::kIdentity3}, {14, 14, 4}}, 150, "blob");
  p.add(Cylinder{{-20, -8, -2}, {20, -8, -2}, 0.5}, 400, "capillary r0.5");
  p.add(Cylinder{{-20, 0, -2}, {20, 0, -2}, 0.75}, 400, "capillary r0.75");
  p.add(Cylinder{{-20, 8, -2}, {20, 8, -2}, 1.0}, 400, "capillary r1.0");
  const PhantomVolume v = voxelizePhantom(p, centredGrid({64, 64, 64}, {0.5, 0.5, 0.5}));
  const auto tf = opacityTf("capillaries", {{0, 0}, {40, 0.004}, {150, 0.03}, {400, 0.8}, {3000, 0.8}});
  const char* what = "thin opaque capillaries (0.5 mm voxels) in faint tissue, in front of a faint blob";
  out.push_back(phantomCase("capillary-r0.5", "capillaries", what, v, tf, alongZ(0, -8), "capillary r0.5"));
  out.push_back(phantomCase("capillary-r0.75", "capillaries", what, v, tf, alongZ(3, 0.2), "capillary r0.75"));
  out.push_back(phantomCase("capillary-r1.0", "capillaries", what, v, tf, alongZ(-5, 8), "capillary r1.0"));
  out.push_back(phantomCase("capillary-r0.75-oblique-ray", "capillaries", what, v, tf,
                            rayThrough({2, 0, -2}, {0.3, 0, 1}), "capillary r0.75"));
}

// A helical vortex tube (a dense core in a fainter sheath) along x, and straight faint
// tubes in front of it: a flow-like field of nested, overlapping structures.
void addVortexTubes(std::vector<StudyCase>& out) {
  constexpr double kRadiusMm = 12, kPitchMm = 40, kPi = 3.14159265358979323846;
  auto helix = [&](double x) {
    const double a = 2 * kPi * x / kPitchMm;
    return Vec3{x, kRadiusMm * std::cos(a), kRadiusMm * std::sin(a)};
  };
  phantom::Phantom p;
  p.add(Cylinder{{-40, 0, -25}, {40, 0, -25}, 3}, 200, "straight tube 1");
  p.add(Cylinder{{-40, -10, -25}, {40, -10, -25}, 3}, 200, "straight tube 2");
  for (double radius : {4.0, 2.0})
    for (double x = -34; x < 34; x += 2)
      p.add(Capsule{helix(x), helix(x + 2), radius}, radius > 3 ? 200 : 600, "vortex tube");
  const PhantomVolume v = voxelizePhantom(p, kCube1mm);
  const auto tf = opacityTf("vortex", {{0, 0}, {100, 0}, {200, 0.05}, {600, 0.6}, {3000, 0.6}});
  const char* what = "a helical vortex tube (core 600, sheath 200) behind faint straight tubes";
  for (double x : {-5.0, 10.0, -15.0, 20.0}) {
    const Vec3 c = helix(x);
    out.push_back(phantomCase("vortex-tube-x" + std::to_string(static_cast<int>(x)), "vortex-tube", what, v, tf,
                              alongZ(x, c.y + 1.0), "vortex tube"));
  }
}

void addNoisyMr(std::vector<StudyCase>& out) {
  phantom::Phantom p;
  p.backgroundValue = 50;
  p.add(Ellipsoid{{{0, 0, 0}, core::kIdentity3}, {22, 26, 24}}, 450, "brain");
  p.add(Ellipsoid{{{0, 0, 0}, core::kIdentity3}, {4, 8, 6}}, 150, "ventricle");
  p.add(Sphere{{6, -4, -14}, 4}, 900, "lesion");
  const PhantomVolume v = voxelizePhantom(p, kCube1mm, 30, core::VoxelType::Float32);
  const char* what = "an MR-like head (float, Gaussian noise sigma 30) under the mr-default preset";
  out.push_back(phantomCase("noisy-mr-surface", "noisy-mr", what, v, picking::preset("mr-default"), alongZ(0, 10),
                            "brain"));
  out.push_back(phantomCase("noisy-mr-surface-offset", "noisy-mr", what, v, picking::preset("mr-default"),
                            alongZ(-8, -5), "brain"));
  const auto lesionTf = opacityTf("mr-lesion", {{0, 0}, {550, 0}, {800, 0.7}, {4095, 0.8}});
  const char* lesion = "the same noisy head with a TF that shows only the bright lesion";
  out.push_back(phantomCase("noisy-mr-lesion", "noisy-mr", lesion, v, lesionTf, alongZ(6, -4), "lesion"));
  out.push_back(phantomCase("noisy-mr-lesion-edge", "noisy-mr", lesion, v, lesionTf, alongZ(8, -2), "lesion"));
}

void addOblique(std::vector<StudyCase>& out) {
  const char* what = "an oblique volume (rotated direction matrix) seen along the patient axis";
  const PhantomVolume shells =
      voxelizePhantom(twoShells(-14, 14, 8), centredGrid({64, 64, 64}, {1, 1, 1}, rotation({1, 2, 3}, 35)));
  out.push_back(phantomCase("oblique-shells", "oblique", what, shells, faintShellTf(0.04), alongZ(1, -1),
                            "back shell"));
  const PhantomVolume vessels =
      voxelizePhantom(tissueAndVessels(-26, -8, 4), centredGrid({64, 64, 64}, {1, 1, 1}, rotation({0, 1, 1}, -25)));
  out.push_back(phantomCase("oblique-faint-vessel", "oblique", what, vessels, kFaintVesselTf, alongZ(0, 0),
                            "vessel r2.5"));
  phantom::Phantom sphere;
  sphere.add(Sphere{{0, 0, 0}, 10}, 1000, "sphere");
  const PhantomVolume fog =
      voxelizePhantom(sphere, centredGrid({64, 64, 64}, {1, 1, 1}, rotation({1, 0, 1}, 40)));
  out.push_back(phantomCase("oblique-fog-oblique-ray", "oblique", "an oblique volume in fog, an oblique ray", fog,
                            opacityTf("fog", {{0, 0.003}, {400, 0.003}, {600, 0.8}, {1000, 0.8}}),
                            rayThrough({0, 0, 0}, {0.2, -0.3, 1}), "sphere"));
}

void addAnisotropic(std::vector<StudyCase>& out) {
  const core::Grid thickSlices = centredGrid({100, 100, 20}, {0.6, 0.6, 3});
  const char* what = "thick-slice CT geometry: 0.6 x 0.6 x 3 mm voxels";
  const PhantomVolume shells = voxelizePhantom(twoShells(-14, 14, 8), thickSlices);
  out.push_back(phantomCase("anisotropic-shells-across-slices", "anisotropic", what, shells, faintShellTf(0.1),
                            alongZ(1, 1), "back shell"));
  out.push_back(phantomCase("anisotropic-shell-in-plane", "anisotropic", what, shells, faintShellTf(0.1),
                            rayThrough({0, 1, 14}, {1, 0, 0}), "back shell"));
  const PhantomVolume vessels = voxelizePhantom(tissueAndVessels(-25, -8, 3), thickSlices);
  out.push_back(phantomCase("anisotropic-faint-vessel", "anisotropic", what, vessels, kFaintVesselTf, alongZ(0, 0),
                            "vessel r2.5"));
}

}  // namespace

std::vector<StudyCase> syntheticCases() {
  std::vector<StudyCase> out;
  addTransparentShells(out);
  addTangentialShells(out);
  addHiddenBright(out);
  addFoggy(out);
  addFaintVessels(out);
  addCapillaries(out);
  addVortexTubes(out);
  addNoisyMr(out);
  addOblique(out);
  addAnisotropic(out);
  return out;
}

}  // namespace accuracy
