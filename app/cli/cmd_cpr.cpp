// sightline-cli cpr DIR --curve FILE.mrk.json --out FILE.nrrd [--width MM] [--pixel MM]
//   [--mode straightened|stretched] [--rotation DEG] [--series UID]
// Curved planar reformation along a curve markup (docs/trace.md): the first image axis runs
// across the curve, the second along it, the curve through the middle column.
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "cli/commands.h"
#include "cli/number_args.h"
#include "cli/terminal_text.h"
#include "cli/volume_loading.h"
#include "io/nrrd_writer.h"
#include "markups/curve_markup.h"
#include "reformat/curved_reformat.h"

namespace {

struct CprArgs {
  std::string dir, curveFile, outFile, seriesUid;
  reformat::CprOptions options;
};

CprArgs parse(const cli::Args& args) {
  CprArgs c;
  c.options.pixelMm = 0;  // 0: the volume's finest spacing
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--curve") {
      c.curveFile = cli::flagValue(args, i);
    } else if (a == "--out") {
      c.outFile = cli::flagValue(args, i);
    } else if (a == "--width") {
      c.options.widthMm = cli::parseNumber(a, cli::flagValue(args, i));
      if (!(c.options.widthMm > 0)) throw std::runtime_error("--width must be a positive number of mm");
    } else if (a == "--pixel") {
      c.options.pixelMm = cli::parseNumber(a, cli::flagValue(args, i));
      if (!(c.options.pixelMm >= 1e-3)) throw std::runtime_error("--pixel must be at least 0.001 mm");
    } else if (a == "--mode") {
      const std::string& m = cli::flagValue(args, i);
      if (!reformat::cprModeFromName(m, c.options.mode))
        throw std::runtime_error("--mode must be straightened or stretched, got '" + m + "'");
    } else if (a == "--rotation") {
      c.options.rotationDeg = cli::parseNumber(a, cli::flagValue(args, i));
    } else if (a == "--series") {
      c.seriesUid = cli::flagValue(args, i);
    } else if (!a.empty() && a[0] == '-') {
      throw std::runtime_error("unknown option '" + a + "' for cpr");
    } else if (c.dir.empty()) {
      c.dir = a;
    } else {
      throw std::runtime_error("unexpected argument '" + a + "' (one DIR only)");
    }
  }
  if (c.dir.empty()) throw std::runtime_error("cpr needs a DIR");
  if (c.curveFile.empty()) throw std::runtime_error("cpr needs --curve FILE.mrk.json");
  if (c.outFile.empty()) throw std::runtime_error("cpr needs --out FILE.nrrd");
  return c;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

int cli::runCpr(const Args& args) {
  CprArgs a = parse(args);
  const markups::CurveMarkup curve = markups::readCurveMarkup(a.curveFile);  // before the load
  const auto volume = loadPickVolume(a.dir, a.seriesUid);
  if (a.options.pixelMm == 0) a.options.pixelMm = defaultSampleDistanceMm(*volume);
  const reformat::Image img = reformat::curvedReformat(volume->view(), curve.pointsLps, a.options);
  // A curve that never enters the volume would give an image of nothing.
  bool inside = false;
  for (int y = 0; y < img.height && !inside; ++y) inside = std::isfinite(img.at(img.width / 2, y));
  if (!inside) throw std::runtime_error("the curve in " + a.curveFile + " lies outside the volume");
  io::NrrdImage nrrd;  // straightened: pixel spacings, no place in the patient
  nrrd.dimension = 2;
  nrrd.sizes = {img.width, img.height, 1};
  nrrd.lps = false;
  nrrd.spacingsMm = {img.pixelXMm, img.pixelYMm, 1};
  nrrd.values = img.values;
  nrrd.comments = {"Sightline curved reformation"};
  nrrd.keyValues = {{"sightline_mode", reformat::cprModeName(a.options.mode)},
                    {"sightline_rotation_deg", number(a.options.rotationDeg)},
                    {"sightline_curve_length_mm", number(picking::arcLength(curve.pointsLps))},
                    {"sightline_series_uid", cli::terminalSafe(volume->seriesUid)}};
  io::writeNrrd(a.outFile, nrrd);
  std::printf("cpr: %s, %d x %d pixels of %.3f mm (%.1f mm across, %.1f mm along the curve) -> %s\n",
              reformat::cprModeName(a.options.mode), img.width, img.height, img.pixelXMm, img.width * img.pixelXMm,
              (img.height - 1) * img.pixelYMm, cli::terminalSafe(a.outFile).c_str());
  return 0;
}
