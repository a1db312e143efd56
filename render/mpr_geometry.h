// Geometry of the MPR panes, free of Qt and VTK: patient plane axes in radiological
// convention, orientation letters, slice step and LPS <-> voxel index mapping.
#pragma once
#include <array>
#include <string>

#include "picking/vec3.h"

namespace render {

enum class PatientPlane { Axial, Coronal, Sagittal };

// Screen axes of a pane in LPS. right x up points out of the screen, towards the viewer.
// Radiological convention: axial seen from the feet (patient right on screen left,
// anterior up), coronal seen from the front (right on screen left, superior up), sagittal
// seen from the patient's left (anterior on screen left, superior up).
struct PlaneAxes {
  picking::Vec3 rightLps;
  picking::Vec3 upLps;
  picking::Vec3 towardsViewerLps;
};
PlaneAxes planeAxes(PatientPlane plane);

// The direction "next slice" moves along: superior (axial), anterior (coronal), left (sagittal).
picking::Vec3 sliceScrollDirection(PatientPlane plane);

// "Axial", "Coronal", "Sagittal".
const char* planeName(PatientPlane plane);

// Letters of the patient directions a unit LPS vector points to, strongest first, e.g.
// "L" for (1,0,0), "LA" for a vector 30 degrees from left towards anterior. Components
// below sin(10 deg) of the vector's length are left out.
std::string orientationLetters(const picking::Vec3& directionLps);

// Voxel geometry: lps = originLps + directionColumns * (spacingMm .* ijk). The direction may
// be non-orthogonal (gantry tilt as shear).
struct VoxelGrid {
  std::array<int, 3> dims{0, 0, 0};
  picking::Vec3 spacingMm{1, 1, 1};
  picking::Vec3 originLps{0, 0, 0};
  picking::Mat3 direction = picking::kIdentity3;
};

picking::Vec3 indexToLps(const VoxelGrid& grid, const picking::Vec3& ijk);
picking::Vec3 lpsToIndex(const VoxelGrid& grid, const picking::Vec3& lps);  // continuous index

// One slice along unitNormalLps: the distance that changes the fastest-changing voxel index by
// exactly one, so stepping never skips a voxel plane. For an axis-aligned volume this is the
// spacing along that axis; for a tilted stack it is the true slice distance.
double sliceStepMm(const VoxelGrid& grid, const picking::Vec3& unitNormalLps);

// The voxel axis (0, 1, 2) whose index changes fastest along unitNormalLps: slice numbers count it.
int sliceAxis(const VoxelGrid& grid, const picking::Vec3& unitNormalLps);

// The eight corner points of the voxel grid (voxel centres at the extremes) in LPS.
std::array<picking::Vec3, 8> cornersLps(const VoxelGrid& grid);

}  // namespace render
