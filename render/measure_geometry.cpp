#include "render/measure_geometry.h"

#include <cmath>

namespace render {
namespace {

// Where the label sits on the whole measurement: a ruler's middle, an angle's vertex.
core::Vec3 labelPoint(const std::vector<core::Vec3>& p) {
  if (p.size() == 2) return 0.5 * (p[0] + p[1]);
  return p.size() >= 3 ? p[1] : p[0];
}

}  // namespace

MeasureGeometry wholeMeasure(const std::vector<core::Vec3>& points, const std::string& label, int grabbed) {
  MeasureGeometry g;
  g.label = label;
  g.points = points;
  for (size_t i = 1; i < points.size(); ++i) g.segments.push_back({points[i - 1], points[i]});
  if (!points.empty()) g.labelAt = labelPoint(points);
  if (grabbed >= 0 && size_t(grabbed) < points.size()) g.grabbed = points[size_t(grabbed)];
  return g;
}

MeasureGeometry measureOnPlane(const std::vector<core::Vec3>& points, const std::string& label,
                               const core::Vec3& planePoint, const core::Vec3& planeNormal, double toleranceMm,
                               int grabbed) {
  MeasureGeometry g;
  g.label = label;
  const core::Vec3 n = normalized(planeNormal);
  const auto distance = [&](const core::Vec3& p) { return dot(p - planePoint, n); };
  const auto project = [&](const core::Vec3& p) { return p - distance(p) * n; };
  const auto near = [&](const core::Vec3& p) { return std::abs(distance(p)) <= toleranceMm; };
  for (size_t i = 1; i < points.size(); ++i) {
    const core::Vec3 a = points[i - 1], b = points[i];
    const double da = distance(a), db = distance(b);
    if (near(a) && near(b)) {
      g.segments.push_back({project(a), project(b)});
    } else if ((da < 0) != (db < 0) && da != db) {
      g.points.push_back(a + (da / (da - db)) * (b - a));  // the crossing, exactly on the plane
    }
  }
  // Markers at the measurement's own points that lie on the slice (the vertex first, so the
  // label of an angle sits at its vertex when the vertex is shown).
  std::vector<size_t> order;
  if (points.size() == 3) order = {1, 0, 2};
  else for (size_t i = 0; i < points.size(); ++i) order.push_back(i);
  std::vector<core::Vec3> own;
  for (size_t i : order)
    if (near(points[i])) own.push_back(project(points[i]));
  g.points.insert(g.points.begin(), own.begin(), own.end());
  if (!own.empty()) {
    // A whole ruler on the slice keeps its label at its middle.
    g.labelAt = points.size() == 2 && own.size() == 2 ? project(labelPoint(points)) : own.front();
  } else if (!g.points.empty()) {
    g.labelAt = g.points.front();  // only crossings: label the first
  }
  if (grabbed >= 0 && size_t(grabbed) < points.size() && near(points[size_t(grabbed)]))
    g.grabbed = project(points[size_t(grabbed)]);
  return g;
}

}  // namespace render
