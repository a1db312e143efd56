// A corpus of broken inputs, generated here: each must give one clear io::Error (or a
// warning), never a crash or a hang, and must leave the input folder untouched.
#include <gtest/gtest.h>

#include <gdcmDataElement.h>
#include <gdcmFileMetaInformation.h>
#include <gdcmUIDGenerator.h>
#include <gdcmWriter.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/dicom_tags.h"
#include "io/series.h"
#include "tests/io/data_paths.h"
#include "phantom/dicom_writer.h"

namespace {

namespace fs = std::filesystem;

std::map<std::string, std::string> snapshot(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file() || e.is_symlink()) continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    files[e.path().string()] = s.str();
  }
  return files;
}

// The message of the io::Error that scanning and loading everything in `path` throws.
std::string errorOf(const std::string& path) {
  try {
    for (const auto& s : io::scanFolder(path)) io::loadSeries(s);
  } catch (const io::Error& e) {
    return e.what();
  }
  return "(no error)";
}

std::string writeSmallSeries(const std::string& name, phantom::TransferSyntax syntax = phantom::TransferSyntax::ExplicitLittleEndian) {
  const std::string dir = iotest::scratchFolder("broken-" + name);
  core::Grid g;
  g.dims = {16, 12, 6};
  phantom::Voxels v;
  v.grid = g;
  v.int16Voxels.assign(size_t(g.voxelCount()), 100);
  phantom::SeriesOptions o;
  o.transferSyntax = syntax;
  phantom::writeSeries(v, o, dir);
  return dir;
}

std::string firstFile(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files.at(0);
}

// Overwrites the first occurrence of `from` in the file with `to` (same length).
void patchBytes(const std::string& path, const std::string& from, const std::string& to) {
  ASSERT_EQ(from.size(), to.size());
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  const std::string bytes = s.str();
  const size_t at = bytes.find(from);
  ASSERT_NE(at, std::string::npos) << "pattern not found in " << path;
  f.seekp(std::streamoff(at));
  f.write(to.data(), std::streamsize(to.size()));
}

TEST(BrokenInput, MissingPath) {
  EXPECT_EQ(errorOf("/nonexistent/sightline/folder"), "no such file or folder: '/nonexistent/sightline/folder'");
}

TEST(BrokenInput, EmptyFolder) {
  const std::string dir = iotest::scratchFolder("broken-empty");
  EXPECT_EQ(errorOf(dir), "no files in '" + dir + "'");
}

TEST(BrokenInput, NonDicomAndZeroByteFiles) {
  const std::string dir = iotest::scratchFolder("broken-non-dicom");
  std::ofstream(dir + "/notes.txt") << "not an image\n";
  std::ofstream(dir + "/empty.dcm");
  std::ofstream(dir + "/random.bin") << std::string(4096, '\x7f');
  const auto before = snapshot(dir);
  EXPECT_EQ(errorOf(dir), "no DICOM files in '" + dir + "'");
  EXPECT_EQ(snapshot(dir), before);
}

TEST(BrokenInput, OnlyAStructuredReport) {
  const std::string dir = iotest::scratchFolder("broken-sr");
  gdcm::Writer w;
  gdcm::DataSet& ds = w.GetFile().GetDataSet();
  auto put = [&](const core::DicomTag& t, const std::string& value, gdcm::VR vr) {
    gdcm::DataElement de(gdcm::Tag(t.group, t.element));
    de.SetVR(vr);
    std::string v = value;
    if (v.size() % 2) v += vr == gdcm::VR::UI ? '\0' : ' ';
    de.SetByteValue(v.data(), uint32_t(v.size()));
    ds.Insert(de);
  };
  gdcm::UIDGenerator uid;
  const char* srClass = "1.2.840.10008.5.1.4.1.1.88.11";  // Basic Text SR
  put(core::tag::SOPClassUID, srClass, gdcm::VR::UI);
  put(core::tag::SOPInstanceUID, uid.Generate(), gdcm::VR::UI);
  put(core::tag::Modality, "SR", gdcm::VR::CS);
  put(core::tag::StudyInstanceUID, uid.Generate(), gdcm::VR::UI);
  put(core::tag::SeriesInstanceUID, uid.Generate(), gdcm::VR::UI);
  w.GetFile().GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
  w.SetFileName((dir + "/report.dcm").c_str());
  ASSERT_TRUE(w.Write());
  const std::string message = errorOf(dir);
  EXPECT_NE(message.find("no image series in '" + dir + "'"), std::string::npos) << message;
}

