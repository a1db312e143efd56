// sightline-cli pick DIR --ray OX OY OZ DX DY DZ [--preset NAME | --tf FILE] [--method M]
//   [--position front|centre] [--sample-distance MM] [--renderer gpu|cpu] [--series UID] [--json]
//   [--sr FILE.dcm] [--mesh FILE --mesh-opacity A]...
// Casts one ray (LPS mm) through the series and prints what the chosen method picks;
// --sr also writes the pick as a DICOM SR Measurement Report (pacs/sr_writer.h).
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>
#include <memory>
#include <stdexcept>

#include "cli/commands.h"
#include "cli/number_args.h"
#include "cli/pick_scene.h"
#include "cli/terminal_text.h"
#include "cli/volume_loading.h"
#include "io/volume.h"
#include "pacs/sr_writer.h"
#include "picking/pick.h"
#ifdef SIGHTLINE_RENDER
#include "meshio/mesh_file.h"
#endif

namespace {

struct PickArgs {
  std::string dir, presetName, tfFile, seriesUid, srFile;
  picking::Ray ray;
  bool haveRay = false, json = false;
  picking::PickOptions options;
  double sampleDistanceMm = 0;  // 0: the TF file's, else the GUI's default
  std::vector<std::string> meshFiles;  // --mesh, in order
  std::vector<double> meshOpacities;   // --mesh-opacity, the i-th for the i-th --mesh
  std::optional<picking::Renderer> renderer;  // none: what the workstation would use here
};

PickArgs parse(const cli::Args& args) {
  PickArgs p;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--ray") {
      p.ray = cli::parseRay(args, i);
      p.haveRay = true;
    } else if (a == "--preset") {
      p.presetName = cli::flagValue(args, i);
    } else if (a == "--tf") {
      p.tfFile = cli::flagValue(args, i);
    } else if (a == "--method") {
      const std::string& m = cli::flagValue(args, i);
      const auto method = picking::methodFromName(m);
      if (!method)
        throw std::runtime_error("unknown method '" + m +
                                 "' (wysiwyp, first-hit, threshold, isovalue, max-value, max-contribution)");
      p.options.method = *method;
    } else if (a == "--position") {
      const std::string& v = cli::flagValue(args, i);
      if (v == "front") p.options.position = picking::Position::Front;
      else if (v == "centre" || v == "center") p.options.position = picking::Position::Centre;
      else throw std::runtime_error("--position must be front or centre, got '" + v + "'");
    } else if (a == "--sample-distance") {
      p.sampleDistanceMm = cli::parseNumber(a, cli::flagValue(args, i));
      if (!(p.sampleDistanceMm >= 1e-3)) throw std::runtime_error("--sample-distance must be at least 0.001 mm");
    } else if (a == "--renderer") {
      const std::string& v = cli::flagValue(args, i);
      if (v == "gpu") p.renderer = picking::Renderer::Gpu;
      else if (v == "cpu") p.renderer = picking::Renderer::Cpu;
      else throw std::runtime_error("--renderer must be gpu or cpu, got '" + v + "'");
    } else if (a == "--series") {
      p.seriesUid = cli::flagValue(args, i);
    } else if (a == "--json") {
      p.json = true;
    } else if (a == "--sr") {
      p.srFile = cli::flagValue(args, i);
    } else if (a == "--mesh") {
      p.meshFiles.push_back(cli::flagValue(args, i));
    } else if (a == "--mesh-opacity") {
      const double alpha = cli::parseNumber(a, cli::flagValue(args, i));
      if (!(alpha >= 0 && alpha <= 1)) throw std::runtime_error("--mesh-opacity must be within [0, 1]");
      p.meshOpacities.push_back(alpha);
    } else if (!a.empty() && a[0] == '-') {
      throw std::runtime_error("unknown option '" + a + "' for pick");
    } else if (p.dir.empty()) {
      p.dir = a;
    } else {
      throw std::runtime_error("unexpected argument '" + a + "' (one DIR only)");
    }
  }
  if (p.dir.empty()) throw std::runtime_error("pick needs a DIR");
  if (!p.haveRay) throw std::runtime_error("pick needs --ray OX OY OZ DX DY DZ");
  if (!p.presetName.empty() && !p.tfFile.empty()) throw std::runtime_error("give --preset or --tf, not both");
  if (p.meshFiles.size() != p.meshOpacities.size())
    throw std::runtime_error("each --mesh needs its --mesh-opacity (got " + std::to_string(p.meshFiles.size()) +
                             " --mesh and " + std::to_string(p.meshOpacities.size()) + " --mesh-opacity)");
  return p;
}

QJsonArray xyz(core::Vec3 v) { return {v.x, v.y, v.z}; }

