// scanFolder and loadSeries: the public face of io/, wiring the steps in the files beside it.
#include "io/series.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "io/dicom_header.h"
#include "io/file_walk.h"
#include "io/mosaic.h"
#include "io/parallel_for.h"
#include "io/pixel_decode.h"
#include "io/series_grouping.h"
#include "io/series_plan.h"
#include "io/slice_geometry.h"
#include "io/volume_file.h"

namespace io {
namespace {

namespace fs = std::filesystem;
using detail::DicomFileHeader;
using detail::FrameRef;
using detail::HeaderStatus;

struct HeaderScan {
  std::vector<DicomFileHeader> images;
  std::vector<DicomFileHeader> objects;  // DICOM objects without pixels that name a series
  std::vector<std::string> volumeFiles;
  std::vector<std::string> warnings;
  size_t dicomObjects = 0;
};

HeaderScan readHeaders(const std::vector<std::string>& files, const Progress& progress) {
  struct Result {
    HeaderStatus status = HeaderStatus::NotDicom;
    DicomFileHeader header;
    std::string why;
    bool unreadable = false, volume = false;
  };
  std::vector<Result> results(files.size());
  detail::parallelFor(
      files.size(),
      [&](size_t i) {
        Result& r = results[i];
        if (detail::isVolumeFile(files[i])) {
          r.volume = true;
        } else if (::access(files[i].c_str(), R_OK) != 0) {
          r.unreadable = true;
        } else {
          r.status = detail::readDicomHeader(files[i], r.header, r.why);
        }
      },
      progress);
  HeaderScan scan;
  for (size_t i = 0; i < files.size(); ++i) {
    Result& r = results[i];
    if (r.volume) {
      scan.volumeFiles.push_back(files[i]);
    } else if (r.unreadable) {
      scan.warnings.push_back("skipped unreadable file '" + files[i] + "'");
    } else if (r.status == HeaderStatus::NotDicom && (r.why.rfind("damaged", 0) == 0 || r.why.rfind("truncated", 0) == 0)) {
      scan.warnings.push_back("skipped damaged DICOM file '" + files[i] + "': " + r.why);
    } else if (r.status != HeaderStatus::NotDicom) {
      ++scan.dicomObjects;
      // A DICOM Segmentation has pixels, but they are a label of another series' images, not a
      // volume of their own: it is listed with the objects (a study browser opens it onto them).
      const bool segmentation = r.header.sopClassUid == "1.2.840.10008.5.1.4.1.1.66.4" || r.header.modality == "SEG";
      if (r.status == HeaderStatus::Image && !segmentation) scan.images.push_back(std::move(r.header));
      else if (!r.header.seriesUid.empty()) scan.objects.push_back(std::move(r.header));
    }
  }
  return scan;
}

// One SeriesInfo per group, with its own copy of the headers it uses.
SeriesInfo describe(const detail::FrameGroup& group, const std::vector<DicomFileHeader>& all) {
  auto plan = std::make_shared<detail::SeriesPlan>();
  std::map<int, int> remap;
  std::vector<FrameRef> frames;
  for (const FrameRef& r : group.frames) {
    auto [it, added] = remap.try_emplace(r.file, int(plan->files.size()));
    if (added) plan->files.push_back(all[size_t(r.file)]);
    frames.push_back(FrameRef{it->second, r.frame});
  }
  detail::StackLayout layout = detail::layoutStack(plan->files, frames);
  plan->slices = std::move(layout.slices);
  plan->resample = std::move(layout.resample);
  plan->grid = layout.grid;

  SeriesInfo s;
  const DicomFileHeader& first = plan->files.front();
  s.uid = group.uid;
  s.description = first.description;
  s.modality = first.modality;
  s.identity = first.identity;
  s.localizer = first.localizer;
  s.colour = first.pixels.samplesPerPixel != 1;
  s.grid = layout.grid;
  // Stored images: a mosaic file is one, however many slices it holds.
  std::set<int> mosaicFiles;
  for (const FrameRef& r : frames) {
    if (plan->files[size_t(r.file)].mosaic.tiles > 0) mosaicFiles.insert(r.file);
    else ++s.images;
  }
  s.images += int(mosaicFiles.size());
  // Files in slice order (the order of k), then any that only hold skipped frames.
  std::vector<bool> listed(plan->files.size(), false);
  for (const FrameRef& r : plan->slices) {
    if (!listed[size_t(r.file)]) s.files.push_back(plan->files[size_t(r.file)].path);
    listed[size_t(r.file)] = true;
  }
  for (size_t f = 0; f < plan->files.size(); ++f)
    if (!listed[f]) s.files.push_back(plan->files[f].path);
  s.warnings = std::move(layout.warnings);
  if (!first.mosaicWarning.empty()) s.warnings.push_back(first.mosaicWarning);
  if (first.pixels.monochrome1) s.warnings.push_back("MONOCHROME1: values kept as rescaled (low values display bright on the scanner)");
  if (first.pixels.samplesPerPixel != 1) s.warnings.push_back("colour images: cannot be loaded as a volume");
  const detail::VoxelEncoding encoding = detail::chooseEncoding(plan->files, !plan->resample.empty());
  s.voxelType = encoding.type;
  s.rescale = encoding.rescale;
  s.plan = plan;
  return s;
}

std::vector<ObjectSeries> objectSeries(const std::vector<DicomFileHeader>& objects) {
  std::vector<ObjectSeries> out;
  for (const DicomFileHeader& h : objects) {
    auto it = std::find_if(out.begin(), out.end(), [&h](const ObjectSeries& s) { return s.uid == h.seriesUid; });
    if (it == out.end()) {
      out.push_back({h.seriesUid, h.description, h.modality, h.sopClassUid, h.identity, {}});
      it = out.end() - 1;
    }
    it->files.push_back(h.path);
  }
  return out;
}

std::vector<SeriesInfo> scanHeaders(const std::vector<std::string>& files, const std::string& where,
                                    const std::vector<std::string>& listWarnings, const Progress& progress,
                                    std::vector<ObjectSeries>* objects = nullptr) {
  HeaderScan scan = readHeaders(files, progress);
  if (objects) *objects = objectSeries(scan.objects);
  std::vector<SeriesInfo> series;
  for (const detail::FrameGroup& g : detail::groupIntoSeries(scan.images)) series.push_back(describe(g, scan.images));
  for (const std::string& v : scan.volumeFiles) {
    try {
      series.push_back(detail::scanVolumeFile(v));
    } catch (const Error& e) {
      scan.warnings.push_back(std::string("skipped volume file: ") + e.what());
    }
  }
  if (series.empty()) {
    if (scan.dicomObjects == 0) throw Error("no DICOM files in '" + where + "'");
    throw Error("no image series in '" + where + "' (" + std::to_string(scan.dicomObjects) +
                " DICOM object(s) without pixel data, such as structured reports)");
  }
  for (SeriesInfo& s : series) {
    s.warnings.insert(s.warnings.end(), listWarnings.begin(), listWarnings.end());
    s.warnings.insert(s.warnings.end(), scan.warnings.begin(), scan.warnings.end());
  }
  return series;
}

// A SeriesInfo without a plan (built by hand): re-read its files' headers.
std::shared_ptr<const detail::SeriesPlan> planFor(const SeriesInfo& info) {
  if (info.plan) return info.plan;
  if (info.files.empty()) throw Error("series '" + info.uid + "' lists no files");
  for (const SeriesInfo& s : scanHeaders(info.files, info.files.front(), {}, {}))
    if (s.uid == info.uid || info.uid.empty()) return s.plan;
  throw Error("series '" + info.uid + "' not found in its files");
}

void refuseAbsurdSize(const core::Grid& g, VoxelType type) {
  const double voxels = double(g.dims[0]) * double(g.dims[1]) * double(g.dims[2]);
  const double bytes = voxels * double(core::voxelSize(type));
  const double memory = double(::sysconf(_SC_PHYS_PAGES)) * double(::sysconf(_SC_PAGE_SIZE));
  if (g.dims[0] <= 0 || g.dims[1] <= 0 || g.dims[2] <= 0 || bytes > memory) {
    char text[160];
    std::snprintf(text, sizeof text, "volume of %lldx%lldx%lld voxels (%.1f GiB) does not fit in memory (%.1f GiB)",
                  static_cast<long long>(g.dims[0]), static_cast<long long>(g.dims[1]),
                  static_cast<long long>(g.dims[2]), bytes / 1073741824.0, memory / 1073741824.0);
    throw Error(text);
  }
}

// A mosaic is decoded whole into a scratch image, then its tiles are copied into their slices.
void decodeMosaic(const DicomFileHeader& file, const std::vector<detail::SliceTarget>& tiles,
                  const detail::VoxelEncoding& encoding, size_t voxelBytes) {
  std::vector<char> mosaic(size_t(file.pixels.rows) * size_t(file.pixels.columns) * voxelBytes);
  detail::decodeFrames(file, {detail::SliceTarget{0, mosaic.data()}}, encoding);
  detail::scatterTiles(mosaic.data(), file.pixels.columns, file.mosaic, voxelBytes, tiles);
}

// Decodes the plan's slices, in order, into consecutive slices from `base`; one work item
// per file so a compressed multi-frame file (or a mosaic) is decoded once.
void decodeSlices(const detail::SeriesPlan& plan, const detail::VoxelEncoding& encoding, void* base,
                  const Progress& progress) {
  const size_t voxelBytes = core::voxelSize(encoding.type);
  const size_t sliceBytes = size_t(plan.grid.dims[0] * plan.grid.dims[1]) * voxelBytes;
  std::vector<std::vector<detail::SliceTarget>> perFile(plan.files.size());
  for (size_t k = 0; k < plan.slices.size(); ++k) {
    const FrameRef& r = plan.slices[k];
    perFile[size_t(r.file)].push_back({r.frame, static_cast<char*>(base) + k * sliceBytes});
  }
  std::vector<size_t> work;
  for (size_t f = 0; f < perFile.size(); ++f)
    if (!perFile[f].empty()) work.push_back(f);
  detail::prepareDecoding(plan.files, detail::threadsFor(work.size()));
  detail::parallelFor(
      work.size(),
      [&](size_t i) {
        const DicomFileHeader& file = plan.files[work[i]];
        if (file.mosaic.tiles > 0) {
          decodeMosaic(file, perFile[work[i]], encoding, voxelBytes);
        } else {
          detail::decodeFrames(file, perFile[work[i]], encoding);
        }
      },
      progress);
}

// Linear interpolation between neighbouring source slices (int16 rounds to nearest).
template <class T>
VoxelVector<T> blendSlices(const VoxelVector<T>& source, const std::vector<detail::SliceBlend>& blends, size_t sliceVoxels) {
  VoxelVector<T> out(blends.size() * sliceVoxels);
  for (size_t k = 0; k < blends.size(); ++k) {
    const T* a = source.data() + size_t(blends[k].below) * sliceVoxels;
    const T* b = a + sliceVoxels;
    const double w = blends[k].weight;
    T* o = out.data() + k * sliceVoxels;
    for (size_t i = 0; i < sliceVoxels; ++i) {
      const double v = (1 - w) * double(a[i]) + w * double(b[i]);
      o[i] = std::is_same_v<T, int16_t> ? T(std::lround(v)) : T(v);
    }
  }
  return out;
}

// Pixel data shorter than Rows x Columns x frames (a cut file, or absurd Rows/Columns) is
// refused before the volume is allocated, not found out after.
void refuseShortPixelData(const DicomFileHeader& f) {
  if (!f.pixels.nativeLittleEndian) return;  // compressed sizes are known only once decoded
  const uint64_t needed = f.pixels.frameBytes() * uint64_t(f.pixels.numberOfFrames);
  if (f.pixels.pixelDataBytes < needed) {
    throw Error("inconsistent pixel data in '" + f.path + "': " + std::to_string(f.pixels.pixelDataBytes) +
                " bytes for " + std::to_string(f.pixels.numberOfFrames) + " frame(s) of " +
                std::to_string(f.pixels.frameBytes()));
  }
  std::error_code ec;
  const uint64_t size = fs::file_size(f.path, ec);
  if (!ec && size < f.pixels.pixelDataOffset + needed) {
    throw Error("truncated pixel data in '" + f.path + "': " + std::to_string(size - std::min(size, f.pixels.pixelDataOffset)) +
                " of " + std::to_string(needed) + " bytes");
  }
}

}  // namespace

std::vector<SeriesInfo> scanFolder(const std::string& path, const Progress& progress,
                                   std::vector<ObjectSeries>* objects) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw Error("no such file or folder: '" + path + "'");
  if (fs::is_regular_file(st)) {
    if (::access(path.c_str(), R_OK) != 0) throw Error("cannot read '" + path + "'");
    if (detail::isVolumeFile(path)) return {detail::scanVolumeFile(path)};
    return scanHeaders({path}, path, {}, progress, objects);
  }
  if (!fs::is_directory(st)) throw Error("'" + path + "' is neither a file nor a folder");
  if (::access(path.c_str(), R_OK | X_OK) != 0) throw Error("cannot read folder '" + path + "'");
  const detail::FileList list = detail::listFiles(path);
  if (list.files.empty()) throw Error("no files in '" + path + "'");
  return scanHeaders(list.files, path, list.warnings, progress, objects);
}

