// Which picking method and position a click in the 3D view uses. The choice is held here;
// the toolbar's box, the Pick menu's radio items and Pick Front Surface (F) only show and
// change it, so nothing reads the method back from a widget.
#pragma once
#include <QList>
#include <QObject>

#include "picking/pick.h"

class QAction;
class QActionGroup;
class QComboBox;
class QWidget;

namespace ui {

// Every method, in the order of the box and the menu.
const QList<picking::Method>& pickMethods();
const char* pickMethodLabel(picking::Method method);

class PickMethodChoice : public QObject {
  Q_OBJECT
 public:
  // parent: the window whose shortcuts (F) the actions use.
  explicit PickMethodChoice(QWidget* parent);

  picking::Method method() const { return method_; }
  picking::Position position() const { return front_ ? picking::Position::Front : picking::Position::Centre; }
  void setMethod(picking::Method method);
  void setFront(bool front);

  QComboBox* methodBox() const { return box_; }  // for the toolbar (which takes ownership)
  QList<QAction*> methodActions() const;        // for the Pick menu
  QAction* frontAction() const { return frontAction_; }

 signals:
  void methodChanged(picking::Method method);

 private:
  picking::Method method_ = picking::Method::Wysiwyp;
  bool front_ = false;
  QComboBox* box_;
  QActionGroup* actions_;
  QAction* frontAction_;
};

}  // namespace ui
