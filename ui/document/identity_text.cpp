#include "ui/document/identity_text.h"

#include <cmath>

#include "core/utf8.h"

namespace ui {
namespace {

void append(QStringList& lines, const QString& line) {
  if (!line.trimmed().isEmpty()) lines << line;
}

}  // namespace

QString untrustedText(const std::string& value) {
  QString out;
  for (size_t i = 0; i < value.size();) {
    unsigned cp = 0;
    const size_t n = static_cast<unsigned char>(value[i]) < 0x80 ? (cp = static_cast<unsigned char>(value[i]), 1)
                                                                 : core::utf8At(value, i, cp);
    if (n == 0) {
      out += QString("\\x%1").arg(static_cast<unsigned char>(value[i]), 2, 16, QChar('0'));
      ++i;
      continue;
    }
    if (cp < 0x20 || cp == 0x7F || (cp >= 0x80 && cp < 0xA0) || cp == 0x2028 || cp == 0x2029 ||
        (cp >= 0x202A && cp <= 0x202E) || (cp >= 0x2066 && cp <= 0x2069)) {
      // Controls, line separators and bidirectional overrides (which can reorder what is shown).
      out += cp < 0x100 ? QString("\\x%1").arg(cp, 2, 16, QChar('0')) : QString("\\u%1").arg(cp, 4, 16, QChar('0'));
    } else {
      out += QString::fromUcs4(reinterpret_cast<const char32_t*>(&cp), 1);
    }
    i += n;
  }
  return out;
}

QString personName(const std::string& pn) {
  // Only the alphabetic group (before '='); components are family^given^middle^prefix^suffix.
  const QString alphabetic = untrustedText(pn.substr(0, pn.find('=')));
  QStringList parts;
  for (const QString& p : alphabetic.split('^'))
    if (!p.trimmed().isEmpty()) parts << p.trimmed();
  return parts.join(", ");
}

QString dicomDate(const std::string& da) {
  const QString d = untrustedText(da).trimmed();
  if (d.size() == 8 && d.toStdString().find_first_not_of("0123456789") == std::string::npos)
    return d.left(4) + "-" + d.mid(4, 2) + "-" + d.mid(6, 2);
  return d;
}

QString dicomTime(const std::string& tm) {
  const QString t = untrustedText(tm).trimmed();
  const std::string digits = t.left(6).toStdString();
  if (t.size() >= 4 && digits.find_first_not_of("0123456789") == std::string::npos) {
    QString out = t.left(2) + ":" + t.mid(2, 2);
    if (digits.size() >= 6) out += ":" + t.mid(4, 2);
    return out;
  }
  return t;
}

QString sexAndAge(const io::StudyIdentity& id) {
  QStringList parts;
  if (!id.patientSex.empty()) parts << untrustedText(id.patientSex);
  if (!id.patientAge.empty()) parts << untrustedText(id.patientAge);
  else if (!id.patientBirthDate.empty()) parts << "born " + dicomDate(id.patientBirthDate);
  return parts.join(", ");
}

QStringList geometryNotes(const core::Grid& grid, bool interpolatedSlices) {
  QStringList notes;
  if (interpolatedSlices) notes << "Interpolated slices: the scanner's gaps were uneven";
  // The angle between the slice axis and the slices' normal: a gantry tilt.
  const core::Mat3& d = grid.direction;
  const core::Vec3 i{d[0], d[3], d[6]}, j{d[1], d[4], d[7]}, k{d[2], d[5], d[8]};
  const core::Vec3 n = cross(i, j);
  const double lengths = norm(n) * norm(k);
  if (lengths > 0) {
    const double tiltDeg = std::acos(std::min(1.0, std::abs(dot(n, k)) / lengths)) * 180.0 / M_PI;
    if (tiltDeg > 0.01) notes << QString("Gantry tilt %1\u00b0 (shown true to the anatomy)").arg(tiltDeg, 0, 'f', 1);
  }
  return notes;
}

QString patientNamed(const std::string& patientName, const std::string& patientId) {
  const QString name = personName(patientName);
  const QString id = untrustedText(patientId);
  if (name.isEmpty() && id.isEmpty()) return "unknown patient";
  if (id.isEmpty()) return name;
  return QString("%1 (ID %2)").arg(name.isEmpty() ? "unnamed" : name, id);
}

QString windowTitle(const io::StudyIdentity& id, const std::string& seriesDescription, bool hideIdentifying) {
  QStringList parts{"Sightline"};
  if (!hideIdentifying && (!id.patientName.empty() || !id.patientId.empty()))
    parts << patientNamed(id.patientName, id.patientId);
  if (!hideIdentifying && !id.studyDate.empty()) parts << dicomDate(id.studyDate);
  if (!seriesDescription.empty()) parts << untrustedText(seriesDescription);
  return parts.join(" - ");
}

QStringList patientLines(const io::StudyIdentity& id, bool hideIdentifying) {
  QStringList lines;
  if (hideIdentifying) {  // sex and age stay (they identify no one); a birth date does not
    io::StudyIdentity anonymous;
    anonymous.patientSex = id.patientSex;
    anonymous.patientAge = id.patientAge;
    append(lines, sexAndAge(anonymous));
    return lines;
  }
  append(lines, personName(id.patientName));
  if (!id.patientId.empty()) lines << "ID " + untrustedText(id.patientId);
  append(lines, sexAndAge(id));
  return lines;
}

QStringList studyLines(const io::StudyIdentity& id, const std::string& seriesDescription, const std::string& modality,
                       bool hideIdentifying) {
  QStringList lines;
  if (!hideIdentifying) append(lines, (dicomDate(id.studyDate) + " " + dicomTime(id.studyTime)).trimmed());
  append(lines, untrustedText(id.studyDescription));
  QString series = untrustedText(seriesDescription);
  if (!id.seriesNumber.empty()) series = QString("Se %1 %2").arg(untrustedText(id.seriesNumber), series).trimmed();
  append(lines, series);
  append(lines, untrustedText(modality));
  if (!hideIdentifying) append(lines, untrustedText(id.institution));
  return lines;
}

}  // namespace ui