std::shared_ptr<Volume> loadSeries(const SeriesInfo& series, const Progress& progress) {
  const std::shared_ptr<const detail::SeriesPlan> plan = planFor(series);
  if (!plan->volumeFile.empty()) return detail::loadVolumeFile(series, progress);

  auto volume = std::make_shared<Volume>();
  volume->grid = plan->grid;
  volume->seriesUid = series.uid;
  volume->description = series.description;
  volume->modality = series.modality;
  volume->identity = plan->files.empty() ? series.identity : plan->files.front().identity;
  volume->interpolatedSlices = !plan->resample.empty();
  volume->warnings = series.warnings;
  if (!plan->files.empty()) volume->sourceFile = plan->files.front().path;
  for (const DicomFileHeader& f : plan->files) volume->sourceFiles.push_back(f.path);
  const detail::VoxelEncoding encoding = detail::chooseEncoding(plan->files, !plan->resample.empty());
  volume->type = encoding.type;
  volume->rescale = encoding.rescale;
  refuseAbsurdSize(plan->grid, volume->type);

  const int64_t sliceVoxels = plan->grid.dims[0] * plan->grid.dims[1];
  for (const DicomFileHeader& f : plan->files) {
    if (f.sliceColumns() != plan->grid.dims[0] || f.sliceRows() != plan->grid.dims[1]) {
      throw Error("inconsistent image size in '" + f.path + "'");
    }
    refuseShortPixelData(f);
  }
  const VoxelType type = volume->type;
  if (plan->resample.empty()) {
    if (type == VoxelType::Int16) {
      volume->int16Voxels.resize(size_t(volume->voxelCount()));
      decodeSlices(*plan, encoding, volume->int16Voxels.data(), progress);
    } else {
      volume->floatVoxels.resize(size_t(volume->voxelCount()));
      decodeSlices(*plan, encoding, volume->floatVoxels.data(), progress);
    }
  } else if (type == VoxelType::Int16) {
    VoxelVector<int16_t> source(plan->slices.size() * size_t(sliceVoxels));
    decodeSlices(*plan, encoding, source.data(), progress);
    volume->int16Voxels = blendSlices(source, plan->resample, size_t(sliceVoxels));
  } else {
    VoxelVector<float> source(plan->slices.size() * size_t(sliceVoxels));
    decodeSlices(*plan, encoding, source.data(), progress);
    volume->floatVoxels = blendSlices(source, plan->resample, size_t(sliceVoxels));
  }
  return volume;
}

}  // namespace io