QJsonObject toJson(const PickArgs& a, const picking::PickResult& r, const std::string& seriesUid,
                   picking::Renderer renderer) {
  QJsonObject o;
  o["hit"] = r.hit;
  o["renderer"] = renderer == picking::Renderer::Cpu ? "cpu" : "gpu";
  o["method"] = picking::methodName(a.options.method);
  o["series_uid"] = QString::fromStdString(seriesUid);
  if (!r.hit) o["reason"] = picking::missReasonText(r.reason);
  if (r.hit) {
    o["position"] = xyz(r.positionLps);
    o["s"] = r.s;
    o["kind"] = r.kind == picking::PickResult::Kind::Surface ? "surface" : "volume";
    o["mesh"] = r.kind == picking::PickResult::Kind::Surface ? QJsonValue(r.surface) : QJsonValue();
  }
  if (r.reason != picking::MissReason::MissesVolume) o["segment"] = QJsonArray{r.sEnter, r.sExit};
  o["final_opacity"] = r.finalOpacity;
  if (a.options.method == picking::Method::Wysiwyp && r.hit) {
    o["front"] = xyz(r.frontLps);
    o["centre"] = xyz(r.centreLps);
    o["back"] = xyz(r.backLps);
    o["jump"] = r.jump;
    o["runner_up_jump"] = r.runnerUpJump;
    o["confidence"] = r.confidence;
  }
  return o;
}

void printText(const PickArgs& a, const picking::PickResult& r) {
  const char* method = picking::methodName(a.options.method);
  if (!r.hit) {
    std::printf("%s: no pick: %s\n", method, picking::missReasonText(r.reason));
    if (r.reason != picking::MissReason::MissesVolume) std::printf("final opacity: %.4f\n", r.finalOpacity);
    return;
  }
  const core::Vec3& p = r.positionLps;
  std::printf("%s: (%.2f, %.2f, %.2f) mm LPS at %.2f mm along the ray\n", method, p.x, p.y, p.z, r.s);
  if (r.kind == picking::PickResult::Kind::Surface) std::printf("  on mesh %d (--mesh %s)\n", r.surface,
                                                               cli::terminalSafe(a.meshFiles.at(r.surface)).c_str());
  if (a.options.method == picking::Method::Wysiwyp) {
    for (auto [name, v] : {std::pair{"front", r.frontLps}, {"centre", r.centreLps}, {"back", r.backLps}})
      std::printf("  %-7s (%.2f, %.2f, %.2f)\n", name, v.x, v.y, v.z);
    std::printf("  jump %.4f, runner-up %.4f, confidence %.2f\n", r.jump, r.runnerUpJump, r.confidence);
  }
  std::printf("final opacity: %.4f\n", r.finalOpacity);
}

// The pick as a TID 1500 report; patient, study and frame of reference from the series.
void writeSr(const PickArgs& a, const picking::PickResult& r, const io::Volume& volume) {
  if (!r.hit) throw std::runtime_error("nothing was picked, so no SR was written");
  if (volume.sourceFile.empty()) throw std::runtime_error("the series is not a DICOM series; an SR needs one");
  pacs::SrPick pick;
  pick.lps = {r.positionLps.x, r.positionLps.y, r.positionLps.z};
  pick.method = picking::methodName(a.options.method);
  pick.position = a.options.position == picking::Position::Front ? "front" : "centre";
  pacs::writeMeasurementReport(volume.sourceFile, {{pick}, {}}, a.srFile);
}

}  // namespace

int cli::runPick(const Args& args) {
  const PickArgs a = parse(args);
  // Bad TF input fails before the (slower) load; without one, the GUI's default preset.
  std::optional<picking::TransferFunction> tf = cli::chosenTransferFunction(a.presetName, a.tfFile);
  std::vector<picking::Surface> surfaces;  // read before the load too
  for (std::size_t i = 0; i < a.meshFiles.size(); ++i) {
#ifdef SIGHTLINE_RENDER
    meshio::MeshFile m = meshio::readMesh(a.meshFiles[i]);
    surfaces.push_back({std::make_shared<const picking::TriangleMesh>(std::move(m.mesh)), a.meshOpacities[i],
                        {1, 1, 1}, a.meshFiles[i]});
#else
    throw std::runtime_error("--mesh needs a build with VTK (SIGHTLINE_RENDER)");
#endif
  }
  const auto volume = loadPickVolume(a.dir, a.seriesUid);
  picking::Scene scene = pickScene(*volume, std::move(tf), a.sampleDistanceMm);
  scene.surfaces = std::move(surfaces);
  scene.renderer = a.renderer ? *a.renderer : cli::workstationRenderer();
  // A ray's sample grid anchor (the near plane) is unknown here: the CPU ray caster's grid is
  // taken to start at the ray origin, so give the origin on the near plane (docs/picking.md).
  const picking::PickResult r = picking::Picker(scene).pick(a.ray, a.options);
  if (a.json)
    std::printf("%s\n", cli::jsonTerminalSafe(QJsonDocument(toJson(a, r, volume->seriesUid, scene.renderer))
                                                 .toJson(QJsonDocument::Compact)
                                                 .toStdString())
                           .c_str());
  else
    printText(a, r);
  if (!a.srFile.empty()) writeSr(a, r, *volume);
  return 0;
}
