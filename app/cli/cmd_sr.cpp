// sightline-cli sr FILE.dcm --images DIR [--series UID] [--json] [--mrk OUT.mrk.json]
// A DICOM SR Measurement Report, ours or another viewer's, as LPS measurements on the series
// under DIR (pacs/sr_reader.h; docs/pacs.md, "Reading measurement reports"). Runs in
// sightline-imaging: choosing the series takes io's folder scan (GDCM), reading the report
// pacs/ (DCMTK's SR), the markups file markups/.
#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "cli/commands.h"
#include "cli/json_text.h"
#include "cli/number_args.h"
#include "cli/terminal_text.h"
#include "io/series.h"
#include "markups/markups_file.h"
#include "pacs/sr_reader.h"

namespace {

struct SrArgs {
  std::string report, imagesDir, seriesUid, mrkFile;
  bool json = false;
};

SrArgs parse(const cli::Args& args) {
  SrArgs s;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--images") s.imagesDir = cli::flagValue(args, i);
    else if (a == "--series") s.seriesUid = cli::flagValue(args, i);
    else if (a == "--mrk") s.mrkFile = cli::flagValue(args, i);
    else if (a == "--json") s.json = true;
    else if (!a.empty() && a[0] == '-') throw std::runtime_error("unknown option '" + a + "' for sr");
    else if (s.report.empty()) s.report = a;
    else throw std::runtime_error("unexpected argument '" + a + "' (one report FILE.dcm only)");
  }
  if (s.report.empty()) throw std::runtime_error("sr needs the report FILE.dcm");
  if (s.imagesDir.empty()) throw std::runtime_error("sr needs --images DIR (the series the report measures)");
  return s;
}

// --series, else the only series under DIR, else the one the report's evidence names.
const io::SeriesInfo& chooseSeries(const std::vector<io::SeriesInfo>& series, const SrArgs& a) {
  auto withUid = [&](const std::string& uid) {
    return std::find_if(series.begin(), series.end(), [&](const io::SeriesInfo& s) { return s.uid == uid; });
  };
  if (!a.seriesUid.empty()) {
    const auto it = withUid(a.seriesUid);
    if (it == series.end()) throw std::runtime_error("no series with UID " + a.seriesUid + " in " + a.imagesDir);
    return *it;
  }
  if (series.size() == 1) return series.front();
  const io::SeriesInfo* chosen = nullptr;
  int named = 0;
  for (const std::string& uid : pacs::reportEvidenceSeries(a.report)) {
    if (const auto it = withUid(uid); it != series.end()) {
      chosen = &*it;
      ++named;
    }
  }
  if (named != 1) {
    throw std::runtime_error(std::to_string(series.size()) + " series in " + a.imagesDir + " and the report names " +
                             (named == 0 ? "none" : "several") + " of them; choose one with --series UID");
  }
  return *chosen;
}

const char* valueSource(const pacs::SrMeasurement& m) {
  return !m.hasValue ? "none" : m.valueFromPoints ? "points" : "report";
}

std::string jsonReport(const pacs::MeasurementReport& r) {
  cli::JsonWriter w;
  w.beginObject();
  w.key("patient_id");
  w.value(r.patientId);
  w.key("patient_name");
  w.value(r.patientName);
  w.key("study_uid");
  w.value(r.studyUid);
  w.key("frame_of_reference_uid");
  w.value(r.series.frameOfReferenceUid);
  w.key("series_uid");  // the images the measurements were read against
  w.value(r.series.seriesUid);
  w.key("report_series_uid");
  w.value(r.seriesUid);
  w.key("report_sop_instance_uid");
  w.value(r.sopInstanceUid);
  w.key("measurements");
  w.beginArray();
  for (const pacs::SrMeasurement& m : r.measurements) {
    w.beginObject();
    w.key("type");
    w.value(m.type);
    w.key("label");
    w.value(m.label);
    w.key("concept");
    w.value(m.concept);
    w.key("points_lps");
    w.beginArray();
    for (const auto& p : m.pointsLps) {
      w.beginArray();
      for (double c : p) w.value(c);
      w.endArray();
    }
    w.endArray();
    w.key("value");
    w.value(m.value);  // NaN (no value) is written as null
    w.key("unit");
    w.value(m.unit);
    w.key("value_source");
    w.value(valueSource(m));
    if (!m.imageSopInstanceUid.empty()) {
      w.key("image_sop_instance_uid");
      w.value(m.imageSopInstanceUid);
      w.key("image_frame");
      w.value(double(m.imageFrame));
    }
    w.endObject();
  }
  w.endArray();
  w.endObject();
  return w.text();
}

