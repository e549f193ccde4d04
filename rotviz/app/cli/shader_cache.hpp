// SPDX-License-Identifier: MIT
#pragma once
/// Mesa's on-disk shader cache, made quiet. Mesa keeps compiled shaders in
/// $MESA_SHADER_CACHE_DIR, else $XDG_CACHE_HOME/mesa_shader_cache, else ~/.cache/mesa_shader_cache
/// (rotviz/render/gl/msaa_resolve.hpp relies on it for speed). When that folder cannot be made or
/// written (XDG_CACHE_HOME=/dev/null, a read-only home, no home), Mesa prints "Cannot use … for
/// shader cache" on stderr, which breaks rotviz's rule of one line per failure and nothing under
/// -q. Mesa would disable the cache then anyway, so rotviz disables it first, silently
/// (MESA_SHADER_CACHE_DISABLE=true); a value the user set is left alone.

namespace rotviz::app {

/// Before the first GL context: disables Mesa's shader cache when its folder is unusable.
void prepare_shader_cache();

}  // namespace rotviz::app
