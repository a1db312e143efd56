#include "phantom/anatomy.h"

#include <cmath>
#include <string>

namespace phantom {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Hounsfield values of the demo study (see docs/phantom.md).
constexpr double kAir = -1000, kFat = -100, kPerirenalFat = -90, kLung = -850;
constexpr double kSoftTissue = 40, kMuscle = 50, kLiver = 60, kSpleen = 50, kFluid = 10;
constexpr double kStomach = 20, kHeart = 40, kBloodPool = 250, kArtery = 300, kVein = 150;
constexpr double kRenalCortex = 150, kRenalMedulla = 40, kCyst = 5, kLesion = 20;
constexpr double kCorticalBone = 700, kCancellousBone = 250, kDisc = 90, kCsf = 15;
constexpr double kRib = 800, kPelvis = 600, kPlaque = 1200;

EllipticCylinder alongZ(double x, double y, double z, double ru, double rv, double half) {
  return {Frame{{x, y, z}, core::kIdentity3}, ru, rv, half};
}

void addBody(Phantom& p) {
  p.add(alongZ(0, 0, 0, 175, 125, 400), kFat, "subcutaneous fat");
  p.add(alongZ(0, 0, 0, 160, 110, 400), kSoftTissue, "soft tissue");
  p.add(alongZ(-35, 92, 0, 24, 14, 400), kMuscle, "right paraspinal muscle");
  p.add(alongZ(35, 92, 0, 24, 14, 400), kMuscle, "left paraspinal muscle");
}

void addAbdominalOrgans(Phantom& p) {
  p.add(Ellipsoid{{{-65, -10, 45}, core::kIdentity3}, {75, 75, 70}}, kLiver, "liver");
  p.add(Ellipsoid{{{-40, -45, 10}, core::kIdentity3}, {15, 15, 30}}, kFluid, "gallbladder");
  p.add(Ellipsoid{frameRotated({95, 40, 60}, 2, -30), {28, 45, 55}}, kSpleen, "spleen");
  p.add(Ellipsoid{{{45, -40, 80}, core::kIdentity3}, {45, 35, 40}}, kStomach, "stomach");
  p.add(Sphere{{45, -62, 95}, 18}, kAir, "stomach gas");
  p.add(Capsule{{-75, -70, -20}, {75, -70, -10}, 14}, kAir, "transverse colon gas");
  p.add(Sphere{{-30, -55, -60}, 9}, kAir, "small bowel gas 1");
  p.add(Sphere{{20, -60, -75}, 7}, kAir, "small bowel gas 2");
  p.add(Sphere{{-5, -45, -95}, 8}, kAir, "small bowel gas 3");
  p.add(Ellipsoid{{{0, -40, -140}, core::kIdentity3}, {45, 35, 30}}, kFluid, "bladder");
  p.add(Sphere{{-80, -20, 40}, 10}, kLesion, "liver lesion");
}

void addKidney(Phantom& p, double side, double z, const std::string& name) {
  const Frame frame = frameRotated({side * 75, 55, z}, 1, side * 12);
  p.add(Ellipsoid{frame, {40, 37, 67}}, kPerirenalFat, name + " perirenal fat");
  p.add(Ellipsoid{frame, {28, 25, 55}}, kRenalCortex, name + " kidney cortex");
  p.add(Ellipsoid{frame, {16, 14, 40}}, kRenalMedulla, name + " kidney medulla");
}

void addChest(Phantom& p) {
  p.add(Ellipsoid{{{-80, 10, 200}, core::kIdentity3}, {60, 80, 120}}, kLung, "right lung");
  p.add(Ellipsoid{{{80, 10, 190}, core::kIdentity3}, {60, 80, 120}}, kLung, "left lung");
  p.add(Ellipsoid{{{15, -40, 150}, core::kIdentity3}, {55, 45, 55}}, kHeart, "heart");
  p.add(Ellipsoid{{{15, -40, 150}, core::kIdentity3}, {40, 32, 42}}, kBloodPool,
        "heart blood pool");
}

// The aorta's and iliacs' axes; demoAortoIliacAxis() gives them to the trace tests.
const Vec3 kAortaTop{15, 15, 400}, kBifurcation{15, 15, -90};
const Vec3 kRightIliacEnd{-60, 30, -200}, kLeftIliacEnd{75, 30, -200};

void addVessels(Phantom& p) {
  const Vec3 bifurcation = kBifurcation;
  p.add(Cylinder{bifurcation, kAortaTop, 12}, kArtery, "aorta");
  p.add(Sphere{bifurcation, 12}, kArtery, "aortic bifurcation");
  p.add(Capsule{bifurcation, kRightIliacEnd, 7}, kArtery, "right iliac artery");
  p.add(Capsule{bifurcation, kLeftIliacEnd, 7}, kArtery, "left iliac artery");
  p.add(Cylinder{{-20, 20, -200}, {-20, 20, 400}, 13}, kVein, "inferior vena cava");
  p.add(Capsule{{15, 15, -5}, {-52, 48, -25}, 3}, kArtery, "right renal artery");
  p.add(Capsule{{15, 15, -5}, {52, 48, -15}, 3}, kArtery, "left renal artery");
  const Vec3 celiac{15, -25, 40};
  p.add(Capsule{{15, 5, 30}, celiac, 3.5}, kArtery, "celiac trunk");
  p.add(Capsule{celiac, {-45, -25, 50}, 2.5}, kArtery, "hepatic artery");
  p.add(Capsule{celiac, {75, 20, 60}, 2.5}, kArtery, "splenic artery");
  p.add(Capsule{{15, 5, 15}, {8, -45, -50}, 3}, kArtery, "superior mesenteric artery");
  p.add(Capsule{{8, -45, -50}, {-10, -60, -110}, 1.5}, kArtery, "ileocolic artery");
  p.add(Sphere{{23, 20, -40}, 3}, kPlaque, "aortic plaque");
}

// Vertebrae every 32 mm: cortical shell, cancellous core, disc, arch and processes.
void addSpine(Phantom& p) {
  p.add(Cylinder{{0, 78, -400}, {0, 78, 400}, 8}, kCsf, "spinal canal");
  for (int v = 0; v < 11; ++v) {
    const double z = -160 + 32.0 * v;
    const std::string id = "vertebra " + std::to_string(v + 1);
    p.add(alongZ(0, 50, z, 22, 18, 12), kCorticalBone, id + " body");
    p.add(alongZ(0, 50, z, 19, 15, 9), kCancellousBone, id + " cancellous bone");
    p.add(alongZ(0, 50, z + 16, 21, 17, 4), kDisc, id + " disc");
    for (double side : {-1.0, 1.0}) {
      p.add(Capsule{{side * 12, 70, z}, {side * 6, 92, z}, 4}, kCorticalBone, id + " lamina");
      p.add(Capsule{{side * 10, 72, z}, {side * 38, 74, z}, 4.5}, kCorticalBone,
            id + " transverse process");
    }
    p.add(Capsule{{0, 90, z}, {0, 108, z - 8}, 5}, kCorticalBone, id + " spinous process");
  }
}

// Ribs: arcs just inside the body wall from the spine to the front, sloping down.
void addRibs(Phantom& p) {
  constexpr int kSegments = 6;
  constexpr double kStartDeg = 70, kEndDeg = -45, kDropMm = 40;
  for (int r = 0; r < 5; ++r) {
    const double zSpine = 40 + 25.0 * r;
    for (double side : {-1.0, 1.0}) {
      auto at = [&](int s) {
        const double f = double(s) / kSegments;
        const double a = (kStartDeg + f * (kEndDeg - kStartDeg)) * kPi / 180;
        return Vec3{side * 150 * std::cos(a), 100 * std::sin(a), zSpine - f * kDropMm};
      };
      const std::string id = std::string(side < 0 ? "right" : "left") + " rib " +
                             std::to_string(12 - r);
      for (int s = 0; s < kSegments; ++s) p.add(Capsule{at(s), at(s + 1), 4.5}, kRib, id);
    }
  }
}

void addPelvis(Phantom& p) {
  p.add(OrientedBox{frameRotated({-105, 40, -135}, 2, 30), {8, 45, 35}}, kPelvis,
        "right iliac bone");
  p.add(OrientedBox{frameRotated({105, 40, -135}, 2, -30), {8, 45, 35}}, kPelvis,
        "left iliac bone");
}

}  // namespace

