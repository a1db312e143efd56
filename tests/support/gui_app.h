// The one QApplication of a GUI test binary: made before the first test, and only when there
// is an X display, with the VTK widget's OpenGL format and settings (recent folders) in a
// scratch folder so tests never touch the user's. Without a display every GUI test skips, so
// ctest reports it as skipped, not passed.
#pragma once
#include <gtest/gtest.h>

namespace testsupport {

bool haveDisplay();  // the QApplication exists

}  // namespace testsupport

#define SIGHTLINE_REQUIRE_DISPLAY() \
  if (!::testsupport::haveDisplay()) GTEST_SKIP() << "needs an X display: run under Xvfb (scripts/test does)"
