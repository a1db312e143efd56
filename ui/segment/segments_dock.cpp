#include "ui/segment/segments_dock.h"

#include <QColorDialog>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPixmap>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "ui/segment/segment_tool.h"

namespace ui {
namespace {
QDoubleSpinBox* spin(double value, double lo, double hi, double step, const QString& suffix, const char* name) {
  auto* s = new QDoubleSpinBox;
  s->setRange(lo, hi);
  s->setDecimals(1);
  s->setSingleStep(step);
  s->setValue(value);
  s->setSuffix(suffix);
  s->setObjectName(name);
  return s;
}
}  // namespace

SegmentsDock::SegmentsDock(SegmentTool* tool, QWidget* parent) : QDockWidget("Segments", parent), tool_(tool) {
  setObjectName("segmentsDock");
  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);
  // Compact (a grid of short buttons), so the dock does not widen the right-hand dock area
  // and shrink the panes; the grow, paint and erase tools are in the toolbar and Segment menu.
  brush_ = spin(tool_->brushRadiusMm(), 0.5, 50, 0.5, " mm", "brushRadius");
  brush_->setToolTip("Brush radius (a ball in LPS mm) for Paint (D) and Erase (E)");
  distance_ = spin(1, 0.1, 30, 0.5, " mm", "growDistance");
  distance_->setToolTip("Grow / Shrink distance (mm)");
  sigma_ = spin(1, 0.2, 10, 0.2, " mm", "smoothSigma");
  sigma_->setToolTip("Smoothing sigma (mm)");
  table_ = new QTableWidget(0, Columns);
  table_->setObjectName("segmentsTable");
  table_->setHorizontalHeaderLabels({"Name", "Volume (ml)", "Surface (mm\u00b2)", "Mean", "SD", "Min", "Max", "Diameter (mm)"});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  table_->setMinimumWidth(120);
  layout->addWidget(table_);
  const auto button = [](const QString& text, const char* name, const QString& tip) {
    auto* b = new QPushButton(text);
    b->setObjectName(name);
    b->setToolTip(tip);
    return b;
  };
  auto* grow = button("Grow", "segmentGrowByButton", "Grow the selected segment by the distance");
  auto* shrink = button("Shrink", "segmentShrinkButton", "Shrink the selected segment by the distance");
  auto* smooth = button("Smooth", "segmentSmoothButton", "Smooth the selected segment (Gaussian of sigma)");
  auto* largest = button("Largest", "segmentKeepLargestButton", "Keep only the largest island of the selected segment");
  colourButton_ = button("Colour", "segmentColourButton", "Colour of the selected segment");
  deleteButton_ = button("Delete", "deleteSegmentButton", "Delete the selected segment");
  opacity_ = new QSpinBox;
  opacity_->setObjectName("segmentOpacity");
  opacity_->setRange(0, 100);
  opacity_->setSingleStep(10);
  opacity_->setSuffix(" %");
  opacity_->setKeyboardTracking(false);  // one step per value entered, not per digit
  opacity_->setToolTip("Opacity of the selected segment's surface in the 3D view: a faint one is seen and picked through");
  auto* grid = new QGridLayout;
  grid->addWidget(new QLabel("Brush"), 0, 0);
  grid->addWidget(brush_, 0, 1);
  grid->addWidget(new QLabel("Distance"), 0, 2);
  grid->addWidget(distance_, 0, 3);
  grid->addWidget(new QLabel("Sigma"), 1, 0);
  grid->addWidget(sigma_, 1, 1);
  grid->addWidget(grow, 1, 2);
  grid->addWidget(shrink, 1, 3);
  grid->addWidget(smooth, 2, 0);
  grid->addWidget(largest, 2, 1);
  grid->addWidget(colourButton_, 2, 2);
  grid->addWidget(deleteButton_, 2, 3);
  grid->addWidget(new QLabel("Opacity"), 3, 0);
  grid->addWidget(opacity_, 3, 1);
  layout->addLayout(grid);
  setWidget(body);

