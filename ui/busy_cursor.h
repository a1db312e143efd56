// The cursor says the window is waiting (issue 24). A scope in which the GUI thread works
// (Qt::WaitCursor: a render that rebuilds VTK's tables, a segment grow, reading a surface or
// a session), or one in which the window waits for a worker (Qt::BusyCursor: the window still
// answers, e.g. Cancel). Restored when the scope ends, by return or by exception.
#pragma once
#include <QApplication>
#include <QCursor>

namespace ui {

class BusyCursor {
 public:
  explicit BusyCursor(Qt::CursorShape shape = Qt::WaitCursor) { QApplication::setOverrideCursor(QCursor(shape)); }
  ~BusyCursor() { QApplication::restoreOverrideCursor(); }
  BusyCursor(const BusyCursor&) = delete;
  BusyCursor& operator=(const BusyCursor&) = delete;
};

}  // namespace ui
