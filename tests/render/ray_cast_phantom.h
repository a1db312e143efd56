// The phantom the CPU ray caster's tests draw and build tables of.
#pragma once
#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace {

// A ball and a slab in noise, beside a uniform band, on an anisotropic grid whose slice count splits unevenly
// between threads, in the scalar type T.
template <class T>
vtkSmartPointer<vtkImageData> phantom(int scalarType, double lo, double hi, int nx = 41, int ny = 33, int nz = 23) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->SetSpacing(0.7, 0.9, 2.5);
  image->AllocateScalars(scalarType, 1);
  T* v = static_cast<T*>(image->GetScalarPointer());
  std::mt19937 noise(7);
  std::normal_distribution<double> n(0.0, 0.04 * (hi - lo));
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const double r = std::hypot((x - 20) * 0.7, (y - 15) * 0.9, (z - 11) * 2.5);
        double s = lo + (hi - lo) * (r < 9 ? 0.8 : (y > 26 ? 0.5 : 0.1)) + n(noise);
        s = std::min(hi, std::max(lo, s));
        if (x < 8) s = lo + 0.3 * (hi - lo);  // a uniform band: no gradient there
        v[(z * ny + y) * nx + x] = static_cast<T>(std::lround(s));
      }
  return image;
}

}  // namespace
