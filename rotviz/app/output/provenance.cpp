// SPDX-License-Identifier: MIT
#include "rotviz/app/output/provenance.hpp"

#include "rotviz/version.hpp"

namespace rotviz::app::provenance {

std::string software() { return std::string("rotviz ") + kVersion; }

}  // namespace rotviz::app::provenance
