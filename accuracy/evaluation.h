// Runs every study method on every case and scores it against the truth.
//
// Scoring rule (docs/accuracy.md): a pick is within tolerance when its distance along the
// ray to the dominant structure's front or centre (whichever is nearer; both are valid
// uses: a point on a surface, a slice through a structure) is at most the case's
// tolerance. "wysiwyp-front" and "wysiwyp-centre" are scored strictly against their own
// reference. A method that reports no hit is outside tolerance.
#pragma once
#include <string>
#include <vector>

#include "picking/pick.h"
#include "accuracy/study_case.h"

namespace accuracy {

enum class Reference { Nearer, Front, Centre };

struct StudyMethod {
  std::string key;  // JSON key: "wysiwyp", "first-hit", ...
  picking::PickOptions options;
  Reference reference = Reference::Nearer;
};

// wysiwyp (the product default: centre, nearer rule), wysiwyp-front, wysiwyp-centre, then
// first-hit, threshold (A > 0.5), isovalue (0.05), max-value, max-contribution.
std::vector<StudyMethod> studyMethods();

struct Outcome {
  bool hit = false;
  std::string missReason;  // when !hit
  double sMm = 0;          // the pick's ray parameter
  double errorMm = 0;      // distance to the reference point (when hit)
  bool within = false;
};

struct CaseResult {
  std::vector<Outcome> outcomes;  // one per studyMethods() entry
};

struct MethodSummary {
  std::string key;
  int cases = 0, within = 0, misses = 0;
  double withinShare = 0;
  // Over the hits: error in mm, and error relative to the case's tolerance.
  double medianErrorMm = 0, p90ErrorMm = 0, maxErrorMm = 0;
  double medianErrorTolerances = 0;
};

struct StudyResult {
  std::vector<StudyMethod> methods;
  std::vector<CaseResult> cases;  // parallel to the cases evaluated
  std::vector<MethodSummary> summaries;  // parallel to methods
};

Outcome score(const StudyCase& c, const picking::PickResult& pick, Reference reference);
StudyResult evaluate(const std::vector<StudyCase>& cases);
// Summaries over a subset of the cases (e.g. one category); indices into `cases`.
std::vector<MethodSummary> summarize(const StudyResult& result, const std::vector<StudyCase>& cases,
                                     const std::vector<int>& subset);

}  // namespace accuracy
