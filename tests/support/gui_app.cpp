#include "tests/support/gui_app.h"

#include <QApplication>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QVTKOpenGLNativeWidget.h>
#include <cstdlib>
#include <memory>

namespace testsupport {
namespace {

class GuiEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display) return;
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    app_ = std::make_unique<QApplication>(argc_, argv_);
    QApplication::setOrganizationName("SightlineTests");
    QApplication::setApplicationName("sightline_gui_test");
    settingsDir_ = std::make_unique<QTemporaryDir>();
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir_->path());
    // Autosaves (ui/document/autosave.h) go under XDG_STATE_HOME: a test's, never the user's.
    qputenv("XDG_STATE_HOME", (settingsDir_->path() + "/state").toLocal8Bit());
  }
  void TearDown() override {
    settingsDir_.reset();
    app_.reset();
  }

 private:
  int argc_ = 1;
  char name_[32] = "sightline_gui_test";
  char* argv_[2] = {name_, nullptr};
  std::unique_ptr<QApplication> app_;
  std::unique_ptr<QTemporaryDir> settingsDir_;
};

// Registered when a test binary links this file, which it does by calling haveDisplay().
::testing::Environment* const kGuiEnvironment = ::testing::AddGlobalTestEnvironment(new GuiEnvironment);

}  // namespace

bool haveDisplay() { return QApplication::instance() != nullptr; }

}  // namespace testsupport
