// The fuzz build's stand-in for io/volume_file.cpp: Debian's ITK headers reject clang
// ("Unsupported compiler"), so the NRRD/MetaImage/NIfTI/raw path is left out of the
// fuzzing library. The harnesses only write .dcm names, which never take that path.
#include "io/volume_file.h"

namespace io::detail {

bool isVolumeFile(const std::string&) { return false; }

SeriesInfo scanVolumeFile(const std::string& path) {
  throw Error("volume files are not part of the fuzz build: '" + path + "'");
}

std::shared_ptr<Volume> loadVolumeFile(const SeriesInfo& series, const Progress&) {
  throw Error("volume files are not part of the fuzz build: '" + series.uid + "'");
}

}  // namespace io::detail
