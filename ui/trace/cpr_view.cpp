#include "ui/trace/cpr_view.h"

#include <QComboBox>
#include <QGridLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QSlider>
#include <QVTKOpenGLNativeWidget.h>
#include <QWheelEvent>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderWindow.h>
#include <algorithm>
#include <cmath>

#include "render/reformat_image_scene.h"
#include "ui/loading/open_series.h"

namespace ui {

namespace {
QVTKOpenGLNativeWidget* imageWidget(QWidget* parent, render::ReformatImageScene& scene) {
  auto window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  auto* widget = new QVTKOpenGLNativeWidget(parent);
  widget->setRenderWindow(window);
  scene.attach(window);
  widget->setMinimumSize(160, 160);
  return widget;
}
}  // namespace

CprView::CprView(QWidget* parent)
    : QWidget(parent),
      cprScene_(std::make_unique<render::ReformatImageScene>()),
      crossScene_(std::make_unique<render::ReformatImageScene>()) {
  cprWidget_ = imageWidget(this, *cprScene_);
  crossWidget_ = imageWidget(this, *crossScene_);
  cprWidget_->setObjectName("cprImage");
  crossWidget_->setObjectName("crossSectionImage");
  cprScene_->setMiddleColumnShown(true);
  for (QWidget* w : {static_cast<QWidget*>(cprWidget_), static_cast<QWidget*>(crossWidget_)}) w->installEventFilter(this);

  mode_ = new QComboBox;
  mode_->setObjectName("cprMode");
  mode_->addItem("Straightened");
  mode_->addItem("Stretched");
  connect(mode_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int i) { setMode(i == 1 ? reformat::CprMode::Stretched : reformat::CprMode::Straightened); });
  rotation_ = new QSlider(Qt::Horizontal);
  rotation_->setObjectName("cprRotation");
  rotation_->setRange(0, 359);
  rotation_->setToolTip("Rotation about the curve (degrees)");
  connect(rotation_, &QSlider::valueChanged, this, &CprView::setRotationDeg);
  position_ = new QSlider(Qt::Horizontal);
  position_->setObjectName("crossSectionPosition");
  position_->setToolTip("The cross-section's place along the curve (also: the wheel over either image)");
  connect(position_, &QSlider::valueChanged, this, [this](int v) {
    if (std::abs(v * pixelMm_ - positionMm_) > 1e-9) setPositionMm(v * pixelMm_);
  });
  measure_ = new QLabel("Trace a vessel in the 3D view (T) to read it here");
  measure_->setObjectName("crossSectionText");
  measure_->setWordWrap(true);

  auto* layout = new QGridLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(cprWidget_, 0, 0, 6, 1);
  layout->addWidget(crossWidget_, 0, 1);
  layout->addWidget(measure_, 1, 1);
  layout->addWidget(new QLabel("Position along the curve"), 2, 1);
  layout->addWidget(position_, 3, 1);
  auto* row = new QWidget;
  auto* rowLayout = new QGridLayout(row);
  rowLayout->setContentsMargins(0, 0, 0, 0);
  rowLayout->addWidget(mode_, 0, 0);
  rowLayout->addWidget(new QLabel("Rotation"), 0, 1);
  layout->addWidget(row, 4, 1);
  layout->addWidget(rotation_, 5, 1);
  layout->setColumnStretch(0, 1);
  layout->setColumnStretch(1, 1);
  layout->setRowStretch(0, 1);
}

CprView::~CprView() = default;

void CprView::setSeries(std::shared_ptr<const OpenSeries> series) {
  series_ = std::move(series);
  pixelMm_ = series_ ? series_->minSpacingMm : 1.0;
  setCurve({});
}

void CprView::setCurve(const picking::Polyline& curve) {
  curve_ = series_ && curve.size() >= 2 ? curve : picking::Polyline{};
  lengthMm_ = picking::arcLength(curve_);
  if (!hasCurve()) {
    cpr_ = {};
    cross_ = {};
    cprScene_->clear();
    crossScene_->clear();
    measure_->setText("Trace a vessel in the 3D view (T) to read it here");
    render();
    return;
  }
  positionMm_ = std::clamp(positionMm_, 0.0, lengthMm_);
  updatePositionSlider();
  updateCpr();
  updateCrossSection();
}

void CprView::setWindowLevel(double window, double level) {
  windowLevel_ = {window, level};
  cprScene_->setWindowLevel(windowLevel_);
  crossScene_->setWindowLevel(windowLevel_);
  render();
}

