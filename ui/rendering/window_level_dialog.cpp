#include "ui/rendering/window_level_dialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>

namespace ui {

WindowLevelDialog::WindowLevelDialog(const render::WindowLevel& current, const QString& unit, QWidget* parent)
    : QDialog(parent), window_(new QDoubleSpinBox), level_(new QDoubleSpinBox) {
  setObjectName("windowLevelDialog");
  setWindowTitle("Set Window/Level");
  window_->setObjectName("windowBox");
  level_->setObjectName("levelBox");
  window_->setRange(1, 1e6);  // a window narrower than one value unit shows nothing more
  level_->setRange(-1e6, 1e6);
  for (QDoubleSpinBox* box : {window_, level_}) {
    box->setDecimals(1);
    box->setSuffix(unit.isEmpty() ? QString() : " " + unit);
  }
  window_->setValue(current.window);
  level_->setValue(current.level);
  auto* form = new QFormLayout(this);
  form->addRow("Window", window_);
  form->addRow("Level", level_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
}

render::WindowLevel WindowLevelDialog::windowLevel() const { return {window_->value(), level_->value()}; }

}  // namespace ui
