#include "ui/segment/seg_identity.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcitem.h>
#include <dcmtk/dcmdata/dcsequen.h>

#include <stdexcept>

namespace ui {
namespace {
constexpr const char* kSegmentationStorage = "1.2.840.10008.5.1.4.1.1.66.4";

std::string value(DcmItem* item, const DcmTagKey& tag) {
  OFString s;
  if (item->findAndGetOFString(tag, s).good()) return s.c_str();
  return {};
}
}  // namespace

SegHeader readSegHeader(const std::string& path) {
  DcmFileFormat file;
  const OFCondition status = file.loadFile(path.c_str(), EXS_Unknown, EGL_noChange, 4096);
  if (status.bad()) throw std::runtime_error(path + " is not a DICOM file (" + status.text() + ")");
  DcmDataset* d = file.getDataset();
  if (value(d, DCM_SOPClassUID) != kSegmentationStorage)
    throw std::runtime_error(path + " is not a DICOM Segmentation");
  SegHeader h;
  h.identity.patientName = value(d, DCM_PatientName);
  h.identity.patientId = value(d, DCM_PatientID);
  h.identity.studyUid = value(d, DCM_StudyInstanceUID);
  h.identity.frameOfReferenceUid = value(d, DCM_FrameOfReferenceUID);
  DcmSequenceOfItems* segments = nullptr;
  if (d->findAndGetSequence(DCM_SegmentSequence, segments).good() && segments)
    for (unsigned long i = 0; i < segments->card(); ++i) {
      DcmItem* item = segments->getItem(i);
      Uint16 number = 0;
      if (item->findAndGetUint16(DCM_SegmentNumber, number).bad()) continue;
      h.segments.emplace_back(int(number), value(item, DCM_SegmentLabel));
    }
  if (h.segments.empty()) throw std::runtime_error(path + " lists no segment");
  DcmSequenceOfItems* series = nullptr;
  if (d->findAndGetSequence(DCM_ReferencedSeriesSequence, series).good() && series)
    for (unsigned long i = 0; i < series->card(); ++i)
      if (std::string uid = value(series->getItem(i), DCM_SeriesInstanceUID); !uid.empty())
        h.referencedSeries.push_back(std::move(uid));
  return h;
}

}  // namespace ui
