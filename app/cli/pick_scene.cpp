#include "cli/pick_scene.h"

#include "cli/volume_loading.h"
#include "ui/rendering/tf_file.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace cli {

picking::Renderer workstationRenderer() {
  const char* software = std::getenv("LIBGL_ALWAYS_SOFTWARE");
  if (software && std::strcmp(software, "0") != 0 && *software) return picking::Renderer::Cpu;
  if (const char* driver = std::getenv("GALLIUM_DRIVER"))
    if (!std::strcmp(driver, "llvmpipe") || !std::strcmp(driver, "softpipe")) return picking::Renderer::Cpu;
  std::error_code ec;
  if (std::filesystem::exists("/dev/nvidiactl", ec)) return picking::Renderer::Gpu;
  for (const auto& entry : std::filesystem::directory_iterator("/dev/dri", ec))
    if (entry.path().filename().string().rfind("renderD", 0) == 0) return picking::Renderer::Gpu;
  return picking::Renderer::Cpu;
}

std::optional<picking::TransferFunction> chosenTransferFunction(const std::string& presetName,
                                                                const std::string& tfFile) {
  if (!tfFile.empty()) return ui::readTransferFunctionFile(tfFile);
  if (!presetName.empty()) return picking::preset(presetName);
  return std::nullopt;
}

picking::Scene pickScene(const io::Volume& volume, std::optional<picking::TransferFunction> tf,
                         double sampleDistanceMm) {
  if (!tf) tf = picking::preset(volume.modality == "MR" ? "mr-default" : "ct-soft-tissue");
  picking::Scene scene;
  scene.volume = volume.view();
  scene.sampleDistanceMm = sampleDistanceMm > 0    ? sampleDistanceMm
                           : tf->sampleDistanceMm > 0 ? tf->sampleDistanceMm
                                                      : defaultSampleDistanceMm(volume);
  scene.gradientOpacity = !tf->gradientOpacity.points.empty();
  scene.tf = std::move(*tf);
  return scene;
}

}  // namespace cli
