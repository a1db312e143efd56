#include "markups/json_file.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonParseError>

namespace markups {

QJsonDocument parseJson(const QByteArray& bytes) {
  QJsonParseError err{};
  const QJsonDocument doc = QJsonDocument::fromJson(bytes, &err);
  if (doc.isNull()) throw JsonFileError("invalid JSON: " + err.errorString().toStdString());
  return doc;
}

QJsonDocument readJsonFile(const std::string& path, qint64 maxBytes,
                           const std::function<std::string(qint64 bytes)>& tooLarge) {
  const QString qpath = QString::fromStdString(path);
  const QFileInfo info(qpath);
  if (!info.exists()) throw JsonFileError("does not exist");
  if (!info.isFile()) throw JsonFileError("is not a regular file");
  if (info.size() > maxBytes) throw JsonFileError(tooLarge(info.size()));
  QFile file(qpath);
  if (!file.open(QIODevice::ReadOnly)) throw JsonFileError("cannot be read: " + file.errorString().toStdString());
  // Read at most the cap: the file may have grown since it was measured.
  return parseJson(file.read(maxBytes));
}

}  // namespace markups
