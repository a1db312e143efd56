// core's DICOM tag table against GDCM's data dictionary (PS3.6 as GDCM ships it): every
// standard tag's keyword is the standard's, and no (group, element) is listed twice.
#include <gtest/gtest.h>

#include <gdcmDicts.h>
#include <gdcmGlobal.h>

#include <set>
#include <string>
#include <utility>

#include "core/dicom_tags.h"

namespace {

bool isPrivate(const core::DicomTag& t) { return t.group % 2 == 1; }

TEST(DicomTags, NoTagIsListedTwice) {
  std::set<std::pair<int, int>> seen;
  std::set<std::string> keywords;
  for (const core::DicomTag& t : core::kDicomTags) {
    EXPECT_TRUE(seen.insert({t.group, t.element}).second) << t.keyword;
    EXPECT_TRUE(keywords.insert(t.keyword).second) << t.keyword;
  }
}

TEST(DicomTags, KeywordsAreTheStandardsAsInGdcmsDictionary) {
  const gdcm::Dict& dict = gdcm::Global::GetInstance().GetDicts().GetPublicDict();
  int standard = 0;
  for (const core::DicomTag& t : core::kDicomTags) {
    if (isPrivate(t)) continue;
    const gdcm::DictEntry& entry = dict.GetDictEntry(gdcm::Tag(t.group, t.element));
    EXPECT_STREQ(entry.GetKeyword(), t.keyword) << std::hex << t.group << "," << t.element;
    ++standard;
  }
  EXPECT_GT(standard, 80);
}

// Hand-written from PS3.6 for the tags the loader's geometry rests on.
TEST(DicomTags, GeometryTagsByHand) {
  EXPECT_EQ(core::tag::ImagePositionPatient.group, 0x0020);
  EXPECT_EQ(core::tag::ImagePositionPatient.element, 0x0032);
  EXPECT_EQ(core::tag::ImageOrientationPatient.element, 0x0037);
  EXPECT_EQ(core::tag::PixelSpacing.group, 0x0028);
  EXPECT_EQ(core::tag::PixelSpacing.element, 0x0030);
  EXPECT_EQ(core::tag::SpacingBetweenSlices.group, 0x0018);
  EXPECT_EQ(core::tag::SpacingBetweenSlices.element, 0x0088);
  EXPECT_EQ(core::tag::PixelData.group, 0x7FE0);
  EXPECT_EQ(core::tag::PixelData.element, 0x0010);
  EXPECT_STREQ(core::tag::RescaleSlope.keyword, "RescaleSlope");
}

// The Siemens private elements: odd groups, in the block their private creator reserves.
TEST(DicomTags, PrivateTagsSitInTheirCreatorsBlock) {
  EXPECT_EQ(core::tag::SiemensMrHeaderCreator.element, 0x0010);
  EXPECT_EQ(core::tag::SiemensNumberOfImagesInMosaic.group, core::tag::SiemensMrHeaderCreator.group);
  EXPECT_EQ(core::tag::SiemensNumberOfImagesInMosaic.element >> 8, 0x10);
  EXPECT_EQ(core::tag::SiemensCsaHeaderCreator.element, 0x0010);
  EXPECT_EQ(core::tag::SiemensCsaImageHeaderInfo.group, core::tag::SiemensCsaHeaderCreator.group);
  EXPECT_EQ(core::tag::SiemensCsaImageHeaderInfo.element >> 8, 0x10);
  int privateTags = 0;
  for (const core::DicomTag& t : core::kDicomTags) privateTags += isPrivate(t);
  EXPECT_EQ(privateTags, 4);
}

}  // namespace
