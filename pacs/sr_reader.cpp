#include "pacs/sr_reader.h"

#include <dcmtk/config/osconfig.h>  // must come first
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcitem.h>
#include <dcmtk/dcmsr/dsrdoc.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <fstream>
#include <locale>
#include <map>
#include <set>
#include <sstream>

#include "pacs/dcmtk_setup.h"
#include "pacs/dicom_meta.h"

namespace pacs {

namespace {

using T = DSRTypes;
using Lps = std::array<double, 3>;

// A value from a file, quoted for a message; long values are cut (a LO is 64 characters,
// a hostile file's may be anything). The caller escapes the message for its display.
std::string inQuotes(const std::string& s) {
  constexpr size_t kMax = 160;
  return "'" + (s.size() > kMax ? s.substr(0, kMax) + "..." : s) + "'";
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
  size_t start = 0;
  while (start < s.size() && s[start] == ' ') ++start;
  return s.substr(start);
}

// Person names compare without the empty trailing components and padding writers differ in
// ("Doe^John^^^" is "Doe^John"); everything else, case included, must be equal.
std::string comparableName(std::string s) {
  s = trimmed(s);
  while (!s.empty() && (s.back() == '^' || s.back() == ' ')) s.pop_back();
  return s;
}

std::string attr(DcmItem& item, const DcmTagKey& tag) {
  OFString v;
  item.findAndGetOFStringArray(tag, v);
  return trimmed(v.c_str());
}

// `n` numbers of a DS/FL/FD attribute of `item`; false when it is absent, shorter or not finite.
bool numbers(DcmItem& item, const DcmTagKey& tag, size_t n, double* out) {
  for (size_t i = 0; i < n; ++i) {
    Float64 v = 0;
    if (item.findAndGetFloat64(tag, v, static_cast<unsigned long>(i)).bad() || !std::isfinite(v)) return false;
    out[i] = v;
  }
  return true;
}

DcmItem* sequenceItem(DcmItem& item, const DcmTagKey& tag, long index = 0) {
  DcmItem* out = nullptr;
  if (item.findAndGetSequenceItem(tag, out, index).bad()) return nullptr;
  return out;
}

// A DICOM file's data set up to its pixel data (large values stay in the file until asked
// for). Throws SrReadError naming the file.
std::unique_ptr<DcmFileFormat> loadHeader(const std::string& path, const char* what) {
  auto file = std::make_unique<DcmFileFormat>();
  const OFCondition c = file->loadFileUntilTag(path.c_str(), EXS_Unknown, EGL_noChange, 4096, ERM_autoDetect, DCM_PixelData);
  if (c.bad()) throw SrReadError(std::string("cannot read ") + what + " " + inQuotes(path) + " as DICOM: " + c.text());
  return file;
}

// The SOP Instance UID in the file meta group of `path` (its first bytes only), "" when the
// file has none there or cannot be read: the caller then reads the data set.
std::string metaSopInstanceUid(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(16 * 1024, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(size_t(in.gcount()));
  return mediaStorageSopInstanceUid(head);
}

// ---- the content tree, copied out of DCMTK into plain values ----

struct Node {
  size_t id = 0;
  T::E_ValueType valueType = T::VT_invalid;
  T::E_RelationshipType relationship = T::RT_invalid;
  std::string conceptCode, conceptScheme, conceptMeaning;
  size_t referencedId = 0;  // by-reference: the target's node ID
  std::string text;         // TEXT, UIDREF
  // NUM
  bool hasNumber = false;
  double number = 0;
  std::string unit;
  // SCOORD (column, row) / SCOORD3D (x, y, z)
  T::E_GraphicType graphic2d = T::GT_invalid;
  T::E_GraphicType3D graphic3d = T::GT3_invalid;
  std::vector<Lps> points;  // 2D: (column, row, 0)
  std::string frameOfReference;
  // IMAGE
  std::string sopInstanceUid;
  std::vector<int> frames;
  std::vector<Node> children;
};

bool isConcept(const Node& n, const char* code, const char* scheme) {
  return n.conceptCode == code && n.conceptScheme == scheme;
}

double parseDecimal(const std::string& s, bool& ok) {
  std::istringstream in(s);
  in.imbue(std::locale::classic());
  double v = 0;
  in >> v;
  ok = !in.fail() && (in >> std::ws).eof() && std::isfinite(v);
  return v;
}

Node copyItem(DSRContentItem& item, size_t id) {
  Node n;
  n.id = id;
  n.valueType = item.getValueType();
  n.relationship = item.getRelationshipType();
  const DSRCodedEntryValue& concept = item.getConceptName();
  n.conceptCode = concept.getCodeValue().c_str();
  n.conceptScheme = concept.getCodingSchemeDesignator().c_str();
  n.conceptMeaning = concept.getCodeMeaning().c_str();
  switch (n.valueType) {
    case T::VT_byReference: n.referencedId = item.getReferencedNodeID(); break;
    case T::VT_Text:
    case T::VT_UIDRef: n.text = item.getStringValue().c_str(); break;
    case T::VT_Num:
      if (const DSRNumericMeasurementValue* v = item.getNumericValuePtr()) {
        Float64 fp = 0;
        if (v->getFloatingPointRepresentation(fp).good() && std::isfinite(fp)) {
          n.number = fp;
          n.hasNumber = true;
        } else if (!v->getNumericValue().empty()) {
          n.number = parseDecimal(trimmed(v->getNumericValue().c_str()), n.hasNumber);
        }
        n.unit = v->getMeasurementUnit().getCodeValue().c_str();
      }
      break;
    case T::VT_SCoord:
      if (DSRSpatialCoordinatesValue* v = item.getSpatialCoordinatesPtr()) {
        n.graphic2d = v->getGraphicType();
        const DSRGraphicDataList& list = v->getGraphicDataList();
        for (size_t i = 1; i <= list.getNumberOfItems(); ++i) {
          const DSRGraphicDataItem& p = list.getItem(i);
          n.points.push_back({double(p.Column), double(p.Row), 0});
        }
      }
      break;
    case T::VT_SCoord3D:
      if (DSRSpatialCoordinates3DValue* v = item.getSpatialCoordinates3DPtr()) {
        n.graphic3d = v->getGraphicType();
        n.frameOfReference = trimmed(v->getFrameOfReferenceUID().c_str());
        const DSRGraphicData3DList& list = v->getGraphicDataList();
        for (size_t i = 1; i <= list.getNumberOfItems(); ++i) {
          const DSRGraphicData3DItem& p = list.getItem(i);
          n.points.push_back({double(p.XCoord), double(p.YCoord), double(p.ZCoord)});
        }
      }
      break;
    case T::VT_Image:
      if (const DSRImageReferenceValue* v = item.getImageReferencePtr()) {
        n.sopInstanceUid = trimmed(v->getSOPInstanceUID().c_str());
        const DSRImageFrameList& frames = v->getFrameList();
        for (size_t i = 1; i <= frames.getNumberOfItems(); ++i) n.frames.push_back(int(frames.getItem(i)));
      }
      break;
    default: break;
  }
  return n;
}

// The subtree at the tree's cursor; the cursor ends where it started.
Node copySubtree(DSRDocumentTree& tree, int depth) {
  if (depth > 64) throw SrReadError("the report's content tree is nested deeper than 64 levels");
  Node n = copyItem(tree.getCurrentContentItem(), tree.getNodeID());
  if (tree.goDown() > 0) {
    do n.children.push_back(copySubtree(tree, depth + 1));
    while (tree.gotoNext() > 0);
    tree.goUp();
  }
  return n;
}

// ---- image geometry ----

struct FramePlane {
  Lps positionLps{};                  // ImagePositionPatient: centre of the first pixel
  Lps rowDirection{}, columnDirection{};  // ImageOrientationPatient's halves
  double rowSpacingMm = 0, columnSpacingMm = 0;  // PixelSpacing [0], [1]
};

// What an image's header says about itself and where each of its frames lies.
struct ImageHeader {
  std::string path, sopInstanceUid, patientId, patientName, studyUid, frameOfReferenceUid;
  long frames = 1;
  std::unique_ptr<DcmFileFormat> file;  // kept to read a frame's functional groups
};

// The geometry attributes are looked up in this order: the frame's own functional groups,
// the shared ones (enhanced multi-frame), then the data set's top level (classic images).
FramePlane framePlane(const ImageHeader& image, int frame) {
  DcmItem& ds = *image.file->getDataset();
  const bool enhanced = sequenceItem(ds, DCM_PerFrameFunctionalGroupsSequence) != nullptr;
  if (!enhanced && image.frames > 1) {
    throw SrReadError("image " + inQuotes(image.sopInstanceUid) + " holds " + std::to_string(image.frames) +
                      " frames without per-frame geometry (no Per-frame Functional Groups)");
  }
  if (frame == 0) {
    if (image.frames > 1) {
      throw SrReadError("a coordinate on image " + inQuotes(image.sopInstanceUid) + " of " + std::to_string(image.frames) +
                        " frames names no Referenced Frame Number");
    }
    frame = 1;
  }
  if (frame < 1 || frame > image.frames) {
    throw SrReadError("a coordinate on image " + inQuotes(image.sopInstanceUid) + " names frame " + std::to_string(frame) +
                      ", which it does not have (" + std::to_string(image.frames) + " frames)");
  }
  std::vector<DcmItem*> places;
  if (enhanced) {
    if (DcmItem* perFrame = sequenceItem(ds, DCM_PerFrameFunctionalGroupsSequence, frame - 1)) places.push_back(perFrame);
    if (DcmItem* shared = sequenceItem(ds, DCM_SharedFunctionalGroupsSequence)) places.push_back(shared);
  }
  auto find = [&](const DcmTagKey& macro, const DcmTagKey& tag, size_t n, double* out) {
    for (DcmItem* place : places) {
      if (DcmItem* m = sequenceItem(*place, macro); m && numbers(*m, tag, n, out)) return true;
    }
    return numbers(ds, tag, n, out);
  };
  FramePlane p;
  double orientation[6], spacing[2];
  const std::string where = "image " + inQuotes(image.sopInstanceUid) + (enhanced ? " frame " + std::to_string(frame) : "");
  if (!find(DCM_PlanePositionSequence, DCM_ImagePositionPatient, 3, p.positionLps.data())) {
    throw SrReadError(where + " has no Image Position (Patient): its coordinates cannot be placed in LPS");
  }
  if (!find(DCM_PlaneOrientationSequence, DCM_ImageOrientationPatient, 6, orientation)) {
    throw SrReadError(where + " has no Image Orientation (Patient): its coordinates cannot be placed in LPS");
  }
  if (!find(DCM_PixelMeasuresSequence, DCM_PixelSpacing, 2, spacing) || !(spacing[0] > 0) || !(spacing[1] > 0)) {
    throw SrReadError(where + " has no positive Pixel Spacing: its coordinates cannot be placed in mm");
  }
  p.rowDirection = {orientation[0], orientation[1], orientation[2]};
  p.columnDirection = {orientation[3], orientation[4], orientation[5]};
  for (Lps* d : {&p.rowDirection, &p.columnDirection}) {
    const double len = std::hypot((*d)[0], (*d)[1], (*d)[2]);
    if (!(std::abs(len - 1) < 1e-2)) throw SrReadError(where + " has an Image Orientation (Patient) that is not two unit vectors");
  }
  p.rowSpacingMm = spacing[0];
  p.columnSpacingMm = spacing[1];
  return p;
}

// (column, row) on the frame, (0,0) the top-left corner of the top-left pixel -> LPS mm.
Lps imageToLps(const FramePlane& p, double column, double row) {
  Lps out{};
  for (int a = 0; a < 3; ++a) {
    out[a] = p.positionLps[a] + (column - 0.5) * p.columnSpacingMm * p.rowDirection[a] +
             (row - 0.5) * p.rowSpacingMm * p.columnDirection[a];
  }
  return out;
}

ImageHeader readImageHeader(const std::string& path) {
  ImageHeader h;
  h.path = path;
  h.file = loadHeader(path, "the image");
  DcmItem& ds = *h.file->getDataset();
  h.sopInstanceUid = attr(ds, DCM_SOPInstanceUID);
  h.patientId = attr(ds, DCM_PatientID);
  h.patientName = attr(ds, DCM_PatientName);
  h.studyUid = attr(ds, DCM_StudyInstanceUID);
  h.frameOfReferenceUid = attr(ds, DCM_FrameOfReferenceUID);
  Sint32 frames = 1;
  if (ds.findAndGetSint32(DCM_NumberOfFrames, frames).good() && frames > 1) h.frames = frames;
  return h;
}

// ---- measurements from the tree ----

const char* typeName2d(T::E_GraphicType g) {
  switch (g) {
    case T::GT_Point: return "point";
    case T::GT_Multipoint: return "points";
    case T::GT_Polyline: return "polyline";
    case T::GT_Circle: return "circle";
    case T::GT_Ellipse: return "ellipse";
    default: return "";
  }
}

const char* typeName3d(T::E_GraphicType3D g) {
  switch (g) {
    case T::GT3_Point: return "point";
    case T::GT3_Multipoint: return "points";
    case T::GT3_Polyline: return "polyline";
    case T::GT3_Polygon: return "polygon";
    case T::GT3_Ellipse: return "ellipse";
    case T::GT3_Ellipsoid: return "ellipsoid";
    default: return "";
  }
}

bool isAngleUnit(const std::string& unit) { return unit == "deg" || unit == "rad"; }

double distance(const Lps& a, const Lps& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

// The angle at b between b->a and b->c, degrees (0 when an arm has no length).
double angleDeg(const Lps& a, const Lps& b, const Lps& c) {
  const Lps u{a[0] - b[0], a[1] - b[1], a[2] - b[2]}, v{c[0] - b[0], c[1] - b[1], c[2] - b[2]};
  const double nu = std::hypot(u[0], u[1], u[2]), nv = std::hypot(v[0], v[1], v[2]);
  if (nu == 0 || nv == 0) return 0;
  const double cosine = (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / (nu * nv);
  return std::acos(std::max(-1.0, std::min(1.0, cosine))) * 180.0 / M_PI;
}

class Reader {
 public:
  Reader(const Node& root, const SrSeriesIdentity& series, const std::vector<std::string>& seriesFiles)
      : series_(series), files_(seriesFiles) {
    index(root);
  }

  std::vector<SrMeasurement> measurements(const Node& root) {
    loadReferencedImages(root);
    walk(root, nullptr, "");
    labelGroups();
    std::vector<SrMeasurement> out;
    for (auto& m : found_) out.push_back(std::move(m.m));
    return out;
  }

 private:
  struct Found {
    SrMeasurement m;
    const Node* group;
  };

  void index(const Node& n) {
    byId_[n.id] = &n;
    if (n.valueType == T::VT_Num) {
      for (const Node& c : n.children) {
        const Node* s = c.relationship == T::RT_inferredFrom ? resolve(c) : nullptr;
        if (s && (s->valueType == T::VT_SCoord || s->valueType == T::VT_SCoord3D)) inferred_.insert(s->id);
      }
    }
    for (const Node& c : n.children) index(c);
  }

  // A by-reference node's target (nullptr when it does not resolve), else the node.
  const Node* resolve(const Node& n) const {
    if (n.valueType != T::VT_byReference) return &n;
    const auto it = byId_.find(n.referencedId);
    return it == byId_.end() || it->second->valueType == T::VT_byReference ? nullptr : it->second;
  }

  // The image a 2D SCOORD is SELECTED FROM, with its frame (0: none given).
  const Node& imageOf(const Node& scoord, const std::string& what) const {
    const Node* image = nullptr;
    for (const Node& c : scoord.children) {
      const Node* r = c.relationship == T::RT_selectedFrom ? resolve(c) : nullptr;
      if (!r || r->valueType != T::VT_Image) continue;
      if (image) throw SrReadError(what + " is selected from more than one image");
      image = r;
    }
    if (!image) throw SrReadError(what + " is a 2D SCOORD that names no image it was drawn on (no SELECTED FROM IMAGE)");
    if (image->frames.size() > 1) throw SrReadError(what + " names more than one frame of image " + inQuotes(image->sopInstanceUid));
    return *image;
  }

  void collectImages(const Node& n, std::set<std::string>& uids) const {
    if (n.valueType == T::VT_SCoord) {
      for (const Node& c : n.children) {
        const Node* r = c.relationship == T::RT_selectedFrom ? resolve(c) : nullptr;
        if (r && r->valueType == T::VT_Image && !r->sopInstanceUid.empty()) uids.insert(r->sopInstanceUid);
      }
    }
    for (const Node& c : n.children) collectImages(c, uids);
  }

  // Finds the series files of the images the 2D coordinates are drawn on: the SOP Instance
  // UID in each file's meta group (a few KiB read) selects the files whose headers are read,
  // which must confirm it in their data set; a file without a meta group is read in full.
  void loadReferencedImages(const Node& root) {
    std::set<std::string> wanted;
    collectImages(root, wanted);
    for (const std::string& path : files_) {
      if (wanted.empty()) break;
      const std::string meta = metaSopInstanceUid(path);
      if (!meta.empty() && !wanted.count(meta)) continue;
      ImageHeader h = readImageHeader(path);
      if (!wanted.count(h.sopInstanceUid)) continue;
      checkSameSeries(h);
      wanted.erase(h.sopInstanceUid);
      const std::string uid = h.sopInstanceUid;
      images_.emplace(uid, std::move(h));
    }
  }

  // An image of the series read in full must carry the identity of the series' first file
  // (a folder whose files disagree is not one patient's series).
  void checkSameSeries(const ImageHeader& h) const {
    auto same = [&](const std::string& what, const std::string& a, const std::string& b) {
      if (a != b) {
        throw SrReadError("image " + inQuotes(h.path) + " of the series has " + what + " " + inQuotes(a) +
                          ", the series' first image " + inQuotes(b));
      }
    };
    same("patient ID", h.patientId, series_.patientId);
    same("study", h.studyUid, series_.studyUid);
    same("frame of reference", h.frameOfReferenceUid, series_.frameOfReferenceUid);
  }

  void walk(const Node& n, const Node* group, std::string trackingId) {
    if (n.valueType == T::VT_Container) {
      for (const Node& c : n.children) {
        if (c.valueType == T::VT_Text && isConcept(c, "112039", "DCM")) {  // Tracking Identifier
          group = &n;
          trackingId = trimmed(c.text);
        }
      }
      if (isConcept(n, "125007", "DCM") && group != &n) {  // a Measurement Group without one
        group = &n;
        trackingId.clear();
      }
    }
    if (n.valueType == T::VT_Num) {
      for (const Node& c : n.children) {
        const Node* s = c.relationship == T::RT_inferredFrom ? resolve(c) : nullptr;
        if (s && (s->valueType == T::VT_SCoord || s->valueType == T::VT_SCoord3D)) add(*s, &n, group, trackingId);
      }
    } else if ((n.valueType == T::VT_SCoord || n.valueType == T::VT_SCoord3D) && !inferred_.count(n.id)) {
      add(n, nullptr, group, trackingId);
    }
    for (const Node& c : n.children) {
      if (c.valueType != T::VT_byReference) walk(c, group, trackingId);
    }
  }

  void add(const Node& shape, const Node* num, const Node* group, const std::string& trackingId) {
    SrMeasurement m;
    m.concept = trimmed(num ? num->conceptMeaning : shape.conceptMeaning);
    m.label = trackingId.empty() ? m.concept : trackingId;
    const std::string what = "measurement " + inQuotes(m.label.empty() ? "(unnamed)" : m.label);
    const size_t n = shape.points.size();
    for (const Lps& p : shape.points) {
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) throw SrReadError(what + " has a coordinate that is not finite");
    }
    if (shape.valueType == T::VT_SCoord3D) {
      m.type = typeName3d(shape.graphic3d);
      if (shape.frameOfReference != series_.frameOfReferenceUid) {
        throw SrReadError(what + " is in frame of reference " + inQuotes(shape.frameOfReference) +
                          ", not the series' frame of reference " + inQuotes(series_.frameOfReferenceUid));
      }
      m.pointsLps = shape.points;
    } else {
      m.type = typeName2d(shape.graphic2d);
      const Node& image = imageOf(shape, what);
      const auto it = images_.find(image.sopInstanceUid);
      if (it == images_.end()) {
        throw SrReadError(what + " is drawn on image " + inQuotes(image.sopInstanceUid) + ", which is not in the series " +
                          inQuotes(series_.seriesUid));
      }
      m.imageSopInstanceUid = image.sopInstanceUid;
      m.imageFrame = image.frames.empty() ? 0 : image.frames.front();
      const FramePlane plane = framePlane(it->second, m.imageFrame);
      for (const Lps& p : shape.points) m.pointsLps.push_back(imageToLps(plane, p[0], p[1]));
    }
    if (m.type.empty()) throw SrReadError(what + " has a graphic type that is not defined");
    if (num && num->hasNumber) {
      m.hasValue = true;
      m.value = num->number;
      m.unit = trimmed(num->unit);
    }
    if (m.type == "polyline") {
      const bool closed = n >= 4 && shape.points.front() == shape.points.back();
      if (n == 2) m.type = "ruler";
      else if (n == 3 && (!m.hasValue || isAngleUnit(m.unit))) m.type = "angle";
      else if (closed) m.type = "polygon";
    }
    const std::map<std::string, size_t> needs{{"point", 1}, {"circle", 2}, {"ellipse", 4}, {"ellipsoid", 6}};
    if (const auto need = needs.find(m.type); need != needs.end() ? n != need->second : n < 1) {
      throw SrReadError(what + ": a " + m.type + " with " + std::to_string(n) + " points");
    }
    if (!m.hasValue && m.type == "ruler") {
      m.hasValue = m.valueFromPoints = true;
      m.value = distance(m.pointsLps[0], m.pointsLps[1]);
      m.unit = "mm";
    } else if (!m.hasValue && m.type == "angle") {
      m.hasValue = m.valueFromPoints = true;
      m.value = angleDeg(m.pointsLps[0], m.pointsLps[1], m.pointsLps[2]);
      m.unit = "deg";
    }
    if (!m.hasValue) m.value = std::nan("");
    found_.push_back({std::move(m), group});
  }

  // A group holding several measurements (a bidirectional's long and short axis) names
  // each by its concept after the tracking identifier.
  void labelGroups() {
    std::map<const Node*, int> count;
    for (const Found& f : found_) ++count[f.group];
    for (Found& f : found_) {
      if (f.group && count[f.group] > 1 && !f.m.concept.empty() && f.m.label != f.m.concept) {
        f.m.label += " (" + f.m.concept + ")";
      }
    }
  }

  const SrSeriesIdentity& series_;
  const std::vector<std::string>& files_;
  std::map<size_t, const Node*> byId_;
  std::set<size_t> inferred_;  // SCOORDs a NUM is inferred from: measured by that NUM
  std::map<std::string, ImageHeader> images_;
  std::vector<Found> found_;
};

struct LoadedReport {
  DcmFileFormat file;
  DSRDocument document;
};

void loadReport(const std::string& srPath, LoadedReport& r) {
  prepareDcmtk();
  const OFCondition c = r.file.loadFile(srPath.c_str());
  if (c.bad()) throw SrReadError("cannot read the report " + inQuotes(srPath) + " as DICOM: " + c.text());
  DcmDataset& ds = *r.file.getDataset();
  const std::string sopClass = attr(ds, DCM_SOPClassUID);
  if (T::sopClassUIDToDocumentType(sopClass.c_str()) == T::DT_invalid) {
    throw SrReadError(inQuotes(srPath) + " is not a DICOM structured report (SOP Class " + inQuotes(sopClass) + ")");
  }
  // Other viewers' reports do not always keep their IOD's relationship constraints (a
  // SCOORD3D in a Comprehensive SR); the content itself must still be valid.
  const OFCondition read = r.document.read(ds, T::RF_ignoreRelationshipConstraints | T::RF_acceptUnknownRelationshipType);
  if (read.bad()) throw SrReadError("cannot read the structured report " + inQuotes(srPath) + ": " + read.text());
}

std::string documentString(OFCondition (DSRDocument::*get)(OFString&, const signed long) const, const DSRDocument& d) {
  OFString v;
  (d.*get)(v, 0);
  return trimmed(v.c_str());
}

}  // namespace

MeasurementReport readMeasurementReport(const std::string& srPath, const std::vector<std::string>& seriesFiles) {
  LoadedReport loaded;
  loadReport(srPath, loaded);
  DSRDocument& doc = loaded.document;
  MeasurementReport report;
  report.patientId = documentString(&DSRDocument::getPatientID, doc);
  report.patientName = documentString(&DSRDocument::getPatientName, doc);
  report.studyUid = documentString(&DSRDocument::getStudyInstanceUID, doc);
  report.seriesUid = documentString(&DSRDocument::getSeriesInstanceUID, doc);
  report.sopInstanceUid = documentString(&DSRDocument::getSOPInstanceUID, doc);

  if (seriesFiles.empty()) throw SrReadError("no image files to read the report against");
  {
    const ImageHeader first = readImageHeader(seriesFiles.front());
    report.series = {first.patientId, first.patientName, first.studyUid,
                     attr(*first.file->getDataset(), DCM_SeriesInstanceUID), first.frameOfReferenceUid};
  }
  const SrSeriesIdentity& s = report.series;
  if (report.patientId != s.patientId) {
    throw SrReadError("the report is for patient ID " + inQuotes(report.patientId) + ", the series for patient ID " +
                      inQuotes(s.patientId));
  }
  if (!report.patientName.empty() && !s.patientName.empty() &&
      comparableName(report.patientName) != comparableName(s.patientName)) {
    throw SrReadError("the report is for patient " + inQuotes(report.patientName) + ", the series for patient " +
                      inQuotes(s.patientName));
  }
  if (report.studyUid != s.studyUid) {
    throw SrReadError("the report belongs to study " + inQuotes(report.studyUid) + ", the series to study " + inQuotes(s.studyUid));
  }

  DSRDocumentTree& tree = doc.getTree();
  if (tree.gotoRoot() == 0) throw SrReadError("the report " + inQuotes(srPath) + " has no content");
  const Node root = copySubtree(tree, 0);
  Reader reader(root, s, seriesFiles);
  report.measurements = reader.measurements(root);
  if (report.measurements.empty()) {
    throw SrReadError("the report " + inQuotes(srPath) + " holds no measurement with coordinates (no SCOORD or SCOORD3D)");
  }
  return report;
}

std::vector<std::string> reportEvidenceSeries(const std::string& srPath) {
  LoadedReport loaded;
  loadReport(srPath, loaded);
  std::vector<std::string> out;
  for (DSRSOPInstanceReferenceList* list :
       {&loaded.document.getCurrentRequestedProcedureEvidence(), &loaded.document.getPertinentOtherEvidence()}) {
    if (list->gotoFirstItem().bad()) continue;
    do {
      OFString uid;
      const std::string series = trimmed(list->getSeriesInstanceUID(uid).c_str());
      if (!series.empty() && std::find(out.begin(), out.end(), series) == out.end()) out.push_back(series);
    } while (list->gotoNextItem().good());
  }
  return out;
}

}  // namespace pacs
