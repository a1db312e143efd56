// What a series is for a reader choosing what to open: a volume, or a series listed and
// marked but not offered as a volume (scouts, colour images, reports, segmentations, other
// objects without pixels). One classification for the Series dock (a scanned folder) and
// the PACS browser (a server's series list, which knows only the modality).
#pragma once
#include <QString>
#include <string>

namespace ui {

// "report" (SR), "segmentation" (SEG), "objects" (any other modality of objects without
// pixels: KO, PR, RT objects, ...), else "" (images; the caller tells volume, scout, colour).
QString objectKind(const std::string& modality);
// The marking a row gets: "volume", "scout (not a volume)", "measurement report
// (double-click opens it)", ...
QString kindText(const QString& kind);

}  // namespace ui
