#include "io/raw_volume_header.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/series.h"

namespace io::detail {
namespace {

std::string upper(std::string s) {
  for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

int bytesForFormat(const std::string& format, const std::string& headerPath) {
  const std::string f = upper(format);
  if (f == "UCHAR" || f == "UINT8") return 1;
  if (f == "USHORT" || f == "UINT16") return 2;
  throw Error("unsupported voxel format '" + format + "' in '" + headerPath + "' (uint8 and uint16 are supported)");
}

// Value of attribute `name` in the first XML element that starts with `element`.
std::string xmlAttribute(const std::string& xml, const std::string& element, const std::string& name) {
  const size_t at = xml.find("<" + element);
  if (at == std::string::npos) return {};
  const size_t close = xml.find('>', at);
  const std::string tag = xml.substr(at, close - at);
  const size_t key = tag.find(" " + name + "=\"");
  if (key == std::string::npos) return {};
  const size_t start = key + name.size() + 3;
  return tag.substr(start, tag.find('"', start) - start);
}

// The <value x= y= z=> of the MetaItem called `item`.
bool xmlVec3(const std::string& xml, const std::string& item, std::array<double, 3>& out) {
  const size_t at = xml.find("name=\"" + item + "\"");
  if (at == std::string::npos) return false;
  const std::string rest = xml.substr(at);
  for (int i = 0; i < 3; ++i) {
    const std::string v = xmlAttribute(rest, "value", std::string(1, char('x' + i)));
    if (v.empty()) return false;
    out[size_t(i)] = std::stod(v);
  }
  return true;
}

RawVolumeHeader readVvd(const std::string& path, const std::string& text) {
  RawVolumeHeader h;
  const std::string file = xmlAttribute(text, "RawData", "filename");
  const std::string format = xmlAttribute(text, "RawData", "format");
  if (file.empty() || format.empty()) throw Error("no RawData element in Voreen header '" + path + "'");
  h.rawPath = file;
  h.bytesPerVoxel = bytesForFormat(format, path);
  for (int i = 0; i < 3; ++i) {
    const std::string v = xmlAttribute(text, "RawData", std::string(1, char('x' + i)));
    h.dims[size_t(i)] = v.empty() ? 0 : std::stoll(v);
  }
  xmlVec3(text, "Spacing", h.spacing);
  xmlVec3(text, "Offset", h.origin);
  return h;
}

RawVolumeHeader readDat(const std::string& path, const std::string& text) {
  RawVolumeHeader h;
  std::istringstream lines(text);
  std::string line, format;
  while (std::getline(lines, line)) {
    const size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = upper(line.substr(0, colon));
    std::istringstream value(line.substr(colon + 1));
    if (key == "OBJECTFILENAME") value >> h.rawPath;
    else if (key == "RESOLUTION") value >> h.dims[0] >> h.dims[1] >> h.dims[2];
    else if (key == "SLICETHICKNESS") value >> h.spacing[0] >> h.spacing[1] >> h.spacing[2];
    else if (key == "FORMAT") value >> format;
  }
  if (h.rawPath.empty() || format.empty()) throw Error("no ObjectFileName or Format in Inviwo header '" + path + "'");
  h.bytesPerVoxel = bytesForFormat(format, path);
  return h;
}

}  // namespace

RawVolumeHeader readRawVolumeHeader(const std::string& headerPath) {
  std::ifstream in(headerPath);
  if (!in) throw Error("cannot read '" + headerPath + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const std::string ext = upper(std::filesystem::path(headerPath).extension().string());
  RawVolumeHeader h;
  try {
    h = ext == ".VVD" ? readVvd(headerPath, text) : readDat(headerPath, text);
  } catch (const std::logic_error&) {  // std::stod/stoll on garbage
    throw Error("malformed number in '" + headerPath + "'");
  }
  for (int64_t d : h.dims) {
    if (d <= 0 || d > 65536) throw Error("bad dimensions in '" + headerPath + "'");
  }
  h.rawPath = (std::filesystem::path(headerPath).parent_path() / h.rawPath).string();
  return h;
}

}  // namespace io::detail
