#include "ui/pick/pick_report.h"

namespace ui {

namespace {
constexpr picking::Method kAllMethods[] = {
    picking::Method::Wysiwyp,  picking::Method::FirstHit, picking::Method::Threshold,
    picking::Method::Isovalue, picking::Method::MaxValue, picking::Method::MaxContribution};
}  // namespace

PickReport pickAllMethods(const picking::Scene& scene, const picking::Ray& ray, picking::Method method,
                          picking::Position position) {
  PickReport report;
  report.ray = ray;
  report.method = method;
  report.position = position;
  const picking::Picker picker(scene);  // prepares the opacity table once for all six methods
  for (picking::Method m : kAllMethods) {
    picking::PickOptions options;
    options.method = m;
    options.position = position;
    options.wantProfile = m == picking::Method::Wysiwyp;
    picking::PickResult r = picker.pick(ray, options);
    report.markers.push_back({methodName(m), r.hit, r.s});
    if (m == picking::Method::Wysiwyp) report.wysiwyp = r;
    if (m == method) report.result = r;
  }
  return report;
}

namespace {
// What the pick placed, in a clinician's words.
QString placedWhat(const PickReport& report) {
  if (report.method != picking::Method::Wysiwyp) return QString("Picked (%1)").arg(picking::methodName(report.method));
  return report.position == picking::Position::Front ? "Front of the visible structure" : "Centre of the visible structure";
}
}  // namespace

QString pickSummary(const PickReport& report) {
  const picking::PickResult& r = report.result;
  if (!r.hit) return QString("Nothing picked: %1").arg(picking::missReasonText(r.reason));
  const core::Vec3& p = r.positionLps;
  QString text = QString("%1 at (%2, %3, %4) mm LPS, %5 mm deep")
                     .arg(placedWhat(report))
                     .arg(p.x, 0, 'f', 1)
                     .arg(p.y, 0, 'f', 1)
                     .arg(p.z, 0, 'f', 1)
                     .arg(r.s - r.sEnter, 0, 'f', 1);
  if (report.method == picking::Method::Wysiwyp) text += QString(", confidence %1").arg(r.confidence, 0, 'f', 2);
  return text;
}

QString pickDetails(const PickReport& report) {
  const picking::PickResult& r = report.result;
  const QString method = picking::methodName(report.method);
  if (!r.hit) return QString("%1: %2").arg(method, picking::missReasonText(r.reason));
  const core::Vec3& p = r.positionLps;
  QString text = QString("%1%2 at (%3, %4, %5) mm LPS, depth %6 mm")
                     .arg(method,
                          report.method == picking::Method::Wysiwyp
                              ? (report.position == picking::Position::Front ? " front" : " centre")
                              : "")
                     .arg(p.x, 0, 'f', 1)
                     .arg(p.y, 0, 'f', 1)
                     .arg(p.z, 0, 'f', 1)
                     .arg(r.s - r.sEnter, 0, 'f', 1);
  if (report.method == picking::Method::Wysiwyp)
    text += QString("; opacity jump %1 (runner-up %2), confidence %3")
                .arg(r.jump, 0, 'f', 2)
                .arg(r.runnerUpJump, 0, 'f', 2)
                .arg(r.confidence, 0, 'f', 2);
  return text;
}

}  // namespace ui
