// SPDX-License-Identifier: MIT
#pragma once
/// Scene text from a toml++ table: the one writer of TOML in rotviz (`rotviz scene`'s remade
/// scenes, the explorer's "scene.toml"). Keys and sub-tables in toml++'s order; arrays and inline
/// tables on one line; strings on one line (never multi-line: toml_guard.hpp keeps non-ASCII text
/// to one-line strings), UTF-8 as it is.

#include <string>
#include <toml++/toml.h>

namespace rotviz::app {

/// The TOML text of `root`, which parses back to the same values (doubles to the same bits).
std::string toml_text(const toml::table& root);

}  // namespace rotviz::app
