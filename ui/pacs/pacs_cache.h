// The local cache of retrieved series: <root>/<study UID>/<series UID>/, one folder per
// series, written through pacs::RetrieveFolder (whole files under final names only). A
// series counts as complete only after a retrieve that brought every image the server
// listed: then a marker <root>/.complete/<study UID>/<series UID> is written (outside the
// study's folder, so that folder holds DICOM files only and loads like any other).
#pragma once
#include <QString>

namespace ui {

class PacsCache {
 public:
  // $XDG_CACHE_HOME/sightline/pacs, else ~/.cache/sightline/pacs.
  static QString defaultRoot();

  explicit PacsCache(QString root) : root_(std::move(root)) {}
  const QString& root() const { return root_; }

  // Both UIDs must be valid DICOM UIDs (they become folder names); throws
  // std::invalid_argument otherwise.
  QString studyFolder(const QString& studyUid) const;
  QString seriesFolder(const QString& studyUid, const QString& seriesUid) const;

  bool isComplete(const QString& studyUid, const QString& seriesUid) const;
  // After a retrieve that brought every image; `images` is recorded in the marker.
  void markComplete(const QString& studyUid, const QString& seriesUid, int images) const;
  // Before a retrieve starts: a series being retrieved again is not complete until it ends.
  void clearComplete(const QString& studyUid, const QString& seriesUid) const;

 private:
  QString markerPath(const QString& studyUid, const QString& seriesUid) const;
  QString root_;
};

}  // namespace ui
