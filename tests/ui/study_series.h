// Three real DICOM series of the sphere phantom (tests/ui/workstation_fixture.h) for the
// document and session tests: "A" (patient ALPHA^ANNA, ID A-001), "A2" (a second series of
// A's study, in another Frame of Reference) and "B" (patient BRAVO^BEN, ID B-002). Written
// once per test binary into a folder removed at exit.
#pragma once
#include <QString>
#include <QTemporaryDir>
#include <string>

#include "phantom/dicom_writer.h"
#include "tests/ui/workstation_fixture.h"

namespace studytest {

inline const std::string kStudyA = "1.2.826.0.1.3680043.9.7781.1";
inline const std::string kFrameA = "1.2.826.0.1.3680043.9.7781.1.1";
inline const std::string kSeriesA = "1.2.826.0.1.3680043.9.7781.1.1.1";

inline phantom::SeriesOptions seriesOf(const std::string& patientName, const std::string& patientId,
                                       const std::string& study, const std::string& frame,
                                       const std::string& description) {
  phantom::SeriesOptions o;
  o.patientName = patientName;
  o.patientId = patientId;
  o.studyUid = study;
  o.frameOfReferenceUid = frame;
  o.seriesDescription = description;
  return o;
}

inline QString seriesFolder(const std::string& which) {
  static QTemporaryDir dir;
  static const bool written = [] {
    const phantom::Voxels v = wstest::sphereVoxels();
    phantom::SeriesOptions a = seriesOf("ALPHA^ANNA", "A-001", kStudyA, kFrameA, "A sphere");
    a.seriesUid = kSeriesA;
    phantom::writeSeries(v, a, (dir.path() + "/A").toStdString());
    phantom::SeriesOptions a2 = seriesOf("ALPHA^ANNA", "A-001", kStudyA, "1.2.826.0.1.3680043.9.7781.1.2", "A second series");
    a2.seriesNumber = 2;
    phantom::writeSeries(v, a2, (dir.path() + "/A2").toStdString());
    phantom::writeSeries(v, seriesOf("BRAVO^BEN", "B-002", "1.2.826.0.1.3680043.9.7781.2", "1.2.826.0.1.3680043.9.7781.2.1", "B sphere"),
                         (dir.path() + "/B").toStdString());
    return true;
  }();
  (void)written;
  return dir.path() + "/" + QString::fromStdString(which);
}

}  // namespace studytest
