// sightline-cli trace DIR --rays RAYS.json [--preset NAME | --tf FILE] [--series UID] [--json]
//   [--mrk OUT.mrk.json]
// Traces a stroke of rays (docs/trace.md) through the series as the GUI's trace mode does.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>
#include <stdexcept>

#include "cli/commands.h"
#include "cli/number_args.h"
#include "cli/pick_scene.h"
#include "cli/rays_file.h"
#include "cli/terminal_text.h"
#include "cli/volume_loading.h"
#include "markups/curve_markup.h"
#include "picking/trace.h"

namespace {

struct TraceArgs {
  std::string dir, raysFile, presetName, tfFile, seriesUid, mrkFile;
  bool json = false;
};

TraceArgs parse(const cli::Args& args) {
  TraceArgs t;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--rays") t.raysFile = cli::flagValue(args, i);
    else if (a == "--preset") t.presetName = cli::flagValue(args, i);
    else if (a == "--tf") t.tfFile = cli::flagValue(args, i);
    else if (a == "--series") t.seriesUid = cli::flagValue(args, i);
    else if (a == "--mrk") t.mrkFile = cli::flagValue(args, i);
    else if (a == "--json") t.json = true;
    else if (!a.empty() && a[0] == '-') throw std::runtime_error("unknown option '" + a + "' for trace");
    else if (t.dir.empty()) t.dir = a;
    else throw std::runtime_error("unexpected argument '" + a + "' (one DIR only)");
  }
  if (t.dir.empty()) throw std::runtime_error("trace needs a DIR");
  if (t.raysFile.empty()) throw std::runtime_error("trace needs --rays RAYS.json");
  if (!t.presetName.empty() && !t.tfFile.empty()) throw std::runtime_error("give --preset or --tf, not both");
  return t;
}

QJsonArray xyz(picking::Vec3 v) { return {v.x, v.y, v.z}; }

}  // namespace

int cli::runTrace(const Args& args) {
  const TraceArgs a = parse(args);
  // Bad rays or TF files fail before the (slower) load.
  const std::vector<picking::Ray> rays = readRaysFile(a.raysFile);
  std::optional<picking::TransferFunction> tf = chosenTransferFunction(a.presetName, a.tfFile);
  const auto volume = loadPickVolume(a.dir, a.seriesUid);
  const picking::Picker picker(pickScene(*volume, std::move(tf)));
  const picking::TraceResult r = picking::trace(picker, rays);

  if (!a.mrkFile.empty()) {
    if (r.curve.empty())
      throw std::runtime_error(std::string("no curve to write to ") + a.mrkFile + ": " +
                               picking::traceStatusText(r.status));
    markups::writeCurveMarkup(a.mrkFile, {"Trace", r.curve});
  }
  if (a.json) {
    QJsonArray points, curve;
    for (const auto& p : r.points) points.append(p ? QJsonValue(xyz(*p)) : QJsonValue());
    for (const picking::Vec3& p : r.curve) curve.append(xyz(p));
    QJsonObject o;
    o["points"] = points;
    o["curve"] = curve;
    o["status"] = picking::traceStatusText(r.status);
    o["length_mm"] = picking::arcLength(r.curve);
    o["series_uid"] = QString::fromStdString(volume->seriesUid);
    std::printf("%s\n", cli::jsonTerminalSafe(QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString()).c_str());
    return 0;
  }
  int traced = 0;
  for (const auto& p : r.points) traced += p.has_value();
  std::printf("trace: %s; %d of %zu rays on the structure\n", picking::traceStatusText(r.status), traced, rays.size());
  if (!r.curve.empty())
    std::printf("curve: %zu points, %.1f mm from (%.2f, %.2f, %.2f) to (%.2f, %.2f, %.2f) mm LPS\n", r.curve.size(),
                picking::arcLength(r.curve), r.curve.front().x, r.curve.front().y, r.curve.front().z,
                r.curve.back().x, r.curve.back().y, r.curve.back().z);
  return 0;
}
