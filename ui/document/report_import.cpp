#include "ui/document/report_import.h"

#include <algorithm>

namespace ui {
namespace {

core::Vec3 lps(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }

template <typename Item, size_t N>
bool holds(const std::vector<Item>& items, const std::array<core::Vec3, N>& points, const std::string& frame) {
  return std::any_of(items.begin(), items.end(), [&](const Item& i) {
    return i.frameOfReferenceUid == frame &&
           samePoints({i.pointsLps.begin(), i.pointsLps.end()}, {points.begin(), points.end()});
  });
}

std::string nameOr(const std::string& label, const std::string& fallback) { return label.empty() ? fallback : label; }

}  // namespace

ReportImport withReport(const DocumentState& state, const pacs::MeasurementReport& report,
                        const std::string& frameOfReferenceUid) {
  ReportImport out;
  out.state = state;
  DocumentState& s = out.state;
  s.picksHow.resize(s.picks.size(), PickHow{"imported", "file"});
  for (const pacs::SrMeasurement& m : report.measurements) {
    const size_t n = m.pointsLps.size();
    if (m.type == "point" && n == 1) {
      const core::Vec3 p = lps(m.pointsLps[0]);
      if (std::any_of(s.picks.begin(), s.picks.end(), [&](const markups::Point& q) {
            return q.frameOfReferenceUid == frameOfReferenceUid && samePoints({q.positionLps}, {p});
          })) {
        ++out.already;
        continue;
      }
      const std::string label = nameOr(m.label, "P-" + std::to_string(s.picks.size() + 1));
      s.picks.push_back({label, lps(m.pointsLps[0]), "from a measurement report: " + m.concept, frameOfReferenceUid});
      s.picksHow.push_back({"report", "file"});
      ++out.points;
    } else if (m.type == "ruler" && n == 2) {
      const std::array<core::Vec3, 2> ends{lps(m.pointsLps[0]), lps(m.pointsLps[1])};
      if (holds(s.lines, ends, frameOfReferenceUid)) {
        ++out.already;
        continue;
      }
      s.lines.push_back({nameOr(m.label, "L-" + std::to_string(s.lines.size() + 1)),
                         {lps(m.pointsLps[0]), lps(m.pointsLps[1])},
                         frameOfReferenceUid});
      ++out.rulers;
    } else if (m.type == "angle" && n == 3) {
      const std::array<core::Vec3, 3> arms{lps(m.pointsLps[0]), lps(m.pointsLps[1]), lps(m.pointsLps[2])};
      if (holds(s.angles, arms, frameOfReferenceUid)) {
        ++out.already;
        continue;
      }
      s.angles.push_back({nameOr(m.label, "A-" + std::to_string(s.angles.size() + 1)),
                          {lps(m.pointsLps[0]), lps(m.pointsLps[1]), lps(m.pointsLps[2])},
                          frameOfReferenceUid});
      ++out.angles;
    } else if (m.type == "polyline" && n >= 2) {
      markups::Curve curve{nameOr(m.label, "Report curve"), {}, frameOfReferenceUid};
      for (const auto& p : m.pointsLps) curve.pointsLps.push_back(lps(p));
      const auto same = [&](const markups::Curve& c) {
        return c.frameOfReferenceUid == frameOfReferenceUid && samePoints(c.pointsLps, curve.pointsLps);
      };
      const bool shown = s.curveFrameOfReference == frameOfReferenceUid && samePoints(s.curve, curve.pointsLps);
      if (shown || std::any_of(s.otherCurves.begin(), s.otherCurves.end(), same)) {
        ++out.already;
        continue;
      }
      s.otherCurves.push_back(curve);
      ++out.curves;
    } else {
      ++out.skipped;
    }
  }
  return out;
}

}  // namespace ui
