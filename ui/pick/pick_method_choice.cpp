#include "ui/pick/pick_method_choice.h"

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QSignalBlocker>
#include <QWidget>

namespace ui {

const QList<picking::Method>& pickMethods() {
  static const QList<picking::Method> methods{
      picking::Method::Wysiwyp,  picking::Method::FirstHit, picking::Method::Threshold,
      picking::Method::Isovalue, picking::Method::MaxValue, picking::Method::MaxContribution};
  return methods;
}

const char* pickMethodLabel(picking::Method m) {
  switch (m) {
    case picking::Method::Wysiwyp: return "Visible structure (WYSIWYP: the largest opacity jump)";
    case picking::Method::FirstHit: return "First visible sample (first hit)";
    case picking::Method::Threshold: return "Half opacity reached (accumulated opacity threshold)";
    case picking::Method::Isovalue: return "Value above a threshold (per-sample isovalue, as VTK picks)";
    case picking::Method::MaxValue: return "Brightest value along the ray (maximum value)";
    case picking::Method::MaxContribution: return "Largest contribution (maximum contribution)";
  }
  return "";
}

namespace {

// The toolbar box's text: what a click does, in a clinician's words, short so the toolbar fits
// a 1100 px window; the full label (with the method's technical name) is the item's tooltip
// and the Pick menu's text.
const char* pickMethodShortLabel(picking::Method m) {
  switch (m) {
    case picking::Method::Wysiwyp: return "visible structure";
    case picking::Method::FirstHit: return "first hit";
    case picking::Method::Threshold: return "half opacity";
    case picking::Method::Isovalue: return "value threshold";
    case picking::Method::MaxValue: return "brightest value";
    case picking::Method::MaxContribution: return "max contribution";
  }
  return "";
}

}  // namespace

PickMethodChoice::PickMethodChoice(QWidget* parent)
    : QObject(parent), box_(new QComboBox), actions_(new QActionGroup(this)), frontAction_(new QAction("Pick &Front Surface", parent)) {
  box_->setToolTip("Which picking method a click in the 3D view uses");
  for (picking::Method m : pickMethods()) {
    box_->addItem(pickMethodShortLabel(m));
    box_->setItemData(box_->count() - 1, pickMethodLabel(m), Qt::ToolTipRole);
    QAction* a = actions_->addAction(pickMethodLabel(m));
    a->setCheckable(true);
    a->setChecked(m == method_);
    connect(a, &QAction::triggered, this, [this, m] { setMethod(m); });
  }
  connect(box_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
    if (i >= 0 && i < pickMethods().size()) setMethod(pickMethods()[i]);
  });
  frontAction_->setCheckable(true);
  frontAction_->setShortcut(Qt::Key_F);
  frontAction_->setToolTip("Place picks on the front of the visible structure instead of its centre (F)");
  connect(frontAction_, &QAction::toggled, this, [this](bool on) { front_ = on; });
}

QList<QAction*> PickMethodChoice::methodActions() const { return actions_->actions(); }

void PickMethodChoice::setMethod(picking::Method method) {
  method_ = method;
  const int index = pickMethods().indexOf(method);
  {
    const QSignalBlocker b(box_);
    box_->setCurrentIndex(index);
  }
  actions_->actions()[index]->setChecked(true);
  emit methodChanged(method);
}

void PickMethodChoice::setFront(bool front) { frontAction_->setChecked(front); }

}  // namespace ui
