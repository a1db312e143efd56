// io::thumbnail (io/series.h): the middle slice decoded as the loader decodes it (native
// pixels read in place, codecs in their child process), windowed and shrunk.
#include <algorithm>
#include <cmath>

#include "io/pixel_decode.h"
#include "io/series.h"
#include "io/series_plan.h"

namespace io {

Thumbnail thumbnail(const SeriesInfo& series, int maxSize) {
  if (!series.plan || series.plan->files.empty() || series.plan->slices.empty())
    throw Error("no DICOM slices to preview in series '" + series.uid + "'");
  if (series.colour) throw Error("colour images have no greyscale preview");
  const detail::SeriesPlan& plan = *series.plan;
  const detail::FrameRef middle = plan.slices[plan.slices.size() / 2];
  const detail::DicomFileHeader& file = plan.files[size_t(middle.file)];
  const int w = file.sliceColumns(), h = file.sliceRows();
  if (w <= 0 || h <= 0) throw Error("no image in '" + file.path + "'");
  // A header may claim anything (65535 x 65535): nothing is allocated for a preview that the
  // file cannot hold or that no scanner makes.
  constexpr int64_t kMaxPreviewPixels = int64_t(8192) * 8192;
  if (int64_t(w) * int64_t(h) > kMaxPreviewPixels) throw Error("slice too large to preview in '" + file.path + "'");
  if (file.pixels.nativeLittleEndian && file.pixels.pixelDataBytes < file.pixels.frameBytes())
    throw Error("truncated pixel data in '" + file.path + "'");
  const detail::VoxelEncoding encoding = detail::chooseEncoding({file});
  std::vector<float> values(size_t(w) * size_t(h));
  if (encoding.type == VoxelType::Int16) {
    std::vector<int16_t> voxels(values.size());
    detail::prepareDecoding({file}, 1);
    detail::decodeFrames(file, {{middle.frame, voxels.data()}}, encoding);
    for (size_t i = 0; i < voxels.size(); ++i) values[i] = float(encoding.rescale.value(voxels[i]));
  } else {
    detail::prepareDecoding({file}, 1);
    detail::decodeFrames(file, {{middle.frame, values.data()}}, encoding);
  }
  // Window: the 1st to 99th percentile of the slice, so a few bright or dark pixels do not
  // flatten the picture.
  std::vector<float> sorted = values;
  const auto at = [&sorted](double q) {
    const size_t k = std::min(sorted.size() - 1, size_t(q * double(sorted.size() - 1)));
    std::nth_element(sorted.begin(), sorted.begin() + long(k), sorted.end());
    return sorted[k];
  };
  const float low = at(0.01), high = at(0.99);
  const float span = high > low ? high - low : 1.0f;
  const double scale = double(std::max(w, h)) / double(std::max(1, maxSize));
  Thumbnail t;
  t.width = std::max(1, int(std::lround(w / std::max(1.0, scale))));
  t.height = std::max(1, int(std::lround(h / std::max(1.0, scale))));
  t.pixels.resize(size_t(t.width) * size_t(t.height));
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x) {
      // The mean of the source pixels this one covers.
      const int x0 = int(x * double(w) / t.width), x1 = std::max(x0 + 1, int((x + 1) * double(w) / t.width));
      const int y0 = int(y * double(h) / t.height), y1 = std::max(y0 + 1, int((y + 1) * double(h) / t.height));
      double sum = 0;
      for (int yy = y0; yy < y1; ++yy)
        for (int xx = x0; xx < x1; ++xx) sum += values[size_t(yy) * size_t(w) + size_t(xx)];
      const double mean = sum / double((x1 - x0) * (y1 - y0));
      t.pixels[size_t(y) * size_t(t.width) + size_t(x)] =
          uint8_t(std::clamp(std::lround(255.0 * (mean - low) / span), 0L, 255L));
    }
  return t;
}

}  // namespace io
