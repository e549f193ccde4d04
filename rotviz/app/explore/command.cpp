// SPDX-License-Identifier: MIT
// `rotviz explore [SCENE] [--port N] [--host ADDR] [--open] [--export DIR]`: the live page, or its static export.
#include <CLI/CLI.hpp>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

#include "rotviz/app/cli/commands.hpp"
#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/explore/export.hpp"
#include "rotviz/app/explore/server.hpp"
#include "rotviz/app/flags/figure.hpp"

extern char** environ;

namespace rotviz::app {
namespace {

namespace fs = std::filesystem;

struct ExploreOptions {
  std::optional<std::string> scene;
  int port = 8080;
  std::string host = "127.0.0.1";
  bool open = false;
  std::optional<std::string> export_dir;
  std::optional<int> steps;
  bool quiet = false;  ///< -q: nothing on stderr on success, warnings included (as render -q)
  FigureFlags figure;
};

/// The scenes the server may show: SCENE and the other *.toml of its folder (SCENE a file), every
/// *.toml of SCENE (a folder), or the built-in default; the command's flags applied to each.
SceneLibrary load_library(const ExploreOptions& o) {
  SceneLibrary library;
  const auto allowed = allowed_folders(o.figure);
  std::vector<fs::path> files;
  std::optional<fs::path> first;
  std::error_code ec;
  if (!o.scene) {
    library.scenes.push_back(default_scene());
  } else if (fs::is_directory(*o.scene, ec)) {
    for (const auto& entry : fs::directory_iterator(*o.scene, ec)) {
      if (entry.path().extension() == ".toml") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw UsageError(*o.scene + ": a folder without scene files (*.toml)");
  } else {
    first = fs::path(*o.scene);
    library.scenes.push_back(load_scene(*first, allowed));  // the one asked for must load
    const fs::path folder = first->parent_path().empty() ? fs::path(".") : first->parent_path();
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
      if (entry.path().extension() == ".toml" && !fs::equivalent(entry.path(), *first, ec)) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
  }
  for (const auto& f : files) {
    try {
      Scene s = load_scene(f, allowed);
      if (library.find(s.name) == nullptr) library.scenes.push_back(std::move(s));
    } catch (const UsageError& e) {
      if (!o.quiet) std::fprintf(stderr, "rotviz: warning: left out %s\n", one_line(e.what()).c_str());
    }
  }
  if (library.scenes.empty()) throw UsageError(*o.scene + ": none of its scene files loads");
  for (auto& s : library.scenes) apply_figure_flags(o.figure, s);
  return library;
}

void open_in_browser(const std::string& url) {
  pid_t pid = 0;
  char* argv[] = {const_cast<char*>("xdg-open"), const_cast<char*>(url.c_str()), nullptr};
  if (posix_spawnp(&pid, "xdg-open", nullptr, nullptr, argv, environ) != 0) {
    std::fprintf(stderr, "rotviz: warning: --open: cannot run xdg-open; open %s yourself\n", url.c_str());
    return;
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "rotviz: warning: --open: xdg-open failed; open %s yourself\n", url.c_str());
  }
}

bool is_loopback(const std::string& host) {
  return host == "127.0.0.1" || host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

int run_explore(const ExploreOptions& o) {
  if (o.host.empty()) throw UsageError("--host: the address is empty (127.0.0.1 for this machine only, 0.0.0.0 for every interface)");
  if (o.export_dir && o.export_dir->empty()) throw UsageError("--export: the folder name is empty");
  if (o.export_dir) {
    SceneLibrary library = load_library(o);
    Scene scene = library.scenes.front();
    if (o.steps) scene.explore.steps = *o.steps;
    const ExportSummary s = export_explorer(scene, *o.export_dir);
    if (o.quiet) return kExitOk;
    if (s.bytes > kExportBudgetBytes) {
      std::fprintf(stderr, "rotviz: warning: the export is %.1f MB, more than the %llu MB budget of a course page "
                   "(fewer [explore] steps or angles, or a smaller --width/--height)\n",
                   static_cast<double>(s.bytes) / (1 << 20), static_cast<unsigned long long>(kExportBudgetBytes >> 20));
    }
    std::fprintf(stderr, "rotviz: wrote %s: %d frames, %.1f MB\n", o.export_dir->c_str(), s.frames,
                 static_cast<double>(s.bytes) / (1 << 20));
    return kExitOk;
  }
  if (o.steps) throw UsageError("--steps: only with --export (the live page has a continuous slider)");
  if (o.port < 0 || o.port > 65535) throw UsageError("--port: must be in 0..65535, got " + std::to_string(o.port));
  SceneLibrary library = load_library(o);

  // SIGINT/SIGTERM go to one thread, which stops the server: every other thread has them blocked.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  ExploreServer server(std::move(library), ExploreServerOptions{o.host, o.port, 64});
  const int port = server.bind();
  if (!is_loopback(o.host)) {
    std::fprintf(stderr, "rotviz: warning: --host %s: the explorer is reachable from other machines\n", o.host.c_str());
  }
  const std::string host = o.host.find(':') != std::string::npos ? "[" + o.host + "]" : o.host;
  const std::string url = "http://" + host + ":" + std::to_string(port) + "/";
  std::printf("%s\n", url.c_str());
  std::fflush(stdout);
  if (!o.quiet) std::fprintf(stderr, "rotviz: explore: serving %s (Ctrl-C stops)\n", url.c_str());
  if (o.open) open_in_browser(url);

  std::atomic<int> caught{0};      // the signal that stopped the server (written by the watcher)
  std::atomic<bool> ended{false};  // run() returned: a signal now only wakes the watcher
  std::thread watcher([&] {
    int sig = 0;
    sigwait(&stop_signals, &sig);
    if (ended) return;
    caught = sig;
    server.stop();
  });
  const bool ok = server.run();
  ended = true;
  if (caught == 0) pthread_kill(watcher.native_handle(), SIGTERM);  // run() ended by itself: wake the watcher
  watcher.join();
  if (!ok && caught == 0) throw EnvironmentError("explore: the server stopped listening on " + url);
  const int sig = caught;
  if (!o.quiet) std::fprintf(stderr, "rotviz: explore: stopped (%s)\n", sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "done");
  return kExitOk;
}

}  // namespace

void register_explore(CLI::App& root, Action& action) {
  auto options = std::make_shared<ExploreOptions>();
  auto* cmd = root.add_subcommand("explore", "Serve the live explorer page on 127.0.0.1, or --export it as a static page");
  cmd->footer(
      "Examples:\n"
      "  rotviz explore                                    the default scene at http://127.0.0.1:8080/\n"
      "  rotviz explore assets/scenes/ --port 0 --open     every scene of the folder, a free port, the browser\n"
      "  rotviz explore assets/scenes/path_comparison.toml --export site/   a static page for a course site");
  cmd->add_option("scene", options->scene,
                  "a scene file (the others of its folder are offered too) or a folder of scenes; none = the built-in default");
  cmd->add_option("--port", options->port, "TCP port, 0 = any free one (default 8080)")->group("Server");
  cmd->add_option("--host", options->host, "address to listen on (default 127.0.0.1: this machine only)")->group("Server");
  cmd->add_flag("--open", options->open, "open the page in the desktop's browser (xdg-open)")->group("Server");
  cmd->add_option("--export", options->export_dir, "write a static page with pre-rendered frames to DIR instead of serving")
      ->type_name("DIR")->group("Export");
  cmd->add_option("--steps", options->steps, "with --export: frames along the path, 2..201 (default: [explore] steps, else 11)")
      ->check(CLI::Range(2, 201))->group("Export");
  add_figure_flags(*cmd, options->figure);
  cmd->add_flag("-q,--quiet", options->quiet, "print nothing on stderr on success (the URL still goes to stdout)");
  cmd->callback([&action, options] { action = [options] { return run_explore(*options); }; });
}

}  // namespace rotviz::app
