#include "io/dicom_preflight.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "io/read_only_file.h"

namespace io::detail {
namespace {

constexpr uint32_t kUndefined = 0xffffffffu;
constexpr int kMaxDepth = 16;

bool isVr(const unsigned char* v) {
  static const char* const kVrs[] = {"AE", "AS", "AT", "CS", "DA", "DS", "DT", "FL", "FD", "IS", "LO",
                                     "LT", "OB", "OD", "OF", "OL", "OV", "OW", "PN", "SH", "SL", "SQ",
                                     "SS", "ST", "SV", "TM", "UC", "UI", "UL", "UN", "UR", "US", "UT", "UV"};
  for (const char* k : kVrs)
    if (v[0] == k[0] && v[1] == k[1]) return true;
  return false;
}

// VRs whose explicit encoding has 2 reserved bytes and a 32-bit length.
bool hasLongLength(const unsigned char* v) {
  for (const char* k : {"OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV"})
    if (v[0] == k[0] && v[1] == k[1]) return true;
  return false;
}

bool is(const unsigned char* v, const char* vr) { return v[0] == vr[0] && v[1] == vr[1]; }

// A file read in blocks with pread: the walk asks for a few bytes per element, and one
// system call per element (two with the seek) cost more than parsing the header. From offset
// 0 the bytes stay in one growing prefix (handed to GDCM afterwards) up to kPrefixLimit; past
// it, or once a walk skips far, a sliding window serves the rest and the prefix is dropped.
class FileBytes {
 public:
  static constexpr uint64_t kBlock = 64 << 10;
  static constexpr uint64_t kPrefixLimit = 8 << 20;

  FileBytes(const ReadOnlyFile& file, uint64_t size) : file_(file), size_(size) {}

  bool fetch(uint64_t at, uint64_t n, unsigned char* out) {
    if (at + n > size_) return false;
    if (prefix_ && at + n > bytes_.size()) growPrefix(at + n);
    if (!prefix_ && (at < windowAt_ || at + n > windowAt_ + bytes_.size())) readWindow(at, n);
    const uint64_t from = at - windowAt_;
    if (from + n > bytes_.size()) return false;  // the file shrank under us
    std::memcpy(out, bytes_.data() + from, n);
    return true;
  }

  // The prefix read so far, if the bytes from 0 are still whole.
  bool takePrefix(std::string* out) {
    if (!prefix_) return false;
    *out = std::move(bytes_);
    return true;
  }

 private:
  void growPrefix(uint64_t needed) {
    if (needed > kPrefixLimit) {
      prefix_ = false;
      return;
    }
    const uint64_t target = std::min(size_, std::max({needed, 2 * uint64_t(bytes_.size()), kBlock}));
    const size_t had = bytes_.size();
    bytes_.resize(target);
    bytes_.resize(had + file_.readAt(had, target - had, &bytes_[had]));
  }
  void readWindow(uint64_t at, uint64_t n) {
    windowAt_ = at;
    bytes_.resize(std::min(size_ - at, std::max(n, kBlock)));
    bytes_.resize(file_.readAt(at, bytes_.size(), &bytes_[0]));
  }

  const ReadOnlyFile& file_;
  uint64_t size_;
  bool prefix_ = true;
  uint64_t windowAt_ = 0;  // where bytes_ starts in the file (0 while it is the prefix)
  std::string bytes_;
};

// Walks element headers (values are skipped, never read): every length must fit in its
// enclosing item or the file, undefined lengths only where DICOM allows them.
class Walker {
 public:
  Walker(FileBytes& in, uint64_t size, bool stopAtPixelData) : in_(in), size_(size), stopAtPixelData_(stopAtPixelData) {}

  void setEncoding(bool explicitVr, bool bigEndian) {
    explicit_ = explicitVr;
    big_ = bigEndian;
  }

