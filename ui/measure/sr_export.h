// The session's picks and rulers as a DICOM SR (pacs/sr_writer.h, TID 1500): patient, study
// and Frame of Reference from the image the loader recorded (io::Volume::sourceFile); each pick with its method and position (front/centre), each ruler with its
// ends and length. Angles have no place in the writer's report yet and are left out.
#pragma once
#include <QString>
#include <vector>

#include "io/volume.h"
#include "ui/pick/click_to_slice.h"

namespace ui {

// Throws std::runtime_error (one line) when the volume is not a DICOM series, there are
// neither picks nor rulers, or writing fails; never overwrites `outPath`.
void writePicksSr(const io::Volume& volume, const std::vector<markups::Point>& picks,
                  const std::vector<PickHow>& how, const std::vector<markups::Line>& rulers,
                  const QString& outPath);

}  // namespace ui
