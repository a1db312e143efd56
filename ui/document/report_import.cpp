#include "ui/document/report_import.h"

namespace ui {
namespace {

core::Vec3 lps(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }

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
      const std::string label = nameOr(m.label, "P-" + std::to_string(s.picks.size() + 1));
      s.picks.push_back({label, lps(m.pointsLps[0]), "from a measurement report: " + m.concept, frameOfReferenceUid});
      s.picksHow.push_back({"report", "file"});
      ++out.points;
    } else if (m.type == "ruler" && n == 2) {
      s.lines.push_back({nameOr(m.label, "L-" + std::to_string(s.lines.size() + 1)),
                         {lps(m.pointsLps[0]), lps(m.pointsLps[1])},
                         frameOfReferenceUid});
      ++out.rulers;
    } else if (m.type == "angle" && n == 3) {
      s.angles.push_back({nameOr(m.label, "A-" + std::to_string(s.angles.size() + 1)),
                          {lps(m.pointsLps[0]), lps(m.pointsLps[1]), lps(m.pointsLps[2])},
                          frameOfReferenceUid});
      ++out.angles;
    } else if (m.type == "polyline" && n >= 2) {
      markups::Curve curve{nameOr(m.label, "Report curve"), {}, frameOfReferenceUid};
      for (const auto& p : m.pointsLps) curve.pointsLps.push_back(lps(p));
      s.otherCurves.push_back(curve);
      ++out.curves;
    } else {
      ++out.skipped;
    }
  }
  return out;
}

}  // namespace ui