  // The file meta group from `at`: where it ends, and its transfer syntax UID.
  bool metaGroup(uint64_t at, uint64_t* end, std::string* syntax) {
    unsigned char h[12];
    // GDCM reads the group by its group length (0002,0000) and asserts on what it then
    // finds, so that length must end exactly where the group 0002 elements end.
    uint64_t declaredEnd = 0;
    if (fetch(at, 12, h) && le16(h) == 0x0002 && le16(h + 2) == 0x0000 && is(h + 4, "UL") && le16(h + 6) == 4)
      declaredEnd = at + 12 + le32(h + 8);
    while (fetch(at, 8, h) && le16(h) == 0x0002) {
      if (!isVr(h + 4) || is(h + 4, "SQ")) return fail("damaged file meta information (bad VR)");
      const bool isLong = hasLongLength(h + 4);
      if (isLong && !fetch(at, 12, h)) return fail("truncated file meta information");
      const uint64_t header = isLong ? 12 : 8, length = isLong ? le32(h + 8) : le16(h + 6);
      if (length == kUndefined || at + header + length > size_) return fail("truncated file meta information");
      if (le16(h + 2) == 0x0010 && length < 128) {
        char uid[128] = {};
        if (!in_.fetch(at + header, length, reinterpret_cast<unsigned char*>(uid))) return fail("truncated file meta information");
        *syntax = std::string(uid, strnlen(uid, length));
        while (!syntax->empty() && syntax->back() == ' ') syntax->pop_back();
      }
      at += header + length;
    }
    if (declaredEnd != 0 && declaredEnd != at) return fail("damaged file meta information (group length)");
    *end = at;
    return true;
  }

  // Elements from `at` to `end`; with untilDelimiter, up to an item delimitation item.
  bool dataSet(uint64_t at, uint64_t end, bool untilDelimiter, uint64_t* stop, int depth) {
    if (depth > kMaxDepth) return fail("data set nested too deeply");
    unsigned char h[12];
    while (at < end) {
      if (!fetch(at, 8, h) || at + 8 > end) return fail("truncated element");
      const uint32_t group = u16(h), element = u16(h + 2);
      if (group == 0xfffe) {
        if (untilDelimiter && element == 0xe00d) {
          *stop = at + 8;
          return true;
        }
        return fail("item tag outside a sequence");
      }
      uint64_t length = 0, header = 8;
      bool sequence = false, mayBeUndefined = false;
      if (explicit_) {
        if (!isVr(h + 4)) return fail("bad VR");
        sequence = is(h + 4, "SQ");
        if (hasLongLength(h + 4)) {
          if (!fetch(at, 12, h) || at + 12 > end) return fail("truncated element");
          length = u32(h + 8);
          header = 12;
          mayBeUndefined = sequence || is(h + 4, "UN") || (group == 0x7fe0 && element == 0x0010);
        } else {
          length = u16(h + 6);
        }
      } else {
        length = u32(h + 4);
        sequence = mayBeUndefined = length == kUndefined;  // implicit VR: sequences and pixel data
      }
      at += header;
      if (stopAtPixelData_ && depth == 0 && group == 0x7fe0 && element == 0x0010) {
        *stop = at;  // the header ends here; the loader checks the pixel data and names the file
        stoppedAtPixelData_ = true;
        return true;
      }
      if (length == kUndefined) {
        if (!mayBeUndefined) return fail("undefined length on a plain element");
        if (!items(at, end, true, stop, depth + 1)) return false;
        at = *stop;
      } else {
        if (length > end - at) return fail("element longer than its container");
        if (sequence && !items(at, at + length, false, stop, depth + 1)) return false;
        at += length;
      }
    }
    if (untilDelimiter) return fail("missing item delimiter");
    *stop = at;
    return true;
  }

  const char* why() const { return why_; }
  bool stoppedAtPixelData() const { return stoppedAtPixelData_; }

