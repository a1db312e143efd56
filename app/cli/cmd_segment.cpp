// sightline-cli segment DIR (--ray OX OY OZ DX DY DZ | --seed X Y Z) [--preset NAME | --tf FILE]
//   [--series UID] [--out LABEL.nrrd] [--mesh OUT.stl] [--seg OUT.dcm] [--json]
// Grows the structure a WYSIWYP pick (or a seed point) landed on (segment/grow.h), measures
// it, and writes the label NRRD on the series' grid, the closed STL mesh and the DICOM SEG.
// Every output is first checked writable, then written to a temporary beside it, and the
// temporaries are renamed only once all are complete: an error leaves nothing.
#include <unistd.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "cli/commands.h"
#include "cli/number_args.h"
#include "cli/pick_scene.h"
#include "cli/terminal_text.h"
#include "cli/volume_loading.h"
#include "io/nrrd_writer.h"
#include "io/volume.h"
#include "picking/pick.h"
#include "segment/grow.h"
#include "segment/measure.h"
#include "segment/mesh.h"
#include "segment/seg_dicom.h"

namespace fs = std::filesystem;

namespace {

struct SegmentArgs {
  std::string dir, presetName, tfFile, seriesUid, labelOut, meshOut, segOut;
  picking::Ray ray;
  core::Vec3 seed;
  bool haveRay = false, haveSeed = false, json = false;
};

SegmentArgs parse(const cli::Args& args) {
  SegmentArgs p;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--ray") {
      p.ray = cli::parseRay(args, i);
      p.haveRay = true;
    } else if (a == "--seed") {
      if (i + 3 >= args.size()) throw std::runtime_error("--seed needs three numbers: X Y Z");
      for (int c = 0; c < 3; ++c) p.seed[c] = cli::parseNumber("--seed", args[++i]);
      p.haveSeed = true;
    } else if (a == "--preset") {
      p.presetName = cli::flagValue(args, i);
    } else if (a == "--tf") {
      p.tfFile = cli::flagValue(args, i);
    } else if (a == "--series") {
      p.seriesUid = cli::flagValue(args, i);
    } else if (a == "--out") {
      p.labelOut = cli::flagValue(args, i);
    } else if (a == "--mesh") {
      p.meshOut = cli::flagValue(args, i);
    } else if (a == "--seg") {
      p.segOut = cli::flagValue(args, i);
    } else if (a == "--json") {
      p.json = true;
    } else if (!a.empty() && a[0] == '-') {
      throw std::runtime_error("unknown option '" + cli::terminalSafe(a) + "' for segment");
    } else if (p.dir.empty()) {
      p.dir = a;
    } else {
      throw std::runtime_error("unexpected argument '" + cli::terminalSafe(a) + "' (one DIR only)");
    }
  }
  if (p.dir.empty()) throw std::runtime_error("segment needs a DIR");
  if (p.haveRay == p.haveSeed) throw std::runtime_error("segment needs one of --ray OX OY OZ DX DY DZ or --seed X Y Z");
  if (!p.presetName.empty() && !p.tfFile.empty()) throw std::runtime_error("give --preset or --tf, not both");
  return p;
}

// Every output can be created (its folder exists and takes a file; it is not a folder) and
// no two are the same file: checked before the volume is loaded.
std::vector<std::string> checkOutputs(const SegmentArgs& a) {
  std::vector<std::string> outs;
  for (const std::string* o : {&a.labelOut, &a.meshOut, &a.segOut})
    if (!o->empty()) outs.push_back(*o);
  for (size_t i = 0; i < outs.size(); ++i) {
    const fs::path path(outs[i]);
    for (size_t j = 0; j < i; ++j)
      if (fs::absolute(path).lexically_normal() == fs::absolute(outs[j]).lexically_normal())
        throw std::runtime_error("two outputs name the same file: " + cli::terminalSafe(outs[i]));
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw std::runtime_error(cli::terminalSafe(outs[i]) + " is a folder");
    const fs::path probe = path.string() + ".probe-" + std::to_string(::getpid());
    std::ofstream f(probe, std::ios::binary);
    if (!f) throw std::runtime_error("cannot write " + cli::terminalSafe(outs[i]));
    f.close();
    fs::remove(probe, ec);
  }
  return outs;
}

QJsonArray xyz(core::Vec3 v) { return {v.x, v.y, v.z}; }

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

io::NrrdImage labelImage(const segment::LabelMap& map, const std::string& seriesUid) {
  io::NrrdImage image;
  const core::Grid& g = map.grid;
  for (int a = 0; a < 3; ++a) image.sizes[size_t(a)] = int(g.dims[size_t(a)]);
  image.originLps = {g.originLps.x, g.originLps.y, g.originLps.z};
  for (int a = 0; a < 3; ++a) {
    const core::Vec3 axis = g.spacingMm[a] * core::column(g.direction, a);
    image.axesLps[size_t(a)] = {axis.x, axis.y, axis.z};
  }
  image.labels.assign(map.voxels.begin(), map.voxels.end());
  image.comments.push_back("Sightline segment label map on series " + cli::terminalSafe(seriesUid));
  // 3D Slicer reads these as the segment's name and colour (Segmentation NRRD convention).
  image.keyValues = {{"Segment0_ID", "Segment_1"}, {"Segment0_Name", "Segment 1"}, {"Segment0_LabelValue", "1"},
                     {"Segment0_Layer", "0"},      {"Segment0_Color", "0.9 0.3 0.2"}};
  return image;
}

}  // namespace

