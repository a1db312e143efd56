#include "tests/render/trilinear_reference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rendertest {
namespace {

core::Mat3 inverted(const core::Mat3& m) {
  core::Mat3 inv;
  if (!core::inverse(m, inv)) throw std::runtime_error("singular voxel-to-LPS matrix");
  return inv;
}

}  // namespace

Vec3 TrilinearField::index(const Vec3& lps) const { return core::mul(indexFromLps, lps) + indexOffset; }

std::optional<double> TrilinearField::at(const Vec3& lps) const {
  const Vec3 ijk = index(lps);
  std::array<int64_t, 3> base{};
  std::array<double, 3> frac{};
  for (int a = 0; a < 3; ++a) {
    const double max = static_cast<double>(dims[a] - 1);
    if (!(ijk[a] >= -1e-9 && ijk[a] <= max + 1e-9)) return std::nullopt;
    const double c = std::clamp(ijk[a], 0.0, max);
    base[a] = std::min<int64_t>(static_cast<int64_t>(std::floor(c)), std::max<int64_t>(dims[a] - 2, 0));
    frac[a] = c - static_cast<double>(base[a]);
  }
  double sum = 0;
  for (int corner = 0; corner < 8; ++corner) {
    double weight = 1;
    std::array<int64_t, 3> at{};
    for (int a = 0; a < 3; ++a) {
      const bool upper = (corner >> a) & 1;
      at[a] = std::min(base[a] + (upper ? 1 : 0), dims[a] - 1);
      weight *= upper ? frac[a] : 1 - frac[a];
    }
    if (weight != 0) sum += weight * values[static_cast<size_t>(at[0] + dims[0] * (at[1] + dims[1] * at[2]))];
  }
  return sum;
}

double TrilinearField::minValue() const { return *std::min_element(values.begin(), values.end()); }
double TrilinearField::maxValue() const { return *std::max_element(values.begin(), values.end()); }

TrilinearField fieldOf(const io::Volume& v) {
  TrilinearField f;
  f.dims = v.grid.dims;
  const int64_t n = v.voxelCount();
  f.values.resize(static_cast<size_t>(n));
  for (int64_t i = 0; i < n; ++i)
    f.values[static_cast<size_t>(i)] = v.valueAt(i);  // values (HU), as the reslice writes them
  const auto& g = v.grid;
  core::Mat3 m{};  // index -> LPS offset: direction columns scaled by the spacing
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[3 * r + c] = g.direction[3 * r + c] * g.spacingMm[c];
  f.indexFromLps = inverted(m);
  f.indexOffset = -1.0 * core::mul(f.indexFromLps, g.originLps);
  return f;
}

TrilinearField fieldOf(const iotest::NiftiReference& nii) {
  TrilinearField f;
  f.dims = {nii.dims[0], nii.dims[1], nii.dims[2]};
  f.values = nii.values;
  f.values.resize(static_cast<size_t>(f.dims[0] * f.dims[1] * f.dims[2]));
  // ras = S * ijk + t, lps = diag(-1, -1, 1) * ras, so ijk = S^-1 (diag(-1,-1,1) lps - t).
  core::Mat3 s{};
  Vec3 t;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) s[3 * r + c] = nii.sformRas[4 * r + c];
    t[r] = nii.sformRas[4 * r + 3];
  }
  const core::Mat3 inv = inverted(s);
  const core::Mat3 flip{-1, 0, 0, 0, -1, 0, 0, 0, 1};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      double sum = 0;
      for (int k = 0; k < 3; ++k) sum += inv[3 * r + k] * flip[3 * k + c];
      f.indexFromLps[3 * r + c] = sum;
    }
  f.indexOffset = -1.0 * core::mul(inv, t);
  return f;
}

std::optional<double> slabAlongNormal(const TrilinearField& field, const Vec3& lps, const Vec3& unitNormal,
                                      double thicknessMm, double stepMm, render::SlabMode mode) {
  const int steps = std::max(1, static_cast<int>(std::ceil(thicknessMm / stepMm)));
  const bool max = mode == render::SlabMode::Mip;
  double best = max ? -1e300 : 1e300, sum = 0;
  for (int s = 0; s <= steps; ++s) {
    const std::optional<double> v = field.at(lps + (-0.5 * thicknessMm + thicknessMm * s / steps) * unitNormal);
    if (!v) return std::nullopt;
    best = max ? std::max(best, *v) : std::min(best, *v);
    sum += (s == 0 || s == steps ? 0.5 : 1.0) * *v;
  }
  return mode == render::SlabMode::Mean ? sum / steps : best;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  const size_t k = std::min(values.size() - 1, static_cast<size_t>(std::ceil(q * values.size())) - 1);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace rendertest
