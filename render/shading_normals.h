// The encoded gradient normals VTK's CPU ray caster shades with, computed as VTK 9.1 does.
//
// vtkFixedPointVolumeRayCastMapper builds, whenever shading is on, a 2-byte encoded normal
// and a 1-byte gradient magnitude per voxel (1.5x the voxels of a 16-bit volume). Only
// gradient opacity reads the magnitudes, and the CPU path refuses gradient opacity, so
// render/cpu_ray_caster hands the mapper these normals alone (1.0x). They are bit-equal to
// VTK's own (vtkFixedPointVolumeRayCastMapperComputeCS1CGradients for one-component integer
// data), including its split of the slices into one run per thread, where the last slice of
// each run takes its z difference one-sided: tests/render compare with VTK's tables.
#pragma once
#include "render/ray_cast_voxels.h"

class vtkDirectionEncoder;

namespace render {

// The first slice of run `run` of `runs` in VTK's split of `slices` slices (run == runs: the end).
int shadingRunStart(int run, int runs, int slices);

// Slices [zBegin, zEnd) of the table (one encoded direction per voxel, x fastest; `out` is the
// whole table), as VTK computes them in a run of slices that ends before runEnd. Disjoint
// slices may be computed on several threads at once: `encoder` must be the mapper's kind
// (its encoding is a pure function, safe to call from several threads).
void shadingNormalsOfSlices(const RayCastVoxels& input, int zBegin, int zEnd, int runEnd, vtkDirectionEncoder& encoder,
                            unsigned short* out);

}  // namespace render
