// Reading a transfer-function file (JSON, docs/design.md) into picking's TransferFunction.
#pragma once
#include <string>

#include "picking/transfer_function.h"

namespace cli {

// Throws std::runtime_error with a one-line message naming the file and the problem.
picking::TransferFunction readTransferFunctionFile(const std::string& path);

}  // namespace cli
