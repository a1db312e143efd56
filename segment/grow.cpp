#include "segment/grow.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <stdexcept>

namespace segment {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + long(mid), v.end());
  double m = v[mid];
  if (v.size() % 2 == 0) m = 0.5 * (m + *std::max_element(v.begin(), v.begin() + long(mid)));
  return m;
}

// Trilinear value at a continuous index, clamped to the voxel-centre box.
double linearValue(const core::VolumeView& view, core::Vec3 c) {
  const auto& d = view.grid.dims;
  double x[3] = {c.x, c.y, c.z};
  int64_t i0[3];
  double f[3];
  for (int a = 0; a < 3; ++a) {
    x[a] = std::clamp(x[a], 0.0, double(d[a] - 1));
    i0[a] = std::min<int64_t>(int64_t(std::floor(x[a])), std::max<int64_t>(0, d[a] - 2));
    f[a] = d[a] > 1 ? x[a] - double(i0[a]) : 0.0;
  }
  double sum = 0;
  for (int corner = 0; corner < 8; ++corner) {
    double w = 1;
    int64_t idx[3];
    for (int a = 0; a < 3; ++a) {
      const int bit = (corner >> a) & 1;
      w *= bit ? f[a] : 1 - f[a];
      idx[a] = std::min<int64_t>(i0[a] + bit, d[a] - 1);
    }
    if (w == 0) continue;
    sum += w * valueAt(view, idx[0] + d[0] * (idx[1] + d[1] * idx[2]));
  }
  return sum;
}

struct FreeDeleter {
  void operator()(uint8_t* p) const { std::free(p); }
};

// Voxel flags during a grow; calloc'd so untouched pages of a large volume cost nothing.
enum : uint8_t { kTested = 1, kCore = 2, kComponent = 4, kLabel = 8 };

struct Offset {
  int64_t di, dj, dk, linear;
  double distanceMm;
};

std::vector<Offset> ballOffsets(const core::Grid& g, double radiusMm, std::array<int64_t, 3>& reach) {
  std::vector<Offset> out;
  const double s[3] = {g.spacingMm.x, g.spacingMm.y, g.spacingMm.z};
  for (int a = 0; a < 3; ++a) reach[a] = radiusMm > 0 ? int64_t(std::floor(radiusMm / s[a])) : 0;
  for (int64_t k = -reach[2]; k <= reach[2]; ++k)
    for (int64_t j = -reach[1]; j <= reach[1]; ++j)
      for (int64_t i = -reach[0]; i <= reach[0]; ++i) {
        if (i == 0 && j == 0 && k == 0) continue;
        const double dmm = std::sqrt(i * i * s[0] * s[0] + j * j * s[1] * s[1] + k * k * s[2] * s[2]);
        if (dmm <= radiusMm * (1 + 1e-9)) out.push_back({i, j, k, i + g.dims[0] * (j + g.dims[1] * k), dmm});
      }
  // Nearest first: a voxel near the edge fails its core test on the first offsets.
  std::sort(out.begin(), out.end(), [](const Offset& a, const Offset& b) { return a.distanceMm < b.distanceMm; });
  return out;
}

class Grower {
 public:
  Grower(const core::VolumeView& view, ValueRange range, double radiusMm, const std::atomic<bool>* cancel)
      : view_(view), d_(view.grid.dims), range_(range), cancel_(cancel) {
    offsets_ = ballOffsets(view.grid, radiusMm, reach_);
    state_.reset(static_cast<uint8_t*>(std::calloc(size_t(view.grid.voxelCount()), 1)));
    if (!state_) throw std::runtime_error("not enough memory to grow a segment on this volume");
  }

  bool inRange(int64_t n) const {
    const double v = valueAt(view_, n);
    return v >= range_.lo && v <= range_.hi;
  }

  bool isCore(int64_t i, int64_t j, int64_t k) {
    const int64_t n = i + d_[0] * (j + d_[1] * k);
    uint8_t& s = state_.get()[n];
    if (s & kTested) return s & kCore;
    s |= kTested;
    if (!inRange(n)) return false;
    const bool interior = i >= reach_[0] && i < d_[0] - reach_[0] && j >= reach_[1] && j < d_[1] - reach_[1] &&
                          k >= reach_[2] && k < d_[2] - reach_[2];
    for (const Offset& o : offsets_) {
      if (!interior && !inside(i + o.di, j + o.dj, k + o.dk)) return false;  // beyond the volume: background
      if (!inRange(n + o.linear)) return false;
    }
    s |= kCore;
    return true;
  }

  bool inside(int64_t i, int64_t j, int64_t k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < d_[0] && j < d_[1] && k < d_[2];
  }

