// sightline-cli info DIR [--json] [--stats]: the image series found under DIR.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "cli/commands.h"
#include "cli/json_text.h"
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
void writeArray(cli::JsonWriter& w, const std::array<T, N>& a) {
  w.beginArray();
  for (T x : a) w.value(double(x));
  w.endArray();
}

void writeVec(cli::JsonWriter& w, const core::Vec3& v) {
  w.beginArray();
  for (int i = 0; i < 3; ++i) w.value(v[i]);
  w.endArray();
}

// Members in key order, as the Qt JSON this replaced wrote them.
void writeSeries(cli::JsonWriter& w, const io::SeriesInfo& s, const Stats* stats) {
  w.beginObject();
  w.key("description");
  w.value(s.description);
  w.key("dimensions");
  writeArray(w, s.grid.dims);
  w.key("direction");
  writeArray(w, s.grid.direction);
  w.key("images");
  w.value(double(s.images));
  w.key("modality");
  w.value(s.modality);
  w.key("origin");
  writeVec(w, s.grid.originLps);
  w.key("rescale");
  w.beginObject();
  w.key("intercept");
  w.value(s.rescale.intercept);
  w.key("slope");
  w.value(s.rescale.slope);
  w.endObject();
  w.key("spacing");
  writeVec(w, s.grid.spacingMm);
  if (stats) {
    w.key("stats");
    w.beginObject();
    w.key("max");
    w.value(stats->max);
    w.key("mean");
    w.value(stats->mean);
    w.key("min");
    w.value(stats->min);
    w.endObject();
  }
  w.key("uid");
  w.value(s.uid);
  w.key("voxel_type");
  w.value(core::voxelTypeName(s.voxelType));
  w.key("warnings");
  w.beginArray();
  for (const auto& warning : s.warnings) w.value(warning);
  w.endArray();
  w.endObject();
}

void printText(const io::SeriesInfo& s, const Stats* stats) {
  const auto& g = s.grid;
  // Header strings are untrusted: escaped, so an ESC byte in a header cannot reach the terminal.
  std::printf("series %s\n", cli::shownUid(s.uid).c_str());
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
  cli::JsonWriter w;
  if (json) {
    w.beginObject();
    w.key("path");
    w.value(dir);
    w.key("series");
    w.beginArray();
  }
  for (const io::SeriesInfo& s : series) {
    Stats st;
    if (stats) {
      const auto v = io::loadSeries(s);
      st = v->type == core::VoxelType::Int16 ? statsOf(v->int16Voxels, v->rescale) : statsOf(v->floatVoxels, v->rescale);
    }
    if (json) {
      writeSeries(w, s, stats ? &st : nullptr);
    } else {
      printText(s, stats ? &st : nullptr);
    }
  }
  if (json) {
    w.endArray();
    w.endObject();
    std::fputs(w.text().c_str(), stdout);
  }
  return 0;
}
