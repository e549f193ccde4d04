// SPDX-License-Identifier: MIT
// Issue 13: a symbolic link swapped in between the path check and the open must not let a scene
// read a mesh outside its folder. A second thread exchanges (renameat2 RENAME_EXCHANGE) the
// scene's regular m.obj with a link to a mesh outside the folder, as fast as it can, while the
// test loads the scene's mesh again and again for a bounded time (1.5 s or 3000 loads): each load
// must give the inside mesh or a clean UsageError, never the outside one. Before the mesh was
// opened beneath its folder (openat2 RESOLVE_BENEATH), about 1 load in 250 read the outside one.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <linux/fs.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/scene/mesh_file.hpp"

namespace {

namespace fs = std::filesystem;

TEST(MeshOpenRace, ALinkSwappedInAfterTheCheckNeverLeadsOut) {
  const fs::path root = fs::temp_directory_path() / ("rotviz_mesh_race_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "scene");
  // Inside: a triangle (3 vertices). Outside: a quad (4 vertices).
  std::ofstream(root / "scene/m.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(root / "outside.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
  fs::create_symlink("../outside.obj", root / "scene/swap");

  std::atomic<bool> done{false};
  std::thread swapper([&] {
    const std::string a = (root / "scene/m.obj").string(), b = (root / "scene/swap").string();
    while (!done.load()) ::syscall(SYS_renameat2, AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE);
  });
  const rotviz::app::PathRules rules{root / "scene", {}};
  int inside = 0, refused = 0, outside = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(1500);
  for (int i = 0; i < 3000 && std::chrono::steady_clock::now() < until; ++i) {
    try {
      const auto mesh = rotviz::app::load_scene_mesh(rules, "m.obj", "s.toml:2: body.mesh");
      (mesh.positions.size() == 9 ? inside : outside) += 1;
    } catch (const rotviz::app::UsageError&) {
      ++refused;
    }
  }
  done = true;
  swapper.join();
  fs::remove_all(root);
  EXPECT_EQ(outside, 0) << "the outside mesh was read " << outside << " times (inside " << inside << ", refused " << refused << ")";
  EXPECT_GT(inside + refused, 0);
}

}  // namespace