  // The nearest core voxel to a continuous index, within `searchVoxels` per axis; -1: none.
  int64_t startNear(core::Vec3 c, int64_t searchVoxels) {
    const double s[3] = {view_.grid.spacingMm.x, view_.grid.spacingMm.y, view_.grid.spacingMm.z};
    const int64_t ci[3] = {int64_t(std::lround(c.x)), int64_t(std::lround(c.y)), int64_t(std::lround(c.z))};
    struct Candidate {
      double d2;
      int64_t i, j, k;
    };
    std::vector<Candidate> cand;
    for (int64_t k = ci[2] - searchVoxels; k <= ci[2] + searchVoxels; ++k)
      for (int64_t j = ci[1] - searchVoxels; j <= ci[1] + searchVoxels; ++j)
        for (int64_t i = ci[0] - searchVoxels; i <= ci[0] + searchVoxels; ++i) {
          if (!inside(i, j, k)) continue;
          const double dx = (i - c.x) * s[0], dy = (j - c.y) * s[1], dz = (k - c.z) * s[2];
          cand.push_back({dx * dx + dy * dy + dz * dz, i, j, k});
        }
    std::sort(cand.begin(), cand.end(), [](const Candidate& a, const Candidate& b) { return a.d2 < b.d2; });
    for (const Candidate& x : cand)
      if (isCore(x.i, x.j, x.k)) return x.i + d_[0] * (x.j + d_[1] * x.k);
    return -1;
  }

