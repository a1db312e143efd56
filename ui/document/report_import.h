// A measurement report (DICOM SR TID 1500, ours or another viewer's; pacs/sr_reader.h) as
// additions to the study's document: its points as picks, its rulers and angles as
// measurements, its open polylines as curves, each in the series' Frame of Reference (the
// reader has already refused another patient, study or Frame of Reference). Closed shapes
// (polygons, circles, ellipses) have no markup of their own yet and are counted, not added.
// What the document already holds (the same kind at bit-equal points in the same Frame of
// Reference: the report opened or retrieved again) is counted, not added twice.
#pragma once
#include <string>

#include "pacs/sr_reader.h"
#include "ui/document/document_state.h"

namespace ui {

struct ReportImport {
  DocumentState state;  // the document with the report's measurements added
  int points = 0, rulers = 0, angles = 0, curves = 0;
  int skipped = 0;  // shapes with no markup (polygon, circle, ellipse, ...)
  int already = 0;  // measurements the document already held
};

ReportImport withReport(const DocumentState& state, const pacs::MeasurementReport& report,
                        const std::string& frameOfReferenceUid);

}  // namespace ui
