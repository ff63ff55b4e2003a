#pragma once
// The text train-controller --print-architecture prints: per network, what it reads and
// drives, its layer sizes and its share of the chromosome, then the chromosome's size.

#include <string>

#include "lib/control/controller.h"

namespace sinew {

std::string format_architecture(const Controller& controller);

}  // namespace sinew