int cli::runSegment(const Args& args) {
  const SegmentArgs a = parse(args);
  const std::vector<std::string> outputs = checkOutputs(a);
  std::optional<picking::TransferFunction> tf = cli::chosenTransferFunction(a.presetName, a.tfFile);
  const bool tfGiven = tf.has_value();
  auto t0 = std::chrono::steady_clock::now();
  std::vector<std::string> files;
  const auto volume = loadPickVolume(a.dir, a.seriesUid, &files);
  if (!a.segOut.empty() && volume->sourceFile.empty())
    throw std::runtime_error("the series is not a DICOM series; a DICOM Segmentation needs one");
  const double loadSeconds = seconds(t0);
  const picking::Scene scene = pickScene(*volume, std::move(tf), 0);

  t0 = std::chrono::steady_clock::now();
  segment::GrowResult grown;
  if (a.haveRay) {
    picking::PickOptions options;
    options.position = picking::Position::Centre;
    const picking::PickResult pick = picking::Picker(scene).pick(a.ray, options);
    if (!pick.hit) throw std::runtime_error(std::string("the ray picks nothing: ") + picking::missReasonText(pick.reason));
    grown = segment::growFromPick(scene, a.ray, pick);
  } else {
    if (!segment::insideGrid(volume->grid, a.seed))
      throw std::runtime_error("the seed lies outside the volume");
    segment::GrowOptions options;
    if (tfGiven) options.tf = &scene.tf;
    grown = segment::grow(scene.volume, a.seed, options);
  }
  const double growSeconds = seconds(t0);

  t0 = std::chrono::steady_clock::now();
  const segment::Mesh mesh = segment::labelSurface(grown.labels, 1, 0.5, &grown.box);
  const segment::Quantities q = segment::measure(grown.labels, 1, scene.volume, &mesh, &grown.box);
  const double measureSeconds = seconds(t0);

  // Temporaries beside each output, renamed together once all are complete.
  t0 = std::chrono::steady_clock::now();
  std::vector<std::pair<fs::path, fs::path>> written;
  auto temporary = [](const std::string& out) { return fs::path(out + ".sightline-" + std::to_string(::getpid())); };
  try {
    if (!a.labelOut.empty()) {
      const fs::path t = temporary(a.labelOut);
      written.push_back({t, a.labelOut});
      io::writeNrrd(t.string(), labelImage(grown.labels, volume->seriesUid));
    }
    if (!a.meshOut.empty()) {
      const fs::path t = temporary(a.meshOut);
      written.push_back({t, a.meshOut});
      segment::writeStl(t.string(), mesh);
    }
    if (!a.segOut.empty()) {
      const fs::path t = temporary(a.segOut);
      written.push_back({t, a.segOut});
      segment::writeSegmentation(t.string(), grown.labels, {{1, "Segment 1"}}, files);
    }
    for (const auto& [t, out] : written) fs::rename(t, out);
  } catch (...) {
    std::error_code ec;
    for (const auto& [t, out] : written) fs::remove(t, ec);
    throw;
  }
  const double writeSeconds = seconds(t0);

  if (a.json) {
    QJsonObject o;
    o["series_uid"] = QString::fromStdString(volume->seriesUid);
    o["seed"] = xyz(grown.seedLps);
    o["value_range"] = QJsonArray{grown.estimate.range.lo, grown.estimate.range.hi};
    o["plateau"] = grown.estimate.plateau;
    o["noise_sigma"] = grown.estimate.noiseSigma;
    o["opening_radius_mm"] = grown.openingRadiusMm;
    o["voxels"] = double(q.voxels);
    o["volume_ml"] = q.volumeMl;
    o["mesh_volume_ml"] = q.meshVolumeMl;
    o["surface_mm2"] = q.surfaceMm2;
    o["mean"] = q.mean;
    o["sd"] = q.sd;
    o["min"] = q.min;
    o["max"] = q.max;
    o["max_diameter_mm"] = q.maxDiameterMm;
    o["triangles"] = double(mesh.triangles.size());
    o["timing"] = QJsonObject{{"load_s", loadSeconds}, {"grow_s", growSeconds}, {"measure_s", measureSeconds},
                              {"write_s", writeSeconds}};
    std::printf("%s\n",
                cli::jsonTerminalSafe(QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString()).c_str());
  } else {
    const core::Vec3& s = grown.seedLps;
    std::printf("segment: seed (%.2f, %.2f, %.2f) mm LPS, values %.1f to %.1f, opening %.2f mm\n", s.x, s.y, s.z,
                grown.estimate.range.lo, grown.estimate.range.hi, grown.openingRadiusMm);
    std::printf("  %lld voxels, %.3f ml, surface %.1f mm2, largest diameter %.1f mm\n", (long long)q.voxels, q.volumeMl,
                q.surfaceMm2, q.maxDiameterMm);
    std::printf("  values mean %.1f, sd %.1f, min %.1f, max %.1f\n", q.mean, q.sd, q.min, q.max);
    for (const std::string& out : outputs) std::printf("  wrote %s\n", cli::terminalSafe(out).c_str());
  }
  return 0;
}
