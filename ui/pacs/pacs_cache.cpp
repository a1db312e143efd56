#include "ui/pacs/pacs_cache.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <stdexcept>

#include "pacs/retrieve_folder.h"

namespace ui {

namespace {

const QString& checkedUid(const QString& uid) {
  if (!pacs::RetrieveFolder::isValidUid(uid.toStdString()))
    throw std::invalid_argument("not a DICOM UID, so not a cache folder name: " + uid.left(80).toStdString());
  return uid;
}

}  // namespace

QString PacsCache::defaultRoot() {
  const QByteArray xdg = qgetenv("XDG_CACHE_HOME");
  const QString base = !xdg.isEmpty() ? QString::fromLocal8Bit(xdg) : QDir::homePath() + "/.cache";
  return base + "/sightline/pacs";
}

QString PacsCache::studyFolder(const QString& studyUid) const { return root_ + "/" + checkedUid(studyUid); }

QString PacsCache::seriesFolder(const QString& studyUid, const QString& seriesUid) const {
  return studyFolder(studyUid) + "/" + checkedUid(seriesUid);
}

QString PacsCache::markerPath(const QString& studyUid, const QString& seriesUid) const {
  return root_ + "/.complete/" + checkedUid(studyUid) + "/" + checkedUid(seriesUid);
}

bool PacsCache::isComplete(const QString& studyUid, const QString& seriesUid) const {
  return QFileInfo(markerPath(studyUid, seriesUid)).isFile() && QFileInfo(seriesFolder(studyUid, seriesUid)).isDir();
}

void PacsCache::markComplete(const QString& studyUid, const QString& seriesUid, int images) const {
  QFile marker(markerPath(studyUid, seriesUid));
  if (!QDir().mkpath(QFileInfo(marker).absolutePath()) || !marker.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
      marker.write(QByteArray::number(images) + " images\n") < 0 || !marker.flush())
    throw std::runtime_error("cannot write " + marker.fileName().toStdString() + ": " +
                             marker.errorString().toStdString());
}

void PacsCache::clearComplete(const QString& studyUid, const QString& seriesUid) const {
  QFile::remove(markerPath(studyUid, seriesUid));
}

}  // namespace ui
