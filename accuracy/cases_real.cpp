// The classic volumes of the paper's user study. There is no analytic model, so the truth
// is the volume's own trilinear field sampled at 1/50 voxel and composited in closed form:
// these cases measure the picking rules and their sampling, not the data.
#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "io/series.h"
#include "accuracy/case_builder.h"
#include "accuracy/cases.h"
#include "accuracy/truth.h"

namespace accuracy {
namespace {

std::shared_ptr<const io::Volume> loadByName(const std::string& folder, const std::string& fileStem) {
  for (const io::SeriesInfo& s : io::scanFolder(folder))
    for (const std::string& f : s.files)
      if (std::filesystem::path(f).stem() == fileStem) return io::loadSeries(s);
  return nullptr;
}

// A ray through the continuous voxel index `throughIndex` along the index-space direction.
StudyCase fieldCase(std::string name, std::string description, const std::shared_ptr<const io::Volume>& volume,
                    picking::TransferFunction tf, core::Vec3 throughIndex, core::Vec3 indexDirection,
                    std::string designed) {
  StudyCase c;
  c.name = std::move(name);
  c.category = "real-volumes";
  c.description = std::move(description);
  c.voxelOwner = volume;
  c.scene = defaultScene(volume->view(), std::move(tf));
  const picking::VolumeView& v = c.scene.volume;
  auto world = [&](core::Vec3 idx) { return v.grid.indexToLps(idx); };
  const core::Vec3 through = world(throughIndex);
  const core::Vec3 dir = core::normalized(world(indexDirection) - world({0, 0, 0}));
  const double extentMm = core::norm(world({double(v.grid.dims[0]), double(v.grid.dims[1]), double(v.grid.dims[2])}) - world({0, 0, 0}));
  c.ray = {through - extentMm * dir, dir};
  c.designedStructure = std::move(designed);
  const double minSpacing = std::min({v.grid.spacingMm.x, v.grid.spacingMm.y, v.grid.spacingMm.z});
  const auto span = volumeSpan(v, c.ray);
  const auto truth =
      span ? dominantStructure(sampledFieldSegments(v, c.ray, *span, minSpacing / 50, c.scene.tf), c.scene.tf)
           : std::nullopt;
  if (!truth) throw std::logic_error("study case '" + c.name + "': nothing visible along its ray");
  c.truth = *truth;
  c.toleranceMm = toleranceMm(c.truth, v);
  return c;
}

}  // namespace

std::vector<StudyCase> realVolumeCases(const std::string& sharedDataDir) {
  std::vector<StudyCase> out;
  if (sharedDataDir.empty()) return out;
  const std::filesystem::path root = std::filesystem::path(sharedDataDir) / "volumes";
  if (!std::filesystem::is_directory(root / "voreen") || !std::filesystem::is_directory(root / "inviwo")) return out;

  const auto nucleon = loadByName((root / "voreen").string(), "nucleon");
  const auto hydrogen = loadByName((root / "inviwo").string(), "hydrogenatom");
  if (!nucleon || !hydrogen) return out;
  const auto nucleonTf = opacityTf("nucleon", {{0, 0}, {100, 0}, {150, 0.5}, {255, 0.9}});
  const char* lobes = "nucleon density, two lobes on the ray; the front lobe occludes the back one";
  out.push_back(fieldCase("nucleon-lobes-x", lobes, nucleon, nucleonTf, {20, 20, 20}, {1, 0, 0}, "run 1"));
  out.push_back(fieldCase("nucleon-lobes-z", lobes, nucleon, nucleonTf, {20, 20, 20}, {0, 0, 1}, "run 1"));
  const auto hydrogenTf = opacityTf("hydrogen", {{0, 0}, {25, 0}, {60, 0.3}, {255, 0.6}});
  // Along x the front lobe dominates; the oblique ray grazes the lobes (a faint run 1) and
  // the bright central core (run 2) dominates.
  const char* orbital = "hydrogen atom probability density: outer lobes and a bright central core";
  out.push_back(fieldCase("hydrogen-lobe-x", orbital, hydrogen, hydrogenTf, {64, 64, 64}, {1, 0, 0}, "run 1"));
  out.push_back(fieldCase("hydrogen-oblique", orbital, hydrogen, hydrogenTf, {64, 64, 64}, {1, 0.5, 0.3}, "run 2"));
  return out;
}

}  // namespace accuracy
