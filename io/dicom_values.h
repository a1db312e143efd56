// Small typed accessors for GDCM data sets (strings trimmed, numbers parsed, US/UL decoded).
#pragma once
#include <gdcmDataSet.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmTag.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/dicom_tags.h"

namespace io::detail {

inline gdcm::Tag gdcmTag(const core::DicomTag& t) { return gdcm::Tag(t.group, t.element); }

// Trimmed text of a string-valued element; "" when absent or empty.
std::string textOf(const gdcm::DataSet& ds, const gdcm::Tag& tag);
// Backslash-separated decimal values (DS, IS); empty when absent or unparsable.
std::vector<double> numbersOf(const gdcm::DataSet& ds, const gdcm::Tag& tag);
// Binary unsigned value (US or UL; GDCM holds them little endian whatever the file's
// byte order) or an IS string; `fallback` when absent.
int64_t integerOf(const gdcm::DataSet& ds, const gdcm::Tag& tag, int64_t fallback);
// Copies the first item of a sequence element into `item`; false when there is none.
bool firstItem(const gdcm::DataSet& ds, const gdcm::Tag& tag, gdcm::DataSet& item);

}  // namespace io::detail
