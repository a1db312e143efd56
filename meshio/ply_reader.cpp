#include "meshio/ply_reader.h"

#include <cmath>
#include <cstdint>
#include <algorithm>
#include <cctype>
#include <cstring>
#include <optional>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace meshio {
namespace {

enum class Format { Ascii, Little, Big };

struct Property {
  std::string name;
  int size = 0;            // bytes of the value (binary)
  bool isFloat = false, isSigned = false;
  bool list = false;
  int countSize = 0;       // list: bytes of the count
  bool countSigned = false;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

bool scalarType(const std::string& t, int& size, bool& isFloat, bool& isSigned) {
  static const struct {
    const char* name;
    int size;
    bool isFloat, isSigned;
  } kTypes[] = {{"char", 1, false, true},    {"int8", 1, false, true},     {"uchar", 1, false, false},
                {"uint8", 1, false, false},  {"short", 2, false, true},    {"int16", 2, false, true},
                {"ushort", 2, false, false}, {"uint16", 2, false, false},  {"int", 4, false, true},
                {"int32", 4, false, true},   {"uint", 4, false, false},    {"uint32", 4, false, false},
                {"float", 4, true, true},    {"float32", 4, true, true},   {"double", 8, true, true},
                {"float64", 8, true, true}};
  for (const auto& k : kTypes)
    if (t == k.name) {
      size = k.size;
      isFloat = k.isFloat;
      isSigned = k.isSigned;
      return true;
    }
  return false;
}

class Reader {
 public:
  Reader(std::vector<char> bytes, std::size_t at, Format f) : b_(std::move(bytes)), at_(at), f_(f) {}

  double value(int size, bool isFloat, bool isSigned) {
    if (f_ == Format::Ascii) return asciiNumber();
    if (at_ + size > b_.size()) throw std::runtime_error("the data ends early");
    unsigned char raw[8];
    std::memcpy(raw, b_.data() + at_, size);
    at_ += size;
    const bool little = f_ == Format::Little;
    std::uint64_t u = 0;
    for (int i = 0; i < size; ++i) u |= std::uint64_t(raw[little ? i : size - 1 - i]) << (8 * i);
    if (isFloat) {
      if (size == 4) {
        const std::uint32_t w = static_cast<std::uint32_t>(u);
        float x;
        std::memcpy(&x, &w, 4);
        return x;
      }
      double x;
      std::memcpy(&x, &u, 8);
      return x;
    }
    if (isSigned && size < 8 && (u >> (8 * size - 1)) & 1u) return double(std::int64_t(u) - (std::int64_t(1) << (8 * size)));
    return double(u);
  }

