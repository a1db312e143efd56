// The workstation's open path on broken folders: MainWindow::openFolder must end in its
// "Could Not Open" dialog (objectName loadErrorDialog) with the loader's message, keep the
// study already open, and leave the folder untouched. Runs under Xvfb (label gui).
#include <gtest/gtest.h>

#include <QApplication>
#include <QMessageBox>
#include <QSignalSpy>

#include <filesystem>
#include <regex>

#include "tests/reliability/broken_corpus.h"
#include "tests/reliability/folder_hash.h"
#include "tests/support/gui_app.h"
#include "ui/main_window.h"

namespace reliability {
namespace {

namespace fs = std::filesystem;

std::string scratch(const std::string& name) {
  const fs::path dir = fs::path(SIGHTLINE_BINARY_DIR) / "reliability-scratch" / ("gui-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

const BrokenCase& caseNamed(const std::string& name) {
  for (const BrokenCase& c : brokenCases())
    if (c.name == name) return c;
  throw std::invalid_argument("no broken case " + name);
}

// Waits for a signal that may already have been emitted synchronously.
bool waitFor(QSignalSpy& spy, int timeoutMs) { return spy.count() > 0 || spy.wait(timeoutMs); }

QMessageBox* visibleLoadErrorDialog(QWidget& window) {
  for (QMessageBox* box : window.findChildren<QMessageBox*>("loadErrorDialog"))
    if (box->isVisible()) return box;
  return nullptr;
}

class GuiOpenBroken : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    SIGHTLINE_REQUIRE_DISPLAY();
    window_ = std::make_unique<ui::MainWindow>();
    window_->setChooseSeriesAutomatically(true);
    window_->resize(1000, 700);
    window_->show();
    const std::string good = scratch("good");
    writeSmallSeries(good);
    QSignalSpy opened(window_.get(), &ui::MainWindow::seriesOpened);
    window_->openFolder(QString::fromStdString(good));
    ASSERT_TRUE(waitFor(opened, 60000)) << "the undamaged series did not open";
    ASSERT_NE(window_->series(), nullptr);
  }
  void TearDown() override { window_.reset(); }

  std::unique_ptr<ui::MainWindow> window_;
};

TEST_P(GuiOpenBroken, ShowsTheErrorDialogAndKeepsTheOpenStudy) {
  const BrokenCase& c = caseNamed(GetParam());
  ASSERT_EQ(c.expect, Expect::Error);
  const std::string dir = scratch(c.name);
  const std::string path = c.build(dir);
  const FolderFingerprint before = fingerprint(dir);
  const ui::OpenSeries* openSeries = window_->series();

  QSignalSpy failed(window_.get(), &ui::MainWindow::loadFailed);
  QSignalSpy opened(window_.get(), &ui::MainWindow::seriesOpened);
  window_->openFolder(QString::fromStdString(path));
  ASSERT_TRUE(waitFor(failed, 60000)) << "no loadFailed for " << c.name;
  QApplication::processEvents();

  const std::string message = failed.front().front().toString().toStdString();
  // The window checks a missing path itself, in its own words; the rest is the loader's message.
  const std::string expected = c.name == "missing_path" ? "does not exist" : c.message;
  EXPECT_TRUE(std::regex_search(message, std::regex(expected, std::regex::icase))) << message;
  QMessageBox* box = visibleLoadErrorDialog(*window_);
  ASSERT_NE(box, nullptr) << "no visible error dialog";
  EXPECT_EQ(box->text().toStdString(), message);
  box->close();
  QApplication::processEvents();

  EXPECT_EQ(opened.count(), 0);
  EXPECT_EQ(window_->series(), openSeries) << "the open study was replaced";
  EXPECT_FALSE(window_->loading());
  EXPECT_EQ(differences(before, fingerprint(dir)), "");
}

INSTANTIATE_TEST_SUITE_P(Corpus, GuiOpenBroken,
                         ::testing::Values("missing_path", "empty_folder", "text_files_only",
                                           "truncated_pixels_all_slices", "no_pixel_data", "absurd_rows_columns",
                                           "symlink_loop_only", "corrupt_jpeg_stream_codec_abort"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
}  // namespace reliability
