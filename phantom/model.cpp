#include "phantom/model.h"

#include <algorithm>

namespace phantom {

Phantom& Phantom::add(Solid solid, double value, std::string name) {
  shapes.push_back({std::move(solid), value, std::move(name)});
  return *this;
}

double Phantom::valueAt(Vec3 pointLps) const {
  for (auto it = shapes.rbegin(); it != shapes.rend(); ++it)
    if (contains(it->solid, pointLps)) return it->value;
  return backgroundValue;
}

std::vector<ShapeSpans> Phantom::spans(const Ray& ray) const {
  std::vector<ShapeSpans> out;
  for (size_t i = 0; i < shapes.size(); ++i) {
    std::vector<Span> s = intersect(shapes[i].solid, ray);
    if (!s.empty()) out.push_back({static_cast<int>(i), shapes[i].name, shapes[i].value, s});
  }
  return out;
}

std::vector<Segment> Phantom::profile(const Ray& ray, double lengthMm) const {
  if (norm(ray.direction) == 0 || !(lengthMm > 0)) return {};
  std::vector<double> cuts{0.0, lengthMm};
  for (const ShapeSpans& s : spans(ray))
    for (Span span : s.spans)
      for (double t : {span.entryMm, span.exitMm})
        if (t > 0 && t < lengthMm) cuts.push_back(t);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());

  const Vec3 dir = normalized(ray.direction);
  std::vector<Segment> out;
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    // Between two consecutive boundaries the value is constant: sample the middle.
    const double mid = 0.5 * (cuts[i] + cuts[i + 1]);
    const double value = valueAt(ray.originLps + mid * dir);
    if (!out.empty() && out.back().value == value)
      out.back().endMm = cuts[i + 1];
    else
      out.push_back({cuts[i], cuts[i + 1], value});
  }
  return out;
}

int Phantom::find(const std::string& name) const {
  for (size_t i = 0; i < shapes.size(); ++i)
    if (shapes[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace phantom