Phantom demoAnatomy() {
  Phantom p;
  p.backgroundValue = kAir;
  addBody(p);
  addAbdominalOrgans(p);
  addKidney(p, -1, -30, "right");
  addKidney(p, 1, -15, "left");
  p.add(Sphere{{90, 60, -5}, 8}, kCyst, "left renal cyst");
  addChest(p);
  addVessels(p);
  addSpine(p);
  addRibs(p);
  addPelvis(p);
  return p;
}

core::Grid demoFieldOfView(std::array<int, 3> dims) {
  constexpr double kWidthMm = 384, kLengthMm = 320;
  core::Grid g;
  g.dims = {dims[0], dims[1], dims[2]};
  g.spacingMm = {kWidthMm / dims[0], kWidthMm / dims[1], kLengthMm / dims[2]};
  g.originLps = {-0.5 * kWidthMm + 0.5 * g.spacingMm.x, -0.5 * kWidthMm + 0.5 * g.spacingMm.y,
                 -0.5 * kLengthMm + 0.5 * g.spacingMm.z};
  return g;
}

core::Grid demoGrid() { return demoFieldOfView({256, 256, 160}); }

Voxels demoStudy() {
  VoxelizeOptions options;
  options.type = core::VoxelType::Int16;
  options.supersample = 2;
  options.noiseSigma = 8;
  options.seed = 2026;
  return voxelize(demoAnatomy(), demoGrid(), options);
}

std::vector<Vec3> demoAortoIliacAxis(bool left) {
  return {kAortaTop, kBifurcation, left ? kLeftIliacEnd : kRightIliacEnd};
}

}  // namespace phantom
