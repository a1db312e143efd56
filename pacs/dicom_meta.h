// The SOP Instance UID of a DICOM Part 10 file held in memory, read from its file meta
// group (0002,0003) without a DICOM toolkit: WADO-RS parts are named by it. Standard
// library only; the bytes are untrusted.
#pragma once
#include <string>

namespace pacs {

// "" when the bytes are not a Part 10 file or carry no MediaStorageSOPInstanceUID.
std::string mediaStorageSopInstanceUid(const std::string& part10);

}  // namespace pacs
