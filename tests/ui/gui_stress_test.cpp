// GUI stress (issue 8): a seeded random sequence of 5,000 interactions with the real
// workstation under Xvfb: clicks, drags and wheel in the panes, keys, 3D-view picks,
// presets and methods, maximising panes, opening folders (good and broken), cancelling a
// load, and closing a second window while it loads. Passing means no crash, no hang, the
// study intact, and resident memory bounded; start and end RSS are printed for
// docs/reliability.md. Replay a failure with --seed=N (printed on failure).
#include <gtest/gtest.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QVTKOpenGLNativeWidget.h>
#include <QWheelEvent>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "picking/transfer_function.h"
#include "tests/reliability/broken_corpus.h"
#include "tests/support/gui_app.h"
#include "ui/main_window.h"
#include "ui/views/dvr_view.h"
#include "ui/views/mpr_view.h"

namespace {

namespace fs = std::filesystem;

uint64_t gSeed = 20261214;
constexpr int kInteractions = 5000;
constexpr int kWarmUp = 1000;  // interactions before the memory baseline (RSS plateaus by then)

double residentMiB() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return double(resident) * double(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

std::string scratch(const std::string& name) {
  const fs::path dir = fs::path(SIGHTLINE_BINARY_DIR) / "gui-stress-scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

void closeDialogs(QWidget& window) {
  for (QMessageBox* box : window.findChildren<QMessageBox*>())
    if (box->isVisible()) box->close();
}

class Driver {
 public:
  Driver(ui::MainWindow& w, uint64_t seed, std::vector<std::string> folders)
      : w_(w), rng_(seed), folders_(std::move(folders)), presets_(picking::presetNames()) {}

  // One random interaction; returns its name (for the failure trace).
  const char* step() {
    // Per mille; loads are rarer than view interactions but still number in the dozens.
    const int kind = pick(0, 999);
    if (kind < 240) return mouseDrag();
    if (kind < 440) return wheel();
    if (kind < 610) return key();
    if (kind < 710) return dvrClick();
    if (kind < 790) return preset();
    if (kind < 850) return method();
    if (kind < 880) return maximise();
    if (kind < 900) return openFolder();
    if (kind < 915) return openAndCancel();
    if (kind < 920) return closeDuringLoad();
    return mprClick();
  }

 private:
  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  ui::MprView& pane() { return *w_.mprView(static_cast<render::PatientPlane>(pick(0, 2))); }
  QPoint pointIn(QWidget* widget) {
    return {pick(0, std::max(1, widget->width() - 1)), pick(0, std::max(1, widget->height() - 1))};
  }

  void mouse(QWidget* t, QEvent::Type type, QPoint p, Qt::MouseButton b, Qt::MouseButtons bs,
             Qt::KeyboardModifiers m = Qt::NoModifier) {
    QMouseEvent e(type, QPointF(p), QPointF(t->mapToGlobal(p)), b, bs, m);
    QApplication::sendEvent(t, &e);
  }

  const char* mouseDrag() {
    QWidget* t = pane().vtkWidget();
    const Qt::MouseButton b = std::array{Qt::LeftButton, Qt::RightButton, Qt::MiddleButton}[size_t(pick(0, 2))];
    const Qt::KeyboardModifiers m = pick(0, 3) == 0 ? Qt::ShiftModifier : Qt::NoModifier;
    QPoint p = pointIn(t);
    mouse(t, QEvent::MouseButtonPress, p, b, b, m);
    for (int i = 0, n = pick(1, 4); i < n; ++i) {
      p += QPoint(pick(-40, 40), pick(-40, 40));
      mouse(t, QEvent::MouseMove, p, Qt::NoButton, b, m);
    }
    mouse(t, QEvent::MouseButtonRelease, p, b, Qt::NoButton, m);
    return "drag";
  }

  const char* mprClick() {
    QWidget* t = pane().vtkWidget();
    const QPoint p = pointIn(t);
    mouse(t, QEvent::MouseButtonPress, p, Qt::LeftButton, Qt::LeftButton);
    mouse(t, QEvent::MouseButtonRelease, p, Qt::LeftButton, Qt::NoButton);
    if (pick(0, 4) == 0) mouse(t, QEvent::MouseButtonDblClick, p, Qt::LeftButton, Qt::LeftButton);
    return "click";
  }

  const char* wheel() {
    QWidget* t = pick(0, 3) == 0 ? static_cast<QWidget*>(w_.dvrView()->vtkWidget()) : pane().vtkWidget();
    const QPoint p = pointIn(t);
    QWheelEvent e(QPointF(p), QPointF(t->mapToGlobal(p)), QPoint(), QPoint(0, pick(0, 1) ? 120 : -120), Qt::NoButton,
                  pick(0, 3) == 0 ? Qt::ControlModifier : Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(t, &e);
    return "wheel";
  }

  const char* key() {
    static const int keys[] = {Qt::Key_Up,   Qt::Key_Down, Qt::Key_PageUp, Qt::Key_PageDown, Qt::Key_Home,
                               Qt::Key_End,  Qt::Key_R,    Qt::Key_Plus,   Qt::Key_Minus,    Qt::Key_1,
                               Qt::Key_2,    Qt::Key_3,    Qt::Key_Space,  Qt::Key_Escape,   Qt::Key_F};
    QWidget* t = pick(0, 4) == 0 ? static_cast<QWidget*>(w_.dvrView()->vtkWidget()) : pane().vtkWidget();
    const int k = keys[pick(0, int(std::size(keys)) - 1)];
    QKeyEvent press(QEvent::KeyPress, k, Qt::NoModifier), release(QEvent::KeyRelease, k, Qt::NoModifier);
    QApplication::sendEvent(t, &press);
    QApplication::sendEvent(t, &release);
    return "key";
  }

  const char* dvrClick() {
    QWidget* t = w_.dvrView()->vtkWidget();
    w_.clickDvr(QPointF(pick(0, std::max(1, t->width() - 1)), pick(0, std::max(1, t->height() - 1))));
    return "3D pick";
  }

  const char* preset() {
    w_.setPreset(presets_[size_t(pick(0, int(presets_.size()) - 1))]);
    return "preset";
  }

  const char* method() {
    w_.setMethod(static_cast<picking::Method>(pick(0, 5)));
    w_.setPickFront(pick(0, 1) == 0);
    return "method";
  }

  const char* maximise() {
    w_.toggleMaximise(pick(0, 1) ? static_cast<QWidget*>(&pane()) : static_cast<QWidget*>(w_.dvrView()));
    return "maximise";
  }

  // Opens a folder (good or broken) and lets the load finish.
  const char* openFolder() {
    QSignalSpy done(&w_, &ui::MainWindow::seriesOpened), failed(&w_, &ui::MainWindow::loadFailed);
    w_.openFolder(QString::fromStdString(folders_[size_t(pick(0, int(folders_.size()) - 1))]));
    QElapsedTimer t;
    t.start();
    while (w_.loading() && t.elapsed() < 30000) QApplication::processEvents(QEventLoop::AllEvents, 20);
    QApplication::processEvents();
    closeDialogs(w_);
    return "open folder";
  }

  // Starts a load and presses the status bar's Cancel before (or while) it runs.
  const char* openAndCancel() {
    w_.openFolder(QString::fromStdString(folders_.front()));
    for (QPushButton* b : w_.findChildren<QPushButton*>())
      if (b->text() == "Cancel" && b->isVisible()) b->click();
    QElapsedTimer t;
    t.start();
    while (w_.loading() && t.elapsed() < 30000) QApplication::processEvents(QEventLoop::AllEvents, 20);
    closeDialogs(w_);
    return "cancel load";
  }

  // A second window closed (destroyed) while its load runs.
  const char* closeDuringLoad() {
    auto other = std::make_unique<ui::MainWindow>();
    other->setChooseSeriesAutomatically(true);
    other->show();
    other->openFolder(QString::fromStdString(folders_.front()));
    for (int i = 0, n = pick(0, 3); i < n; ++i) QApplication::processEvents();
    other->close();
    other.reset();
    return "close during load";
  }

  ui::MainWindow& w_;
  std::mt19937_64 rng_;
  std::vector<std::string> folders_;
  std::vector<std::string> presets_;
};

TEST(GuiStress, FiveThousandSeededInteractions) {
  SIGHTLINE_REQUIRE_DISPLAY();
  const std::string good = scratch("good");
  reliability::writeSmallSeries(good);
  std::vector<std::string> folders{good};
  for (const char* name : {"empty_folder", "truncated_pixels_all_slices", "no_image_position", "missing_slices"}) {
    for (const reliability::BrokenCase& c : reliability::brokenCases())
      if (c.name == name) folders.push_back(c.build(scratch(name)));
  }

  ui::MainWindow w;
  w.setChooseSeriesAutomatically(true);
  w.resize(640, 480);  // small panes: software rendering under Xvfb is the cost
  w.show();
  QSignalSpy opened(&w, &ui::MainWindow::seriesOpened);
  w.openFolder(QString::fromStdString(good));
  ASSERT_TRUE(opened.count() > 0 || opened.wait(60000));

  const double startMiB = residentMiB();
  double peakMiB = startMiB, warmMiB = startMiB;
  Driver driver(w, gSeed, folders);
  QElapsedTimer clock;
  clock.start();
  for (int i = 0; i < kInteractions; ++i) {
    const char* what = driver.step();
    QApplication::processEvents();
    if (i % 250 == 0) {
      peakMiB = std::max(peakMiB, residentMiB());
      if (i == kWarmUp) warmMiB = residentMiB();
      std::fprintf(stderr, "gui_stress: %d interactions, %.1f s, last %s, RSS %.1f MiB\n", i, clock.elapsed() / 1000.0,
                   what, residentMiB());
    }
    ASSERT_NE(w.series(), nullptr) << "no study after interaction " << i << " (" << what << "), seed " << gSeed;
  }
  while (w.loading()) QApplication::processEvents(QEventLoop::AllEvents, 20);
  const double endMiB = residentMiB();
  std::printf("gui_stress: seed %llu, %d interactions in %.1f s; RSS start %.1f MiB, after %d %.1f MiB, peak %.1f MiB, "
              "end %.1f MiB\n",
              static_cast<unsigned long long>(gSeed), kInteractions, clock.elapsed() / 1000.0, startMiB, kWarmUp, warmMiB,
              std::max(peakMiB, endMiB), endMiB);
  // The first interactions warm up VTK pipelines and GL buffers (about 135 MiB); after
  // that a leak of even 16 kB per interaction over the remaining 4,000 would exceed this.
  EXPECT_LT(endMiB - warmMiB, 64.0) << "resident memory grew from " << warmMiB << " MiB after " << kWarmUp
                                    << " interactions to " << endMiB << " MiB";
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--seed=", 0) == 0) gSeed = std::stoull(a.substr(7));
  }
  return RUN_ALL_TESTS();  // the QApplication: tests/support/gui_app.h
}
