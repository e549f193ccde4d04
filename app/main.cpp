// rotviz: parse the command line, run the chosen subcommand, map failures to exit codes.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <unistd.h>
#include <exception>
#include <new>
#include <string>

#include "app/commands.hpp"
#include "app/errors.hpp"
#include "rotviz/version.hpp"

namespace {

/// llvmpipe touches tens of MB of fresh framebuffer memory on the first frame, and on this kind of
/// machine the page faults cost more than the drawing (measured: ~25 % of a whole `render`).
/// glibc backs malloc with transparent huge pages only when told so before the process starts,
/// so rotviz re-executes itself once with that tunable. A user's own GLIBC_TUNABLES is left alone,
/// and if the re-exec fails rotviz simply runs as it is.
/// The same re-exec keeps freed memory in the process: blocks up to 32 MiB come from the heap
/// (mmap_threshold, glibc's largest) and the heap is never trimmed (trim_threshold 1 GiB), so the
/// PNG encoder's multi-MB buffers of each animation frame reuse the last frame's pages instead of
/// faulting fresh ones in (measured, reference animation at load 4.5: 1.0 → 0.1–0.3 s system time,
/// 5.5–5.9 → 3.4–3.9 s wall; peak RSS 147 → 150 MB).
void reexec_with_huge_pages(char** argv) {
  if (std::getenv("GLIBC_TUNABLES") != nullptr) return;
  if (setenv("GLIBC_TUNABLES",
             "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=1073741824",
             1) != 0)
    return;
  execv("/proc/self/exe", argv);
  unsetenv("GLIBC_TUNABLES");  // only reached when execv failed
}

/// The one line on stderr that every failure prints (app/errors.hpp one_line).
int fail(const std::string& what, int code) {
  std::fprintf(stderr, "rotviz: error: %s\n", rotviz::app::one_line(what).c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  // A write past the file-size limit (ulimit -f) then fails with EFBIG, which is reported like a
  // full disk (exit 1, one line), instead of killing rotviz with SIGXFSZ and a core dump.
  std::signal(SIGXFSZ, SIG_IGN);
  reexec_with_huge_pages(argv);
  using namespace rotviz::app;
  CLI::App root{"rotviz — an explorer of 3D rotations (ME 115(a) notes): analysis, figures, animations"};
  root.name("rotviz");
  root.set_version_flag("--version", std::string("rotviz ") + rotviz::kVersion);
  root.require_subcommand(1);

  Action action;
  register_analyze(root, action);
  register_render(root, action);
  register_diff(root, action);
  register_animate(root, action);

  try {
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return root.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(std::string(e.what()) + " (see rotviz --help)", kExitBadInput);
  } catch (const UsageError& e) {  // raised by a subcommand's callback while parsing
    return fail(e.what(), kExitBadInput);
  }

  try {
    return action();
  } catch (const UsageError& e) {
    return fail(e.what(), kExitBadInput);
  } catch (const EnvironmentError& e) {
    return fail(e.what(), kExitFailure);
  } catch (const std::bad_alloc&) {
    return fail("out of memory (a smaller --width/--height, --supersample or mesh needs less)", kExitFailure);
  } catch (const std::exception& e) {
    return fail(e.what(), kExitFailure);
  }
}
