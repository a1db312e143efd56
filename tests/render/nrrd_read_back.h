// Reading `sightline-cli reslice`'s NRRD back through ITK (io's volume-file reader), a peer
// of Sightline's own writer, and the LPS centre of each of its pixels from that header.
#pragma once
#include <memory>
#include <string>

#include "io/series.h"
#include "core/vec3.h"

namespace rendertest {

struct ReadBack {
  io::SeriesInfo info;
  std::shared_ptr<io::Volume> volume;
  core::Vec3 axis(int a) const;                 // LPS step of index axis a (mm)
  core::Vec3 pixelLps(int col, int row) const;  // centre of sample (col, row, 0)
  float at(int col, int row) const;
};

ReadBack readNrrd(const std::string& path);

}  // namespace rendertest
