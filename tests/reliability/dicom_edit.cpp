#include "tests/reliability/dicom_edit.h"

#include <gdcmReader.h>
#include <gdcmWriter.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace reliability {
namespace {

gdcm::Tag toGdcm(DicomTag t) { return gdcm::Tag(t.group, t.element); }

template <class Edit>
void editFile(const std::string& path, Edit edit) {
  gdcm::Reader reader;
  reader.SetFileName(path.c_str());
  if (!reader.Read()) throw std::runtime_error("cannot read DICOM file " + path);
  gdcm::File& file = reader.GetFile();
  edit(file.GetDataSet());
  gdcm::Writer writer;
  writer.SetFileName(path.c_str());
  writer.SetFile(file);
  writer.CheckFileMetaInformationOff();
  if (!writer.Write()) throw std::runtime_error("cannot write DICOM file " + path);
}

std::vector<double> numbers(const std::string& text) {
  std::vector<double> v;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, '\\')) v.push_back(std::stod(item));
  return v;
}

template <class T>
std::string binary(const std::string& text) {
  std::string bytes;
  for (double x : numbers(text)) {
    const T v = T(x);
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof v);
    bytes.append(b, sizeof b);
  }
  return bytes;
}

}  // namespace

void setElement(const std::string& path, DicomTag tag, const std::string& vr, const std::string& value) {
  const gdcm::VR::VRType type = gdcm::VR::GetVRType(vr.c_str());
  if (type == gdcm::VR::INVALID || type == gdcm::VR::VR_END) throw std::invalid_argument("unknown VR " + vr);
  std::string bytes = vr == "US" ? binary<uint16_t>(value) : vr == "FD" ? binary<double>(value) : value;
  if (bytes.size() % 2) bytes.push_back(vr == "UI" ? '\0' : ' ');
  editFile(path, [&](gdcm::DataSet& ds) {
    gdcm::DataElement de(toGdcm(tag));
    de.SetVR(type);
    de.SetByteValue(bytes.data(), uint32_t(bytes.size()));
    ds.Replace(de);
  });
}

void removeElement(const std::string& path, DicomTag tag) {
  editFile(path, [&](gdcm::DataSet& ds) { ds.Remove(toGdcm(tag)); });
}

uint64_t pixelDataOffset(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The last PixelData element header (explicit VR: tag, "OW"/"OB", 2 reserved, 4 length).
  for (const char* vr : {"OW", "OB"}) {
    const std::string header = std::string("\xe0\x7f\x10\x00", 4) + vr;
    const size_t at = bytes.rfind(header);
    if (at != std::string::npos) return at + 12;
  }
  throw std::runtime_error("no native PixelData in " + path);
}

void setPixelDataLength(const std::string& path, uint32_t length) {
  std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  for (const bool big : {false, true}) {
    const std::string tag = big ? std::string("\x7f\xe0\x00\x10", 4) : std::string("\xe0\x7f\x10\x00", 4);
    for (const char* vr : {"OW", "OB"}) {
      const size_t at = bytes.rfind(tag + vr);
      if (at == std::string::npos) continue;
      char value[4];
      for (int b = 0; b < 4; ++b) value[big ? 3 - b : b] = char((length >> (8 * b)) & 0xff);
      file.clear();
      file.seekp(std::streamoff(at + 8));
      file.write(value, 4);
      return;
    }
  }
  throw std::runtime_error("no PixelData element in " + path);
}

void insertStrayBytesBeforeJpegScan(const std::string& path) {
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const size_t soi = bytes.find("\xff\xd8\xff", 0, 3);
  const size_t sos = soi == std::string::npos ? soi : bytes.find("\xff\xda", soi, 2);
  // The fragment's item header (FFFE,E000 and a 32-bit length) sits right before the stream.
  if (sos == std::string::npos || soi < 8 || std::memcmp(bytes.data() + soi - 8, "\xfe\xff\x00\xe0", 4) != 0) {
    throw std::runtime_error("no JPEG fragment in " + path);
  }
  uint32_t length;
  std::memcpy(&length, bytes.data() + soi - 4, 4);
  length += 12;
  std::memcpy(bytes.data() + soi - 4, &length, 4);
  bytes.insert(sos, std::string(10, '\0') + "\x07\x0a");
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

}  // namespace reliability