void CprView::setRotationDeg(int degrees) {
  if (rotation_->value() != degrees) {
    const QSignalBlocker b(rotation_);
    rotation_->setValue(degrees);
  }
  options_.rotationDeg = degrees;
  if (!hasCurve()) return;
  updateCpr();
  updateCrossSection();
}

void CprView::setMode(reformat::CprMode mode) {
  {
    const QSignalBlocker b(mode_);
    mode_->setCurrentIndex(mode == reformat::CprMode::Stretched ? 1 : 0);
  }
  options_.mode = mode;
  if (hasCurve()) updateCpr();
}

void CprView::setPositionMm(double arcLengthMm) {
  positionMm_ = std::clamp(arcLengthMm, 0.0, lengthMm_);
  updatePositionSlider();
  if (!hasCurve()) return;
  updateCrossSection();
}

void CprView::stepPosition(int steps) { setPositionMm(positionMm_ + steps * pixelMm_); }

void CprView::updatePositionSlider() {
  const QSignalBlocker b(position_);
  position_->setRange(0, static_cast<int>(std::floor(lengthMm_ / pixelMm_)));
  position_->setValue(static_cast<int>(std::lround(positionMm_ / pixelMm_)));
}

void CprView::updateCpr() {
  options_.widthMm = kCprWidthMm;
  options_.pixelMm = pixelMm_;
  cpr_ = reformat::curvedReformat(series_->data.volume->view(), curve_, options_);
  cprScene_->setImage(cpr_);
  cprScene_->setWindowLevel(windowLevel_);
  cprScene_->setMarkerRowMm(positionMm_);
  cprWidget_->renderWindow()->Render();
}

void CprView::updateCrossSection() {
  reformat::CrossSectionOptions o;
  o.widthMm = kCrossWidthMm;
  o.pixelMm = 0.5 * pixelMm_;
  o.rotationDeg = options_.rotationDeg;
  cross_ = reformat::crossSection(series_->data.volume->view(), curve_, positionMm_, o);
  crossScene_->setImage(cross_.image);
  crossScene_->setWindowLevel(windowLevel_);
  cprScene_->setMarkerRowMm(positionMm_);
  measure_->setText(measureText());
  render();
}

QString CprView::measureText() const {
  if (!hasCurve()) return {};
  QString text = QString("At %1 of %2 mm: ").arg(positionMm_, 0, 'f', 1).arg(lengthMm_, 0, 'f', 1);
  const reformat::LumenMeasure& l = cross_.lumen;
  if (!l.valid) return text + "no lumen measured here";
  return text + QString("diameter min %1 mm, max %2 mm; area %3 mm²")
                    .arg(l.minDiameterMm, 0, 'f', 1)
                    .arg(l.maxDiameterMm, 0, 'f', 1)
                    .arg(l.areaMm2, 0, 'f', 1);
}

void CprView::render() {
  cprWidget_->renderWindow()->Render();
  crossWidget_->renderWindow()->Render();
}

bool CprView::eventFilter(QObject* watched, QEvent* event) {
  // The images stay put (no camera interaction): the wheel scrolls the cross-section along
  // the curve, a left press or drag on the CPR puts it at that row.
  switch (event->type()) {
    case QEvent::Resize:
      QMetaObject::invokeMethod(this, [this] {
        cprScene_->fit();
        crossScene_->fit();
        render();
      }, Qt::QueuedConnection);
      return false;
    case QEvent::Wheel: {
      const int delta = static_cast<QWheelEvent*>(event)->angleDelta().y();
      if (delta != 0) stepPosition(delta > 0 ? -1 : 1);
      return true;
    }
    case QEvent::MouseButtonPress:
    case QEvent::MouseMove: {
      auto* e = static_cast<QMouseEvent*>(event);
      if (watched == cprWidget_ && (e->buttons() & Qt::LeftButton) && hasCurve()) {
        // Widget row -> image row through the scene's camera (row 0 at the top).
        const double dpr = cprWidget_->devicePixelRatioF();
        double world[3];
        cprScene_->displayToImageMm(e->localPos().x() * dpr, (cprWidget_->height() - e->localPos().y()) * dpr, world);
        setPositionMm(world[1]);
      }
      return true;
    }
    case QEvent::MouseButtonRelease:
    case QEvent::MouseButtonDblClick:
      return true;
    default:
      return false;
  }
}

}  // namespace ui
