// The workstation's presets on the demo abdomen. Each ray runs anterior to posterior (+y);
// only a column of the demo grid around it is voxelized, at the demo study's spacing and
// noise, so the cases stay cheap while the ray sees the whole body.
#include "phantom/anatomy.h"
#include "accuracy/case_builder.h"
#include "accuracy/cases.h"

namespace accuracy {
namespace {

StudyCase columnCase(const phantom::Phantom& anatomy, std::string name, const std::string& presetName, double xMm,
                     double zMm, std::string designed) {
  core::Grid g;
  g.dims = {27, 268, 21};
  g.spacingMm = {1.5, 1.5, 2};
  g.originLps = {xMm - 19.5, -200.25, zMm - 20};
  const PhantomVolume v = voxelizePhantom(anatomy, g, 8);
  return phantomCase(std::move(name), "demo-anatomy",
                     "the demo abdomen (1.5 x 1.5 x 2 mm, noise 8 HU) under the " + presetName + " preset", v,
                     picking::preset(presetName), {{xMm, -300, zMm}, {0, 1, 0}}, std::move(designed));
}

}  // namespace

std::vector<StudyCase> anatomyCases() {
  const phantom::Phantom a = phantom::demoAnatomy();
  std::vector<StudyCase> out;
  out.push_back(columnCase(a, "anatomy-bone-vertebra", "ct-bone", -3, 0, "vertebra 6 body"));
  out.push_back(columnCase(a, "anatomy-bone-pelvis", "ct-bone", -105, -135, "right iliac bone"));
  out.push_back(columnCase(a, "anatomy-angio-aorta", "ct-angio", 15, 100, "aorta"));
  out.push_back(columnCase(a, "anatomy-angio-iliac", "ct-angio", 45, -145, "left iliac artery"));
  out.push_back(columnCase(a, "anatomy-soft-tissue-liver", "ct-soft-tissue", -60, 45, "soft tissue"));
  out.push_back(columnCase(a, "anatomy-lung-base", "ct-lung", -80, 120, "right lung"));
  out.push_back(columnCase(a, "anatomy-foggy-vertebra", "ct-foggy", -3, 0, "vertebra 6 body"));
  return out;
}

}  // namespace accuracy
