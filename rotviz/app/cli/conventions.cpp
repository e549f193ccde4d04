// SPDX-License-Identifier: MIT
#include "rotviz/app/cli/conventions.hpp"

#include <CLI/CLI.hpp>
#include <cctype>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/limits.hpp"
#include "rotviz/app/cli/suggest.hpp"
#include "rotviz/version.hpp"

namespace rotviz::app {
namespace {

std::vector<std::string> subcommand_names(const CLI::App& root) {
  std::vector<std::string> names;
  // The commands a user is offered: hidden ones (an empty group, such as `manpage`) are left out.
  for (const auto* sub : root.get_subcommands([](const CLI::App* s) { return !s->get_group().empty(); }))
    names.push_back(sub->get_name());
  return names;
}

const CLI::App* find_subcommand(const CLI::App& root, const std::string& name) {
  const auto found = root.get_subcommands([&](const CLI::App* sub) { return sub->get_name() == name; });
  return found.empty() ? nullptr : found.front();
}

std::vector<std::string> long_flags(const CLI::App& cmd) {
  std::vector<std::string> names;
  for (const auto* opt : cmd.get_options()) {
    for (const auto& n : opt->get_lnames()) names.push_back("--" + n);
  }
  return names;
}

/// What a flag's value is, as --help, the man page and the completion show it, by long name
/// (the same name for the same flag in every command); "command --flag" where one differs.
/// An enumerated flag names its values itself, at its definition ("light|dark"), next to the
/// code that checks them; so does a flag with CLI::IsMember.
const std::map<std::string, std::string>& value_names() {
  static const std::map<std::string, std::string> names = {
      {"--output", "FILE"}, {"animate --output", "DIR"}, {"--point", "X,Y,Z"}, {"--axis", "X,Y,Z"},
      {"--angle", "ANGLE"}, {"--matrix", "MATRIX"}, {"--gibbs", "X,Y,Z"}, {"--quaternion", "W,X,Y,Z"},
      {"--rotvec", "X,Y,Z"}, {"--euler", "ORDER:A,B,C"}, {"--tolerance", "TOL"}, {"--width", "PX"},
      {"--height", "PX"}, {"--supersample", "N"}, {"--azimuth", "DEG"}, {"--elevation", "DEG"},
      {"--report", "DIR"}, {"--out", "FILE"}, {"golden check --out", "DIR"}, {"--max-rms", "RMS"},
      {"--max-pixels", "PERCENT"}, {"--max-delta", "LEVELS"}, {"--junit", "FILE"}, {"--hashes", "FILE"},
      {"--video", "FILE"}, {"--steps", "N"}, {"--shard", "K/N"}, {"--port", "PORT"}, {"--host", "ADDRESS"},
      {"--layout", "FILE"}, {"--goldens", "DIR"}, {"--frames-count", "N"}, {"--frames", "A:B"},
      {"--fps", "FPS"}, {"--export", "DIR"}};
  return names;
}

/// CLI11's own labels of a value's C++ type ("INT", "FLOAT", "TEXT", …), which say nothing to a user.
bool is_type_label(const std::string& name) {
  static const std::set<std::string> labels = {"TEXT", "INT", "UINT", "FLOAT", "NUMBER", "BOOLEAN", "CHAR", "ENUM", ""};
  return labels.contains(name);
}

/// "{png,pdf,svg}" (CLI::IsMember's description) → "png|pdf|svg"; "" for any other description.
std::string member_values(std::string description) {
  if (description.size() < 2 || description.front() != '{' || description.back() != '}') return "";
  description = description.substr(1, description.size() - 2);
  for (char& c : description) if (c == ',') c = '|';
  return description;
}

/// Gives every option of `cmd` (and of its subcommands) its value name, and drops the validators'
/// type descriptions ("INT:INT", "FLOAT:NUMBER") from --help: the description says the range.
void name_values(CLI::App& cmd, const std::string& path) {
  for (CLI::Option* opt : cmd.get_options([](const CLI::Option*) { return true; })) {
    if (opt->get_expected_max() == 0) continue;  // a flag: no value
    std::string from_validator;
    for (int i = 0;; ++i) {
      CLI::Validator* v = nullptr;
      try {
        v = opt->get_validator(i);
      } catch (const CLI::OptionNotFound&) {
        break;
      }
      if (from_validator.empty()) from_validator = member_values(v->get_description());
      v->description("");
    }
    const std::string own = opt->get_type_name();  // without the validators now
    std::string name = own;
    if (!from_validator.empty()) {
      name = from_validator;
    } else if (!opt->get_lnames().empty()) {
      const std::string flag = "--" + opt->get_lnames().front();
      const auto& names = value_names();
      if (const auto it = names.find(path + " " + flag); it != names.end()) name = it->second;
      else if (const auto at = names.find(flag); at != names.end() && is_type_label(own)) name = at->second;
      else if (is_type_label(own)) {
        name = flag.substr(2);
        for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      }
    } else if (is_type_label(own)) {
      name = "";  // a positional: its name says it ("scenes ..." rather than "scenes TEXT ...")
    }
    opt->type_name(name);
  }
  for (CLI::App* sub : cmd.get_subcommands([](const CLI::App*) { return true; }))
    name_values(*sub, (path.empty() ? "" : path + " ") + sub->get_name());
}

/// The environment variables of rotviz/app/base/limits.hpp, for the end of --help.
std::string limits_footer() {
  std::string text = "Limits (environment variables, a whole number each; rotviz(1), ENVIRONMENT):\n";
  for (const Limit* l : {&limits::kPixels, &limits::kFrames, &limits::kSceneBytes, &limits::kMeshBytes,
                         &limits::kMeshVertices, &limits::kMeshTriangles}) {
    char line[256];
    std::snprintf(line, sizeof line, "  %-26s %s: default %lld, at most %lld\n", l->env, l->what,
                  static_cast<long long>(l->fallback), static_cast<long long>(l->ceiling));
    text += line;
  }
  text += "  " + std::string(limits::kMemoryEnv) + std::string(26 - std::string(limits::kMemoryEnv).size(), ' ') +
          " memory of one frame in MB: default MemAvailable of /proc/meminfo";
  return text;
}

}  // namespace

void add_cli_conventions(CLI::App& root, Action& action) {
  const std::string version = std::string("rotviz ") + kVersion;
  const std::string footer = limits_footer();
  for (auto* sub : root.get_subcommands([](const CLI::App*) { return true; })) {
    const std::string name = sub->get_name();
    if (name == "render" || name == "animate")  // after the command's own examples
      sub->footer(sub->get_footer().empty() ? footer : sub->get_footer() + "\n\n" + footer);
  }
  root.footer("Run `rotviz help COMMAND` (or rotviz COMMAND --help) for a subcommand's flags.\n\n" + footer);

  auto topic = std::make_shared<std::string>();
  auto* help = root.add_subcommand("help", "Print the help of rotviz or of one subcommand");
  help->footer("Examples:\n  rotviz help                                       the commands\n"
               "  rotviz help render                                the flags of render");
  help->add_option("command", *topic, "a subcommand (analyze, render, animate, diff, scene)");
  help->set_version_flag("--version", version);
  help->callback([&root, &action, topic] {
    action = [&root, topic] {
      if (topic->empty() || *topic == "help") {
        // Not root.help(): once a subcommand is parsed (help itself) CLI11 prints that one's help.
        std::printf("%s", root.get_formatter()->make_help(&root, root.get_name(), CLI::AppFormatMode::Normal).c_str());
        return kExitOk;
      }
      const CLI::App* sub = find_subcommand(root, *topic);
      if (!sub) {
        const auto near = nearest_name(*topic, subcommand_names(root));
        throw UsageError("help: no subcommand \"" + *topic + "\"" + (near ? "; did you mean '" + *near + "'?" : "") +
                         " (see rotviz --help)");
      }
      std::printf("%s", sub->help(root.get_name()).c_str());
      return kExitOk;
    };
  });
}

std::optional<std::string> unknown_subcommand(const CLI::App& root, int argc, const char* const* argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;
    if (arg.empty() || arg[0] == '-') continue;  // root flags (--version, --help)
    if (find_subcommand(root, arg)) return std::nullopt;
    std::string known;
    for (const auto& name : subcommand_names(root)) known += (known.empty() ? "" : ", ") + name;
    const auto near = nearest_name(arg, subcommand_names(root));
    return "unknown subcommand \"" + arg + "\"" + (near ? "; did you mean '" + *near + "'?" : " (one of: " + known + ")");
  }
  return std::nullopt;
}