TEST(BrokenInput, TruncatedPixelDataNamesTheFile) {
  const std::string dir = writeSmallSeries("truncated");
  const std::string victim = firstFile(dir);
  fs::resize_file(victim, fs::file_size(victim) - 100);
  const auto before = snapshot(dir);
  const std::string message = errorOf(dir);
  EXPECT_NE(message.find("truncated pixel data in '" + victim + "'"), std::string::npos) << message;
  EXPECT_EQ(snapshot(dir), before);
}

TEST(BrokenInput, TruncatedCompressedFileNamesTheFile) {
  const std::string dir = writeSmallSeries("truncated-rle", phantom::TransferSyntax::RleLossless);
  const std::string victim = firstFile(dir);
  fs::resize_file(victim, fs::file_size(victim) - 60);
  const std::string message = errorOf(dir);
  EXPECT_NE(message.find(victim), std::string::npos) << message;
}

TEST(BrokenInput, AbsurdDimensionsAreRefusedBeforeAllocating) {
  const std::string dir = writeSmallSeries("absurd");
  // Rows = Columns = 65535 in every file: 65535 x 65535 x 6 int16 is 48 GiB.
  for (const auto& e : fs::directory_iterator(dir)) {
    patchBytes(e.path().string(), std::string("\x28\x00\x10\x00US\x02\x00", 8) + std::string("\x0c\x00", 2),
               std::string("\x28\x00\x10\x00US\x02\x00", 8) + std::string("\xff\xff", 2));
    patchBytes(e.path().string(), std::string("\x28\x00\x11\x00US\x02\x00", 8) + std::string("\x10\x00", 2),
               std::string("\x28\x00\x11\x00US\x02\x00", 8) + std::string("\xff\xff", 2));
  }
  const std::string message = errorOf(dir);
  EXPECT_NE(message.find("65535x65535x6 voxels"), std::string::npos) << message;
  EXPECT_NE(message.find("does not fit in memory"), std::string::npos) << message;
}

TEST(BrokenInput, InconsistentPixelLengthNamesTheFile) {
  const std::string dir = writeSmallSeries("inconsistent");
  const std::string victim = firstFile(dir);
  // Rows 12 -> 13 in one file: its PixelData is now too short for the header.
  patchBytes(victim, std::string("\x28\x00\x10\x00US\x02\x00\x0c\x00", 10), std::string("\x28\x00\x10\x00US\x02\x00\x0d\x00", 10));
  const auto series = io::scanFolder(dir);
  ASSERT_EQ(series.size(), 2u);  // a different image size splits the UID
  bool named = false;
  for (const auto& s : series) {
    try {
      io::loadSeries(s);
    } catch (const io::Error& e) {
      named |= std::string(e.what()).find("inconsistent pixel data in '" + victim + "'") != std::string::npos;
    }
  }
  EXPECT_TRUE(named);
}

TEST(BrokenInput, UnsupportedTransferSyntaxIsNamed) {
  const std::string dir = writeSmallSeries("unsupported", phantom::TransferSyntax::JpegLossless);
  // JPEG lossless (.70) relabelled as JPIP referenced (.94), which no codec decodes.
  for (const auto& e : fs::directory_iterator(dir))
    patchBytes(e.path().string(), "1.2.840.10008.1.2.4.70", "1.2.840.10008.1.2.4.94");
  const std::string message = errorOf(dir);
  EXPECT_NE(message.find("1.2.840.10008.1.2.4.94"), std::string::npos) << message;
  EXPECT_NE(message.find("transfer syntax"), std::string::npos) << message;
}

TEST(BrokenInput, SymlinkLoopIsListedOnce) {
  const std::string dir = writeSmallSeries("symlink-loop");
  fs::create_directory_symlink(dir, dir + "/loop");
  fs::create_directory_symlink(dir + "/loop", dir + "/loop2");
  const auto series = io::scanFolder(dir);
  ASSERT_EQ(series.size(), 1u);
  EXPECT_EQ(series[0].images, 6);
  EXPECT_EQ(series[0].grid.dims[2], 6);
}

TEST(BrokenInput, UnreadableFileIsSkippedWithAWarning) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: file permissions are not enforced";
  const std::string dir = writeSmallSeries("unreadable");
  const std::string extra = dir + "/stray.dcm";
  std::ofstream(extra) << "x";
  fs::permissions(extra, fs::perms::none);
  const auto series = io::scanFolder(dir);
  fs::permissions(extra, fs::perms::owner_all);
  ASSERT_EQ(series.size(), 1u);
  bool warned = false;
  for (const auto& w : series[0].warnings) warned |= w == "skipped unreadable file '" + extra + "'";
  EXPECT_TRUE(warned);
  EXPECT_EQ(io::loadSeries(series[0])->voxelCount(), 16 * 12 * 6);
}

}  // namespace
