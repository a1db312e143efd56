// The Help window's text: mouse and keyboard conventions, click-to-slice, coordinates.
#pragma once
#include <QString>

namespace ui {
QString helpHtml();
}  // namespace ui
