// SPDX-License-Identifier: MIT
#include "rotviz/app/base/output_target.hpp"

#include "rotviz/text/utf8.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <climits>
#include <cstring>

#include "rotviz/app/base/errors.hpp"

namespace rotviz::app {

namespace fs = std::filesystem;

namespace {

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

std::string cut_for_message(std::string_view text, std::size_t max_bytes) { return rotviz::text::shortened(text, max_bytes, max_bytes); }

InputFile input_file_of(int fd, const fs::path& path) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) return {path, 0, 0};
  return {path, st.st_dev, st.st_ino};
}

void add_input_file(std::vector<InputFile>& inputs, const fs::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) inputs.push_back({path, st.st_dev, st.st_ino});
}

void check_path_length(const fs::path& path, std::string_view flag) {
  const std::string& text = path.native();
  if (text.empty()) throw UsageError(std::string(flag) + ": the path is empty");
  if (text.size() >= PATH_MAX) {
    throw UsageError(std::string(flag) + ": the path \"" + cut_for_message(text, 60) + "\" is " +
                     std::to_string(text.size()) + " bytes long, more than the " + std::to_string(PATH_MAX - 1) +
                     " the system allows");
  }
  for (const fs::path& part : path) {
    if (part.native().size() > NAME_MAX) {
      throw UsageError(std::string(flag) + ": the name \"" + cut_for_message(part.native(), 60) + "\" is " +
                       std::to_string(part.native().size()) + " bytes long, more than the " +
                       std::to_string(NAME_MAX) + " a file name may have");
    }
  }
}

void check_output_target(const fs::path& target, std::string_view flag, const std::vector<InputFile>& inputs) {
  check_path_length(target, flag);
  const std::string where = std::string(flag) + ": " + cut_for_message(target.native());
  struct stat st {};
  if (::lstat(target.c_str(), &st) != 0) return;  // absent (or its folder is: the caller says so)
  if (S_ISLNK(st.st_mode)) return;                 // the link is replaced; what it points to is not touched
  if (!S_ISREG(st.st_mode)) {
    throw UsageError(where + " exists and is " + kind_of(st.st_mode) +
                     "; rotviz replaces only regular files (remove it or choose another name)");
  }
  for (const InputFile& in : inputs) {
    if (in.device == st.st_dev && in.inode == st.st_ino) {
      throw UsageError(where + " is " + (in.path == target ? std::string("an input of this run")
                                                           : "the same file as the input " + in.path.string()) +
                       "; writing it would destroy that input (choose another name)");
    }
  }
}

}  // namespace rotviz::app