void name_flag_values(CLI::App& root) { name_values(root, ""); }

void add_common_flags(CLI::App& root) {
  const std::string version = std::string("rotviz ") + kVersion;
  // Every subcommand at every depth (golden hash too) takes --version and -q; one whose own
  // --quiet is missing prints nothing on stderr on success anyway.
  const std::function<void(CLI::App&)> everywhere = [&](CLI::App& app) {
    for (auto* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      sub->set_version_flag("--version", version);
      if (!sub->get_option_no_throw("--quiet")) {
        sub->add_flag("-q,--quiet")->description("print nothing on stderr on success (accepted by every subcommand)");
      }
      everywhere(*sub);
    }
  };
  everywhere(root);
}

std::string help_hint(const CLI::App& root, int argc, const char* const* argv) {
  std::string path;
  const CLI::App* at = &root;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;
    if (arg.empty() || arg[0] == '-') continue;
    const CLI::App* sub = find_subcommand(*at, arg);
    if (!sub) {
      if (at == &root) continue;  // a word before any subcommand: not one of ours
      break;                      // a value or positional of the subcommand: the path is complete
    }
    path += " " + arg;
    at = sub;
  }
  return " (see " + root.get_name() + path + " --help)";
}

std::string typo_hint(const CLI::App& root, int argc, const char* const* argv) {
  const CLI::App* sub = nullptr;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;
    if (!sub) {
      if (arg.empty() || arg[0] == '-') continue;
      sub = find_subcommand(root, arg);
      if (!sub) return "";
      continue;
    }
    if (arg.rfind("--", 0) != 0) continue;
    const std::string name = arg.substr(0, arg.find('='));
    if (sub->get_option_no_throw(name)) continue;
    const auto near = nearest_name(name, long_flags(*sub));
    return near ? "; did you mean '" + *near + "'?" : "";
  }
  return "";
}

}  // namespace rotviz::app
