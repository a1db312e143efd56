#include "markups/curve_markup.h"

namespace markups {

std::string curveMarkupJson(const CurveMarkup& curve) { return markupsJson(Document{{}, {}, {}, {curve}}); }

void writeCurveMarkup(const std::string& path, const CurveMarkup& curve) {
  writeMarkupsFile(path, Document{{}, {}, {}, {curve}});
}

CurveMarkup readCurveMarkup(const std::string& path) {
  const Document d = readMarkupsFile(path, OtherNodes::Skip);
  if (d.curves.empty()) throw MarkupsError("markups file " + path + ": holds no Curve markup");
  return d.curves.front();
}

}  // namespace markups
