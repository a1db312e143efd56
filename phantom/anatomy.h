// The built-in demo study: a contrast-enhanced abdominal CT in Hounsfield units.
#pragma once
#include "phantom/voxelize.h"

namespace phantom {

// Air outside; body with subcutaneous fat; lung bases, heart, liver (with a hypodense
// lesion), gallbladder, spleen, stomach, bowel gas, kidneys (cortex, medulla, a cyst) in
// perirenal fat, bladder; contrast aorta with branches, iliac arteries and IVC; vertebrae,
// ribs and iliac bones. docs/phantom.md lists every structure and its value.
Phantom demoAnatomy();

// 256 x 256 x 160 voxels of 1.5 x 1.5 x 2 mm (a 384 mm field of view, 320 mm long),
// axial, identity direction, voxel centres from (-191.25, -191.25, -159) mm.
core::Grid demoGrid();

// The same field of view (384 x 384 x 320 mm, voxel centres half a voxel inside) at another
// matrix size, e.g. {512, 512, 300} for a benchmark series (0.75 x 0.75 x 1.0667 mm).
core::Grid demoFieldOfView(std::array<int, 3> dims);

// demoAnatomy() on demoGrid(), int16 HU, 2x2x2 supersampled edges, noise sigma 8 HU
// (seed 2026): the volume the GUI shows and `sightline-cli demo` writes.
Voxels demoStudy();

// The axis of the aorta (radius 12 mm, from z = 400 down to its bifurcation) and of one
// iliac artery (radius 7 mm) as polyline vertices: top, bifurcation, iliac end.
std::vector<Vec3> demoAortoIliacAxis(bool left);

}  // namespace phantom
