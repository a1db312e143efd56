// The Segments dock (beside the Measurements dock): one row per segment of the study with
// its colour, name (edit the cell to rename; its tick shows or hides the segment) and
// quantities (volume ml, surface mm^2, mean/SD/min/max, largest diameter), updated after
// each edit; the segment tools (grow, paint, erase, brush radius) and the edits of the
// selected segment (grow/shrink by mm, smooth, keep the largest island, colour, its surface's
// opacity in the 3D view and the pick, delete). Every edit goes through SegmentTool,
// so each is one undoable step of the document.
#pragma once
#include <QDockWidget>

class QDoubleSpinBox;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace ui {

class SegmentTool;

class SegmentsDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit SegmentsDock(SegmentTool* tool, QWidget* parent = nullptr);
  QTableWidget* table() const { return table_; }
  // Column of each quantity in the table.
  enum Column { Name = 0, Volume, Surface, Mean, Sd, Min, Max, Diameter, Columns };

 private:
  void refresh();

  SegmentTool* tool_;
  QTableWidget* table_;
  QDoubleSpinBox* brush_;
  QDoubleSpinBox* distance_;
  QDoubleSpinBox* sigma_;
  QSpinBox* opacity_;
  QPushButton* colourButton_;
  QPushButton* deleteButton_;
  bool refreshing_ = false;
};

}  // namespace ui