  connect(brush_, qOverload<double>(&QDoubleSpinBox::valueChanged), tool_, &SegmentTool::setBrushRadiusMm);
  connect(grow, &QPushButton::clicked, tool_, [this] { tool_->growBy(distance_->value()); });
  connect(shrink, &QPushButton::clicked, tool_, [this] { tool_->growBy(-distance_->value()); });
  connect(smooth, &QPushButton::clicked, tool_, [this] { tool_->smooth(sigma_->value()); });
  connect(largest, &QPushButton::clicked, tool_, [this] { tool_->keepLargestIsland(); });
  connect(deleteButton_, &QPushButton::clicked, tool_, [this] { tool_->remove(tool_->selected()); });
  connect(colourButton_, &QPushButton::clicked, this, [this] {
    const int row = tool_->selected();
    if (row < 0) return;
    const auto c = tool_->segmentAt(row).colour;
    const QColor chosen = QColorDialog::getColor(QColor(c[0], c[1], c[2]), this, "Segment Colour");
    if (chosen.isValid())
      tool_->recolour(row, {uint8_t(chosen.red()), uint8_t(chosen.green()), uint8_t(chosen.blue())});
  });
  connect(tool_, &SegmentTool::segmentsChanged, this, &SegmentsDock::refresh);
  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
    if (refreshing_) return;
    const QList<QTableWidgetSelectionRange> ranges = table_->selectedRanges();
    const int row = ranges.isEmpty() ? -1 : ranges.first().topRow();
    if (row != tool_->selected()) tool_->select(row);
  });
  connect(opacity_, qOverload<int>(&QSpinBox::valueChanged), this, [this](int percent) {
    const int row = tool_->selected();
    if (refreshing_ || row < 0) return;
    tool_->setLook(row, percent / 100.0, tool_->segmentAt(row).visible);
  });
  connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (refreshing_ || item->column() != Name) return;
    const Segment& s = tool_->segmentAt(item->row());
    if (item->text().toStdString() != s.name) tool_->rename(item->row(), item->text());
    else if ((item->checkState() == Qt::Checked) != s.visible)
      tool_->setLook(item->row(), s.opacity, item->checkState() == Qt::Checked);
  });
  refresh();
}

void SegmentsDock::refresh() {
  refreshing_ = true;
  table_->setRowCount(tool_->count());
  for (int row = 0; row < tool_->count(); ++row) {
    const Segment& s = tool_->segmentAt(row);
    auto* name = new QTableWidgetItem(QString::fromStdString(s.name));
    QPixmap swatch(12, 12);
    swatch.fill(QColor(s.colour[0], s.colour[1], s.colour[2]));
    name->setIcon(QIcon(swatch));
    name->setFlags(name->flags() | Qt::ItemIsUserCheckable);
    name->setCheckState(s.visible ? Qt::Checked : Qt::Unchecked);
    name->setToolTip("Tick: shown in the panes and the 3D view, and picked");
    table_->setItem(row, Name, name);
    const segment::Quantities* q = tool_->quantitiesAt(row);
    const bool here = tool_->onSeries(row);
    // Being derived on the worker (after undo, redo, a session, a stroke): said, never a stale value.
    const QString none = tool_->derivePending(row) ? QString("computing...") : QString("...");
    const double values[] = {q ? q->volumeMl : 0, q ? q->surfaceMm2 : 0, q ? q->mean : 0, q ? q->sd : 0,
                             q ? q->min : 0,      q ? q->max : 0,        q ? q->maxDiameterMm : 0};
    const int decimals[] = {2, 0, 1, 1, 0, 0, 1};
    for (int c = Volume; c < Columns; ++c) {
      auto* item = new QTableWidgetItem(!here ? (c == Volume ? QString("not on this series") : QString())
                                              : (q ? QString::number(values[c - 1], 'f', decimals[c - 1]) : none));
      item->setFlags(item->flags() & ~Qt::ItemIsEditable);
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      if (!here) item->setForeground(QColor(128, 128, 128));
      table_->setItem(row, c, item);
    }
  }
  table_->clearSelection();
  if (tool_->selected() >= 0) table_->selectRow(tool_->selected());
  colourButton_->setEnabled(tool_->selected() >= 0);
  opacity_->setEnabled(tool_->selected() >= 0);
  if (tool_->selected() >= 0) opacity_->setValue(int(std::lround(tool_->segmentAt(tool_->selected()).opacity * 100)));
  deleteButton_->setEnabled(tool_->selected() >= 0);
  table_->resizeColumnsToContents();
  refreshing_ = false;
}

}  // namespace ui
