// Geometry of the MPR panes, free of Qt and VTK: patient plane axes in radiological
// convention, orientation letters, slice step along a voxel grid (core::Grid maps LPS <-> voxel index).
#pragma once
#include <array>
#include <string>

#include "core/grid.h"
#include "core/vec3.h"

namespace render {

enum class PatientPlane { Axial, Coronal, Sagittal };

// Screen axes of a pane in LPS. right x up points out of the screen, towards the viewer.
// Radiological convention: axial seen from the feet (patient right on screen left,
// anterior up), coronal seen from the front (right on screen left, superior up), sagittal
// seen from the patient's left (anterior on screen left, superior up).
struct PlaneAxes {
  core::Vec3 rightLps;
  core::Vec3 upLps;
  core::Vec3 towardsViewerLps;
};
PlaneAxes planeAxes(PatientPlane plane);

// The direction "next slice" moves along: superior (axial), anterior (coronal), left (sagittal).
core::Vec3 sliceScrollDirection(PatientPlane plane);

using Rgb = std::array<unsigned char, 3>;
// Slicer's colour convention: axial red, coronal green, sagittal yellow.
Rgb planeColour(PatientPlane plane);
constexpr Rgb kPickedPlaneColour{90, 200, 235};

// One crosshair line: the cut of another plane with the pane's, in that plane's colour.
struct CrossLine {
  core::Vec3 directionLps;  // unit, in the pane's plane
  Rgb colour;
};

// Rotation handles sit on each crosshair line, this far from the centre (logical pixels).
constexpr double kRotationHandleOffsetPx = 70;

// "Axial", "Coronal", "Sagittal".
const char* planeName(PatientPlane plane);

// Letters of the patient directions a unit LPS vector points to, strongest first, e.g.
// "L" for (1,0,0), "LA" for a vector 30 degrees from left towards anterior. Components
// below sin(10 deg) of the vector's length are left out.
std::string orientationLetters(const core::Vec3& directionLps);

// One slice along unitNormalLps: the distance that changes the fastest-changing voxel index by
// exactly one, so stepping never skips a voxel plane. For an axis-aligned volume this is the
// spacing along that axis; for a tilted stack it is the true slice distance.
double sliceStepMm(const core::Grid& grid, const core::Vec3& unitNormalLps);

// The voxel axis (0, 1, 2) whose index changes fastest along unitNormalLps: slice numbers count it.
int sliceAxis(const core::Grid& grid, const core::Vec3& unitNormalLps);

}  // namespace render
