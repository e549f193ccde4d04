// SPDX-License-Identifier: MIT
// The catalogue of bad inputs (issue 5): one table, one row per way an untrusted scene, mesh,
// PNG, flag or environment can be wrong. Each row runs the built rotviz and checks
//   - the exit code: 2 for bad input, 1 for a failure of the environment (docs/reference/exit-codes.md);
//   - that stderr is exactly one line, "rotviz: error: …" (or "rotviz: error: diff: …"), holding
//     the row's substrings: the file, line and key, or the flag, and what is wrong;
//   - that nothing was left behind: after the run the test folder holds exactly the files the
//     row made (no figure, no frame, no manifest, no video, no temporary ".*.tmp.*" file).
// Failures of the environment are real, also as root (CI runs as root): a folder without write
// permission and an unreadable file are made so by dropping CAP_DAC_OVERRIDE in the child (or
// running it as nobody), a full disk is a file-size limit (RLIMIT_FSIZE, always) and, where the
// test may mount (CAP_SYS_ADMIN), a tiny tmpfs; ffmpeg is missing (PATH) or a script that fails.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <linux/capability.h>
#include <pty.h>
#include <sched.h>
#include <sys/mount.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <zlib.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "rotviz/render/image/image.hpp"
#include "rotviz/render/image/png.hpp"
#include "rotviz/text/utf8.hpp"
#include "tests/cli/run_binary.hpp"

namespace {

namespace fs = std::filesystem;

// ---- what a row may need besides files -------------------------------------------------------

/// In the child: lose the right to ignore file permissions. As root, CAP_DAC_OVERRIDE,
/// CAP_DAC_READ_SEARCH and CAP_FOWNER leave the bounding, permitted, effective and inheritable
/// sets, so that after exec root obeys mode bits like anyone (the files stay root's, so the
/// binary and its folders remain reachable). Without CAP_SETPCAP it becomes nobody instead.
void drop_file_permission_override() {
  if (::geteuid() != 0) return;  // an ordinary user obeys mode bits already
  bool dropped = true;
  for (const int cap : {CAP_DAC_OVERRIDE, CAP_DAC_READ_SEARCH, CAP_FOWNER}) {
    if (::prctl(PR_CAPBSET_DROP, cap, 0, 0, 0) != 0) dropped = false;
  }
  __user_cap_header_struct header{_LINUX_CAPABILITY_VERSION_3, 0};
  __user_cap_data_struct data[2]{};
  if (dropped && ::syscall(SYS_capget, &header, data) == 0) {
    for (const int cap : {CAP_DAC_OVERRIDE, CAP_DAC_READ_SEARCH, CAP_FOWNER}) {
      const unsigned bit = 1u << (cap % 32);
      data[cap / 32].effective &= ~bit;
      data[cap / 32].permitted &= ~bit;
      data[cap / 32].inheritable &= ~bit;
    }
    if (::syscall(SYS_capset, &header, data) == 0) return;
  }
  if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(125);
}

/// In the child: no file larger than 1 KB may be written (rotviz ignores SIGXFSZ, so a write past
/// it fails with EFBIG, as a full disk fails with ENOSPC).
void limit_file_size() {
  rlimit small{1024, 1024};
  if (::setrlimit(RLIMIT_FSIZE, &small) != 0) ::_exit(125);
}

/// The test process gets a mount namespace of its own (so its mounts vanish with it) and mounts a
/// tmpfs at `where`. False when this process may not mount (no CAP_SYS_ADMIN).
bool mount_tmpfs(const fs::path& where, const char* options, unsigned long flags = 0) {
  static bool own_namespace = ::unshare(CLONE_NEWNS) == 0 &&
                              ::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) == 0;
  if (!own_namespace) return false;
  return ::mount("tmpfs", where.c_str(), "tmpfs", flags, options) == 0;
}

/// A valid PNG (w×h, a gradient so that it does not compress to nothing).
std::string png_bytes(int w, int h) {
  rotviz::render::image::Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      auto* p = image.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 7);
      p[1] = static_cast<std::uint8_t>(y * 13);
      p[2] = static_cast<std::uint8_t>(x * y);
      p[3] = 255;
    }
  }
  const auto bytes = rotviz::render::image::encode_png(image);
  return std::string(bytes.begin(), bytes.end());
}

std::string with_broken_crc(std::string png) {
  png[png.size() / 2] = static_cast<char>(png[png.size() / 2] ^ 0x55);  // inside IDAT
  return png;
}

std::string polygon_obj(int corners) {
  std::string obj;
  for (int i = 0; i < corners; ++i) {
    const double a = 6.283185307179586 * i / corners;
    // Appended piece by piece: GCC 12 warns falsely on chains of string + (PR 105329).
    obj.append("v ").append(std::to_string(std::cos(a))).append(" ").append(std::to_string(std::sin(a))).append(" 0\n");
  }
  obj += "f";
  for (int i = 1; i <= corners; ++i) obj.append(" ").append(std::to_string(i));
  return obj + "\n";
}

const char* const kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
const char* const kQuad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
const char* const kSmall = "[output]\nwidth = 160\nheight = 90\n";


// ---- issue 13 ------------------------------------------------------------------------------------

/// A scene that nests `levels` deep by `open` … `close` around `inner`.
std::string nested(const std::string& before, const std::string& open, const std::string& inner, const std::string& close,
                   int levels) {
  std::string text = before;
  for (int i = 0; i < levels; ++i) text += open;
  text += inner;
  for (int i = 0; i < levels; ++i) text += close;
  return text + "\n";
}
std::string dotted(int components) {
  std::string key = "a";
  for (int i = 1; i < components; ++i) key += ".a";
  return key;
}

/// `png` with its IHDR claiming w×h (CRC fixed): a header that promises a huge image.
std::string with_size(std::string png, std::uint32_t w, std::uint32_t h) {
  for (int k = 0; k < 4; ++k) {
    png[16 + k] = static_cast<char>(w >> (24 - 8 * k));
    png[20 + k] = static_cast<char>(h >> (24 - 8 * k));
  }
  const auto crc = static_cast<std::uint32_t>(
      ::crc32(0L, reinterpret_cast<const Bytef*>(png.data() + 12), 17));
  for (int k = 0; k < 4; ++k) png[29 + k] = static_cast<char>(crc >> (24 - 8 * k));
  return png;
}

bool make_fifo(const fs::path& p) { return ::mkfifo(p.c_str(), 0644) == 0; }

/// In the child: standard output is /dev/full, so every write to it fails with ENOSPC.
void stdout_to_dev_full() {
  const int fd = ::open("/dev/full", O_WRONLY);
  if (fd < 0 || ::dup2(fd, STDOUT_FILENO) < 0) ::_exit(125);
}

