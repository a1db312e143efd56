#include "ui/series/series_kind.h"

#include <set>

namespace ui {

QString objectKind(const std::string& modality) {
  if (modality == "SR") return "report";
  if (modality == "SEG") return "segmentation";
  static const std::set<std::string> objects{"KO", "PR", "RTSTRUCT", "RTPLAN", "RTRECORD", "RTDOSE", "REG", "FID", "DOC", "AU"};
  return objects.count(modality) ? "objects" : QString();
}

QString kindText(const QString& kind) {
  if (kind == "scout") return "scout (not a volume)";
  if (kind == "colour") return "colour images (not a volume)";
  if (kind == "report") return "measurement report (double-click opens it)";
  if (kind == "segmentation") return "segmentation (double-click opens it)";
  if (kind == "objects") return "objects without pixels";
  return "volume";
}

}  // namespace ui
