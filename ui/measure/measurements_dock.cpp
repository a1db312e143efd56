#include "ui/measure/measurements_dock.h"

#include <QColor>
#include <QHeaderView>
#include <QKeyEvent>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "ui/measure/measure_tool.h"

namespace ui {

MeasurementsDock::MeasurementsDock(MeasureTool* tool, QWidget* parent)
    : QDockWidget("Measurements", parent), tool_(tool) {
  setObjectName("measurementsDock");
  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);
  table_ = new QTableWidget(0, 2);
  table_->setObjectName("measurementsTable");
  table_->setHorizontalHeaderLabels({"Name", "Value"});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->installEventFilter(this);
  deleteButton_ = new QPushButton("Delete");
  deleteButton_->setObjectName("deleteMeasurementButton");
  deleteButton_->setEnabled(false);
  layout->addWidget(table_);
  layout->addWidget(deleteButton_);
  setWidget(body);

  connect(tool_, &MeasureTool::measurementsChanged, this, &MeasurementsDock::refresh);
  connect(deleteButton_, &QPushButton::clicked, this, &MeasurementsDock::deleteSelected);
  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
    const QList<QTableWidgetSelectionRange> ranges = table_->selectedRanges();
    const int row = ranges.isEmpty() ? -1 : ranges.first().topRow();
    deleteButton_->setEnabled(row >= 0);
    if (row != tool_->selected()) tool_->select(row);
  });
  refresh();
}

void MeasurementsDock::refresh() {
  const QSignalBlocker block(table_);
  table_->setRowCount(tool_->count());
  for (int row = 0; row < tool_->count(); ++row) {
    auto* name = new QTableWidgetItem(tool_->nameAt(row));
    // Placed on a series in another Frame of Reference of this study: listed, not drawn here.
    const bool here = tool_->onSeries(row);
    auto* value = new QTableWidgetItem(here ? tool_->valueTextAt(row) : QString("not on this series"));
    value->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    if (!here) {
      name->setForeground(QColor(128, 128, 128));
      value->setForeground(QColor(128, 128, 128));
      value->setToolTip(QString("%1 (%2) was placed on another series of this study, in another Frame of Reference")
                            .arg(tool_->nameAt(row), tool_->valueTextAt(row)));
    }
    table_->setItem(row, 0, name);
    table_->setItem(row, 1, value);
  }
  table_->clearSelection();
  if (tool_->selected() >= 0) table_->selectRow(tool_->selected());
  deleteButton_->setEnabled(tool_->selected() >= 0);
}

void MeasurementsDock::deleteSelected() {
  const QList<QTableWidgetSelectionRange> ranges = table_->selectedRanges();
  if (!ranges.isEmpty()) tool_->remove(ranges.first().topRow());
}

bool MeasurementsDock::eventFilter(QObject* watched, QEvent* event) {
  if (watched == table_ && event->type() == QEvent::KeyPress) {
    const int key = static_cast<QKeyEvent*>(event)->key();
    if (key == Qt::Key_Delete || key == Qt::Key_Backspace) {
      deleteSelected();
      return true;
    }
  }
  return QDockWidget::eventFilter(watched, event);
}

}  // namespace ui
