// Retrieves that do not finish, over DICOMweb and DIMSE, through pacs::Client in-process
// (the progress callback acts at a known image): a cancel, a server killed (SIGKILL) and a
// server that stops answering (SIGSTOP) mid-transfer. Each must leave only complete images
// under final names, no temporary file, fewer images than listed (never presented as a
// complete series), an error for the failures, and a folder that a second retrieve
// completes to a voxel-identical copy of the source.
#include <gtest/gtest.h>

#include <signal.h>

#include <memory>

#include "pacs/client.h"
#include "tests/pacs/orthanc_server.h"
#include "tests/pacs/pacs_fixture.h"

using pacstest::OrthancServer;

namespace {

// 160 images of 256 x 256 (128 KiB each, 20 MiB): more than localhost's socket buffers
// and the DICOMweb client's 4 MiB read buffer hold, so stopping or killing the server at
// image 3 interrupts the transfer.
const std::array<int, 3> kDims{256, 256, 160};
const int kStopAt = 3;
const int kStallTimeoutS = 5;

pacstest::WrittenSeries* source = nullptr;
std::string* seed = nullptr;                // a stopped Orthanc's storage holding `source`
std::unique_ptr<OrthancServer>* healthy;    // a server that keeps answering

class InterruptedRetrieve : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() {
    if (!OrthancServer::missingReason().empty() || source) return;
    pacstest::ensureQtApplication();
    source = new pacstest::WrittenSeries(pacstest::phantomSeries("interrupted-256x256x160", kDims, {}));
    seed = new std::string(pacstest::seededStorage("interrupted", {*source}));
    healthy = new std::unique_ptr<OrthancServer>(
        std::make_unique<OrthancServer>(pacstest::scratchFolder("orthanc-healthy"), *seed));
  }
  static void TearDownTestSuite() {
    delete healthy;
    delete seed;
    delete source;
    source = nullptr;
  }
  void SetUp() override {
    if (const std::string why = OrthancServer::missingReason(); !why.empty()) GTEST_SKIP() << why;
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string name = std::string(test->name()).substr(0, std::string(test->name()).find('/'));
    // The cancel test leaves its server running: it shares the healthy one.
    if (name.find("Cancel") == std::string::npos) {
      own_ = std::make_unique<OrthancServer>(pacstest::scratchFolder("orthanc-" + name + "-" + GetParam()), *seed);
    }
    server_ = own_ ? own_.get() : healthy->get();
    pacs::Server s;
    s.name = GetParam();
    if (GetParam() == "web") {
      s.dicomweb = server_->dicomWebUrl();
      s.user = OrthancServer::kUser;
    } else {
      s.dimse = pacs::DimseEndpoint{"127.0.0.1", server_->dicomPort(), OrthancServer::kAet, OrthancServer::kCallingAet};
    }
    server = s;
  }

  std::unique_ptr<pacs::Client> client(double timeoutS = 30) const {
    return pacs::makeClient(server, OrthancServer::kPassword, pacs::ClientOptions{timeoutS});
  }
  const std::string& study() const { return source->studyUid; }
  const std::string& series() const { return source->seriesUid; }
  int total() const { return int(source->files.size()); }

  // Only complete images under final names, fewer than the series has; then a second
  // retrieve from a healthy server completes it.
  void expectConsistentAndCompletable(pacs::RetrieveFolder& folder, int received) {
    EXPECT_EQ(pacstest::filesEndingWith(folder.dir(), ".partial"), 0);
    EXPECT_EQ(pacstest::filesEndingWith(folder.dir(), ".dcm"), folder.count());
    EXPECT_GE(folder.count(), kStopAt);
    EXPECT_EQ(folder.count(), received);
    EXPECT_LT(folder.count(), total()) << "the interruption came too late to test anything";
    const auto scanned = io::scanFolder(folder.dir());
    ASSERT_EQ(scanned.size(), 1u);
    EXPECT_EQ(scanned[0].images, folder.count());

    pacs::Server s = server;
    if (s.dimse) s.dimse->port = (*healthy)->dicomPort();
    else s.dicomweb = (*healthy)->dicomWebUrl();
    pacs::RetrieveFolder again(folder.dir());
    const auto outcome = pacs::makeClient(s, OrthancServer::kPassword)->retrieve(study(), series(), again, {});
    EXPECT_EQ(outcome.received, total());
    EXPECT_EQ(outcome.written, total() - folder.count());
    EXPECT_TRUE(pacstest::voxelIdentical(*pacstest::loadOnlySeries(folder.dir()), *pacstest::loadOnlySeries(source->folder)));
  }

  std::unique_ptr<OrthancServer> own_;
  OrthancServer* server_ = nullptr;
  pacs::Server server;
};

TEST_P(InterruptedRetrieve, CancelLeavesAConsistentFolder) {
  pacs::RetrieveFolder folder(pacstest::scratchFolder("cancel-" + GetParam()));
  const auto outcome = client()->retrieve(study(), series(), folder, [](int received) { return received < kStopAt; });
  EXPECT_TRUE(outcome.cancelled);
  expectConsistentAndCompletable(folder, outcome.received);
}

TEST_P(InterruptedRetrieve, ServerKilledMidTransferIsAnError) {
  pacs::RetrieveFolder folder(pacstest::scratchFolder("killed-" + GetParam()));
  int received = 0;
  EXPECT_THROW(client()->retrieve(study(), series(), folder,
                                  [&](int n) {
                                    received = n;
                                    if (n == kStopAt) ::kill(server_->pid(), SIGKILL);
                                    return true;
                                  }),
               std::runtime_error);
  server_->stop();
  expectConsistentAndCompletable(folder, received);
}

TEST_P(InterruptedRetrieve, ServerThatStopsAnsweringTimesOut) {
  pacs::RetrieveFolder folder(pacstest::scratchFolder("stopped-" + GetParam()));
  int received = 0;
  try {
    // The timeout covers the whole association, so it must also outlast setting it up and the
    // first images on a loaded CI machine (2 s did not, once): the stall is what it catches.
    client(kStallTimeoutS)->retrieve(study(), series(), folder, [&](int n) {
      received = n;
      if (n == kStopAt) ::kill(server_->pid(), SIGSTOP);
      return true;
    });
    ADD_FAILURE() << "a retrieve from a stopped server succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("did not answer within " + std::to_string(kStallTimeoutS) + " s"), std::string::npos)
        << e.what();
  }
  server_->stop();
  expectConsistentAndCompletable(folder, received);
}

INSTANTIATE_TEST_SUITE_P(Protocols, InterruptedRetrieve, ::testing::Values("web", "dimse"),
                         [](const auto& info) { return info.param; });

}  // namespace
