// The scene a picking command sees: the TF chosen by --preset / --tf (read before the
// slower load, so bad input fails first) on the loaded volume, as the GUI would show it.
#pragma once
#include <optional>
#include <string>

#include "io/volume.h"
#include "picking/scene.h"

namespace cli {

// The TF named by --preset or read from --tf (at most one is non-empty); nullopt for neither.
std::optional<picking::TransferFunction> chosenTransferFunction(const std::string& presetName,
                                                                const std::string& tfFile);

// tf (or the GUI's default for the modality), its gradient opacity, and the sample distance:
// sampleDistanceMm if > 0, else the TF's, else the volume's smallest spacing.
picking::Scene pickScene(const io::Volume& volume, std::optional<picking::TransferFunction> tf,
                         double sampleDistanceMm = 0);

// The ray caster the workstation's Auto would draw with on this machine, without an OpenGL
// context (the CLI has none): CPU where OpenGL would be software, i.e. LIBGL_ALWAYS_SOFTWARE=1,
// GALLIUM_DRIVER=llvmpipe|softpipe, or no GPU device node (/dev/dri/renderD*, /dev/nvidiactl);
// GPU otherwise. `pick --renderer gpu|cpu` overrides it.
picking::Renderer workstationRenderer();

}  // namespace cli