/// Whether a child may make a mount namespace of its own (root, CAP_SYS_ADMIN).
bool may_unshare_mounts(const fs::path&) {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(::unshare(CLONE_NEWNS) == 0 ? 0 : 1);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

/// In the child: its own mount namespace where the overlay font is an empty file (or, with
/// `missing`, where the font's folder is an empty tmpfs): what a broken fonts-dejavu-core leaves.
void break_the_font(bool missing) {
  if (::unshare(CLONE_NEWNS) != 0 || ::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) ::_exit(125);
  const fs::path font(ROTVIZ_FONT_SANS);
  if (missing) {
    if (::mount("tmpfs", font.parent_path().c_str(), "tmpfs", 0, "size=16k") != 0) ::_exit(125);
    return;
  }
  char empty[] = "/tmp/rotviz_empty_font_XXXXXX";
  const int fd = ::mkstemp(empty);
  if (fd < 0 || ::mount(empty, font.c_str(), nullptr, MS_BIND, nullptr) != 0) ::_exit(125);
  ::close(fd);
  ::unlink(empty);  // the mount keeps the empty file
}

/// DejaVu Sans with the table directory's offset of `tag` (or, with `inner` ≥ 0, the 32-bit word
/// `inner` bytes into that table) set to `value`: what "move its cmap or loca offsets past the
/// end of the file" makes.
std::string corrupt_font(const char* tag, std::uint32_t value, long inner = -1) {
  std::ifstream in(ROTVIZ_FONT_SANS, std::ios::binary);
  std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto be16 = [&](std::size_t i) { return std::uint32_t(std::uint8_t(b[i])) << 8 | std::uint8_t(b[i + 1]); };
  const auto be32 = [&](std::size_t i) { return be16(i) << 16 | be16(i + 2); };
  for (std::size_t t = 0; t < be16(4); ++t) {
    const std::size_t entry = 12 + 16 * t;
    if (b.compare(entry, 4, tag) != 0) continue;
    const std::size_t where = inner < 0 ? entry + 8 : be32(entry + 8) + static_cast<std::size_t>(inner);
    for (int k = 0; k < 4; ++k) b[where + k] = static_cast<char>(value >> (24 - 8 * k));
  }
  return b;
}

std::string repeated(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

const char* const kType1Font = "/usr/share/fonts/X11/Type1/NimbusSans-Regular.pfb";
const char* const kLabelFontScene = "[style]\nlabel_typeface = \"bad.ttf\"\n[output]\nwidth = 160\nheight = 90\n";
const char* const kStillScene = "[output]\nwidth = 64\nheight = 36\n";

const char* const kMeshScene = "[body]\nmesh = \"m.obj\"\n";

// ---- the table -------------------------------------------------------------------------------

struct Row {
  std::string name;
  /// Arguments after the binary; "{dir}" is replaced by the row's folder.
  std::vector<std::string> args;
  /// Files the row makes in its folder before the run (path relative to it → bytes).
  std::vector<std::pair<std::string, std::string>> files;
  int exit_code;
  /// Each must appear in the one line on stderr ("{dir}" replaced).
  std::vector<std::string> message;
  /// "NAME=value" for the child; "{dir}" replaced.
  std::vector<std::string> env = {};
  /// Runs in the test before the run (chmod, symlinks, mounts); false: the row cannot run here.
  std::function<bool(const fs::path& dir)> prepare = {};
  /// Runs in the child before exec.
  std::function<void()> in_child = {};
  /// Complete frames (and their manifest) may stay: only for failures after the frames were made.
  bool frames_may_stay = false;
};

/// `rotviz render -q …`, into {dir}/out.png unless the row names its own -o.
std::vector<std::string> render(std::vector<std::string> extra) {
  std::vector<std::string> args{"render", "-q"};
  args.insert(args.end(), extra.begin(), extra.end());
  if (std::find(extra.begin(), extra.end(), "-o") == extra.end()) args.insert(args.end(), {"-o", "{dir}/out.png"});
  return args;
}
std::vector<std::string> render_scene(std::vector<std::string> extra = {}) {
  std::vector<std::string> args{"render", "-q", "{dir}/bad.toml", "-o", "{dir}/out.png"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}
/// `rotviz animate -q …`, small (160×90, 3 frames) unless the row sets a size or a count.
std::vector<std::string> animate(std::vector<std::string> extra) {
  std::vector<std::string> args{"animate", "-q"};
  args.insert(args.end(), extra.begin(), extra.end());
  for (const auto& [flag, value] : {std::pair{"--width", "160"}, std::pair{"--height", "90"}, std::pair{"--frames-count", "3"}}) {
    if (std::find(extra.begin(), extra.end(), flag) == extra.end()) args.insert(args.end(), {flag, value});
  }
  return args;
}

bool chmod_to(const fs::path& p, fs::perms perms) {
  fs::permissions(p, perms);
  return true;
}

std::vector<Row> catalogue() {
  const std::string png = png_bytes(16, 12);
  std::vector<Row> rows{
      // -- malformed TOML ------------------------------------------------------------------------
      {"TomlUnclosedTable", render_scene(), {{"bad.toml", "[rotation\naxis = [0,0,1]\n"}}, 2, {"{dir}/bad.toml:1: "}},
      {"TomlDuplicateKey", render_scene(), {{"bad.toml", "[camera]\nazimuth = 1\nazimuth = 2\n"}}, 2,
       {"{dir}/bad.toml:3: "}},
      {"TomlUnterminatedString", render_scene(), {{"bad.toml", "title = \"no end\n"}}, 2, {"{dir}/bad.toml:1: "}},
      {"TomlInvalidUtf8", render_scene(), {{"bad.toml", "\n\ntitle = \"\xff\xfe\"\n"}}, 2, {"{dir}/bad.toml:3: "}},
      {"TomlIntegerOverflow", render_scene(), {{"bad.toml", "[output]\nwidth = 99999999999999999999\n"}}, 2,
       {"{dir}/bad.toml:2: "}},
      {"TomlFloatOverflow", render_scene(), {{"bad.toml", "point = [1e999, 0, 0]\n"}}, 2, {"{dir}/bad.toml:1: "}},
      // -- unknown keys (a scene never names an output: [output] knows only sizes) ----------------
      {"UnknownTopLevelKey", render_scene(), {{"bad.toml", "colour = 1\n"}}, 2,
       {"{dir}/bad.toml:1: unknown key \"colour\" in the scene"}},
      {"UnknownKeyInTable", render_scene(), {{"bad.toml", "[camera]\nazimut = 20\n"}}, 2,
       {"{dir}/bad.toml:2: unknown key \"azimut\" in [camera] (known keys: azimuth,"}},
      {"UnknownTable", render_scene(), {{"bad.toml", "[outputs]\nwidth = 10\n"}}, 2,
       {"{dir}/bad.toml:1: unknown key \"outputs\" in the scene"}},
      {"SceneCannotNameAnOutputFile", render_scene(), {{"bad.toml", "[output]\nfile = \"/tmp/evil.png\"\n"}}, 2,
       {"{dir}/bad.toml:2: unknown key \"file\" in [output] (known keys: height, supersample, width)"}},
      {"SceneCannotNameAVideo", animate({"{dir}/bad.toml", "-o", "{dir}/out"}),
       {{"bad.toml", "[animation]\nvideo = \"/tmp/evil.mp4\"\n"}}, 2,
       {"{dir}/bad.toml:2: unknown key \"video\" in [animation]"}},
      {"UnknownFlag", render({"--colour", "red"}), {}, 2, {"--colour"}},
      {"NoSubcommand", {}, {}, 2, {"subcommand"}},
      {"AnimateWithoutOutputFolder", {"animate", "-q"}, {}, 2, {"--output"}},
      {"TwoRotationForms", render({"--axis", "0,0,1", "--angle", "30", "--matrix", "1,0,0,0,1,0,0,0,1"}), {}, 2,
       {"--matrix and --axis/--angle both give the rotation; give only one"}},
      {"AnalyzeZeroAxis", {"analyze", "--axis", "0,0,0", "--angle", "30"}, {}, 2, {"--axis: axis is the zero vector"}},
      {"AnalyzeTooFewMatrixEntries", {"analyze", "--matrix", "1,0,0; 0,1,0"}, {}, 2, {"--matrix: expected 9 numbers, got 6"}},
      {"AnalyzeHugePoint", {"analyze", "--point", "1e300,0,0"}, {}, 2, {"--point: each coordinate must be in [-1e+06, 1e+06]"}},
      {"AnalyzeNanMatrix", {"analyze", "--matrix", "1,0,0,0,1,0,0,0,nan"}, {}, 2, {"--matrix: \"nan\" is not finite"}},
      // -- wrong types -----------------------------------------------------------------------------
      {"StringForNumber", render_scene(), {{"bad.toml", "[camera]\nazimuth = \"left\"\n"}}, 2,
       {"{dir}/bad.toml:2: camera.azimuth: expected a number, got a string"}},
      {"FloatForInteger", render_scene(), {{"bad.toml", "[output]\nwidth = 1.5\n"}}, 2,
       {"{dir}/bad.toml:2: output.width: expected an integer, got a number"}},
      {"IntegerForBoolean", render_scene(), {{"bad.toml", "[show]\naxis = 1\n"}}, 2,
       {"{dir}/bad.toml:2: show.axis: expected true or false, got an integer"}},
      {"TableForArray", render_scene(), {{"bad.toml", "[rotation]\nmatrix = { a = 1 }\n"}}, 2,
       {"{dir}/bad.toml:2: rotation.matrix: expected an array of numbers, got a table"}},
      {"StringInMatrix", render_scene(), {{"bad.toml", "[rotation]\nmatrix = [1,0,0, 0,1,0, 0,0,\"1\"]\n"}}, 2,
       {"{dir}/bad.toml:2: rotation.matrix: expected numbers, got a string"}},
      {"DateForNumber", render_scene(), {{"bad.toml", "[camera]\nazimuth = 1979-05-27\n"}}, 2,
       {"{dir}/bad.toml:2: camera.azimuth: expected a number, got a date or time"}},
      {"ArrayForTable", render_scene(), {{"bad.toml", "camera = [1, 2]\n"}}, 2,
       {"{dir}/bad.toml:1: camera: expected a table, got an array"}},
      {"WordForFlagNumber", render({"--width", "wide"}), {}, 2, {"--width"}},
      {"FractionForFlagInteger", render({"--height", "7.5"}), {}, 2, {"--height"}},
      // -- NaN, Inf, huge numbers ----------------------------------------------------------------
      {"NanInScene", render_scene(), {{"bad.toml", "[camera]\nazimuth = nan\n"}}, 2,
       {"{dir}/bad.toml:2: camera.azimuth: must be finite, got nan"}},
      {"InfInScene", render_scene(), {{"bad.toml", "point = [inf, 0, 0]\n"}}, 2,
       {"{dir}/bad.toml:1: point: must be finite, got inf"}},
      {"InfInMatrix", render_scene(), {{"bad.toml", "[rotation]\nmatrix = [1,0,0, 0,1,0, 0,0,-inf]\n"}}, 2,
       {"{dir}/bad.toml:2: rotation.matrix: must be finite, got -inf"}},
      {"HugePointInScene", render_scene(), {{"bad.toml", "point = [1e300, 0, 0]\n"}}, 2,
       {"{dir}/bad.toml:1: point: must be in [-1e+06, 1e+06]"}},
      {"HugeIntegerInScene", render_scene(), {{"bad.toml", "[output]\nheight = 9223372036854775807\n"}}, 2,
       {"{dir}/bad.toml:2: output.height: must be in [1, 8192], got 9223372036854775807"}},
      {"HugeAngleInScene", render_scene(), {{"bad.toml", "[rotation]\naxis = [0,0,1]\nangle = \"1e300deg\"\n"}}, 2,
       {"{dir}/bad.toml:3: rotation.angle: ", "must be in [-1e+06, 1e+06]"}},
      {"NanFlag", render({"--axis", "nan,0,1", "--angle", "30"}), {}, 2, {"--axis: \"nan\" is not finite"}},
      {"InfFlag", render({"--axis", "0,0,1", "--angle", "inf"}), {}, 2, {"--angle: \"inf\" is not finite"}},
      {"HugeFlag", render({"--point", "1e400,0,0"}), {}, 2, {"--point: \"1e400\" is out of range"}},
      {"HugePointFlag", render({"--point", "1e300,0,0"}), {}, 2, {"--point: each coordinate must be in [-1e+06, 1e+06], got 1e+300"}},
      {"HugeAngleFlag", render({"--axis", "0,0,1", "--angle", "1e300rad"}), {}, 2,  // degrees: reduced exactly, any size
       {"--angle: ", "must be in [-1e+06, 1e+06]"}},
      // -- not rotations -------------------------------------------------------------------------
      {"Reflection", render_scene(), {{"bad.toml", "[rotation]\nmatrix = [1,0,0, 0,1,0, 0,0,-1]\n"}}, 2,
       {"{dir}/bad.toml:2: rotation.matrix: not a rotation (det = -1.000", "it is a reflection"}},
      {"NotOrthogonal", render_scene(), {{"bad.toml", "[rotation]\nmatrix = [[1,0,0],[0,1,0],[0,0,2]]\n"}}, 2,
       {"{dir}/bad.toml:2: rotation.matrix: not a rotation (det = 2.000", "it is not orthogonal"}},
      {"DeterminantZero", render_scene(), {{"bad.toml", "[rotation]\nmatrix = [[1,0,0],[0,1,0],[0,0,0]]\n"}}, 2,
       {"{dir}/bad.toml:2: rotation.matrix: not a rotation (det = 0.000"}},
      {"ReflectionFlag", render({"--matrix", "1,0,0,0,1,0,0,0,-1"}), {}, 2,
       {"--matrix: not a rotation (det = -1.000", "it is a reflection"}},
      {"NotOrthogonalFlag", render({"--matrix", "2,0,0,0,1,0,0,0,1"}), {}, 2, {"--matrix: not a rotation (det = 2.000"}},
      {"CayleyPathAtHalfTurnFlag", animate({"--axis", "0,0,1", "--angle", "180", "--path", "cayley", "-o", "{dir}/out"}),
       {}, 2, {"--path cayley: the Cayley-linear path does not exist at φ = π"}},
      {"CayleyPathAtHalfTurnScene", animate({"{dir}/bad.toml", "-o", "{dir}/out"}),
       {{"bad.toml", "[rotation]\naxis = [0,0,1]\nangle = 180\n\n[animation]\npath = \"cayley\"\n"}}, 2,
       {"{dir}/bad.toml:6: animation.path: the Cayley-linear path does not exist at φ = π"}},
      {"ZeroAxisScene", render_scene(), {{"bad.toml", "[rotation]\naxis = [0,0,0]\nangle = 30\n"}}, 2,
       {"{dir}/bad.toml:2: rotation.axis: axis is the zero vector"}},
      {"ZeroAxisFlag", render({"--axis", "0,0,0", "--angle", "30"}), {}, 2, {"--axis: axis is the zero vector"}},
      {"ZeroQuaternionFlag", render({"--quaternion", "0,0,0,0"}), {}, 2, {"--quaternion: quaternion is zero"}},
      // -- empty and binary files ----------------------------------------------------------------
      {"EmptyScene", render_scene(), {{"bad.toml", ""}}, 2, {"{dir}/bad.toml: the scene file is empty"}},
      {"BlankScene", render_scene(), {{"bad.toml", " \n\t\n"}}, 2, {"{dir}/bad.toml: the scene file is empty"}},
      {"BinaryScene", render_scene(), {{"bad.toml", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16)}}, 2,
       {"{dir}/bad.toml: is a binary file, not a TOML scene"}},
      {"BinarySceneWithoutNul", render_scene(), {{"bad.toml", "\x80\x81\xfe\xff\xc3\x28"}}, 2, {"{dir}/bad.toml:1: "}},
      {"EmptyMesh", render_scene(), {{"bad.toml", "[body]\nmesh = \"m.obj\"\n"}, {"m.obj", ""}}, 2,
       {"{dir}/bad.toml:2: body.mesh: ", "m.obj has no triangles"}},
      {"BinaryMesh", render_scene(), {{"bad.toml", "[body]\nmesh = \"m.obj\"\n"}, {"m.obj", png}}, 2,
       {"{dir}/bad.toml:2: body.mesh: ", "m.obj is a binary file, not a Wavefront OBJ mesh"}},
      {"EmptyPngForDiff", {"diff", "{dir}/a.png", "{dir}/b.png"}, {{"a.png", png}, {"b.png", ""}}, 2,
       {"rotviz: error: diff: ", "{dir}/b.png"}},
      // -- scene files that cannot be read -------------------------------------------------------
      {"MissingScene", render({"{dir}/nope.toml", "-o", "{dir}/out.png"}), {}, 2,
       {"{dir}/nope.toml: cannot open the scene file: No such file or directory"}},
      {"SceneIsAFolder", render({"{dir}/sub", "-o", "{dir}/out.png"}), {{"sub/keep", ""}}, 2,
       {"{dir}/sub: is a directory, not a scene file"}},
      {"UnreadableScene", render_scene(), {{"bad.toml", kSmall}}, 2,
       {"{dir}/bad.toml: cannot open the scene file: Permission denied"}, {},
       [](const fs::path& d) { return chmod_to(d / "bad.toml", fs::perms::none); }, drop_file_permission_override},
      {"SceneBeyondTheLimit", render_scene(), {{"bad.toml", kSmall}}, 2,
       {"{dir}/bad.toml: the scene file is larger than 16 bytes", "ROTVIZ_MAX_SCENE_BYTES=N raises it"},
       {"ROTVIZ_MAX_SCENE_BYTES=16"}},
      // -- meshes --------------------------------------------------------------------------------
      {"MissingMesh", render_scene(), {{"bad.toml", "[body]\nmesh = \"missing.obj\"\n"}}, 2,
       {"{dir}/bad.toml:2: body.mesh: no such mesh file"}},
      {"MeshIsAFolder", render_scene(), {{"bad.toml", "[body]\nmesh = \"sub\"\n"}, {"sub/keep", ""}}, 2,
       {"{dir}/bad.toml:2: body.mesh: ", "sub is a folder, not a mesh file"}},
      {"UnreadableMesh", render_scene(), {{"bad.toml", "[body]\nmesh = \"m.obj\"\n"}, {"m.obj", kTriangle}}, 2,
       {"{dir}/bad.toml:2: body.mesh: cannot open mesh file", "Permission denied"}, {},
       [](const fs::path& d) { return chmod_to(d / "m.obj", fs::perms::none); }, drop_file_permission_override},
      {"MeshWithoutTriangles", render_scene(), {{"bad.toml", "[body]\nmesh = \"m.obj\"\n"}, {"m.obj", "v 0 0 0\nv 1 0 0\n"}},
       2, {"{dir}/bad.toml:2: body.mesh: ", "m.obj has no triangles"}},
      {"MeshWithAbsurdIndex", render_scene(),
       {{"bad.toml", "[body]\nmesh = \"m.obj\"\n"}, {"m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n"}}, 2,
       {"{dir}/bad.toml:2: body.mesh: ", "has a face with vertex index 99 but only 3 vertices"}},
      {"MeshWithHugeIndex", render_scene(),
       {{"bad.toml", "[body]\nmesh = \"m.obj\"\n"}, {"m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2147483647\n"}}, 2,
       {"{dir}/bad.toml:2: body.mesh: ", "has a face with vertex index"}},
      {"MeshWithNegativeIndex", render_scene(),
       {{"bad.toml", "[body]\nmesh = \"m.obj\"\n"}, {"m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -9\n"}}, 2,
       {"{dir}/bad.toml:2: body.mesh: ", "has a face with vertex index"}},
      {"MeshWithInfiniteVertex", render_scene(),
       {{"bad.toml", "[body]\nmesh = \"m.obj\"\n"}, {"m.obj", "v 1e39 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"}}, 2,
       {"{dir}/bad.toml:2: body.mesh: ", "has a vertex that is not finite"}},
      {"MeshFaceWithTooManyCorners", render_scene(), {{"bad.toml", "[body]\nmesh = \"m.obj\"\n"}, {"m.obj", polygon_obj(300)}},
       2, {"{dir}/bad.toml:2: body.mesh: ", "m.obj:301: a face with 300 corners, more than the 256"}},
      {"MeshBeyondTheTriangleLimit", render_scene(), {{"bad.toml", "[body]\nmesh = \"m.obj\"\n"}, {"m.obj", kQuad}}, 2,
       {"{dir}/bad.toml:2: body.mesh: ", "has 2 triangles (the limit is 1 mesh triangles; ROTVIZ_MAX_MESH_TRIANGLES=N raises it"},
       {"ROTVIZ_MAX_MESH_TRIANGLES=1"}},
      {"MeshBeyondTheVertexLimit", render_scene(), {{"bad.toml", "[body]\nmesh = \"m.obj\"\n"}, {"m.obj", kQuad}}, 2,
       {"{dir}/bad.toml:2: body.mesh: ", "has 4 vertices (the limit is 3 mesh vertices; ROTVIZ_MAX_MESH_VERTICES=N raises it"},
       {"ROTVIZ_MAX_MESH_VERTICES=3"}},
      {"MeshBeyondTheByteLimit", render_scene(), {{"bad.toml", "[body]\nmesh = \"m.obj\"\n"}, {"m.obj", kQuad}}, 2,
       {"{dir}/bad.toml:2: body.mesh: ", "is 42 bytes (the limit is 40 bytes of a mesh file; ROTVIZ_MAX_MESH_BYTES=N raises it"},
       {"ROTVIZ_MAX_MESH_BYTES=40"}},
      // -- paths a scene may not reach (tests/cli/scene_paths_test.cpp: what --allow-path allows) --
      {"MeshPathAbsolute", render_scene(), {{"bad.toml", "[body]\nmesh = \"/etc/passwd\"\n"}}, 2,
       {"{dir}/bad.toml:2: body.mesh: \"/etc/passwd\" is absolute", "--allow-path DIR"}},
      {"MeshPathDotDotOut", render_scene(), {{"bad.toml", "[body]\nmesh = \"sub/../../x.obj\"\n"}, {"sub/keep", ""}}, 2,
       {"{dir}/bad.toml:2: body.mesh: \"sub/../../x.obj\" leads out of the scene's folder", "--allow-path DIR"}},
      {"MeshPathSymlinkOut", render_scene(), {{"bad.toml", "[body]\nmesh = \"link.obj\"\n"}}, 2,
       {"{dir}/bad.toml:2: body.mesh: \"link.obj\" leads out of the scene's folder"}, {},
       [](const fs::path& d) {
         fs::create_symlink("/etc/hostname", d / "link.obj");
         return true;
       }},
      {"AllowPathNotAFolder", render({"--allow-path", "{dir}/nope", "{dir}/bad.toml", "-o", "{dir}/out.png"}),
       {{"bad.toml", kSmall}}, 2, {"--allow-path {dir}/nope: not an existing folder"}},
      // -- sizes ---------------------------------------------------------------------------------
      {"WidthZeroFlag", render({"--width", "0"}), {}, 2, {"--width: must be in 1..8192, got 0"}},
      {"WidthBeyondTheLimitFlag", render({"--width", "8193"}), {}, 2,
       {"--width: must be in 1..8192, got 8193 (the renderer's largest side, a fixed limit)"}},
      {"HeightNegativeFlag", render({"--height=-5"}), {}, 2, {"--height: must be in 1..8192, got -5"}},
      {"WidthZeroScene", render_scene(), {{"bad.toml", "[output]\nwidth = 0\n"}}, 2,
       {"{dir}/bad.toml:2: output.width: must be in [1, 8192], got 0"}},
      {"HeightBeyondTheLimitScene", render_scene(), {{"bad.toml", "[output]\n\nheight = 8193\n"}}, 2,
       {"{dir}/bad.toml:3: output.height: must be in [1, 8192], got 8193 (a fixed limit of the renderer)"}},
      {"SupersampleBeyondTheLimit", render({"--supersample", "5"}), {}, 2,
       {"--supersample: must be in 1..4, got 5 (a fixed limit of the renderer)"}},
      {"SupersampledSideBeyondTheLimit", render_scene(), {{"bad.toml", "[output]\nwidth = 4000\nsupersample = 3\n"}}, 2,
       {"{dir}/bad.toml:3: output.supersample: width and height × supersample must be at most 8192, got 12000×2160"}},
      {"PixelsBeyondTheLimit", render({"--width", "8192", "--height", "8192"}), {}, 2,
       {"--width/--height: 8192×8192 × supersample 1² = 67108864 pixels to render (the limit is 33554432 pixels",
        "ROTVIZ_MAX_PIXELS=N raises it, up to 67108864"}},
      {"PixelsBeyondTheLimitScene", render_scene(), {{"bad.toml", "[output]\nwidth = 4096\nheight = 4096\nsupersample = 2\n"}},
       2, {"{dir}/bad.toml:4: output.supersample: 4096×4096 × supersample 2² = 67108864 pixels to render",
           "ROTVIZ_MAX_PIXELS=N raises it"}},
      {"PixelsBeyondALoweredLimit", render({"-o", "{dir}/out.png"}), {}, 2,
       {"default: output: 1280×720 × supersample 1² = 921600 pixels to render (the limit is 1000 pixels"},
       {"ROTVIZ_MAX_PIXELS=1000"}},
      {"LimitVariableNotANumber", render({"-o", "{dir}/out.png"}), {}, 2,
       {"ROTVIZ_MAX_PIXELS=lots: must be a whole number in 1..67108864"}, {"ROTVIZ_MAX_PIXELS=lots"}},
      {"LimitVariableBeyondItsCeiling", render({"-o", "{dir}/out.png"}), {}, 2,
       {"ROTVIZ_MAX_PIXELS=67108865: must be a whole number in 1..67108864"}, {"ROTVIZ_MAX_PIXELS=67108865"}},
      {"RenderNeedsMoreMemoryThanAllowed", render({"--width", "1920", "--height", "1080", "-o", "{dir}/out.png"}), {}, 1,
       {"a 1920×1080 frame (supersample 1) needs about", "but only 50 MB are allowed (ROTVIZ_MAX_MEMORY_MB)"},
       {"ROTVIZ_MAX_MEMORY_MB=50"}},
      {"AnimateNeedsMoreMemoryThanAllowed", animate({"--width", "1920", "--height", "1080", "-o", "{dir}/out"}), {}, 1,
       {"a 1920×1080 frame (supersample 1) needs about", "but only 50 MB are allowed (ROTVIZ_MAX_MEMORY_MB)"},
       {"ROTVIZ_MAX_MEMORY_MB=50"}},
      {"MemoryVariableNotANumber", render({"-o", "{dir}/out.png"}), {}, 2,
       {"ROTVIZ_MAX_MEMORY_MB=1e3: must be a whole number of megabytes"}, {"ROTVIZ_MAX_MEMORY_MB=1e3"}},
      // -- frame counts --------------------------------------------------------------------------
      {"FrameCountZeroFlag", animate({"--frames-count", "0", "-o", "{dir}/out"}), {}, 2,
       {"--frames-count: must be in 1..100000, got 0"}},
      {"FrameCountBeyondTheLimitFlag", animate({"--frames-count", "100001", "-o", "{dir}/out"}), {}, 2,
       {"--frames-count: must be in 1..100000, got 100001 (the limit is 100000 frames; ROTVIZ_MAX_FRAMES=N raises it, up "
        "to 1000000)"}},
      {"FrameCountZeroScene", animate({"{dir}/bad.toml", "-o", "{dir}/out"}), {{"bad.toml", "[animation]\nframes = 0\n"}}, 2,
       {"{dir}/bad.toml:2: animation.frames: must be in [1, 100000], got 0"}},
      {"FrameCountBeyondTheLimitScene", animate({"{dir}/bad.toml", "-o", "{dir}/out"}),
       {{"bad.toml", "[animation]\nframes = 100001\n"}}, 2,
       {"{dir}/bad.toml:2: animation.frames: must be in [1, 100000], got 100001", "ROTVIZ_MAX_FRAMES=N raises it"}},
      {"DurationBeyondTheLimitScene", animate({"{dir}/bad.toml", "-o", "{dir}/out"}),
       {{"bad.toml", "[animation]\nduration = 10000\n"}}, 2,
       {"{dir}/bad.toml:2: animation.duration: ", "= 300000 frames; must be in [1, 100000]", "ROTVIZ_MAX_FRAMES=N raises it"}},
      {"FrameCountBeyondALoweredLimit", animate({"--frames-count", "6", "-o", "{dir}/out"}), {}, 2,
       {"--frames-count: must be in 1..5, got 6 (the limit is 5 frames; ROTVIZ_MAX_FRAMES=N raises it"},
       {"ROTVIZ_MAX_FRAMES=5"}},
      // -- output folders ------------------------------------------------------------------------
      {"RenderOutputFolderMissing", render({"-o", "{dir}/no_such_dir/x.png"}), {}, 2,
       {"-o: the folder {dir}/no_such_dir does not exist"}},
      {"RenderOutputUnderARegularFile", render({"-o", "{dir}/file/x.png"}), {{"file", "x"}}, 2,
       {"-o: {dir}/file is not a folder"}},
      {"AnimateOutputIsARegularFile", animate({"-o", "{dir}/file"}), {{"file", "x"}}, 2,
       {"-o: {dir}/file exists and is not a folder"}},
      {"AnimateOutputUnderARegularFile", animate({"-o", "{dir}/file/frames"}), {{"file", "x"}}, 2,
       {"-o: {dir}/file is not a folder"}},
      {"AnimateOutputFarUnderARegularFile", animate({"-o", "{dir}/file/a/b"}), {{"file", "x"}}, 2,
       {"-o: {dir}/file is not a folder"}},
      {"RenderOutputFolderNotWritable", render({"--width", "64", "--height", "36", "-o", "{dir}/ro/x.png"}), {{"ro/keep", ""}},
       1, {"cannot write {dir}/ro/x.png: Permission denied"}, {},
       [](const fs::path& d) { return chmod_to(d / "ro", fs::perms(0555)); }, drop_file_permission_override},
      {"AnimateOutputFolderNotWritable", animate({"-o", "{dir}/ro"}), {{"ro/keep", ""}}, 1,
       {"cannot write {dir}/ro/frame_0000.png: Permission denied"}, {},
       [](const fs::path& d) { return chmod_to(d / "ro", fs::perms(0555)); }, drop_file_permission_override},
      {"AnimateOutputParentNotWritable", animate({"-o", "{dir}/ro/frames"}), {{"ro/keep", ""}}, 1,
       {"-o: cannot create the folder {dir}/ro/frames: Permission denied"}, {},
       [](const fs::path& d) { return chmod_to(d / "ro", fs::perms(0555)); }, drop_file_permission_override},
      {"DiffImageFolderNotWritable", {"diff", "{dir}/a.png", "{dir}/a.png", "--out", "{dir}/ro/d.png"},
       {{"a.png", png}, {"ro/keep", ""}}, 2, {"rotviz: error: diff: cannot write the diff image: Permission denied ({dir}/ro/d.png)"},
       {}, [](const fs::path& d) { return chmod_to(d / "ro", fs::perms(0555)); }, drop_file_permission_override},
      {"RenderOutputOnAReadOnlyFileSystem", render({"--width", "64", "--height", "36", "-o", "{dir}/ro/x.png"}), {}, 1,
       {"cannot write {dir}/ro/x.png: Read-only file system"}, {},
       [](const fs::path& d) {
         fs::create_directory(d / "ro");
         return mount_tmpfs(d / "ro", "size=64k", MS_RDONLY);
       }},
      // -- a full disk ---------------------------------------------------------------------------
      {"RenderFileSizeLimit", render({"--width", "320", "--height", "180", "-o", "{dir}/x.png"}), {}, 1,
       {"cannot write {dir}/x.png: File too large"}, {}, {}, limit_file_size},
      {"AnimateFileSizeLimit", animate({"-o", "{dir}/out"}), {}, 1, {"cannot write {dir}/out/frame_0000.png: File too large"},
       {}, {}, limit_file_size},
      {"DiffImageFileSizeLimit", {"diff", "{dir}/a.png", "{dir}/a.png", "--out", "{dir}/d.png"}, {{"a.png", png_bytes(64, 64)}},
       2, {"rotviz: error: diff: cannot write the diff image: File too large ({dir}/d.png)"}, {}, {}, limit_file_size},
      {"RenderFullDisk", render({"--width", "640", "--height", "360", "-o", "{dir}/full/x.png"}), {}, 1,
       {"cannot write {dir}/full/x.png: No space left on device"}, {},
       [](const fs::path& d) {
         fs::create_directory(d / "full");
         return mount_tmpfs(d / "full", "size=8k");
       }},
      {"AnimateFullDisk", animate({"--width", "640", "--height", "360", "-o", "{dir}/full"}), {}, 1,
       {"cannot write {dir}/full/frame_0000.png: No space left on device"}, {},
       [](const fs::path& d) {
         fs::create_directory(d / "full");
         return mount_tmpfs(d / "full", "size=8k");
       }},
      // -- rotviz diff: PNGs that are not ---------------------------------------------------------
      {"DiffNotAPng", {"diff", "{dir}/a.png", "{dir}/b.png"}, {{"a.png", png}, {"b.png", "just text\n"}}, 2,
       {"rotviz: error: diff: not a PNG file", "{dir}/b.png"}},
      {"DiffTruncatedPng", {"diff", "{dir}/a.png", "{dir}/b.png"}, {{"a.png", png}, {"b.png", png.substr(0, png.size() / 2)}},
       2, {"rotviz: error: diff: truncated PNG", "{dir}/b.png"}},
      {"DiffCorruptPng", {"diff", "{dir}/a.png", "{dir}/b.png"}, {{"a.png", png}, {"b.png", with_broken_crc(png)}}, 2,
       {"rotviz: error: diff: ", "{dir}/b.png"}},
      {"DiffMissingPng", {"diff", "{dir}/a.png", "{dir}/nope.png"}, {{"a.png", png}}, 2,
       {"rotviz: error: diff: ", "{dir}/nope.png"}},
      {"DiffUnreadablePng", {"diff", "{dir}/a.png", "{dir}/b.png"}, {{"a.png", png}, {"b.png", png}}, 2,
       {"rotviz: error: diff: ", "Permission denied", "{dir}/b.png"}, {},
       [](const fs::path& d) { return chmod_to(d / "b.png", fs::perms::none); }, drop_file_permission_override},
      {"DiffSizeMismatch", {"diff", "{dir}/a.png", "{dir}/b.png", "--out", "{dir}/d.png"},
       {{"a.png", png}, {"b.png", png_bytes(17, 12)}}, 2, {"rotviz: error: diff: ", "{dir}/a.png, {dir}/b.png"}},
      {"DiffBadTolerance", {"diff", "{dir}/a.png", "{dir}/a.png", "--max-delta", "256"}, {{"a.png", png}}, 2,
       {"rotviz: error: diff: --max-delta must be an integer from 0 to 255 (got \"256\")"}},
      // -- ffmpeg --------------------------------------------------------------------------------
      {"FfmpegMissing", animate({"-o", "{dir}/out", "--video", "{dir}/v.mp4"}), {}, 1,
       {"--video: ffmpeg is not on PATH", "no frame was drawn"}, {"PATH={dir}/empty_bin"},
       [](const fs::path& d) {
         fs::create_directory(d / "empty_bin");
         return true;
       }},
      {"FfmpegFailing", animate({"-o", "{dir}/out", "--video", "{dir}/v.mp4"}),
       {{"bin/ffmpeg", "#!/bin/sh\necho 'frame_%04d.png: something went wrong' >&2\necho 'Conversion failed!' >&2\nexit 1\n"}},
       1, {"--video: ffmpeg failed (exit status 1) making {dir}/v.mp4: Conversion failed!"}, {"PATH={dir}/bin:/usr/bin:/bin"},
       [](const fs::path& d) { return chmod_to(d / "bin/ffmpeg", fs::perms(0755)); }, {}, /*frames_may_stay=*/true},
      {"VideoFolderMissing", animate({"-o", "{dir}/out", "--video", "{dir}/no_such_dir/v.mp4"}), {}, 2,
       {"--video: the folder {dir}/no_such_dir does not exist"}},
      // -- issue 13: nesting (toml++ parses each level by recursion) --------------------------
      {"DeeplyNestedTableHeader", render_scene(), {{"bad.toml", "[" + dotted(40000) + "]\n"}}, 2,
       {"{dir}/bad.toml:1: the scene nests deeper than 64 levels"}},
      {"DeeplyNestedArrayOfTables", render_scene(), {{"bad.toml", "[[" + dotted(40000) + "]]\n"}}, 2,
       {"{dir}/bad.toml:1: the scene nests deeper than 64 levels"}},
      {"DeeplyNestedDottedKey", render_scene(), {{"bad.toml", "\n" + dotted(40000) + " = 1\n"}}, 2,
       {"{dir}/bad.toml:2: the scene nests deeper than 64 levels"}},
      {"DeeplyNestedArray", render_scene(), {{"bad.toml", nested("point = ", "[", "1", "]", 40000)}}, 2,
       {"{dir}/bad.toml:1: the scene nests deeper than 64 levels"}},
      {"DeeplyNestedMultiLineArray", render_scene(), {{"bad.toml", nested("point = ", "[\n", "1", "]", 40000)}}, 2,
       {"the scene nests deeper than 64 levels"}},
      {"DeeplyNestedInlineTable", render_scene(), {{"bad.toml", nested("x = ", "{a=", "1", "}", 40000)}}, 2,
       {"{dir}/bad.toml:1: the scene nests deeper than 64 levels"}},
      {"NestedDottedKeysInInlineTables", render_scene(), {{"bad.toml", nested("x = ", "{a.a.a.a=", "1", "}", 20)}}, 2,
       {"{dir}/bad.toml:1: the scene nests deeper than 64 levels"}},
      // -- issue 13: float keys given integers above 2^53 (were "bad optional access") -------------
      {"HugeIntegerForFloatKey", render_scene(), {{"bad.toml", "[camera]\nazimuth = 9007199254740993\n"}}, 2,
       {"{dir}/bad.toml:2: camera.azimuth: must be in [-360, 360], got 9.0072e+15"}},
      {"HugeIntegerInPoint", render_scene(), {{"bad.toml", "point = [9007199254740993, 0, 0]\n"}}, 2,
       {"{dir}/bad.toml:1: point: must be in [-1e+06, 1e+06]"}},
      {"HugeIntegerForAngle", render_scene(), {{"bad.toml", "[rotation]\naxis = [0,0,1]\nangle = -9223372036854775807\n"}}, 2,
       {"{dir}/bad.toml:3: rotation.angle: must be in [-1e+06, 1e+06]"}},
      // -- issue 13: outputs that are not regular files, or are inputs -----------------------------
      {"RenderOutputIsDevNull", render({"--width", "16", "--height", "16", "-o", "/dev/null"}), {}, 2,
       {"-o: /dev/null exists and is a character device; rotviz replaces only regular files"}},
      {"RenderOutputIsAFifo", render({"--width", "16", "--height", "16", "-o", "{dir}/fifo"}), {}, 2,
       {"-o: {dir}/fifo exists and is a FIFO"}, {}, [](const fs::path& d) { return make_fifo(d / "fifo"); }},
      {"RenderOverItsOwnScene", {"render", "-q", "{dir}/s.toml", "-o", "{dir}/s.toml"}, {{"s.toml", kSmall}}, 2,
       {"-o: {dir}/s.toml is an input of this run"}},
      {"RenderOverItsOwnMesh", {"render", "-q", "{dir}/s.toml", "-o", "{dir}/m.obj"},
       {{"s.toml", kMeshScene}, {"m.obj", kTriangle}}, 2, {"-o: {dir}/m.obj is an input of this run"}},
      {"RenderOverAHardLinkOfItsScene", {"render", "-q", "{dir}/s.toml", "-o", "{dir}/t.png"}, {{"s.toml", kSmall}}, 2,
       {"-o: {dir}/t.png is the same file as the input {dir}/s.toml"}, {},
       [](const fs::path& d) {
         fs::create_hard_link(d / "s.toml", d / "t.png");
         return true;
       }},
      {"RenderOutputEmpty", render({"-o", ""}), {}, 2, {"-o: the path is empty"}},
      {"AnimateOutputEmpty", {"animate", "-q", "-o", ""}, {}, 2, {"-o: the path is empty"}},
      {"RenderOutputPathTooLong", render({"-o", "{dir}/" + std::string(4540, 'a')}), {}, 2,
       {"-o: the path \"", "bytes long, more than the 4095 the system allows"}},
      {"RenderOutputNameTooLong", render({"-o", "{dir}/" + std::string(300, 'a') + ".png"}), {}, 2,
       {"-o: the name \"", "is 304 bytes long, more than the 255 a file name may have"}},
      {"DiffOutOverItsInput", {"diff", "{dir}/a.png", "{dir}/b.png", "--out", "{dir}/b.png"}, {{"a.png", png}, {"b.png", png}},
       2, {"rotviz: error: diff: --out: {dir}/b.png is an input of this run"}},
      {"DiffOutIsAFifo", {"diff", "{dir}/a.png", "{dir}/a.png", "--out", "{dir}/fifo"}, {{"a.png", png}}, 2,
       {"rotviz: error: diff: --out: {dir}/fifo exists and is a FIFO"}, {}, [](const fs::path& d) { return make_fifo(d / "fifo"); }},
      {"DiffOutIsDevNull", {"diff", "{dir}/a.png", "{dir}/a.png", "--out", "/dev/null"}, {{"a.png", png}}, 2,
       {"rotviz: error: diff: --out: /dev/null exists and is a character device"}},
      {"VideoIsAFolder", animate({"-o", "{dir}/out", "--video", "{dir}/v.mp4"}), {{"v.mp4/keep", ""}}, 2,
       {"--video: {dir}/v.mp4 exists and is a folder"}},
      {"VideoIsAFifo", animate({"-o", "{dir}/out", "--video", "{dir}/v.mp4"}), {}, 2, {"--video: {dir}/v.mp4 exists and is a FIFO"},
       {}, [](const fs::path& d) { return make_fifo(d / "v.mp4"); }},
      {"ManifestIsAFolder", animate({"-o", "{dir}/out"}), {{"out/manifest.json/keep", ""}}, 2,
       {"-o: {dir}/out/manifest.json exists and is a folder"}},
      {"FrameIsAFifo", animate({"-o", "{dir}/out"}), {{"out/keep", ""}}, 2, {"-o: {dir}/out/frame_0001.png exists and is a FIFO"},
       {}, [](const fs::path& d) { return make_fifo(d / "out/frame_0001.png"); }},
      {"AnimateOverItsOwnScene", animate({"{dir}/out/frame_0000.png", "-o", "{dir}/out"}), {{"out/frame_0000.png", kSmall}}, 2,
       {"-o: {dir}/out/frame_0000.png is an input of this run"}},
      // -- issue 13: meshes counted as tinyobjloader parses them; numbers it would change ----------
      {"MeshCrOnlyBeyondTheVertexLimit", render_scene(),
       {{"bad.toml", kMeshScene}, {"m.obj", "v 0 0 0\rv 1 0 0\rv 1 1 0\rv 0 1 0\rf 1 2 3 4\r"}}, 2,
       {"{dir}/bad.toml:2: body.mesh: ", "has 4 vertices (the limit is 3 mesh vertices"}, {"ROTVIZ_MAX_MESH_VERTICES=3"}},
      {"MeshCrOnlyFaceWithTooManyCorners", render_scene(), {{"bad.toml", kMeshScene}, {"m.obj", [] {
         std::string obj = polygon_obj(300);
         std::replace(obj.begin(), obj.end(), '\n', '\r');
         return obj;
       }()}},
       2, {"{dir}/bad.toml:2: body.mesh: ", "m.obj:301: a face with 300 corners, more than the 256"}},
      {"MeshMixedLineEndsTriangleLimit", render_scene(),
       {{"bad.toml", kMeshScene}, {"m.obj", "v 0 0 0\r\nv 1 0 0\rv 1 1 0\nv 0 1 0\rf 1 2 3\rf 1 3 4\r\n"}}, 2,
       {"has 2 triangles (the limit is 1 mesh triangles"}, {"ROTVIZ_MAX_MESH_TRIANGLES=1"}},
      {"MeshNanVertex", render_scene(), {{"bad.toml", kMeshScene}, {"m.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"}}, 2,
       {"{dir}/bad.toml:2: body.mesh: ", "m.obj:2: has a vertex that is not finite or not a number: \"nan\""}},
      {"MeshInfVertex", render_scene(), {{"bad.toml", kMeshScene}, {"m.obj", "v inf 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"}}, 2,
       {"m.obj:1: has a vertex that is not finite or not a number: \"inf\""}},
      {"MeshWordVertex", render_scene(), {{"bad.toml", kMeshScene}, {"m.obj", "v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n"}}, 2,
       {"m.obj:2: has a vertex that is not finite or not a number: \"zero\""}},
      {"MeshVertexWithTwoCoordinates", render_scene(), {{"bad.toml", kMeshScene}, {"m.obj", "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"}},
       2, {"m.obj:1: a vertex needs 3 coordinates"}},
      {"MeshIndexBeyondAnInt", render_scene(),
       {{"bad.toml", kMeshScene}, {"m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n"}}, 2,
       {"m.obj:4: a face index \"99999999999999999999\" is not a whole number"}},
      {"MeshIndexZero", render_scene(), {{"bad.toml", kMeshScene}, {"m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"}}, 2,
       {"m.obj:4: a face index \"0\" is not a whole number"}},
      {"MeshNormalIndexBeyondAnInt", render_scene(),
       {{"bad.toml", kMeshScene}, {"m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//4294967297 2 3\n"}}, 2,
       {"m.obj:4: a face index \"1//4294967297\""}},
      {"MeshAbsurdIndexNamesItsLine", render_scene(), {{"bad.toml", kMeshScene}, {"m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 99\n"}},
       2, {"m.obj:5: has a face with vertex index 99 but only 3 vertices"}},
      // -- issue 13: fonts (in a mount namespace of the child's own) --------------------------------
      {"FontIsEmpty", render({"--width", "64", "--height", "36"}), {}, 1,
       {"cannot use the overlay font " ROTVIZ_FONT_SANS ": the file is empty", "dpkg -S " ROTVIZ_FONT_SANS},
       {}, may_unshare_mounts, [] { break_the_font(false); }},
      // (A missing DejaVu Sans is no error: the panel is set in the label font, and fontconfig
      // offers another file for a character the label font lacks.)
      // -- issue 11: the label font (--label-font, [style] label_typeface) ---------------------------
      {"LabelFontFileIsMissing", render({"--label-font", "{dir}/none.otf"}), {}, 1,
       {"label font \"{dir}/none.otf\": the file is missing"}},
      {"LabelFontFileIsEmpty", render({"--label-font", "{dir}/empty.otf"}), {{"empty.otf", ""}}, 1,
       {"label font \"{dir}/empty.otf\": the file is empty"}},
      {"LabelFontFileIsNotAFont", render({"--label-font", "{dir}/junk.ttf"}), {{"junk.ttf", "no font here\n"}}, 1,
       {"label font \"{dir}/junk.ttf\": the file is not a font FreeType can read"}},
      {"LabelFontFileIsNotAFontInAPdf", render({"--label-font", "{dir}/junk.ttf", "-o", "{dir}/out.pdf"}),
       {{"junk.ttf", "no font here\n"}}, 1, {"label font \"{dir}/junk.ttf\": the file is not a font FreeType can read"}},
      {"LabelFontFamilyIsUnknown", render({"--label-font", "No Such Family"}), {}, 1,
       {"label font \"No Such Family\": fontconfig has no such family (looked in ", "fc-list"}},
      {"LabelFontIsEmpty", render({"--label-font", ""}), {}, 2, {"--label-font: the name is empty"}},
      // The default label font missing is no longer an error: the labels fall back to an installed
      // serif italic with one warning (tests/package/deb_test.sh draws that way with STIX hidden).
      // -- fonts, golden outputs and TeX as untrusted input -------------------------------------------
      {"LabelFontType1File", render({"--label-font", kType1Font}), {}, 1,
       {std::string("label font \"") + kType1Font + "\": the file is a Type 1 font, not TrueType or OpenType"}, {},
       [](const fs::path&) { return fs::exists(kType1Font); }},
      {"LabelFontCmapPastTheEnd", render_scene(), {{"bad.toml", kLabelFontScene}, {"bad.ttf", corrupt_font("cmap", 0x7FFFFFF0u)}}, 1,
       {"{dir}/bad.ttf"}},
      {"LabelFontLocaPastTheEnd", render_scene(), {{"bad.toml", kLabelFontScene}, {"bad.ttf", corrupt_font("loca", 0x7FFFFFF0u)}}, 1,
       {"{dir}/bad.ttf"}},
      {"LabelFontCmapPastTheEndAnimate", animate({"{dir}/bad.toml", "-o", "{dir}/out"}),
       {{"bad.toml", kLabelFontScene}, {"bad.ttf", corrupt_font("cmap", 0x7FFFFFF0u)}}, 1, {"{dir}/bad.ttf"}},
      {"LabelFontLocaPastTheEndGolden", {"golden", "update", "{dir}/bad.toml", "--goldens", "{dir}/g", "-q"},
       {{"bad.toml", kLabelFontScene}, {"bad.ttf", corrupt_font("loca", 0x7FFFFFF0u)}}, 2, {"{dir}/bad.ttf"}},
      // ImGui sizes a font by its line: a line of 37 units of 2048 made every glyph huge (a crash
      // in ImGui's FreeType builder, found by fuzz_font); one line naming the file, at once.
      {"LabelFontWithAThinLine", render_scene(),
       {{"bad.toml", kLabelFontScene}, {"bad.ttf", corrupt_font("hhea", (20u << 16) | 0xFFEFu, 4)}}, 1,
       {"{dir}/bad.ttf: its line (ascender − descender) is 0.0181 em: a corrupt font"}},
      {"LabelFontWithAThinLineAnimate", animate({"{dir}/bad.toml", "-o", "{dir}/out"}),
       {{"bad.toml", kLabelFontScene}, {"bad.ttf", corrupt_font("hhea", (20u << 16) | 0xFFEFu, 4)}}, 1,
       {"{dir}/bad.ttf: its line (ascender − descender) is 0.0181 em"}},
      {"LabelFontOfALaterSceneIsMissing", {"render", "-q", "{dir}/a.toml", "{dir}/b.toml", "-o", "{dir}/figs/"},
       {{"a.toml", kStillScene}, {"b.toml", "[style]\nlabel_typeface = \"none.otf\"\n"}}, 1,
       {"label font \"{dir}/none.otf\": the file is missing"}},
      {"GoldenUpdateWritesThroughNoSymlink", {"golden", "update", "{dir}/s.toml", "--goldens", "{dir}/g", "-q"},
       {{"s.toml", kStillScene}, {"elsewhere/s.png", png}}, 2,
       {"--goldens: {dir}/g/s.png is a symbolic link"}, {},
       [](const fs::path& d) {
         fs::create_directories(d / "g");
         fs::create_symlink("../elsewhere/s.png", d / "g" / "s.png");
         return true;
       }},
      {"GoldenUpdateFollowsNoSymlinkedFolder", {"golden", "update", "{dir}/anim.toml", "--goldens", "{dir}/g", "-q"},
       {{"anim.toml", "[output]\nwidth = 64\nheight = 36\n[animation]\nframes = 2\n"}, {"elsewhere/frame_0000.png", png}}, 2,
       {"--goldens: {dir}/g/anim is a symbolic link"}, {},
       [](const fs::path& d) {
         fs::create_directories(d / "g");
         fs::create_directory_symlink("../elsewhere", d / "g" / "anim");
         return true;
       }},
      {"DiffJunitIsAGolden", {"diff", "{dir}/g", "{dir}/a", "--junit", "{dir}/g/b.png"}, {{"g/b.png", png}, {"a/b.png", png}}, 2,
       {"--junit {dir}/g/b.png: overlaps the golden folder"}},
      {"DiffJunitIsAnActual", {"diff", "{dir}/g", "{dir}/a", "--junit", "{dir}/a/b.png"}, {{"g/b.png", png}, {"a/b.png", png}}, 2,
       {"--junit {dir}/a/b.png: overlaps the actual folder"}},
      {"DiffOutIsTheGoldenFolder", {"diff", "{dir}/g", "{dir}/a", "--out", "{dir}/g"}, {{"g/b.png", png}, {"a/b.png", png}}, 2,
       {"--out {dir}/g: overlaps the golden folder"}},
      {"DiffReportHoldsTheGoldens", {"diff", "{dir}/g", "{dir}/a", "--report", "{dir}"}, {{"g/b.png", png}, {"a/b.png", png}}, 2,
       {"--report {dir}: overlaps the golden folder"}},
      {"GoldenCheckJunitIsTheScene", {"golden", "check", "-q", "{dir}/s.toml", "--goldens", "{dir}/g", "--junit", "{dir}/s.toml"},
       {{"s.toml", kStillScene}, {"g/s.png", png}}, 2, {"--junit", "{dir}/s.toml", "an input of this run"}},
      {"LatexNameWithTexCommands", render({"--latex", "-o", "{dir}/a\\input{x}.pdf"}), {}, 2,
       {"--latex: a\\input{x}.pdf: the PDF's name holds characters TeX would read as commands"}},
      {"LatexNameWithALineBreak", render({"--latex", "-o", "{dir}/a\n\\input{x}.pdf"}), {}, 2,
       {"--latex: a\\n\\input{x}.pdf: the PDF's name holds characters TeX would read as commands"}},
      {"SceneLabelTypefaceOutsideItsFolder", render_scene(), {{"bad.toml", "[style]\nlabel_typeface = \"/etc/x.otf\"\n"}}, 2,
       {"{dir}/bad.toml:2: ", "--allow-path"}},
      {"SceneVectorDecorationIsUnknown", render_scene(), {{"bad.toml", "[style]\nvector_decoration = \"arrows\"\n"}}, 2,
       {"{dir}/bad.toml:2: ", "vector_decoration"}},
      {"VectorDecorationIsUnknown", render({"--vector-decoration", "arrows"}), {}, 2,
       {"--vector-decoration: unknown decoration \"arrows\" (plain, arrow or bold)"}},
      // -- issue 13: numbers on the command line: one grammar --------------------------------------
      {"EmptyWidthFlag", render({"--width", ""}), {}, 2, {"--width: must be a whole decimal number, got \"\""}},
      {"EmptySupersampleFlag", render({"--supersample", ""}), {}, 2, {"--supersample: must be a whole decimal number"}},
      {"EmptyAzimuthFlag", render({"--azimuth", ""}), {}, 2, {"--azimuth: must be a finite decimal number, got \"\""}},
      {"EmptyFpsFlag", animate({"-o", "{dir}/out", "--fps", ""}), {}, 2, {"--fps: must be a finite decimal number, got \"\""}},
      {"EmptyFrameCountFlag", {"animate", "-q", "-o", "{dir}/out", "--frames-count", ""}, {}, 2,
       {"--frames-count: must be a whole decimal number, got \"\""}},
      {"HexFpsFlag", animate({"-o", "{dir}/out", "--fps", "0x10"}), {}, 2, {"--fps: must be a finite decimal number, got \"0x10\""}},
      {"HexWidthFlag", render({"--width", "0x10"}), {}, 2, {"--width: must be a whole decimal number, got \"0x10\""}},
      {"HugeArgumentIsCut", render({"--width", std::string(131000, '9')}), {}, 2,
       {"--width", "… (131000 bytes)"}},
      // Cut at a code point, never inside one (the message stays UTF-8): 30 φ of the 600.
      {"HugeNonAsciiArgumentIsCutAtACodePoint", render({"--width", repeated("φ", 600)}), {}, 2,
       {"got \"" + repeated("φ", 30) + "… (1200 bytes)\""}},
      {"LongNonAsciiNumberListIsCutAtACodePoint", render({"--matrix", "a" + repeated("φ", 100)}), {}, 2,
       {"--matrix: ", "\"a" + repeated("φ", 49) + "… (201 bytes)\""}},
      // -- issue 13: variables checked at the start, whatever the command --------------------------
      {"FrameLimitVariableZeroForRender", render({"--width", "16", "--height", "16"}), {}, 2,
       {"ROTVIZ_MAX_FRAMES=0: must be a whole number in 1..1000000"}, {"ROTVIZ_MAX_FRAMES=0"}},
      {"MeshLimitVariableBadForAnalyze", {"analyze"}, {}, 2, {"ROTVIZ_MAX_MESH_VERTICES=x: must be a whole number"},
       {"ROTVIZ_MAX_MESH_VERTICES=x"}},
      {"SceneLimitAboveThePngTextChunk", render({"--width", "16", "--height", "16"}), {}, 2,
       {"ROTVIZ_MAX_SCENE_BYTES=20000000: must be a whole number in 1..16777216"}, {"ROTVIZ_MAX_SCENE_BYTES=20000000"}},
      {"FfmpegStallVariableBad", animate({"-o", "{dir}/out", "--video", "{dir}/v.mp4"}), {}, 2,
       {"ROTVIZ_FFMPEG_STALL_SECONDS=0: must be a whole number of seconds"}, {"ROTVIZ_FFMPEG_STALL_SECONDS=0"}},
      {"AllowPathMissingWithoutScene", render({"--allow-path", "/nonexistent", "--width", "16", "--height", "16"}), {}, 2,
       {"--allow-path /nonexistent: not an existing folder"}},
      {"AllowPathMissingWithoutSceneAnimate", animate({"--allow-path", "/nonexistent", "-o", "{dir}/out"}), {}, 2,
       {"--allow-path /nonexistent: not an existing folder"}},
      // -- issue 13: standard output that cannot be written -----------------------------------------
      {"AnalyzeStdoutFull", {"analyze", "--json"}, {}, 1, {"cannot write to standard output: No space left on device"}, {}, {},
       stdout_to_dev_full},
      {"DiffStdoutFull", {"diff", "{dir}/a.png", "{dir}/a.png", "--json"}, {{"a.png", png}}, 2,
       {"rotviz: error: diff: cannot write to standard output: No space left on device"}, {}, {}, stdout_to_dev_full},
      // -- issue 13: diff reads a PNG's header first, streams the rest, refuses special files ------
      {"DiffFromDevZero", {"diff", "{dir}/a.png", "/dev/zero"}, {{"a.png", png}}, 2,
       {"rotviz: error: diff: is not a regular file (a character device)", "(/dev/zero)"}},
      {"DiffFromAFifo", {"diff", "{dir}/a.png", "{dir}/fifo"}, {{"a.png", png}}, 2,
       {"rotviz: error: diff: is not a regular file (a FIFO)", "({dir}/fifo)"}, {}, [](const fs::path& d) { return make_fifo(d / "fifo"); }},
      {"DiffHugeImageBeyondTheMemoryBudget", {"diff", "{dir}/a.png", "{dir}/b.png", "--out", "{dir}/d.png"},
       {{"a.png", with_size(png, 8000, 8000)}, {"b.png", png}}, 2,
       {"rotviz: error: diff: PNG is 8000x8000: decoding it needs 256 MB, more than the 16 MB", "ROTVIZ_MAX_MEMORY_MB", "{dir}/a.png"},
       {"ROTVIZ_MAX_MEMORY_MB=50"}},
      // -- issue 13: Mesa's shader-cache warning is not a second line ------------------------------
      {"UnusableShaderCacheStillOneLine", render({"--width", "320", "--height", "180", "-o", "{dir}/x.png"}), {}, 1,
       {"cannot write {dir}/x.png: File too large"}, {"XDG_CACHE_HOME=/dev/null"}, {}, limit_file_size},
      // -- issue 13: a stalled ffmpeg -----------------------------------------------------------
      {"FfmpegStalled", animate({"-o", "{dir}/out", "--video", "{dir}/v.mp4"}), {{"bin/ffmpeg", "#!/bin/sh\nexec sleep 600\n"}}, 1,
       {"--video: ffmpeg reported no progress for 1 s making {dir}/v.mp4 and was stopped"},
       {"PATH={dir}/bin:/usr/bin:/bin", "ROTVIZ_FFMPEG_STALL_SECONDS=1"},
       [](const fs::path& d) { return chmod_to(d / "bin/ffmpeg", fs::perms(0755)); }, {}, /*frames_may_stay=*/true},
  };
  return rows;
}

std::string substitute(std::string text, const fs::path& dir) {
  for (std::size_t at; (at = text.find("{dir}")) != std::string::npos;) text.replace(at, 5, dir.string());
  return text;
}

/// Every file under `dir` (relative paths), following no links.
std::set<std::string> files_under(const fs::path& dir) {
  std::set<std::string> out;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
    if (!it->is_directory() || it->is_symlink()) out.insert(fs::relative(it->path(), dir).string());
  }
  return out;
}

class BadInputCatalogue : public ::testing::TestWithParam<Row> {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rotviz_catalogue_" + std::to_string(::getpid()) + "_" + GetParam().name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    for (const char* mount_point : {"ro", "full"}) ::umount2((dir_ / mount_point).c_str(), MNT_DETACH);
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir_, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
      if (!it->is_symlink()) fs::permissions(it->path(), fs::perms::owner_all, fs::perm_options::add, ec);
    }
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

TEST_P(BadInputCatalogue, ExitCodeOneLineNamingItAndNothingLeft) {
  const Row& row = GetParam();
  for (const auto& [name, bytes] : row.files) {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << bytes;
  }
  if (row.prepare && !row.prepare(dir_)) {
    GTEST_SKIP() << "this machine does not let the test mount a tmpfs (needs CAP_SYS_ADMIN); the file-size-limit rows "
                    "cover a full disk everywhere";
  }
  const std::set<std::string> before = files_under(dir_);

  std::vector<std::string> args, env;
  for (const auto& a : row.args) args.push_back(substitute(a, dir_));
  for (const auto& e : row.env) env.push_back(substitute(e, dir_));
  const auto r = rotviz::test::run_rotviz(args, env, row.in_child);
  ASSERT_NE(r.exit_code, 125) << "the child could not drop its privileges or set its limit";

  EXPECT_EQ(r.exit_code, row.exit_code) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "not one line:\n" << r.err;
  EXPECT_TRUE(r.err.ends_with("\n")) << r.err;
  EXPECT_TRUE(rotviz::text::is_valid_utf8(r.err)) << "not UTF-8 (a name is shown with U+FFFD, a cut ends at a code point):\n" << r.err;
  const bool diff = !args.empty() && args[0] == "diff";
  const bool golden = !args.empty() && args[0] == "golden";
  EXPECT_TRUE(r.err.starts_with(diff ? "rotviz: error: diff: " : golden ? "rotviz golden: error: " : "rotviz: error: ")) << r.err;
  for (const auto& part : row.message) {
    const std::string expected = substitute(part, dir_);
    EXPECT_NE(r.err.find(expected), std::string::npos) << "expected \"" << expected << "\" in:\n" << r.err;
  }

  // Nothing left: the same files as before (a created, empty output folder is not a file).
  std::set<std::string> after = files_under(dir_);
  for (const auto& f : after) {
    EXPECT_EQ(fs::path(f).filename().string().find(".tmp."), std::string::npos) << "a temporary file is left: " << f;
  }
  if (row.frames_may_stay) {
    std::erase_if(after, [](const std::string& f) {
      const std::string name = fs::path(f).filename().string();
      return (name.starts_with("frame_") && name.ends_with(".png")) || name == "manifest.json";
    });
  }
  EXPECT_EQ(after, before) << "rotviz left files behind (or removed some)";
}

INSTANTIATE_TEST_SUITE_P(Rows, BadInputCatalogue, ::testing::ValuesIn(catalogue()),
                         [](const ::testing::TestParamInfo<Row>& info) { return info.param.name; });

// The neighbours of the rows that are not errors: what the hostile cases now do instead.
class HostileNeighbours : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rotviz_hostile_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& rel, const std::string& bytes) {
    fs::create_directories((dir_ / rel).parent_path());
    std::ofstream(dir_ / rel, std::ios::binary) << bytes;
  }
  fs::path dir_;
};

