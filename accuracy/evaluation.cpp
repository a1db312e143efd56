#include "accuracy/evaluation.h"

#include <algorithm>
#include <cmath>

namespace accuracy {
namespace {

picking::PickOptions optionsFor(picking::Method method, picking::Position position) {
  picking::PickOptions o;
  o.method = method;
  o.position = position;
  return o;
}

// The q-quantile by nearest rank (q = 0.5: the median of an odd count).
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

}  // namespace

std::vector<StudyMethod> studyMethods() {
  using picking::Method;
  using picking::Position;
  return {
      {"wysiwyp", optionsFor(Method::Wysiwyp, Position::Centre), Reference::Nearer},
      {"wysiwyp-front", optionsFor(Method::Wysiwyp, Position::Front), Reference::Front},
      {"wysiwyp-centre", optionsFor(Method::Wysiwyp, Position::Centre), Reference::Centre},
      {"first-hit", optionsFor(Method::FirstHit, Position::Front), Reference::Nearer},
      {"threshold", optionsFor(Method::Threshold, Position::Front), Reference::Nearer},
      {"isovalue", optionsFor(Method::Isovalue, Position::Front), Reference::Nearer},
      {"max-value", optionsFor(Method::MaxValue, Position::Front), Reference::Nearer},
      {"max-contribution", optionsFor(Method::MaxContribution, Position::Front), Reference::Nearer},
  };
}

Outcome score(const StudyCase& c, const picking::PickResult& pick, Reference reference) {
  Outcome o;
  o.hit = pick.hit;
  if (!pick.hit) {
    o.missReason = picking::missReasonText(pick.reason);
    return o;
  }
  o.sMm = pick.s;
  const double toFront = std::abs(pick.s - c.truth.sFrontMm), toCentre = std::abs(pick.s - c.truth.sCentreMm());
  o.errorMm = reference == Reference::Front ? toFront
              : reference == Reference::Centre ? toCentre
                                               : std::min(toFront, toCentre);
  o.within = o.errorMm <= c.toleranceMm;
  return o;
}

StudyResult evaluate(const std::vector<StudyCase>& cases) {
  StudyResult r;
  r.methods = studyMethods();
  for (const StudyCase& c : cases) {
    const picking::Picker picker(c.scene);
    CaseResult cr;
    for (const StudyMethod& m : r.methods) cr.outcomes.push_back(score(c, picker.pick(c.ray, m.options), m.reference));
    r.cases.push_back(std::move(cr));
  }
  std::vector<int> all(cases.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  r.summaries = summarize(r, cases, all);
  return r;
}

std::vector<MethodSummary> summarize(const StudyResult& result, const std::vector<StudyCase>& cases,
                                     const std::vector<int>& subset) {
  std::vector<MethodSummary> out;
  for (std::size_t m = 0; m < result.methods.size(); ++m) {
    MethodSummary s;
    s.key = result.methods[m].key;
    std::vector<double> errors, relative;
    for (int i : subset) {
      const Outcome& o = result.cases[i].outcomes[m];
      ++s.cases;
      if (!o.hit) {
        ++s.misses;
        continue;
      }
      if (o.within) ++s.within;
      errors.push_back(o.errorMm);
      relative.push_back(o.errorMm / cases[i].toleranceMm);
    }
    s.withinShare = s.cases > 0 ? double(s.within) / s.cases : 0;
    s.medianErrorMm = quantile(errors, 0.5);
    s.p90ErrorMm = quantile(errors, 0.9);
    s.maxErrorMm = errors.empty() ? 0 : *std::max_element(errors.begin(), errors.end());
    s.medianErrorTolerances = quantile(relative, 0.5);
    out.push_back(s);
  }
  return out;
}

}  // namespace accuracy