std::string plainLine(const pacs::SrMeasurement& m) {
  std::string line = m.type + " '" + m.label + "'";
  if (m.hasValue) {
    char v[64];
    std::snprintf(v, sizeof v, " %.3f %s", m.value, m.unit.c_str());
    line += v;
    if (m.valueFromPoints) line += " (from its points)";
  }
  line += " at";
  for (const auto& p : m.pointsLps) {
    char xyz[96];
    std::snprintf(xyz, sizeof xyz, " (%.3f, %.3f, %.3f)", p[0], p[1], p[2]);
    line += xyz;
  }
  return cli::terminalSafe(line);
}

core::Vec3 vec(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }

// Rulers as Lines, angles as Angles, points (and MULTIPOINT's) as Fiducial points, open
// polylines as Curves; the closed shapes have no node in the markups model.
markups::Document markupsOf(const pacs::MeasurementReport& r, std::vector<std::string>& left) {
  markups::Document d;
  for (const pacs::SrMeasurement& m : r.measurements) {
    const auto& p = m.pointsLps;
    if (m.type == "point") {
      d.points.push_back({m.label, vec(p[0]), m.concept});
    } else if (m.type == "points") {
      for (size_t i = 0; i < p.size(); ++i) d.points.push_back({m.label + "-" + std::to_string(i + 1), vec(p[i]), m.concept});
    } else if (m.type == "ruler") {
      d.lines.push_back({m.label, {vec(p[0]), vec(p[1])}});
    } else if (m.type == "angle") {
      d.angles.push_back({m.label, {vec(p[0]), vec(p[1]), vec(p[2])}});
    } else if (m.type == "polyline") {
      markups::Curve c;
      c.name = m.label;
      for (const auto& q : p) c.pointsLps.push_back(vec(q));
      d.curves.push_back(c);
    } else {
      left.push_back(m.type + " '" + m.label + "'");
    }
  }
  return d;
}

}  // namespace

int cli::runSr(const Args& args) {
  const SrArgs a = parse(args);
  const std::vector<io::SeriesInfo> series = io::scanFolder(a.imagesDir);
  const io::SeriesInfo& chosen = chooseSeries(series, a);
  const pacs::MeasurementReport report = pacs::readMeasurementReport(a.report, chosen.files);

  // Everything is read and checked; only now is anything written.
  if (!a.mrkFile.empty()) {
    std::vector<std::string> left;
    const markups::Document d = markupsOf(report, left);
    if (d.empty()) throw std::runtime_error("no measurement of the report has a Slicer markup; " + a.mrkFile + " not written");
    markups::writeMarkupsFile(a.mrkFile, d);
    for (const std::string& l : left) {
      std::fprintf(stderr, "warning: %s has no Slicer markup here; not in %s\n", terminalSafe(l).c_str(),
                   terminalSafe(a.mrkFile).c_str());
    }
  }
  if (a.json) {
    std::fputs(jsonReport(report).c_str(), stdout);
  } else {
    for (const pacs::SrMeasurement& m : report.measurements) std::printf("%s\n", plainLine(m).c_str());
  }
  return 0;
}
