#include "ui/series/series_browser.h"

#include <QHeaderView>
#include <QImage>
#include <QPixmap>
#include <QTableWidget>
#include <set>
#include <tuple>

#include "ui/document/identity_text.h"
#include "ui/series/series_kind.h"

namespace ui {
namespace {

constexpr int kPreviewPx = 48;

QString dateTime(const std::string& date, const std::string& time) {
  return (dicomDate(date) + " " + dicomTime(time)).trimmed();
}

}  // namespace

SeriesBrowser::SeriesBrowser(QWidget* parent) : QDockWidget("Series", parent), table_(new QTableWidget(0, 6)) {
  setObjectName("seriesDock");
  table_->setObjectName("seriesTable");
  table_->setHorizontalHeaderLabels({"", "No.", "Description", "Modality", "Images", "Date and time"});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setIconSize(QSize(kPreviewPx, kPreviewPx));
  table_->verticalHeader()->setDefaultSectionSize(kPreviewPx + 4);
  setWidget(table_);
  connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) {
    if (row < 0 || row >= int(rows_.size())) return;
    const Row& r = rows_[size_t(row)];
    if (r.kind != "volume" || r.series < 0) return;  // listed, not offered as a volume
    const io::SeriesInfo& s = listing_.series[size_t(r.series)];
    if (s.uid != current_) emit seriesChosen(s, folder_);
  });
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row, int) {
    if (row < 0 || row >= int(rows_.size())) return;
    const Row& r = rows_[size_t(row)];
    if (r.objects < 0 || listing_.objects[size_t(r.objects)].files.empty()) return;
    const QString file = QString::fromStdString(listing_.objects[size_t(r.objects)].files.front());
    if (r.kind == "report") emit reportChosen(file);
    if (r.kind == "segmentation") emit segmentationChosen(file);
  });
}

void SeriesBrowser::clearStudy() {
  table_->setRowCount(0);
  rows_.clear();
  listing_ = {};
  folder_.clear();
}

void SeriesBrowser::addRow(const Row& row, const QStringList& cells, const io::Thumbnail* preview) {
  const int r = table_->rowCount();
  table_->insertRow(r);
  auto* icon = new QTableWidgetItem;
  if (preview && !preview->pixels.empty()) {
    const QImage image(preview->pixels.data(), preview->width, preview->height, preview->width, QImage::Format_Grayscale8);
    icon->setData(Qt::DecorationRole, QPixmap::fromImage(image.copy()).scaled(kPreviewPx, kPreviewPx, Qt::KeepAspectRatio));
  }
  table_->setItem(r, 0, icon);
  for (int c = 0; c < cells.size(); ++c) {
    auto* item = new QTableWidgetItem(cells[c]);
    item->setToolTip(kindText(row.kind));
    if (row.kind != "volume") item->setForeground(QColor(140, 140, 140));
    table_->setItem(r, c + 1, item);
  }
  rows_.push_back(row);
}

void SeriesBrowser::setStudy(const QString& folder, const StudyListing& listing) {
  clearStudy();
  folder_ = folder;
  listing_ = listing;
  // The same series twice (copies of the files under other names): listed once.
  std::set<std::tuple<std::string, int, std::string>> seen;
  for (size_t i = 0; i < listing_.series.size(); ++i) {
    const io::SeriesInfo& s = listing_.series[i];
    if (!seen.insert({s.uid, s.images, s.description}).second) continue;
    const QString kind = s.colour ? "colour" : (s.localizer ? "scout" : "volume");
    const std::string& date = s.identity.seriesDate.empty() ? s.identity.studyDate : s.identity.seriesDate;
    const std::string& time = s.identity.seriesDate.empty() ? s.identity.studyTime : s.identity.seriesTime;
    QString description = untrustedText(s.description);
    if (kind != "volume") description += " [" + kindText(kind).section(' ', 0, 0) + "]";
    addRow({kind, int(i), -1},
           {untrustedText(s.identity.seriesNumber), description, untrustedText(s.modality), QString::number(s.images),
            dateTime(date, time)},
           i < listing_.thumbnails.size() ? &listing_.thumbnails[i] : nullptr);
  }
  for (size_t i = 0; i < listing_.objects.size(); ++i) {
    const io::ObjectSeries& o = listing_.objects[i];
    if (!seen.insert({o.uid, int(o.files.size()), o.description}).second) continue;
    QString kind = objectKind(o.modality);
    if (kind.isEmpty()) kind = "objects";  // no pixels, whatever the modality says
    addRow({kind, -1, int(i)},
           {untrustedText(o.identity.seriesNumber), untrustedText(o.description) + " [" + kind + "]",
            untrustedText(o.modality), QString::number(o.files.size()),
            dateTime(o.identity.seriesDate.empty() ? o.identity.studyDate : o.identity.seriesDate,
                     o.identity.seriesDate.empty() ? o.identity.studyTime : o.identity.seriesTime)},
           nullptr);
  }
  table_->resizeColumnsToContents();
  setCurrent(current_);
}

void SeriesBrowser::setCurrent(const std::string& seriesUid) {
  current_ = seriesUid;
  for (int r = 0; r < int(rows_.size()); ++r) {
    const Row& row = rows_[size_t(r)];
    const bool open = row.series >= 0 && listing_.series[size_t(row.series)].uid == seriesUid;
    for (int c = 1; c < table_->columnCount(); ++c)
      if (QTableWidgetItem* item = table_->item(r, c)) {
        QFont f = item->font();
        f.setBold(open);
        item->setFont(f);
      }
  }
}

QString SeriesBrowser::kindAt(int row) const {
  return row >= 0 && row < int(rows_.size()) ? rows_[size_t(row)].kind : QString();
}

}  // namespace ui
