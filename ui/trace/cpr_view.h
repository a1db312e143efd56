// The curved-MPR dock (docs/trace.md): the straightened (or stretched) CPR along the curve,
// its length down the image and the curve in the middle column, rotatable about the curve;
// beside it the cross-section perpendicular to the curve at a position that scrolls along it
// (a marker on the CPR shows where), with the lumen's minimum and maximum diameter and area.
// The images come from reformat/ (the code sightline-cli cpr runs) and are shown with VTK
// (render::ReformatImageScene); window/level follows the MPR panes.
#pragma once
#include <QWidget>
#include <memory>

#include "picking/polyline.h"
#include "reformat/cross_section.h"
#include "reformat/curved_reformat.h"
#include "render/window_level.h"

class QComboBox;
class QLabel;
class QSlider;
class QVTKOpenGLNativeWidget;

namespace render {
class ReformatImageScene;
}

namespace ui {

struct OpenSeries;

class CprView : public QWidget {
  Q_OBJECT
 public:
  static constexpr double kCprWidthMm = 50;
  static constexpr double kCrossWidthMm = 30;

  explicit CprView(QWidget* parent = nullptr);
  ~CprView() override;

  void setSeries(std::shared_ptr<const OpenSeries> series);  // clears the images
  void setCurve(const picking::Polyline& curve);  // recomputes both images; empty clears
  void setWindowLevel(double window, double level);

  void setRotationDeg(int degrees);  // 0..359, about the curve
  void setMode(reformat::CprMode mode);
  void setPositionMm(double arcLengthMm);  // the cross-section's place along the curve
  void stepPosition(int steps);            // one step = one CPR pixel

  bool hasCurve() const { return curve_.size() >= 2; }
  double curveLengthMm() const { return lengthMm_; }
  double positionMm() const { return positionMm_; }
  double pixelMm() const { return pixelMm_; }
  const reformat::Image& cprImage() const { return cpr_; }
  const reformat::CrossSection& crossSection() const { return cross_; }
  QString measureText() const;
  void render();
  QVTKOpenGLNativeWidget* cprWidget() const { return cprWidget_; }
  QVTKOpenGLNativeWidget* crossWidget() const { return crossWidget_; }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void updateCpr();
  void updateCrossSection();
  void updatePositionSlider();

  std::shared_ptr<const OpenSeries> series_;
  picking::Polyline curve_;
  double lengthMm_ = 0, positionMm_ = 0, pixelMm_ = 1;
  reformat::CprOptions options_;
  reformat::Image cpr_;
  reformat::CrossSection cross_;
  render::WindowLevel windowLevel_{400, 40};

  QVTKOpenGLNativeWidget* cprWidget_;
  QVTKOpenGLNativeWidget* crossWidget_;
  std::unique_ptr<render::ReformatImageScene> cprScene_, crossScene_;
  QSlider* rotation_;
  QSlider* position_;
  QComboBox* mode_;
  QLabel* measure_;
};

}  // namespace ui