 private:
  double asciiNumber() {
    while (at_ < b_.size() && std::isspace(static_cast<unsigned char>(b_[at_]))) ++at_;
    if (at_ >= b_.size()) throw std::runtime_error("the data ends early");
    std::size_t end = at_;
    while (end < b_.size() && !std::isspace(static_cast<unsigned char>(b_[end]))) ++end;
    const std::string token(b_.data() + at_, end - at_);
    at_ = end;
    char* stop = nullptr;
    const double v = std::strtod(token.c_str(), &stop);
    if (stop == token.c_str() || *stop != '\0') throw std::runtime_error("'" + token.substr(0, 20) + "' is not a number");
    return v;
  }
  std::vector<char> b_;
  std::size_t at_;
  Format f_;
};

}  // namespace

picking::TriangleMesh readPly(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot be opened");
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The header: lines up to "end_header".
  std::size_t at = 0;
  auto line = [&]() {
    const std::size_t end = std::find(bytes.begin() + at, bytes.end(), '\n') - bytes.begin();
    if (end >= bytes.size()) throw std::runtime_error("the header has no end_header line");
    std::string l(bytes.data() + at, end - at);
    at = end + 1;
    if (!l.empty() && l.back() == '\r') l.pop_back();
    return l;
  };
  if (line() != "ply") throw std::runtime_error("not a PLY file (no 'ply' line)");
  std::optional<Format> format;
  std::vector<Element> elements;
  for (;;) {
    std::istringstream l(line());
    std::string word;
    l >> word;
    if (word == "end_header") break;
    if (word == "comment" || word == "obj_info" || word.empty()) continue;
    if (word == "format") {
      std::string f;
      l >> f;
      if (f == "ascii") format = Format::Ascii;
      else if (f == "binary_little_endian") format = Format::Little;
      else if (f == "binary_big_endian") format = Format::Big;
      else throw std::runtime_error("unknown PLY format '" + f + "'");
    } else if (word == "element") {
      Element e;
      long long n = -1;
      l >> e.name >> n;
      if (!l || n < 0) throw std::runtime_error("bad element line");
      // Each element takes at least one byte: a count beyond the file is a lie.
      if (std::uint64_t(n) > bytes.size()) throw std::runtime_error("element " + e.name + " claims more items than the file holds");
      e.count = std::uint64_t(n);
      elements.push_back(e);
    } else if (word == "property") {
      if (elements.empty()) throw std::runtime_error("a property before any element");
      Property p;
      std::string type;
      l >> type;
      if (type == "list") {
        std::string ct, it;
        l >> ct >> it >> p.name;
        bool f = false;
        if (!scalarType(ct, p.countSize, f, p.countSigned) || f || !scalarType(it, p.size, p.isFloat, p.isSigned))
          throw std::runtime_error("bad list property types '" + ct + " " + it + "'");
        p.list = true;
      } else {
        l >> p.name;
        if (!scalarType(type, p.size, p.isFloat, p.isSigned)) throw std::runtime_error("unknown property type '" + type + "'");
      }
      if (p.name.empty()) throw std::runtime_error("a property without a name");
      elements.back().properties.push_back(p);
    } else {
      throw std::runtime_error("unexpected header line '" + word + "'");
    }
  }
  if (!format) throw std::runtime_error("the header has no format line");
  Reader r(std::move(bytes), at, *format);
  picking::TriangleMesh mesh;
  bool haveVertices = false, haveFaces = false;
  for (const Element& e : elements) {
    int xyz[3] = {-1, -1, -1}, indices = -1;
    for (int i = 0; i < static_cast<int>(e.properties.size()); ++i) {
      const Property& p = e.properties[i];
      for (int c = 0; c < 3; ++c)
        if (!p.list && p.name == std::string(1, char('x' + c))) xyz[c] = i;
      if (p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) indices = i;
    }
    const bool isVertex = e.name == "vertex", isFace = e.name == "face";
    if (isVertex && (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0)) throw std::runtime_error("the vertex element has no x, y, z");
    if (isFace && indices < 0) throw std::runtime_error("the face element has no vertex_indices list");
    haveVertices |= isVertex;
    haveFaces |= isFace;
    std::vector<double> poly;
    for (std::uint64_t k = 0; k < e.count; ++k) {
      core::Vec3 v;
      for (int i = 0; i < static_cast<int>(e.properties.size()); ++i) {
        const Property& p = e.properties[i];
        if (!p.list) {
          const double x = r.value(p.size, p.isFloat, p.isSigned);
          for (int c = 0; c < 3; ++c)
            if (i == xyz[c]) v[c] = x;
          continue;
        }
        const double n = r.value(p.countSize, false, p.countSigned);
        if (!(n >= 0) || n > 1e6) throw std::runtime_error("a list of " + std::to_string(n) + " items");
        poly.clear();
        for (int j = 0; j < static_cast<int>(n); ++j) poly.push_back(r.value(p.size, p.isFloat, p.isSigned));
        if (isFace && i == indices)
          for (std::size_t j = 2; j < poly.size(); ++j)  // fan
            mesh.triangles.push_back({int(poly[0]), int(poly[j - 1]), int(poly[j])});
      }
      if (isVertex) {
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
          throw std::runtime_error("vertex " + std::to_string(k) + " is not a finite number");
        mesh.verticesLps.push_back(v);
      }
    }
  }
  if (!haveVertices) throw std::runtime_error("no vertex element");
  if (!haveFaces || mesh.triangles.empty()) throw std::runtime_error("no triangles in the file");
  return mesh;
}

}  // namespace meshio
