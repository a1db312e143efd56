// The Slab dock: per MPR pane a mode (MIP, MinIP, mean) and a thickness in mm (0 = a thin
// plane). A thickness beyond the volume's extent along the pane's normal is clamped by the
// pane; the row then shows the clamped value and says so. Disabled while no series is open.
#pragma once
#include <QString>
#include <QWidget>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace ui {

class MprView;

class SlabPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SlabPanel(QWidget* parent = nullptr);
  void addPane(const QString& name, MprView* pane);
  void refresh();  // every row from its pane

  // For tests: the row of a pane.
  QComboBox* modeBox(int row) const { return rows_[static_cast<size_t>(row)].mode; }
  QDoubleSpinBox* thicknessBox(int row) const { return rows_[static_cast<size_t>(row)].thickness; }
  QString note(int row) const;

 private:
  struct Row {
    MprView* pane;
    QComboBox* mode;
    QDoubleSpinBox* thickness;
    QLabel* note;
  };
  void refresh(const Row& row);
  void apply(const Row& row);
  std::vector<Row> rows_;
};

}  // namespace ui
