#include "pacs/sr_writer.h"

#include <dcmtk/config/osconfig.h>  // must come first
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmsr/dsrdoc.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "pacs/dcmtk_setup.h"

namespace pacs {

namespace {

using T = DSRTypes;

// Codes of TID 1500 and its sub-templates (DCM, SCT, UCUM), and Sightline's own for the
// picking method, under a private coding scheme as PS3.16 8.2 allows.
const DSRCodedEntryValue kReport("126000", "DCM", "Imaging Measurement Report");
const DSRCodedEntryValue kLanguage("121049", "DCM", "Language of Content Item and Descendants");
const DSRCodedEntryValue kEnglish("eng", "RFC5646", "English");
const DSRCodedEntryValue kObserverType("121005", "DCM", "Observer Type");
const DSRCodedEntryValue kDevice("121007", "DCM", "Device");
const DSRCodedEntryValue kDeviceUid("121012", "DCM", "Device Observer UID");
const DSRCodedEntryValue kDeviceName("121013", "DCM", "Device Observer Name");
const DSRCodedEntryValue kProcedure("121058", "DCM", "Procedure reported");
const DSRCodedEntryValue kImagingProcedure("363679005", "SCT", "Imaging procedure");
const DSRCodedEntryValue kImageLibrary("111028", "DCM", "Image Library");
const DSRCodedEntryValue kMeasurements("126010", "DCM", "Imaging Measurements");
const DSRCodedEntryValue kGroup("125007", "DCM", "Measurement Group");
const DSRCodedEntryValue kTrackingId("112039", "DCM", "Tracking Identifier");
const DSRCodedEntryValue kTrackingUid("112040", "DCM", "Tracking Unique Identifier");
const DSRCodedEntryValue kMethod("370129005", "SCT", "Measurement Method");
const DSRCodedEntryValue kRegion("111030", "DCM", "Image Region");
const DSRCodedEntryValue kLength("410668003", "SCT", "Length");
const DSRCodedEntryValue kMillimetre("mm", "UCUM", "millimeter");

std::string newUid() {
  char uid[100];
  dcmGenerateUniqueIdentifier(uid, SITE_INSTANCE_UID_ROOT);
  return uid;
}

void check(const OFCondition& c, const char* what) {
  if (c.bad()) throw std::runtime_error(std::string("writing the SR: ") + what + ": " + c.text());
}

class Builder {
 public:
  explicit Builder(DSRDocumentTree& tree) : tree_(tree) {}
  // A content item below (child) or after (sibling) the current one; it becomes current.
  DSRContentItem& child(T::E_RelationshipType r, T::E_ValueType v, const DSRCodedEntryValue& concept) {
    check(tree_.addChildContentItem(r, v, concept), "adding a content item");
    return tree_.getCurrentContentItem();
  }
  DSRContentItem& sibling(T::E_RelationshipType r, T::E_ValueType v, const DSRCodedEntryValue& concept) {
    check(tree_.addContentItem(r, v, concept), "adding a content item");
    return tree_.getCurrentContentItem();
  }
  void up() { tree_.goUp(); }

