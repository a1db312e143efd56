#include "io/volume_file.h"

#include <itkImageIOBase.h>
#include <itkMetaImageIO.h>
#include <itkNiftiImageIO.h>
#include <itkNrrdImageIO.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "io/raw_volume_header.h"
#include "io/series_plan.h"

namespace io::detail {
namespace {

namespace fs = std::filesystem;

bool endsWith(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  return std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(),
                    [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == b; });
}

bool isRawHeader(const std::string& path) { return endsWith(path, ".dat") || endsWith(path, ".vvd"); }

itk::ImageIOBase::Pointer itkReaderFor(const std::string& path) {
  const itk::ImageIOBase::Pointer candidates[] = {itk::NrrdImageIO::New().GetPointer(),
                                                  itk::MetaImageIO::New().GetPointer(),
                                                  itk::NiftiImageIO::New().GetPointer()};
  for (const auto& io : candidates) {
    if (io->CanReadFile(path.c_str())) {
      io->SetFileName(path);
      return io;
    }
  }
  throw Error("cannot read volume file '" + path + "'");
}

// uint16 voxels stay 16-bit: moved down by 32768 in place (x - 32768 as two's complement
// int16), which the rescale's intercept takes back.
constexpr Rescale kUnsigned16{1, 32768};
void settleUnsigned16(Volume& v) {
  auto* u = reinterpret_cast<uint16_t*>(v.int16Voxels.data());
  for (size_t i = 0, n = v.int16Voxels.size(); i < n; ++i) u[i] ^= 0x8000;
  v.rescale = kUnsigned16;
}

template <class T>
void widen(const std::vector<char>& raw, Volume& v) {
  const size_t n = raw.size() / sizeof(T);
  const T* p = reinterpret_cast<const T*>(raw.data());
  if constexpr (std::is_same_v<T, uint8_t> || std::is_same_v<T, int8_t> || std::is_same_v<T, int16_t>) {
    v.int16Voxels.assign(p, p + n);
  } else {
    v.type = VoxelType::Float32;
    v.floatVoxels.assign(p, p + n);
  }
}

void readItkVoxels(const std::string& path, Volume& v) {
  const itk::ImageIOBase::Pointer io = itkReaderFor(path);
  io->ReadImageInformation();
  if (io->GetNumberOfComponents() != 1) throw Error("'" + path + "' is not a scalar volume");
  itk::ImageIORegion region(io->GetNumberOfDimensions());
  for (unsigned i = 0; i < io->GetNumberOfDimensions(); ++i) region.SetSize(i, io->GetDimensions(i));
  io->SetIORegion(region);  // the whole volume (NIfTI reads only the requested region)
  using C = itk::IOComponentEnum;
  const C type = io->GetComponentType();
  if (type == C::USHORT || type == C::SHORT) {
    v.int16Voxels.resize(size_t(v.voxelCount()));
    io->Read(v.int16Voxels.data());
    if (type == C::USHORT) settleUnsigned16(v);
    return;
  }
  std::vector<char> raw(io->GetImageSizeInBytes());
  io->Read(raw.data());
  switch (type) {
    case C::UCHAR: widen<uint8_t>(raw, v); break;
    case C::CHAR: widen<int8_t>(raw, v); break;
    case C::UINT: widen<uint32_t>(raw, v); break;
    case C::INT: widen<int32_t>(raw, v); break;
    case C::FLOAT: widen<float>(raw, v); break;
    case C::DOUBLE: widen<double>(raw, v); break;
    default: throw Error("unsupported voxel type in '" + path + "'");
  }
}

void readRawVoxels(const RawVolumeHeader& h, Volume& v) {
  const uint64_t bytes = uint64_t(v.voxelCount()) * uint64_t(h.bytesPerVoxel);
  std::error_code ec;
  const auto size = fs::file_size(h.rawPath, ec);
  if (ec) throw Error("cannot read raw data '" + h.rawPath + "': " + ec.message());
  if (size < bytes) {
    throw Error("truncated raw data '" + h.rawPath + "': " + std::to_string(size) + " of " + std::to_string(bytes) + " bytes");
  }
  std::ifstream in(h.rawPath, std::ios::binary);
  v.int16Voxels.resize(size_t(v.voxelCount()));
  char* dst = reinterpret_cast<char*>(v.int16Voxels.data());
  in.read(dst, std::streamsize(bytes));
  if (!in) throw Error("cannot read raw data '" + h.rawPath + "'");
  if (h.bytesPerVoxel == 1) {
    // Widen uint8 to int16 in place, last voxel first.
    for (int64_t i = v.voxelCount() - 1; i >= 0; --i) v.int16Voxels[size_t(i)] = int16_t(static_cast<uint8_t>(dst[i]));
  } else {
    settleUnsigned16(v);
  }
}

}  // namespace

