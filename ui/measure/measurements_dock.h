// The Measurements dock: every ruler and angle of the session with its value (mm, degrees),
// a Delete button (and the Delete key on the list), and selection, which highlights the
// measurement in every pane and moves the crosshairs to it (a ruler's middle, an angle's
// vertex). It only shows and edits MeasureTool's model; measurements placed on another series
// of the study (another Frame of Reference) are listed greyed as "not on this series".
#pragma once
#include <QDockWidget>

class QPushButton;
class QTableWidget;

namespace ui {

class MeasureTool;

class MeasurementsDock : public QDockWidget {
  Q_OBJECT
 public:
  MeasurementsDock(MeasureTool* tool, QWidget* parent);
  QTableWidget* table() const { return table_; }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void refresh();
  void deleteSelected();

  MeasureTool* tool_;
  QTableWidget* table_;
  QPushButton* deleteButton_;
};

}  // namespace ui
