// sightline-cli info DIR [--json] [--stats]: the image series found under DIR.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "cli/commands.h"
#include "cli/terminal_text.h"
#include "io/series.h"

namespace {

struct Stats {
  double min = 0, max = 0, mean = 0;
};

// Of the values: the voxels' extremes and mean through the volume's rescale (a positive slope).
template <class T>
Stats statsOf(const io::VoxelVector<T>& v, const io::Rescale& r) {
  Stats s;
  if (v.empty()) return s;
  double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest(), sum = 0;
  for (T x : v) {
    lo = std::min(lo, double(x));
    hi = std::max(hi, double(x));
    sum += double(x);
  }
  return {r.value(lo), r.value(hi), r.value(sum / double(v.size()))};
}


template <class T, size_t N>
QJsonArray jsonArray(const std::array<T, N>& a) {
  QJsonArray out;
  for (T x : a) out.append(double(x));
  return out;
}

QJsonObject seriesJson(const io::SeriesInfo& s, const Stats* stats) {
  QJsonObject o;
  o["uid"] = QString::fromStdString(s.uid);
  o["description"] = QString::fromStdString(s.description);
  o["modality"] = QString::fromStdString(s.modality);
  o["dimensions"] = jsonArray(s.grid.dims);
  o["spacing"] = QJsonArray{s.grid.spacingMm.x, s.grid.spacingMm.y, s.grid.spacingMm.z};
  o["origin"] = QJsonArray{s.grid.originLps.x, s.grid.originLps.y, s.grid.originLps.z};
  o["direction"] = jsonArray(s.grid.direction);
  o["images"] = s.images;
  o["voxel_type"] = core::voxelTypeName(s.voxelType);
  o["rescale"] = QJsonObject{{"slope", s.rescale.slope}, {"intercept", s.rescale.intercept}};
  QJsonArray warnings;
  for (const auto& w : s.warnings) warnings.append(QString::fromStdString(w));
  o["warnings"] = warnings;
  if (stats) o["stats"] = QJsonObject{{"min", stats->min}, {"max", stats->max}, {"mean", stats->mean}};
  return o;
}

void printText(const io::SeriesInfo& s, const Stats* stats) {
  const auto& g = s.grid;
  // Header strings are untrusted: escaped, so an ESC byte in a header cannot reach the terminal.
  std::printf("series %s\n", cli::terminalSafe(s.uid).c_str());
  std::printf("  description: %s\n  modality:    %s\n  images:      %d\n", cli::terminalSafe(s.description).c_str(),
              cli::terminalSafe(s.modality).c_str(), s.images);
  std::printf("  dimensions:  %lld x %lld x %lld\n", static_cast<long long>(g.dims[0]),
              static_cast<long long>(g.dims[1]), static_cast<long long>(g.dims[2]));
  std::printf("  spacing:     %.6g %.6g %.6g mm\n", g.spacingMm[0], g.spacingMm[1], g.spacingMm[2]);
  std::printf("  origin:      %.6g %.6g %.6g mm (LPS)\n", g.originLps[0], g.originLps[1], g.originLps[2]);
  std::printf("  direction:   [%.6g %.6g %.6g; %.6g %.6g %.6g; %.6g %.6g %.6g]\n", g.direction[0], g.direction[1],
              g.direction[2], g.direction[3], g.direction[4], g.direction[5], g.direction[6], g.direction[7],
              g.direction[8]);
  std::printf("  voxels:      %s, value = voxel * %.10g %c %.10g\n", core::voxelTypeName(s.voxelType), s.rescale.slope,
              s.rescale.intercept < 0 ? '-' : '+', std::abs(s.rescale.intercept));
  if (stats) std::printf("  stats:       min %.6g  max %.6g  mean %.6g\n", stats->min, stats->max, stats->mean);
  for (const auto& w : s.warnings) std::printf("  warning:     %s\n", cli::terminalSafe(w).c_str());
}

}  // namespace

int cli::runInfo(const Args& args) {
  std::string dir;
  bool json = false, stats = false;
  for (const std::string& a : args) {
    if (a == "--json") {
      json = true;
    } else if (a == "--stats") {
      stats = true;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "error: unknown option '%s' (usage: info DIR [--json] [--stats])\n", a.c_str());
      return 2;
    } else if (dir.empty()) {
      dir = a;
    } else {
      std::fprintf(stderr, "error: more than one DIR given (usage: info DIR [--json] [--stats])\n");
      return 2;
    }
  }
  if (dir.empty()) {
    std::fprintf(stderr, "error: missing DIR (usage: info DIR [--json] [--stats])\n");
    return 2;
  }
  const std::vector<io::SeriesInfo> series = io::scanFolder(dir);
  QJsonArray list;
  for (const io::SeriesInfo& s : series) {
    Stats st;
    if (stats) {
      const auto v = io::loadSeries(s);
      st = v->type == core::VoxelType::Int16 ? statsOf(v->int16Voxels, v->rescale) : statsOf(v->floatVoxels, v->rescale);
    }
    if (json) {
      list.append(seriesJson(s, stats ? &st : nullptr));
    } else {
      printText(s, stats ? &st : nullptr);
    }
  }
  if (json) {
    const QJsonObject root{{"path", QString::fromStdString(dir)}, {"series", list}};
    std::fputs(QJsonDocument(root).toJson(QJsonDocument::Indented).constData(), stdout);
  }
  return 0;
}