 private:
  // Items of a sequence (or fragments of encapsulated pixel data), to `end` or, when
  // undefinedLength, to the sequence delimiter.
  bool items(uint64_t at, uint64_t end, bool undefinedLength, uint64_t* stop, int depth) {
    unsigned char h[8];
    while (at < end) {
      if (!fetch(at, 8, h) || at + 8 > end) return fail("truncated item");
      const uint32_t group = u16(h), element = u16(h + 2), length = u32(h + 4);
      if (group != 0xfffe) return fail("not an item");
      at += 8;
      if (element == 0xe0dd) {  // sequence delimitation
        *stop = at;
        return undefinedLength || fail("sequence delimiter in a sequence with a length");
      }
      if (element != 0xe000) return fail("unexpected delimiter");
      if (length == kUndefined) {
        if (!dataSet(at, end, true, stop, depth)) return false;
        at = *stop;
      } else {
        if (length > end - at) return fail("item longer than its sequence");
        at += length;  // a nested data set or a fragment, bounded by the item
      }
    }
    *stop = at;
    return !undefinedLength || fail("missing sequence delimiter");
  }

  bool fetch(uint64_t at, uint64_t n, unsigned char* out) { return in_.fetch(at, n, out); }
  static uint32_t le16(const unsigned char* p) { return uint32_t(p[0]) | uint32_t(p[1]) << 8; }
  static uint32_t le32(const unsigned char* p) { return le16(p) | le16(p + 2) << 16; }
  uint32_t u16(const unsigned char* p) const { return big_ ? uint32_t(p[0]) << 8 | p[1] : le16(p); }
  uint32_t u32(const unsigned char* p) const { return big_ ? u16(p) << 16 | u16(p + 2) : le32(p); }
  bool fail(const char* why) {
    why_ = why;
    return false;
  }

  FileBytes& in_;
  uint64_t size_;
  bool stopAtPixelData_;
  bool explicit_ = true, big_ = false, stoppedAtPixelData_ = false;
  const char* why_ = "";
};

}  // namespace

bool passesPreflight(const std::string& path, std::string& why, bool wholeFile, FileHead* head) {
  const ReadOnlyFile file(path);
  uint64_t size = 0;
  if (!file.regularSize(&size)) {
    why = "cannot read file";
    return false;
  }
  if (size < 8) {
    why = "too short for DICOM";
    return false;
  }
  FileBytes in(file, size);
  unsigned char head132[132] = {};
  in.fetch(0, std::min<uint64_t>(size, sizeof head132), head132);
  Walker walker(in, size, !wholeFile);
  uint64_t dataSetStart = 0;
  std::string syntax;
  if (size >= 132 && std::memcmp(head132 + 128, "DICM", 4) == 0) {
    if (!walker.metaGroup(132, &dataSetStart, &syntax)) {
      why = walker.why();
      return false;
    }
    if (syntax.empty()) {
      why = "file meta information without a transfer syntax";
      return false;
    }
  } else if ((head132[0] | head132[1] << 8) == 0x0008) {
    // A bare data set (no Part 10 header), explicit or implicit VR little endian.
    syntax = isVr(head132 + 4) ? "1.2.840.10008.1.2.1" : "1.2.840.10008.1.2";
  } else {
    why = "no DICM prefix and no data set at the start";
    return false;
  }
  if (head) head->fileSize = size;
  if (syntax == "1.2.840.10008.1.2.1.99") return true;  // deflated: structure known only once inflated
  walker.setEncoding(syntax != "1.2.840.10008.1.2", syntax == "1.2.840.10008.1.2.2");
  uint64_t stop = 0;
  if (!walker.dataSet(dataSetStart, size, false, &stop, 0)) {
    why = std::string("damaged DICOM data set: ") + walker.why();
    return false;
  }
  if (head && walker.stoppedAtPixelData() && in.takePrefix(&head->bytes)) head->pixelData = stop;
  return true;
}

}  // namespace io::detail