 private:
  DSRDocumentTree& tree_;
};

DSRSpatialCoordinates3DValue coordinates(T::E_GraphicType3D type, const std::vector<std::array<double, 3>>& points,
                                         const std::string& frameOfReference) {
  DSRSpatialCoordinates3DValue v(type);
  for (const auto& p : points) v.getGraphicDataList().addItem(Float32(p[0]), Float32(p[1]), Float32(p[2]));
  check(v.setFrameOfReferenceUID(frameOfReference.c_str()), "the frame of reference");
  return v;
}

std::string methodCode(const SrPick& p) { return p.method + "-" + p.position; }

std::string decimal(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3f", v);
  return s;
}

// The group's tracking identifier and UID (TID 1501 rows 2-3).
void tracking(Builder& b, const std::string& name) {
  b.child(T::RT_hasObsContext, T::VT_Text, kTrackingId).setStringValue(name.c_str());
  b.sibling(T::RT_hasObsContext, T::VT_UIDRef, kTrackingUid).setStringValue(newUid().c_str());
}

}  // namespace

void writeMeasurementReport(const std::string& sourceImage, const SrContent& content, const std::string& outPath) {
  prepareDcmtk();
  if (content.picks.empty() && content.rulers.empty()) throw std::runtime_error("no picks or rulers to report");
  if (std::filesystem::exists(outPath)) throw std::runtime_error("'" + outPath + "' exists; the SR never overwrites a file");
  DcmFileFormat source;
  if (source.loadFile(sourceImage.c_str(), EXS_Unknown, EGL_noChange, 64 * 1024).bad()) {
    throw std::runtime_error("cannot read the source image '" + sourceImage + "'");
  }
  DcmDataset& src = *source.getDataset();
  auto attr = [&](const DcmTagKey& tag) {
    OFString v;
    src.findAndGetOFStringArray(tag, v);
    return v;
  };
  const OFString studyUid = attr(DCM_StudyInstanceUID), frameOfReference = attr(DCM_FrameOfReferenceUID);
  if (studyUid.empty()) throw std::runtime_error("the source image has no Study Instance UID");
  if (frameOfReference.empty()) throw std::runtime_error("the source image has no Frame of Reference UID");

  DSRDocument doc(T::DT_Comprehensive3DSR);
  check(doc.createNewSeriesInStudy(studyUid), "the study");  // new series and SOP instance UIDs
  check(doc.setPatientName(attr(DCM_PatientName), OFFalse), "the patient name");
  check(doc.setPatientID(attr(DCM_PatientID), OFFalse), "the patient ID");
  check(doc.setPatientBirthDate(attr(DCM_PatientBirthDate), OFFalse), "the birth date");
  check(doc.setPatientSex(attr(DCM_PatientSex), OFFalse), "the patient sex");
  check(doc.setStudyDate(attr(DCM_StudyDate), OFFalse), "the study date");
  check(doc.setStudyTime(attr(DCM_StudyTime), OFFalse), "the study time");
  check(doc.setStudyID(attr(DCM_StudyID), OFFalse), "the study ID");
  check(doc.setAccessionNumber(attr(DCM_AccessionNumber), OFFalse), "the accession number");
  check(doc.setReferringPhysicianName(attr(DCM_ReferringPhysicianName), OFFalse), "the referring physician");
  check(doc.setStudyDescription(attr(DCM_StudyDescription), OFFalse), "the study description");
  check(doc.setSeriesDescription("Sightline picks and rulers"), "the series description");
  check(doc.setManufacturer("Sightline"), "the manufacturer");
  // The image the report was made on names its series, so a PACS browser can open the
  // report with those images (pacs::reportEvidenceSeries).
  const OFString seriesUid = attr(DCM_SeriesInstanceUID), sopClass = attr(DCM_SOPClassUID), sopInstance = attr(DCM_SOPInstanceUID);
  // A source whose UIDs DCMTK refuses (a hostile header) gets none: the report stands without it.
  if (!seriesUid.empty() && !sopClass.empty() && !sopInstance.empty())
    (void)doc.getCurrentRequestedProcedureEvidence().addItem(studyUid, seriesUid, sopClass, sopInstance);

  DSRDocumentTree& tree = doc.getTree();
  Builder b(tree);
  check(tree.addContentItem(T::RT_isRoot, T::VT_Container, kReport), "the root");
  check(tree.getCurrentContentItem().setTemplateIdentification("1500", "DCMR"), "the template");
  b.child(T::RT_hasConceptMod, T::VT_Code, kLanguage).setCodeValue(kEnglish);
  b.sibling(T::RT_hasObsContext, T::VT_Code, kObserverType).setCodeValue(kDevice);
  b.sibling(T::RT_hasObsContext, T::VT_UIDRef, kDeviceUid).setStringValue(newUid().c_str());
  b.sibling(T::RT_hasObsContext, T::VT_Text, kDeviceName).setStringValue("Sightline");
  b.sibling(T::RT_hasConceptMod, T::VT_Code, kProcedure).setCodeValue(kImagingProcedure);
  b.sibling(T::RT_contains, T::VT_Container, kImageLibrary);
  b.sibling(T::RT_contains, T::VT_Container, kMeasurements);
  bool first = true;
  auto group = [&] {
    if (first) b.child(T::RT_contains, T::VT_Container, kGroup);
    else b.sibling(T::RT_contains, T::VT_Container, kGroup);
    first = false;
  };
  int n = 0;
  for (const SrPick& p : content.picks) {
    group();
    tracking(b, "pick " + std::to_string(++n));
    b.sibling(T::RT_hasConceptMod, T::VT_Code, kMethod)
        .setCodeValue(DSRCodedEntryValue(methodCode(p).c_str(), "99SIGHTLINE",
                                         ("Sightline " + p.method + " pick, " + p.position).c_str()));
    b.sibling(T::RT_contains, T::VT_SCoord3D, kRegion)
        .setSpatialCoordinates3D(coordinates(T::GT3_Point, {p.lps}, frameOfReference.c_str()));
    b.up();
  }
  n = 0;
  for (const SrRuler& r : content.rulers) {
    group();
    tracking(b, "ruler " + std::to_string(++n));
    const double length = std::hypot(r.b[0] - r.a[0], r.b[1] - r.a[1], r.b[2] - r.a[2]);
    b.sibling(T::RT_contains, T::VT_Num, kLength)
        .setNumericValue(DSRNumericMeasurementValue(decimal(length).c_str(), kMillimetre));
    b.child(T::RT_inferredFrom, T::VT_SCoord3D, kRegion)
        .setSpatialCoordinates3D(coordinates(T::GT3_Polyline, {r.a, r.b}, frameOfReference.c_str()));
    b.up();
    b.up();
  }

  DcmFileFormat out;
  check(doc.write(*out.getDataset()), "the data set");
  check(out.saveFile(outPath.c_str(), EXS_LittleEndianExplicit), ("the file '" + outPath + "'").c_str());
}

}  // namespace pacs
