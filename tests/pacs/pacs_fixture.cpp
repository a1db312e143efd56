#include "tests/pacs/pacs_fixture.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcfilefo.h>

#include <QCoreApplication>

#include <filesystem>
#include <fstream>

#include "tests/pacs/orthanc_server.h"

namespace fs = std::filesystem;

namespace pacstest {

void ensureQtApplication() {
  static int argc = 1;
  static char name[] = "pacs-test";
  static char* argv[] = {name, nullptr};
  static QCoreApplication* app = QCoreApplication::instance() ? nullptr : new QCoreApplication(argc, argv);
  (void)app;
}

std::string scratchFolder(const std::string& name) {
  const auto dir = fs::path(SIGHTLINE_BINARY_DIR) / "pacs-test-scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

namespace {
fs::path cacheFolder(const std::string& name) { return fs::path(SIGHTLINE_BINARY_DIR) / "pacs-test-cache" / name; }

std::vector<std::string> linesOf(const fs::path& file) {
  std::vector<std::string> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}
}  // namespace

WrittenSeries phantomSeries(const std::string& name, std::array<int, 3> dims, const phantom::SeriesOptions& options) {
  const fs::path dir = cacheFolder(name), record = cacheFolder(name + ".uids");
  WrittenSeries s;
  s.folder = dir.string();
  if (const auto lines = linesOf(record); lines.size() > 2) {  // study, series, files
    s.studyUid = lines[0];
    s.seriesUid = lines[1];
    s.files.assign(lines.begin() + 2, lines.end());
    if (!options.studyUid.empty() && options.studyUid != s.studyUid) {
      throw std::runtime_error("cached series " + name + " belongs to another study");
    }
    return s;
  }
  phantom::Voxels v;
  v.grid.dims = {dims[0], dims[1], dims[2]};
  v.grid.spacingMm = {0.8, 0.8, 2.5};
  v.grid.originLps = {-20, -30, 100};
  v.int16Voxels.resize(size_t(v.grid.voxelCount()));
  for (int k = 0; k < dims[2]; ++k) {
    for (int j = 0; j < dims[1]; ++j) {
      for (int i = 0; i < dims[0]; ++i) {
        const int di = i - dims[0] / 2, dj = j - dims[1] / 2;
        v.int16Voxels[size_t(i + dims[0] * (j + dims[1] * k))] = int16_t((di * di + dj * dj < dims[0] * dims[0] / 9 ? 300 : -100) + 7 * k + (i ^ j) % 13);
      }
    }
  }
  fs::remove_all(dir);
  const phantom::SeriesTruth truth = phantom::writeSeries(v, options, s.folder);
  s.studyUid = truth.studyUid;
  s.seriesUid = truth.seriesUid;
  std::ofstream out(record.string() + ".tmp");
  out << s.studyUid << "\n" << s.seriesUid << "\n";
  for (const auto& f : truth.files) {
    s.files.push_back(f.path);
    out << f.path << "\n";
  }
  out.close();
  fs::rename(record.string() + ".tmp", record);
  return s;
}

std::string seededStorage(const std::string& name, const std::vector<WrittenSeries>& series) {
  const fs::path dir = cacheFolder("orthanc-" + name), record = cacheFolder("orthanc-" + name + ".uids");
  std::string uids;
  for (const auto& s : series) uids += s.seriesUid + "\n";
  const auto lines = linesOf(record);
  std::string recorded;
  for (const auto& l : lines) recorded += l + "\n";
  if (recorded == uids && fs::is_directory(dir / "db")) return (dir / "db").string();
  fs::remove(record);
  {
    OrthancServer server(dir.string());
    for (const auto& s : series) server.upload(s.files);
  }
  std::ofstream(record) << uids;
  return (dir / "db").string();
}

std::string attribute(const std::string& file, const core::DicomTag& tag) {
  DcmFileFormat f;
  if (f.loadFile(file.c_str()).bad()) return {};
  OFString v;
  f.getDataset()->findAndGetOFStringArray(DcmTagKey(tag.group, tag.element), v);
  return v.c_str();
}

std::shared_ptr<io::Volume> loadOnlySeries(const std::string& dir) {
  const auto series = io::scanFolder(dir);
  if (series.size() != 1) throw std::runtime_error(dir + " holds " + std::to_string(series.size()) + " series, not 1");
  return io::loadSeries(series[0]);
}

::testing::AssertionResult voxelIdentical(const io::Volume& a, const io::Volume& b) {
  const core::Grid &g = a.grid, &h = b.grid;
  if (g.dims != h.dims) return ::testing::AssertionFailure() << "dimensions differ";
  for (int c = 0; c < 3; ++c) {
    if (g.spacingMm[c] != h.spacingMm[c] || g.originLps[c] != h.originLps[c])
      return ::testing::AssertionFailure() << "geometry differs on axis " << c;
  }
  for (int r = 0; r < 9; ++r) {
    if (g.direction[r] != h.direction[r]) return ::testing::AssertionFailure() << "directions differ";
  }
  if (a.type != b.type) return ::testing::AssertionFailure() << "voxel types differ";
  const bool same = a.type == core::VoxelType::Int16 ? a.int16Voxels == b.int16Voxels : a.floatVoxels == b.floatVoxels;
  if (!same) return ::testing::AssertionFailure() << "voxel values differ";
  return ::testing::AssertionSuccess();
}

int filesEndingWith(const std::string& dir, const std::string& suffix) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) ++n;
  }
  return n;
}

}  // namespace pacstest
