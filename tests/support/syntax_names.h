// Parameterised tests over phantom::TransferSyntax show the syntax's name in the test name and
// in gtest's "GetParam() = ..." line, not the enum's bytes.
#pragma once
#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "phantom/dicom_writer.h"

namespace phantom {

inline const char* syntaxName(TransferSyntax syntax) {
  switch (syntax) {
    case TransferSyntax::ExplicitLittleEndian: return "ExplicitLittleEndian";
    case TransferSyntax::ImplicitLittleEndian: return "ImplicitLittleEndian";
    case TransferSyntax::ExplicitBigEndian: return "ExplicitBigEndian";
    case TransferSyntax::RleLossless: return "RleLossless";
    case TransferSyntax::JpegLossless: return "JpegLossless";
    case TransferSyntax::JpegLsLossless: return "JpegLsLossless";
    case TransferSyntax::Jpeg2000Lossless: return "Jpeg2000Lossless";
  }
  return "Unknown";
}

// Found by gtest through argument-dependent lookup.
inline void PrintTo(TransferSyntax syntax, std::ostream* os) { *os << syntaxName(syntax); }

// For INSTANTIATE_TEST_SUITE_P's name generator.
inline std::string syntaxTestName(const testing::TestParamInfo<TransferSyntax>& info) {
  return syntaxName(info.param);
}

}  // namespace phantom