TEST_F(HostileNeighbours, GoldenUpdateRemovesOnlyWhatItsManifestLists) {
  write("photos.toml", kStillScene);
  for (const char* f : {"photos/holiday.png", "photos/sub/kid.png", "photos/manifest-2019.json", "photos/manifest.json"})
    write(f, png_bytes(4, 4));
  const auto r = rotviz::test::run_rotviz({"golden", "update", (dir_ / "photos.toml").string(), "--goldens", dir_.string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "photos.png"));
  // photos/manifest.json is not a manifest rotviz wrote (no frames list): nothing it names goes.
  for (const char* f : {"photos/holiday.png", "photos/sub/kid.png", "photos/manifest-2019.json"})
    EXPECT_TRUE(fs::exists(dir_ / f)) << f << " was removed";
}

TEST_F(HostileNeighbours, GoldenUpdateRemovesTheFramesItsOwnManifestListed) {
  write("anim.toml", "[output]\nwidth = 64\nheight = 36\n[animation]\nframes = 3\n");
  const auto first = rotviz::test::run_rotviz({"golden", "update", (dir_ / "anim.toml").string(), "--goldens", (dir_ / "g").string(), "-q"});
  ASSERT_EQ(first.exit_code, 0) << first.err;
  ASSERT_TRUE(fs::exists(dir_ / "g/anim/frame_0002.png"));
  write("g/anim/notes.png", png_bytes(4, 4));  // not listed: stays
  write("anim.toml", "[output]\nwidth = 64\nheight = 36\n[animation]\nframes = 2\n");
  const auto second = rotviz::test::run_rotviz({"golden", "update", (dir_ / "anim.toml").string(), "--goldens", (dir_ / "g").string()});
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_FALSE(fs::exists(dir_ / "g/anim/frame_0002.png")) << second.out;
  EXPECT_TRUE(fs::exists(dir_ / "g/anim/notes.png"));
}

