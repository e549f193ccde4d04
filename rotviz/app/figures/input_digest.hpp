// SPDX-License-Identifier: MIT
#pragma once
/// The identity of an animation's inputs (without it, `--resume` kept frames of another animation).
///
/// A digest of everything that decides a frame's pixels, normalised: the rotviz version, the
/// scene text, the rotation and point in force after the flags (so `--angle 90` and `--angle
/// 90deg` agree), the mesh's vertices and triangles, every figure flag by its parsed value, and
/// the animation settings (frame count, fps, path, easing, comparison, orbit, fade, stages).
/// Flags that only choose which frames to draw or where they go (-o, --frames, --shard, --resume,
/// --video, -q) are not part of it. `animate` stores it in the manifest ("inputs_digest") and in
/// each frame's PNG text ("rotviz:inputs"); --resume keeps a frame only when its digest and its
/// "rotviz:frame" text match this run's.
///
/// Two 64-bit FNV-1a hashes of the normalised text (32 hex digits): an identity check against
/// mistakes, not a defence against someone forging frames in the user's own folder.

#include <string>

#include "rotviz/app/flags/figure.hpp"
#include "rotviz/app/scene/scene.hpp"

namespace rotviz::app {

std::string animation_inputs_digest(const Scene& scene, const FigureFlags& flags, const AnimationSettings& settings,
                                    int frame_count);

}  // namespace rotviz::app
