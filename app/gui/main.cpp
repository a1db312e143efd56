// sightline: the workstation. Without a folder it opens the built-in demo study.
#include <QApplication>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>

#include "ui/main_window.h"

int main(int argc, char** argv) {
  // Must precede QApplication so every QVTKOpenGLNativeWidget gets a matching GL context.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  ui::MainWindow window;
  window.show();
  return app.exec();
}
