// What the PACS tests share: a QCoreApplication, scratch folders, phantom series written
// by the phantom generator (GDCM), their attributes as DCMTK reads them from the files
// (the truth a query must return), and volume comparison through io/.
#pragma once
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "io/series.h"
#include "phantom/dicom_writer.h"

namespace pacstest {

void ensureQtApplication();

// A fresh, empty folder under the build tree.
std::string scratchFolder(const std::string& name);

// A phantom series written to `folder`: a blob pattern on a dims grid, CT or MR.
struct WrittenSeries {
  std::string folder;
  phantom::SeriesTruth truth;
  std::vector<std::string> files() const;
};
WrittenSeries writePhantomSeries(const std::string& folder, std::array<int, 3> dims, const phantom::SeriesOptions& options);

// An attribute of a DICOM file, read with DCMTK (not with the writer's own library).
std::string attribute(const std::string& file, unsigned group, unsigned element);

// Loads the one series under `dir` through io/ (as sightline-cli info and the GUI do).
std::shared_ptr<io::Volume> loadOnlySeries(const std::string& dir);

// Same geometry and the same voxel values, bit for bit.
::testing::AssertionResult voxelIdentical(const io::Volume& a, const io::Volume& b);

// Files in `dir` whose names end in `suffix`.
int filesEndingWith(const std::string& dir, const std::string& suffix);

}  // namespace pacstest