bool isVolumeFile(const std::string& path) {
  for (const char* ext : {".nrrd", ".nhdr", ".mha", ".mhd", ".nii", ".nii.gz", ".dat", ".vvd"})
    if (endsWith(path, ext)) return true;
  return false;
}

SeriesInfo scanVolumeFile(const std::string& path) {
  SeriesInfo s;
  s.uid = path;
  s.description = fs::path(path).filename().string();
  s.modality = "OT";
  s.images = 1;
  s.files = {path};
  core::Grid& g = s.grid;
  if (isRawHeader(path)) {
    const RawVolumeHeader h = readRawVolumeHeader(path);
    if (h.bytesPerVoxel == 2) s.rescale = kUnsigned16;
    g.dims = h.dims;
    g.spacingMm = {h.spacing[0], h.spacing[1], h.spacing[2]};
    g.originLps = {h.origin[0], h.origin[1], h.origin[2]};
  } else {
    const itk::ImageIOBase::Pointer io = itkReaderFor(path);
    try {
      io->ReadImageInformation();
    } catch (const itk::ExceptionObject&) {
      throw Error("cannot read volume file '" + path + "'");
    }
    if (io->GetNumberOfDimensions() > 3 || io->GetNumberOfDimensions() < 2) {
      throw Error("'" + path + "' has " + std::to_string(io->GetNumberOfDimensions()) + " dimensions (2 or 3 supported)");
    }
    for (unsigned i = 0; i < io->GetNumberOfDimensions(); ++i) {
      g.dims[i] = int64_t(io->GetDimensions(i));
      g.spacingMm[int(i)] = io->GetSpacing(i);
      g.originLps[int(i)] = io->GetOrigin(i);
      const auto column = io->GetDirection(i);
      for (unsigned r = 0; r < io->GetNumberOfDimensions(); ++r) g.direction[r * 3 + i] = column[r];
    }
    if (io->GetNumberOfDimensions() == 2) g.dims[2] = 1;
    using C = itk::IOComponentEnum;
    const C type = io->GetComponentType();
    if (type == C::USHORT) s.rescale = kUnsigned16;
    if (type != C::USHORT && type != C::SHORT && type != C::UCHAR && type != C::CHAR) s.voxelType = VoxelType::Float32;
  }
  auto plan = std::make_shared<SeriesPlan>();
  plan->volumeFile = path;
  plan->grid = g;
  s.plan = plan;
  return s;
}

std::shared_ptr<Volume> loadVolumeFile(const SeriesInfo& series, const Progress& progress) {
  const SeriesInfo info = series.plan ? series : scanVolumeFile(series.files.at(0));
  auto v = std::make_shared<Volume>();
  v->grid = info.grid;
  v->seriesUid = info.uid;
  v->description = info.description;
  v->modality = info.modality;
  if (progress && !progress(0.0)) throw Cancelled();
  const std::string& path = info.plan->volumeFile;
  try {
    if (isRawHeader(path)) {
      readRawVoxels(readRawVolumeHeader(path), *v);
    } else {
      readItkVoxels(path, *v);
    }
  } catch (const itk::ExceptionObject& e) {
    throw Error("cannot read volume file '" + path + "': " + e.GetDescription());
  }
  if (progress && !progress(1.0)) throw Cancelled();
  return v;
}

}  // namespace io::detail