TEST_F(HostileNeighbours, NamesThatAreNotUtf8AreShownWithReplacementCharacters) {
  const std::string name = "bad\xff\xfe.png";
  write("g/" + name, png_bytes(4, 4));
  write("a/" + name, png_bytes(4, 4));
  const auto r = rotviz::test::run_rotviz({"diff", (dir_ / "g").string(), (dir_ / "a").string(), "--json", "--junit",
                                           (dir_ / "j.xml").string(), "--report", (dir_ / "report").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);  // valid JSON: the bad bytes are U+FFFD
  EXPECT_NE(r.out.find("bad\xef\xbf\xbd\xef\xbf\xbd.png"), std::string::npos) << r.out;
  std::ifstream junit(dir_ / "j.xml");
  const std::string xml((std::istreambuf_iterator<char>(junit)), std::istreambuf_iterator<char>());
  EXPECT_NE(xml.find("bad\xef\xbf\xbd\xef\xbf\xbd.png"), std::string::npos) << xml;
  EXPECT_EQ(xml.find("\xff"), std::string::npos);
  const auto h = rotviz::test::run_rotviz({"golden", "hash", (dir_ / "g").string()});
  ASSERT_EQ(h.exit_code, 0) << h.err;
  EXPECT_NO_THROW((void)nlohmann::json::parse(h.out)) << h.out;
}

TEST_F(HostileNeighbours, ASceneNameCannotPutLiveTexIntoTheLatexFile) {
  const std::string scene = "x\n\\input{/etc/hostname}\n%.toml";
  write(scene, kStillScene);
  const auto r = rotviz::test::run_rotviz({"render", "-q", (dir_ / scene).string(), "--latex", "-o", (dir_ / "fig.pdf").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir_ / "fig.tex");
  std::string line;
  while (std::getline(in, line)) EXPECT_FALSE(line.starts_with("\\input")) << line;
}

/// `rotviz ARGS` with its standard output and error on a new pseudo-terminal (a user's terminal):
/// what it wrote there, and its exit code.
std::pair<std::string, int> run_on_a_terminal(const std::vector<std::string>& args) {
  int master = -1;
  const pid_t pid = ::forkpty(&master, nullptr, nullptr, nullptr);
  if (pid == 0) {
    std::vector<char*> argv{const_cast<char*>(ROTVIZ_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(ROTVIZ_BINARY, argv.data());
    ::_exit(127);
  }
  std::string out;
  char buf[4096];
  for (;;) {  // EIO once the child has exited and closed the terminal's other side
    const ssize_t n = ::read(master, buf, sizeof buf);
    if (n <= 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  ::close(master);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return {out, WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)};
}

// A figure is anyone's file: the scene it records may hold the sequences that retitle or clear
// a terminal. On a terminal `rotviz scene` shows them escaped, with a warning; into a pipe the
// recorded text goes unchanged (it remakes the figure).
TEST_F(HostileNeighbours, SceneShowsAFiguresControlCharactersEscapedOnATerminal) {
  // A crafted PNG: its rotviz:scene chunk holds raw ESC and BEL (a scene file cannot: TOML
  // refuses control characters, so `rotviz render` never records them).
  rotviz::render::image::PngEncodeOptions crafted;
  crafted.text = {{"rotviz:scene", "title = \"x\x1b]0;owned\x07\x1b[2J\"\n[output]\nwidth = 64\nheight = 36\n"}};
  const auto bytes = rotviz::render::image::encode_png(rotviz::render::image::Image(4, 4), crafted);
  write("evil.png", std::string(bytes.begin(), bytes.end()));
  const std::string png = (dir_ / "evil.png").string();

  const auto piped = rotviz::test::run_rotviz({"scene", "-q", png});
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_NE(piped.out.find("\x1b]0;owned\x07\x1b[2J"), std::string::npos) << "the pipe gets the recorded text as it is";

  const auto [shown, code] = run_on_a_terminal({"scene", png});
  EXPECT_EQ(code, 0) << shown;
  EXPECT_EQ(shown.find('\x1b'), std::string::npos) << "an escape sequence reached the terminal:\n" << shown;
  EXPECT_EQ(shown.find('\x07'), std::string::npos) << shown;
  EXPECT_NE(shown.find("x\\x1b]0;owned\\x07\\x1b[2J"), std::string::npos) << shown;
  EXPECT_NE(shown.find("control characters or bytes that are not UTF-8, shown escaped"), std::string::npos) << shown;
  // The rest of the scene reads as it was: newlines stay newlines on the terminal (its \r\n).
  EXPECT_NE(shown.find("width = 64"), std::string::npos) << shown;
}

TEST_F(HostileNeighbours, LabelFamiliesWithoutTheLabelLettersDraw) {
  // fonts-stix's symbol families have none of the label characters: ImGui crashed (exit 139).
  for (const char* family : {"STIXVariants", "STIXIntegralsD", "STIXNonUnicode", "STIXSizeOneSym"}) {
    const auto r = rotviz::test::run_rotviz(
        {"render", "-q", "--label-font", family, "--width", "160", "--height", "90", "-o", (dir_ / "x.png").string()});
    EXPECT_TRUE(r.exit_code == 0 || (r.exit_code == 1 && std::count(r.err.begin(), r.err.end(), '\n') == 1)) << family << ": " << r.err;
  }
}

// Huge numbers that are still a rotation are not errors, and must not turn into a wrong one: a
// Gibbs vector of 1e300 is a half turn; a quaternion of four 1e308 (its norm overflows a double)
// is 120° about (1, 1, 1) — it used to come out as the identity.
TEST(HugeButValidNumbers, AreTheRightRotation) {
  const auto q = rotviz::test::run_rotviz({"analyze", "--quaternion", "1e308,1e308,1e308,1e308", "--json"});
  ASSERT_EQ(q.exit_code, 0) << q.err;
  EXPECT_NEAR(nlohmann::json::parse(q.out)["angle_deg"].get<double>(), 120.0, 1e-9) << q.out;
  EXPECT_NEAR(nlohmann::json::parse(q.out)["axis"][0].get<double>(), 1 / std::sqrt(3.0), 1e-12) << q.out;
  const auto b = rotviz::test::run_rotviz({"analyze", "--gibbs", "1e300,1e300,0", "--json"});
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NEAR(nlohmann::json::parse(b.out)["angle_deg"].get<double>(), 180.0, 1e-9) << b.out;
}

// The table is the catalogue issue 5 asks for: every class it names has at least one row.
TEST(BadInputCatalogueCoverage, EveryClassOfTheIssueHasARow) {
  std::set<std::string> names;
  for (const Row& row : catalogue()) EXPECT_TRUE(names.insert(row.name).second) << "duplicate row " << row.name;
  const std::vector<std::vector<std::string>> classes{
      {"TomlUnclosedTable"}, {"UnknownKeyInTable"}, {"StringForNumber"}, {"NanInScene", "InfInScene", "HugePointInScene"},
      {"Reflection", "NotOrthogonal", "DeterminantZero"}, {"CayleyPathAtHalfTurnFlag"}, {"ZeroAxisScene"},
      {"EmptyScene", "BinaryScene"}, {"MissingMesh", "UnreadableMesh"}, {"MeshWithoutTriangles", "MeshWithAbsurdIndex"},
      {"WidthZeroFlag", "WidthBeyondTheLimitFlag"}, {"FrameCountZeroFlag", "FrameCountBeyondTheLimitFlag"},
      {"RenderOutputFolderMissing", "RenderOutputFolderNotWritable"}, {"RenderFileSizeLimit", "RenderFullDisk"},
      {"DiffNotAPng", "DiffTruncatedPng"}, {"FfmpegMissing", "FfmpegFailing"},
      {"LabelFontCmapPastTheEnd", "LabelFontLocaPastTheEnd", "LabelFontType1File", "LabelFontWithAThinLine"},
      {"HugeArgumentIsCut", "HugeNonAsciiArgumentIsCutAtACodePoint", "LongNonAsciiNumberListIsCutAtACodePoint"},
      {"GoldenUpdateWritesThroughNoSymlink", "GoldenUpdateFollowsNoSymlinkedFolder"},
      {"DiffJunitIsAGolden", "DiffOutIsTheGoldenFolder", "GoldenCheckJunitIsTheScene"},
      {"LatexNameWithTexCommands", "LatexNameWithALineBreak"}};
  for (const auto& group : classes) {
    for (const auto& name : group) EXPECT_TRUE(names.contains(name)) << name;
  }
}

}  // namespace
