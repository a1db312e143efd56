#include "picking/transfer_function.h"

#include <stdexcept>

namespace picking {
double PiecewiseLinear::operator()(double) const { return 0.0; }
std::vector<std::string> presetNames() { return {}; }
TransferFunction preset(const std::string& name) {
  throw std::invalid_argument("unknown preset '" + name + "'");
}
}  // namespace picking
