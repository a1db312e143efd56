// What the PACS tests share: a QCoreApplication, scratch folders, phantom series written
// by the phantom generator (GDCM), their attributes as DCMTK reads them from the files
// (the truth a query must return), and volume comparison through io/.
#pragma once
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "core/dicom_tags.h"
#include "io/series.h"
#include "phantom/dicom_writer.h"

namespace pacstest {

void ensureQtApplication();

// A fresh, empty folder under the build tree.
std::string scratchFolder(const std::string& name);

// A phantom series (a disc pattern on a dims grid, CT or MR) written by the phantom
// generator. ctest runs every test in its own process, so a series is written once per
// build tree under the name (with its UIDs beside it) and reused by later processes.
struct WrittenSeries {
  std::string folder, studyUid, seriesUid;
  std::vector<std::string> files;
};
WrittenSeries phantomSeries(const std::string& name, std::array<int, 3> dims, const phantom::SeriesOptions& options);

// The storage folder of a stopped Orthanc that holds `series` (uploaded through its REST
// API), made once per build tree like phantomSeries and copied into each test's server.
std::string seededStorage(const std::string& name, const std::vector<WrittenSeries>& series);

// An attribute of a DICOM file, read with DCMTK (not with the writer's own library).
std::string attribute(const std::string& file, const core::DicomTag& tag);

// Loads the one series under `dir` through io/ (as sightline-cli info and the GUI do).
std::shared_ptr<io::Volume> loadOnlySeries(const std::string& dir);

// Same geometry and the same voxel values, bit for bit.
::testing::AssertionResult voxelIdentical(const io::Volume& a, const io::Volume& b);

// Files in `dir` whose names end in `suffix`.
int filesEndingWith(const std::string& dir, const std::string& suffix);

}  // namespace pacstest
