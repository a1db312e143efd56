#include "io/pixel_decode.h"

#include <gdcmImage.h>
#include <gdcmReader.h>
#include <gdcmUIDs.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>

#include "io/dicom_preflight.h"
#include "io/dicom_values.h"
#include "io/isolated_decode.h"
#include "io/read_only_file.h"
#include "io/rle_decode.h"
#include "io/series.h"

namespace io::detail {
namespace {

// Stored-value layout after decoding (GDCM may change it for compressed syntaxes).
struct StoredLayout {
  int bitsAllocated = 16, bitsStored = 16;
  bool isSigned = false;
};

bool integral(double v) { return std::abs(v - std::round(v)) < 1e-9; }

std::string syntaxName(const std::string& uid) {
  gdcm::UIDs u;
  if (u.SetFromUID(uid.c_str()) && u.GetName()) return std::string(u.GetName()) + " (" + uid + ")";
  return uid;
}

template <class Src, class Dst>
void convert(const unsigned char* src, Dst* dst, int64_t count, const StoredLayout& s, double slope, double intercept) {
  const int shift = int(sizeof(Src) * 8) - s.bitsStored;  // masks bits above BitsStored
  const bool masked = shift > 0;
  const bool identity = slope == 1 && intercept == 0 && !masked;
  auto one = [&](int64_t i) {
    Src raw;
    std::memcpy(&raw, src + i * int64_t(sizeof(Src)), sizeof raw);
    int64_t v = raw;
    if (masked) {
      using U = std::make_unsigned_t<Src>;
      const U bits = U(U(raw) << shift);
      v = s.isSigned ? int64_t(std::make_signed_t<U>(bits) >> shift) : int64_t(U(bits >> shift));
    }
    Dst out;
    if constexpr (std::is_same_v<Dst, int16_t>) {
      out = identity ? Dst(v) : Dst(v * std::llround(slope) + std::llround(intercept));
    } else {
      out = Dst(double(v) * slope + intercept);
    }
    std::memcpy(dst + i, &out, sizeof out);
  };
  // Source and destination may share memory (the raw frame read into the slice's leading
  // bytes): a wider destination converts backwards so no value is overwritten before it is read.
  if (identity && sizeof(Src) == sizeof(Dst) && static_cast<const void*>(src) == static_cast<const void*>(dst)) return;
  if (sizeof(Dst) > sizeof(Src)) {
    for (int64_t i = count - 1; i >= 0; --i) one(i);
  } else {
    for (int64_t i = 0; i < count; ++i) one(i);
  }
}

// 16-bit stored values, the common case, in loops the compiler vectorises: masking and sign
// extension as one shift pair, the signedness hoisted out of the loop.
template <bool Signed, class Dst>
void convert16(const unsigned char* src, Dst* dst, int64_t count, int bitsStored, double slope, double intercept) {
  const unsigned shift = 32u - unsigned(bitsStored);
  auto stored = [shift](const unsigned char* at) {
    uint16_t raw;
    std::memcpy(&raw, at, sizeof raw);
    const uint32_t high = uint32_t(raw) << shift;
    return Signed ? int32_t(high) >> shift : int32_t(high >> shift);
  };
  if constexpr (std::is_same_v<Dst, int16_t>) {
    const int32_t m = int32_t(std::llround(slope)), b = int32_t(std::llround(intercept));
    for (int64_t i = 0; i < count; ++i) {
      const int16_t out = int16_t(stored(src + 2 * i) * m + b);
      std::memcpy(dst + i, &out, sizeof out);
    }
  } else {
    // Wider destination, possibly over its own source: last voxel first.
    for (int64_t i = count - 1; i >= 0; --i) {
      const float out = float(stored(src + 2 * i) * slope + intercept);
      std::memcpy(dst + i, &out, sizeof out);
    }
  }
}

template <class Dst>
void convertAs(const unsigned char* src, Dst* dst, int64_t count, const StoredLayout& s, double slope, double intercept) {
  if (s.bitsAllocated == 8) {
    s.isSigned ? convert<int8_t>(src, dst, count, s, slope, intercept) : convert<uint8_t>(src, dst, count, s, slope, intercept);
  } else if (s.bitsAllocated == 16) {
    const bool identity = slope == 1 && intercept == 0 && s.bitsStored == 16 && s.isSigned;
    if (identity && std::is_same_v<Dst, int16_t> && static_cast<const void*>(src) == static_cast<const void*>(dst)) return;
    s.isSigned ? convert16<true>(src, dst, count, s.bitsStored, slope, intercept)
               : convert16<false>(src, dst, count, s.bitsStored, slope, intercept);
  } else {
    s.isSigned ? convert<int32_t>(src, dst, count, s, slope, intercept) : convert<uint32_t>(src, dst, count, s, slope, intercept);
  }
}

// Converts `count` stored values at `src` into the slice at `dst` (src may equal dst).
void store(const unsigned char* src, void* dst, int64_t count, const StoredLayout& s, const FrameHeader& frame,
           const VoxelEncoding& e) {
  if (e.type == VoxelType::Float32) {
    convertAs(src, static_cast<float*>(dst), count, s, frame.slope, frame.intercept);
  } else if (e.perFrameRescale) {
    convertAs(src, static_cast<int16_t*>(dst), count, s, frame.slope, frame.intercept);
  } else {
    convertAs(src, static_cast<int16_t*>(dst), count, s, 1.0, double(e.offset));
  }
}

void requireOpen(const ReadOnlyFile& in, const std::string& path) {
  if (!in.isOpen()) throw Error("cannot open '" + path + "': " + std::strerror(in.openError()));
}

void decodeNative(const DicomFileHeader& file, const std::vector<SliceTarget>& targets, const VoxelEncoding& e) {
  const PixelFormat& px = file.pixels;
  const uint64_t frameBytes = px.frameBytes();
  if (px.pixelDataBytes < frameBytes * uint64_t(px.numberOfFrames)) {
    throw Error("inconsistent pixel data in '" + file.path + "': " + std::to_string(px.pixelDataBytes) +
                " bytes for " + std::to_string(px.numberOfFrames) + " frame(s) of " + std::to_string(frameBytes));
  }
  const ReadOnlyFile in(file.path);
  requireOpen(in, file.path);
  const StoredLayout layout{px.bitsAllocated, px.bitsStored, px.isSigned};
  const int64_t count = int64_t(px.rows) * px.columns;
  const bool inPlace = uint64_t(px.bitsAllocated / 8) <= core::voxelSize(e.type);
  std::vector<unsigned char> scratch(inPlace ? 0 : frameBytes);
  for (const SliceTarget& t : targets) {
    auto* buffer = inPlace ? static_cast<unsigned char*>(t.slice) : scratch.data();
    const size_t done = in.readAt(px.pixelDataOffset + uint64_t(t.frame) * frameBytes, frameBytes, buffer);
    if (done < frameBytes) {
      throw Error("truncated pixel data in '" + file.path + "': frame " + std::to_string(t.frame) + " has " +
                  std::to_string(done) + " of " + std::to_string(frameBytes) + " bytes");
    }
    store(buffer, t.slice, count, layout, file.frames[size_t(t.frame)], e);
  }
}

// The GDCM part of decoding, run in the decoder child: reads the file and writes the
// decoded stored values of all its frames to `out` (`bytes` long).
void gdcmDecodeInto(const DicomFileHeader& file, const std::string& syntax, unsigned char* out, uint64_t bytes) {
  // Only the pixel codecs of GDCM are used: gdcm::ImageReader would re-derive spacing,
  // rescale and orientation through ImageHelper, whose assertions (Debian builds GDCM with
  // them on) abort on values our own header parse already handled (e.g. a RescaleSlope of 0,
  // found by the fuzzer). The pixel format comes from that parse.
  gdcm::Reader reader;
  reader.SetFileName(file.path.c_str());
  if (!reader.Read()) throw Error("cannot decode '" + file.path + "' (transfer syntax " + syntax + ")");
  const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
  const gdcm::Tag pixelData = gdcmTag(core::tag::PixelData);
  if (!ds.FindDataElement(pixelData)) throw Error("no pixel data in '" + file.path + "'");
  const PixelFormat& px = file.pixels;
  gdcm::Image image;
  image.SetNumberOfDimensions(px.numberOfFrames > 1 ? 3 : 2);
  image.SetDimension(0, unsigned(px.columns));
  image.SetDimension(1, unsigned(px.rows));
  if (px.numberOfFrames > 1) image.SetDimension(2, unsigned(px.numberOfFrames));
  image.SetPixelFormat(gdcm::PixelFormat(1, (unsigned short)px.bitsAllocated, (unsigned short)px.bitsStored,
                                         (unsigned short)(px.bitsStored - 1), px.isSigned ? 1 : 0));
  image.SetPhotometricInterpretation(px.monochrome1 ? gdcm::PhotometricInterpretation::MONOCHROME1
                                                    : gdcm::PhotometricInterpretation::MONOCHROME2);
  image.SetTransferSyntax(reader.GetFile().GetHeader().GetDataSetTransferSyntax());
  image.SetDataElement(ds.GetDataElement(pixelData));
  const uint64_t length = image.GetBufferLength();
  if (length < bytes) throw Error("truncated pixel data in '" + file.path + "'");
  std::vector<char> wider(length > bytes ? length : 0);  // GDCM writes its whole buffer length
  if (!image.GetBuffer(wider.empty() ? reinterpret_cast<char*>(out) : wider.data())) {
    throw Error("unsupported transfer syntax " + syntax + " in '" + file.path + "' (cannot decode its pixel data)");
  }
  if (!wider.empty()) std::memcpy(out, wider.data(), bytes);
}

// What the decoder child needs of a file: its path and the pixel format our header parse found
// (the child cannot see the parent's memory as it is now, only as it was when it was forked).
std::string requestFor(const DicomFileHeader& f) {
  const PixelFormat& p = f.pixels;
  return std::to_string(p.rows) + ' ' + std::to_string(p.columns) + ' ' + std::to_string(p.numberOfFrames) + ' ' +
         std::to_string(p.bitsAllocated) + ' ' + std::to_string(p.bitsStored) + ' ' + std::to_string(int(p.isSigned)) +
         ' ' + std::to_string(int(p.monochrome1)) + ' ' + p.transferSyntaxUid + '\n' + f.path;
}

DicomFileHeader fromRequest(const std::string& request) {
  DicomFileHeader f;
  PixelFormat& p = f.pixels;
  const size_t newline = request.find('\n');
  std::istringstream fields(request.substr(0, newline));
  int isSigned = 0, monochrome1 = 0;
  fields >> p.rows >> p.columns >> p.numberOfFrames >> p.bitsAllocated >> p.bitsStored >> isSigned >> monochrome1 >>
      p.transferSyntaxUid;
  p.isSigned = isSigned != 0;
  p.monochrome1 = monochrome1 != 0;
  f.path = request.substr(newline + 1);
  return f;
}

// The decoder children, shared by every load of the process.
DecoderPool& decoders() {
  static DecoderPool pool([](const std::string& request, unsigned char* out, size_t bytes) {
    const DicomFileHeader file = fromRequest(request);
    gdcmDecodeInto(file, syntaxName(file.pixels.transferSyntaxUid), out, bytes);
  });
  return pool;
}

void decodeWithGdcm(const DicomFileHeader& file, const std::vector<SliceTarget>& targets, const VoxelEncoding& e) {
  // GDCM allocates (and zeroes) whatever length an element declares before reading it: a
  // 1 kB file declaring 4 GB of pixel data would cost 4 GB and seconds. Walk it first.
  std::string damage;
  if (!passesPreflight(file.path, damage, true)) throw Error("damaged pixel data in '" + file.path + "': " + damage);
  const PixelFormat& px = file.pixels;
  const StoredLayout layout{px.bitsAllocated, px.bitsStored, px.isSigned};
  const uint64_t frameBytes = uint64_t(px.rows) * px.columns * uint64_t(layout.bitsAllocated / 8);
  const uint64_t bytes = frameBytes * uint64_t(px.numberOfFrames);
  // The codecs assert (abort) on some corrupt streams: they run in a child process.
  const DecoderPool::Lease lease = decoders().acquire();
  const unsigned char* decoded = lease.decoder().decode(requestFor(file), bytes, file.path,
                                                        syntaxName(px.transferSyntaxUid), isolatedDecodeTimeoutS(bytes));
  const int64_t count = int64_t(px.rows) * px.columns;
  for (const SliceTarget& t : targets)
    store(decoded + uint64_t(t.frame) * frameBytes, t.slice, count, layout, file.frames[size_t(t.frame)], e);
}

const char kRleLossless[] = "1.2.840.10008.1.2.5";

// RLE in process (io/rle_decode.h). The file's encapsulated value and the decoded frame go
// through buffers each loading thread keeps, so a series costs no allocation per file.
void decodeRle(const DicomFileHeader& file, const std::vector<SliceTarget>& targets, const VoxelEncoding& e) {
  const PixelFormat& px = file.pixels;
  const ReadOnlyFile in(file.path);
  requireOpen(in, file.path);
  uint64_t end = 0;
  if (!in.regularSize(&end) || end < px.encapsulatedOffset) throw Error("truncated pixel data in '" + file.path + "'");
  thread_local std::vector<unsigned char> value, frame;
  value.resize(size_t(end - px.encapsulatedOffset));
  if (in.readAt(px.encapsulatedOffset, value.size(), value.data()) < value.size()) {
    throw Error("truncated pixel data in '" + file.path + "'");
  }
  const StoredLayout layout{px.bitsAllocated, px.bitsStored, px.isSigned};
  const size_t count = size_t(px.rows) * size_t(px.columns);
  const int bytesPerSample = px.bitsAllocated / 8;
  try {
    auto fragments = rleFragments(value.data(), value.size());
    // One fragment per frame is the rule; a single frame split over several is read joined.
    std::vector<unsigned char> joined;
    if (px.numberOfFrames == 1 && fragments.size() > 1) {
      for (const auto& f : fragments) joined.insert(joined.end(), f.first, f.first + f.second);
      fragments = {{joined.data(), joined.size()}};
    }
    if (fragments.size() != size_t(px.numberOfFrames)) {
      throw std::runtime_error(std::to_string(fragments.size()) + " fragments for " + std::to_string(px.numberOfFrames) +
                               " frames (RLE needs one per frame)");
    }
    frame.resize(count * size_t(bytesPerSample));
    for (const SliceTarget& t : targets) {
      const auto& fragment = fragments[size_t(t.frame)];
      decodeRleFrame(fragment.first, fragment.second, count, bytesPerSample, frame.data());
      store(frame.data(), t.slice, int64_t(count), layout, file.frames[size_t(t.frame)], e);
    }
  } catch (const std::runtime_error& damage) {
    throw Error("damaged pixel data in '" + file.path + "': " + damage.what());
  }
}

bool decodedInProcess(const PixelFormat& px) { return px.nativeLittleEndian || px.transferSyntaxUid == kRleLossless; }

}  // namespace

void prepareDecoding(const std::vector<DicomFileHeader>& files, size_t threads) {
  const bool compressed = std::any_of(files.begin(), files.end(), [](const DicomFileHeader& f) {
    return !decodedInProcess(f.pixels) && f.pixels.samplesPerPixel == 1;
  });
  if (compressed) decoders().prepare(threads);
}

VoxelEncoding chooseEncoding(const std::vector<DicomFileHeader>& files, bool blended) {
  VoxelEncoding e;
  bool shared = true, integralFits = true;
  const FrameHeader* first = nullptr;
  bool unsigned16 = false, over16 = false;
  for (const DicomFileHeader& f : files) {
    const int bits = f.pixels.bitsStored;
    if (bits > 16 || bits <= 0) over16 = true;
    unsigned16 |= !f.pixels.isSigned && bits == 16;
    const double lo = f.pixels.isSigned ? -std::ldexp(1.0, bits - 1) : 0.0;
    const double hi = f.pixels.isSigned ? std::ldexp(1.0, bits - 1) - 1 : std::ldexp(1.0, bits) - 1;
    for (const FrameHeader& fr : f.frames) {
      if (!first) first = &fr;
      shared &= fr.slope == first->slope && fr.intercept == first->intercept;
      if (!integral(fr.slope) || !integral(fr.intercept)) integralFits = false;
      const double a = lo * fr.slope + fr.intercept, b = hi * fr.slope + fr.intercept;
      if (std::min(a, b) < -32768 || std::max(a, b) > 32767) integralFits = false;
    }
  }
  if (over16 || !first) {
    e.type = over16 ? VoxelType::Float32 : VoxelType::Int16;
    return e;
  }
  // A signed/unsigned mix (never seen in one series) cannot share the offset: per-frame rules.
  const bool mixed = unsigned16 && std::any_of(files.begin(), files.end(), [](const DicomFileHeader& f) {
    return f.pixels.isSigned || f.pixels.bitsStored != 16;
  });
  if (!blended && shared && !mixed && std::isfinite(first->slope) && std::isfinite(first->intercept) && first->slope > 0) {
    e.offset = unsigned16 ? -32768 : 0;
    e.rescale = {first->slope, first->intercept - e.offset * first->slope};
    return e;
  }
  if (integralFits) {
    e.perFrameRescale = true;
    return e;
  }
  e.type = VoxelType::Float32;
  return e;
}

void decodeFrames(const DicomFileHeader& file, const std::vector<SliceTarget>& targets, const VoxelEncoding& e) {
  if (file.pixels.samplesPerPixel != 1) {
    throw Error("colour images are not supported ('" + file.path + "' has " +
                std::to_string(file.pixels.samplesPerPixel) + " samples per pixel)");
  }
  // Layouts the conversion has no rule for (its masking shifts by BitsAllocated - BitsStored),
  // and that gdcm::PixelFormat would assert on, are refused first.
  const PixelFormat& px = file.pixels;
  if ((px.bitsAllocated != 8 && px.bitsAllocated != 16 && px.bitsAllocated != 32) || px.bitsStored < 1 ||
      px.bitsStored > px.bitsAllocated) {
    throw Error("unsupported pixel format in '" + file.path + "' (BitsAllocated " +
                std::to_string(px.bitsAllocated) + ", BitsStored " + std::to_string(px.bitsStored) + ")");
  }
  if (file.pixels.nativeLittleEndian) {
    decodeNative(file, targets, e);
  } else if (px.transferSyntaxUid == kRleLossless) {
    decodeRle(file, targets, e);
  } else {
    decodeWithGdcm(file, targets, e);
  }
}

}  // namespace io::detail
