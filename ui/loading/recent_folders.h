// File > Open Recent: the last folders opened (newest first, at most kMaxRecentFolders),
// kept in QSettings under "recentFolders" so they survive a restart.
#pragma once
#include <QObject>
#include <QStringList>

class QMenu;

namespace ui {

constexpr int kMaxRecentFolders = 8;

class RecentFolders : public QObject {
  Q_OBJECT
 public:
  // Fills menu (and refills it after each add); its items emit openRequested.
  RecentFolders(QMenu* menu, QObject* parent);

  void add(const QString& path);
  QStringList folders() const;

 signals:
  void openRequested(const QString& path);

 private:
  void refreshMenu();
  QMenu* menu_;
};

}  // namespace ui
