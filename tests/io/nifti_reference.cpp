#include "tests/io/nifti_reference.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace iotest {
namespace {

template <class T>
T field(const unsigned char* header, size_t offset) {
  T v;
  std::memcpy(&v, header + offset, sizeof v);
  return v;
}

template <class T>
void append(const std::vector<unsigned char>& raw, size_t count, double slope, double inter, std::vector<double>& out) {
  for (size_t i = 0; i < count; ++i) {
    T v;
    std::memcpy(&v, raw.data() + i * sizeof(T), sizeof v);
    out.push_back(double(v) * slope + inter);
  }
}

}  // namespace

NiftiReference readNifti(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");  // reads plain and gzip-compressed files alike
  if (!f) throw std::runtime_error("cannot open " + path);
  unsigned char h[352];
  if (gzread(f, h, sizeof h) != int(sizeof h) || field<int32_t>(h, 0) != 348) {
    gzclose(f);
    throw std::runtime_error("not a little-endian NIfTI-1 file: " + path);
  }
  NiftiReference nii;
  for (int i = 0; i < 3; ++i) nii.dims[size_t(i)] = field<int16_t>(h, 42 + 2 * size_t(i));
  nii.dims[3] = std::max<int>(1, field<int16_t>(h, 48));
  const int16_t datatype = field<int16_t>(h, 70);
  const float voxOffset = field<float>(h, 108);
  float slope = field<float>(h, 112);
  const float inter = field<float>(h, 116);
  if (slope == 0) slope = 1;
  for (int i = 0; i < 12; ++i) nii.sformRas[size_t(i)] = field<float>(h, 280 + 4 * size_t(i));
  const size_t count = size_t(nii.dims[0]) * size_t(nii.dims[1]) * size_t(nii.dims[2]);
  const size_t bytes = datatype == 2 ? 1 : (datatype == 4 || datatype == 512) ? 2 : 4;
  gzseek(f, long(voxOffset), SEEK_SET);
  std::vector<unsigned char> raw(count * bytes);
  const int got = gzread(f, raw.data(), unsigned(raw.size()));
  gzclose(f);
  if (got != int(raw.size())) throw std::runtime_error("truncated NIfTI file: " + path);
  switch (datatype) {
    case 2: append<uint8_t>(raw, count, slope, inter, nii.values); break;
    case 4: append<int16_t>(raw, count, slope, inter, nii.values); break;
    case 512: append<uint16_t>(raw, count, slope, inter, nii.values); break;
    case 16: append<float>(raw, count, slope, inter, nii.values); break;
    default: throw std::runtime_error("unsupported NIfTI datatype in " + path);
  }
  return nii;
}

std::array<Point, 8> cornersLps(const NiftiReference& nii) {
  std::array<Point, 8> c{};
  for (int n = 0; n < 8; ++n) {
    const double ijk[3] = {(n & 1) ? nii.dims[0] - 1.0 : 0.0, (n & 2) ? nii.dims[1] - 1.0 : 0.0,
                           (n & 4) ? nii.dims[2] - 1.0 : 0.0};
    for (int r = 0; r < 3; ++r) {
      const double* row = &nii.sformRas[size_t(r) * 4];
      const double ras = row[0] * ijk[0] + row[1] * ijk[1] + row[2] * ijk[2] + row[3];
      c[size_t(n)][size_t(r)] = r < 2 ? -ras : ras;
    }
  }
  return c;
}

std::array<Point, 8> cornersLps(const core::Grid& g) {
  std::array<Point, 8> c{};
  for (int n = 0; n < 8; ++n) {
    const double mm[3] = {((n & 1) ? g.dims[0] - 1.0 : 0.0) * g.spacingMm[0],
                          ((n & 2) ? g.dims[1] - 1.0 : 0.0) * g.spacingMm[1],
                          ((n & 4) ? g.dims[2] - 1.0 : 0.0) * g.spacingMm[2]};
    for (int r = 0; r < 3; ++r) {
      c[size_t(n)][size_t(r)] = g.originLps[size_t(r)] + g.direction[size_t(r) * 3] * mm[0] +
                                g.direction[size_t(r) * 3 + 1] * mm[1] + g.direction[size_t(r) * 3 + 2] * mm[2];
    }
  }
  return c;
}

double cornerSetDistance(const std::array<Point, 8>& a, const std::array<Point, 8>& b) {
  double worst = 0;
  for (const Point& p : a) {
    double nearest = std::numeric_limits<double>::max();
    for (const Point& q : b)
      nearest = std::min(nearest, std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
    worst = std::max(worst, nearest);
  }
  return worst;
}

Stats statsOf(const std::vector<double>& values) {
  Stats s{std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(), 0, 0};
  for (double v : values) {
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
    s.sum += v;
  }
  s.mean = values.empty() ? 0 : s.sum / double(values.size());
  return s;
}

Stats statsOf(const io::Volume& v) {
  std::vector<double> values;
  values.reserve(size_t(v.voxelCount()));
  for (int64_t n = 0; n < v.voxelCount(); ++n) values.push_back(v.valueAt(n));
  return statsOf(values);
}

}  // namespace iotest