  // The 6-connected core component of `start`, dilated by the ball within the range.
  std::vector<int64_t> growFrom(int64_t start, Box& box) {
    uint8_t* st = state_.get();
    std::vector<int64_t> component{start};
    st[start] |= kComponent;
    const int64_t plane = d_[0] * d_[1];
    for (size_t q = 0; q < component.size(); ++q) {
      if (q % kPollEvery == 0) poll();
      const int64_t n = component[q];
      const int64_t k = n / plane, j = (n % plane) / d_[0], i = n % d_[0];
      const int64_t nb[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k}, {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
      for (const auto& p : nb) {
        if (!inside(p[0], p[1], p[2])) continue;
        const int64_t m = p[0] + d_[0] * (p[1] + d_[1] * p[2]);
        if (st[m] & kComponent) continue;
        if (isCore(p[0], p[1], p[2])) {
          st[m] |= kComponent;
          component.push_back(m);
        }
      }
    }
    std::vector<int64_t> labelled;
    labelled.reserve(component.size() * 2);
    for (const int64_t n : component) {
      st[n] |= kLabel;
      labelled.push_back(n);
    }
    if (!offsets_.empty()) {
      for (size_t q = 0; q < component.size(); ++q) {
        if (q % kPollEvery == 0) poll();
        const int64_t n = component[q];
        const int64_t k = n / plane, j = (n % plane) / d_[0], i = n % d_[0];
        bool boundary = false;
        const int64_t nb[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k}, {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
        for (const auto& p : nb)
          if (!inside(p[0], p[1], p[2]) || !(st[p[0] + d_[0] * (p[1] + d_[1] * p[2])] & kComponent)) boundary = true;
        if (!boundary) continue;
        for (const Offset& o : offsets_) {
          if (!inside(i + o.di, j + o.dj, k + o.dk)) continue;
          const int64_t m = n + o.linear;
          if ((st[m] & kLabel) || !inRange(m)) continue;
          st[m] |= kLabel;
          labelled.push_back(m);
        }
      }
    }
    // One 6-neighbour step within the range: the opening also trims the noisy edge's
    // one-voxel bumps, which belong to the structure (one voxel cannot cross a neck or shell
    // the core stopped at).
    if (!offsets_.empty()) {
      const size_t grown = labelled.size();
      for (size_t q = 0; q < grown; ++q) {
        if (q % kPollEvery == 0) poll();
        const int64_t n = labelled[q];
        const int64_t k = n / plane, j = (n % plane) / d_[0], i = n % d_[0];
        const int64_t nb[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k}, {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
        for (const auto& p : nb) {
          if (!inside(p[0], p[1], p[2])) continue;
          const int64_t m = p[0] + d_[0] * (p[1] + d_[1] * p[2]);
          if ((st[m] & kLabel) || !inRange(m)) continue;
          st[m] |= kLabel;
          labelled.push_back(m);
        }
      }
    }
    box = Box{{d_[0], d_[1], d_[2]}, {0, 0, 0}};
    for (const int64_t n : labelled) {
      const int64_t c[3] = {n % d_[0], (n % plane) / d_[0], n / plane};
      for (int a = 0; a < 3; ++a) {
        box.lo[a] = std::min(box.lo[a], c[a]);
        box.hi[a] = std::max(box.hi[a], c[a] + 1);
      }
    }
    return labelled;
  }

  const std::array<int64_t, 3>& reach() const { return reach_; }

 private:
  static constexpr size_t kPollEvery = 1 << 16;  // voxels between two looks at the cancel flag
  void poll() const {
    if (cancel_ && cancel_->load(std::memory_order_relaxed)) throw Cancelled();
  }

  const core::VolumeView& view_;
  std::array<int64_t, 3> d_;
  ValueRange range_;
  const std::atomic<bool>* cancel_;
  std::vector<Offset> offsets_;
  std::array<int64_t, 3> reach_{0, 0, 0};
  std::unique_ptr<uint8_t, FreeDeleter> state_;
};

// The contiguous run of values around m where the TF's opacity is above zero.
void limitToVisibleRun(const picking::TransferFunction& tf, double m, ValueRange& r) {
  const auto& pts = tf.scalarOpacity.points;
  if (pts.empty() || !(tf.scalarOpacity(m) > 0)) return;
  const double span = std::max(1e-9, pts.back()[0] - pts.front()[0]);
  const double step = span / 4000;
  double lo = m, hi = m;
  while (lo > r.lo && tf.scalarOpacity(lo - step) > 0) lo -= step;
  while (hi < r.hi && tf.scalarOpacity(hi + step) > 0) hi += step;
  r.lo = std::max(r.lo, lo);
  r.hi = std::min(r.hi, hi);
}

}  // namespace

bool insideGrid(const core::Grid& grid, const core::Vec3& lps, core::Vec3* index) {
  const core::Vec3 c = grid.lpsToIndex(lps);
  if (index) *index = c;
  for (int a = 0; a < 3; ++a)
    if (!(c[a] >= -0.5 && c[a] <= double(grid.dims[a]) - 0.5)) return false;
  return true;
}

std::vector<double> valuesAlongRay(const core::VolumeView& view, const picking::Ray& ray, double s0, double s1) {
  const core::Vec3 u = core::normalized(ray.direction);
  const auto& sp = view.grid.spacingMm;
  const double h = 0.5 * std::min({sp.x, sp.y, sp.z});
  std::vector<double> out;
  for (double s = s0; s <= s1 + 1e-9; s += h) {
    const core::Vec3 p = ray.originLps + s * u;
    core::Vec3 c;
    if (insideGrid(view.grid, p, &c)) out.push_back(linearValue(view, c));
  }
  return out;
}

RangeEstimate estimateRange(const core::VolumeView& view, const core::Vec3& seedLps,
                            const std::vector<double>& intervalValues, const picking::TransferFunction* tf) {
  core::Vec3 c;
  if (!insideGrid(view.grid, seedLps, &c)) throw std::invalid_argument("the seed lies outside the volume");
  const auto& d = view.grid.dims;
  const int64_t ci[3] = {std::clamp<int64_t>(std::lround(c.x), 0, d[0] - 1),
                         std::clamp<int64_t>(std::lround(c.y), 0, d[1] - 1),
                         std::clamp<int64_t>(std::lround(c.z), 0, d[2] - 1)};
  auto cube = [&](int64_t r) {
    std::vector<double> v;
    for (int64_t k = std::max<int64_t>(0, ci[2] - r); k <= std::min(d[2] - 1, ci[2] + r); ++k)
      for (int64_t j = std::max<int64_t>(0, ci[1] - r); j <= std::min(d[1] - 1, ci[1] + r); ++j)
        for (int64_t i = std::max<int64_t>(0, ci[0] - r); i <= std::min(d[0] - 1, ci[0] + r); ++i) {
          const double x = valueAt(view, i + d[0] * (j + d[1] * k));
          if (std::isfinite(x)) v.push_back(x);
        }
    return v;
  };
  RangeEstimate e;
  if (intervalValues.size() >= 4) {
    // The middle half of the picked interval: its plateau, away from the ramps at either end.
    const size_t n = intervalValues.size();
    e.plateau = median(std::vector<double>(intervalValues.begin() + long(n / 4), intervalValues.begin() + long(n - n / 4)));
  } else {
    e.plateau = median(cube(1));
  }
  if (!std::isfinite(e.plateau)) throw std::runtime_error("the seed's value is not a number");
  const double m = e.plateau;
  {
    std::vector<double> v = cube(2), dev;
    const double med = median(v);
    for (double x : v) dev.push_back(std::fabs(x - med));
    e.noiseSigma = 1.4826 * median(dev);
  }
  const double departure = std::max(5 * e.noiseSigma, 1.0);

  // 26 probes from the seed: where the value leaves m by more than 5 sigma, and the level
  // 1.5-3.5 mm beyond (past the edge's ramp): the surroundings on that side.
  const core::Mat4 M = view.grid.indexToLpsMatrix();
  const auto& sp = view.grid.spacingMm;
  const double h = 0.5 * std::min({sp.x, sp.y, sp.z});
  std::vector<double> darker, brighter;
  for (int a = -1; a <= 1; ++a)
    for (int b = -1; b <= 1; ++b)
      for (int cc = -1; cc <= 1; ++cc) {
        if (a == 0 && b == 0 && cc == 0) continue;
        const core::Vec3 stepLps{M[0] * a + M[1] * b + M[2] * cc, M[4] * a + M[5] * b + M[6] * cc,
                                 M[8] * a + M[9] * b + M[10] * cc};
        const double len = core::norm(stepLps);
        const core::Vec3 stepIdx = (h / len) * core::Vec3{double(a), double(b), double(cc)};
        auto at = [&](double t) -> std::optional<double> {
          const core::Vec3 q = c + (t / h) * stepIdx;
          for (int ax = 0; ax < 3; ++ax)
            if (q[ax] < 0 || q[ax] > double(d[ax] - 1)) return std::nullopt;
          return linearValue(view, q);
        };
        double t0 = -1;
        for (double t = 0; t <= 50; t += h) {
          const auto v = at(t), w = at(t + h);
          if (!v || !w) break;
          if (std::fabs(*v - m) > departure && std::fabs(*w - m) > departure && ((*v > m) == (*w > m))) {
            t0 = t;
            break;
          }
        }
        if (t0 < 0) continue;
        std::vector<double> beyond;
        for (double t = t0 + 1.5; t <= t0 + 3.5; t += h)
          if (const auto v = at(t)) beyond.push_back(*v);
        if (beyond.empty()) continue;
        const double level = median(beyond);
        if (level < m - departure) darker.push_back(level);
        else if (level > m + departure) brighter.push_back(level);
      }
  e.darker = median(darker);
  e.brighter = median(brighter);
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  if (!darker.empty()) {
    lo = 0.5 * (m + e.darker);
    hi = std::min(hi, m + (m - lo));
  }
  if (!brighter.empty()) {
    const double half = 0.5 * (m + e.brighter);
    hi = std::min(hi, half);
    lo = std::max(lo, m - (half - m));
  }
  if (!std::isfinite(lo)) lo = m - std::max(6 * e.noiseSigma, departure);
  if (!std::isfinite(hi)) hi = m + std::max(6 * e.noiseSigma, departure);
  e.range = {lo, hi};
  if (tf) limitToVisibleRun(*tf, m, e.range);
  return e;
}

GrowResult grow(const core::VolumeView& view, const core::Vec3& seedLps, const GrowOptions& options) {
  if (!view.voxels || view.grid.voxelCount() <= 0) throw std::invalid_argument("the volume holds no voxels");
  core::Vec3 c;
  if (!insideGrid(view.grid, seedLps, &c)) throw std::invalid_argument("the seed lies outside the volume");
  GrowResult out;
  out.seedLps = seedLps;
  if (options.range) {
    out.estimate.range = *options.range;
    out.estimate.plateau = 0.5 * (options.range->lo + options.range->hi);
  } else {
    out.estimate = estimateRange(view, seedLps, {}, options.tf);
  }
  const auto& sp = view.grid.spacingMm;
  const double minSpacing = std::min({sp.x, sp.y, sp.z});
  double r = options.openingRadiusMm >= 0 ? options.openingRadiusMm : std::max({1.5, sp.x, sp.y, sp.z});
  // A structure thinner than the opening has no core at the seed: halve the radius until it has.
  for (;;) {
    Grower g(view, out.estimate.range, r, options.cancel);
    const int64_t search = std::max({g.reach()[0], g.reach()[1], g.reach()[2]}) + 2;
    const int64_t start = g.startNear(c, search);
    if (start >= 0) {
      const std::vector<int64_t> labelled = g.growFrom(start, out.box);
      out.labels = LabelMap(view.grid);
      for (const int64_t n : labelled) out.labels.voxels[size_t(n)] = options.label;
      out.voxels = int64_t(labelled.size());
      out.openingRadiusMm = r;
      return out;
    }
    if (r == 0) break;
    r = r / 2 < 0.5 * minSpacing ? 0 : r / 2;
  }
  throw std::runtime_error("no voxel near the seed has a value within the range");
}

GrowResult growFromPick(const picking::Scene& scene, const picking::Ray& ray, const picking::PickResult& pick,
                        GrowOptions options) {
  if (!pick.hit) throw std::runtime_error(std::string("the ray picks nothing: ") + picking::missReasonText(pick.reason));
  const std::vector<double> values = valuesAlongRay(scene.volume, ray, pick.sFront, pick.sBack);
  if (!options.tf) options.tf = &scene.tf;
  if (options.range) return grow(scene.volume, pick.centreLps, options);
  const RangeEstimate e = estimateRange(scene.volume, pick.centreLps, values, options.tf);
  options.range = e.range;
  GrowResult r = grow(scene.volume, pick.centreLps, options);
  r.estimate = e;
  return r;
}

}  // namespace segment
