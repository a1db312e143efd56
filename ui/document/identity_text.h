// Whose study is open, as text for the title bar and the panes' corner annotations, as
// clinical viewers show it. Every value comes from a header or a server: untrustedText()
// makes it safe to show (control characters and invalid UTF-8 as visible escapes), and
// DICOM's own forms become readable (PN "DOE^JOHN" -> "DOE, JOHN", dates 2024-03-05).
#pragma once
#include <QString>
#include <QStringList>
#include <string>

#include "core/grid.h"
#include "io/study_identity.h"

namespace ui {

QString untrustedText(const std::string& value);
QString personName(const std::string& pn);    // "DOE^JOHN^^DR" -> "DOE, JOHN, DR"
QString dicomDate(const std::string& da);     // "20240305" -> "2024-03-05"; else as is
QString dicomTime(const std::string& tm);     // "142301.123" -> "14:23:01"; else as is
QString sexAndAge(const io::StudyIdentity& id);  // "F, 054Y" or "F, born 1970-02-01"

// The title bar: "Sightline - DOE, JOHN (ID 123) - 2024-03-05 - CT Abdomen". Hiding the
// identifying lines (View > Hide Patient Details, for screenshots and teaching) drops name,
// ID, birth date, study date and time and institution everywhere; sex and age stay.
QString windowTitle(const io::StudyIdentity& id, const std::string& seriesDescription, bool hideIdentifying);

// The corner annotations every pane shows. Top left: who (name, ID, sex and age), empty when
// hidden; top right: the study and series (date and time, descriptions, series number and
// modality, institution).
QStringList patientLines(const io::StudyIdentity& id, bool hideIdentifying);
QStringList studyLines(const io::StudyIdentity& id, const std::string& seriesDescription, const std::string& modality,
                       bool hideIdentifying);

// What a clinician must know about the geometry shown, in plain words: slices filled in by
// interpolation where the scanner's gaps were uneven, and a gantry tilt (kept exact, so
// the anatomy is not distorted). Empty for a plain stack.
QStringList geometryNotes(const core::Grid& grid, bool interpolatedSlices);

// "DOE, JOHN (ID 123)" for dialogs that name a patient, "unknown patient" without one.
QString patientNamed(const std::string& patientName, const std::string& patientId);

}  // namespace ui
