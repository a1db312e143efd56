// View > Window/Level > Set...: exact window and level values typed in (in the volume's
// values, HU for CT), for every pane and the 3D slice.
#pragma once
#include <QDialog>

#include "render/window_level.h"

class QDoubleSpinBox;

namespace ui {

class WindowLevelDialog : public QDialog {
  Q_OBJECT
 public:
  WindowLevelDialog(const render::WindowLevel& current, const QString& unit, QWidget* parent);
  render::WindowLevel windowLevel() const;
  QDoubleSpinBox* windowBox() const { return window_; }
  QDoubleSpinBox* levelBox() const { return level_; }

 private:
  QDoubleSpinBox* window_;
  QDoubleSpinBox* level_;
};

}  // namespace ui
