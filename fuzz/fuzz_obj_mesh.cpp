// SPDX-License-Identifier: MIT
/// OBJ mesh loading: rotviz/app/mesh_file.cpp load_obj_mesh (tinyobjloader, triangulation, index and
/// size checks), on the input written to a file as a scene's `body.mesh` would be.
/// Bad input must be a UsageError with a one-line message; a mesh that loads must have
/// triangles, indices inside its vertices and finite positions.
#include <cmath>
#include <cstdint>
#include <string>

#include "rotviz/app/errors.hpp"
#include "rotviz/app/mesh_file.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 65536) return -1;
  using rotviz::fuzz::violated;
  const auto path =
      rotviz::fuzz::write_temp_file("mesh.obj", std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    const auto mesh = rotviz::app::load_obj_mesh(path, "body.mesh");
    if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) violated("load_obj_mesh: not whole triangles");
    for (const auto i : mesh.indices)
      if (i >= mesh.positions.size() / 3) violated("load_obj_mesh: index out of range");
    for (const float x : mesh.positions)
      if (!std::isfinite(x)) violated("load_obj_mesh: non-finite position");
  } catch (const rotviz::app::UsageError& e) {
    rotviz::fuzz::check_one_line("load_obj_mesh", e.what());
  }
  return 0;
}
