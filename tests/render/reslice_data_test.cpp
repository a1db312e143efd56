// A real MR (Philips 3D pCASL, 96x96x40 at 2.5x2.5x4 mm) resliced by `sightline-cli reslice`
// on an oblique plane and an oblique slab, against the tests' own trilinear sampling of
// dcm2niix's NIfTI of the same files: nothing of io/ or VTK is in the truth.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "tests/io/data_paths.h"
#include "tests/io/nifti_reference.h"
#include "tests/render/nrrd_read_back.h"
#include "tests/render/trilinear_reference.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_data.h"

namespace {

using core::Vec3;

struct Reference {
  rendertest::TrilinearField field;
  Vec3 centreLps;
  double range = 1;
};

Reference pcaslReference() {
  const auto nii = iotest::readNifti(testsupport::testData("dicom/mr-philips-reference/1901_WIP_3DpCASL_cl.nii.gz"));
  Reference r;
  r.field = rendertest::fieldOf(nii);
  for (const auto& c : iotest::cornersLps(nii)) r.centreLps = r.centreLps + 0.125 * Vec3{c[0], c[1], c[2]};
  r.range = r.field.maxValue() - r.field.minValue();
  return r;
}

// p99 of |NRRD - truth| over the pixels where the truth has a value; at least minCompared of them.
double p99Error(const rendertest::ReadBack& nrrd, size_t minCompared,
                const std::function<std::optional<double>(const Vec3&)>& truthAt) {
  std::vector<double> errors;
  const auto& dims = nrrd.volume->grid.dims;
  for (int row = 0; row < dims[1]; ++row)
    for (int col = 0; col < dims[0]; ++col)
      if (const auto truth = truthAt(nrrd.pixelLps(col, row))) errors.push_back(std::abs(nrrd.at(col, row) - *truth));
  EXPECT_GE(errors.size(), minCompared);
  return rendertest::quantile(errors, 0.99);
}

std::string lpsWord(double v) { return std::to_string(v); }

TEST(ResliceRealMr, ObliquePlaneMatchesDcm2niixVolume) {
  SIGHTLINE_REQUIRE_TEST_DATA("dicom/mr-philips-pcasl-classic");
  const Reference ref = pcaslReference();
  const std::string out = iotest::scratchFolder("reslice-real-mr") + "/plane.nrrd";
  const Vec3 c = ref.centreLps;
  const auto r = testsupport::runCli({"reslice", testsupport::testData("dicom/mr-philips-pcasl-classic"), "--point",
                                      lpsWord(c.x), lpsWord(c.y), lpsWord(c.z), "--normal", "0.3", "0.4", "0.87",
                                      "--size", "200", "200", "--pixel", "1", "--out", out});
  ASSERT_TRUE(testsupport::exitedInTime(r));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto nrrd = rendertest::readNrrd(out);
  EXPECT_LE(p99Error(nrrd, 10000, [&](const Vec3& lps) { return ref.field.at(lps); }), 0.01 * ref.range);
}

TEST(ResliceRealMr, ObliqueMeanSlabMatchesDcm2niixVolume) {
  SIGHTLINE_REQUIRE_TEST_DATA("dicom/mr-philips-pcasl-classic");
  const Reference ref = pcaslReference();
  const std::string out = iotest::scratchFolder("reslice-real-mr-slab") + "/slab.nrrd";
  const Vec3 c = ref.centreLps;
  const auto r = testsupport::runCli({"reslice", testsupport::testData("dicom/mr-philips-pcasl-classic"), "--point",
                                      lpsWord(c.x), lpsWord(c.y), lpsWord(c.z), "--normal", "-0.5", "0.2", "0.84",
                                      "--size", "160", "160", "--pixel", "1.25", "--slab", "16", "--slab-mode", "mean",
                                      "--out", out});
  ASSERT_TRUE(testsupport::exitedInTime(r));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto nrrd = rendertest::readNrrd(out);
  const Vec3 n = normalized(Vec3{-0.5, 0.2, 0.84});
  EXPECT_LE(p99Error(nrrd, 5000,
                     [&](const Vec3& lps) {
                       return rendertest::slabAlongNormal(ref.field, lps, n, 16, 0.25, render::SlabMode::Mean);
                     }),
            0.02 * ref.range);
}

}  // namespace
