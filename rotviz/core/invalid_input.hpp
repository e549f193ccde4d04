// SPDX-License-Identifier: MIT
#pragma once
/// rotviz/core/invalid_input.hpp — the one exception core throws, at its boundary (spec.hpp).

#include <stdexcept>

namespace rotviz::core {

/// A rotation given by a user that does not describe a matrix. what() is a short lower-case
/// reason without a trailing period, e.g. "quaternion is zero"; the app prefixes the field.
class InvalidInput : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace rotviz::core
