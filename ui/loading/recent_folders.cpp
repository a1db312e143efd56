#include "ui/loading/recent_folders.h"

#include <QMenu>
#include <QSettings>

namespace ui {

namespace {
const char* kRecentKey = "recentFolders";
}

RecentFolders::RecentFolders(QMenu* menu, QObject* parent) : QObject(parent), menu_(menu) { refreshMenu(); }

QStringList RecentFolders::folders() const { return QSettings().value(kRecentKey).toStringList(); }

void RecentFolders::add(const QString& path) {
  QStringList recent = folders();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecentFolders) recent.removeLast();
  QSettings().setValue(kRecentKey, recent);
  refreshMenu();
}

void RecentFolders::refreshMenu() {
  menu_->clear();
  const QStringList recent = folders();
  for (const QString& path : recent) menu_->addAction(path, this, [this, path] { emit openRequested(path); });
  menu_->setEnabled(!recent.isEmpty());
}

}  // namespace ui
