// SPDX-License-Identifier: MIT
#include "rotviz/app/cli/cli_conventions.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <optional>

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

/// The environment variables of rotviz/app/base/limits.hpp, for the end of --help.
std::string limits_footer() {
  std::string text = "Limits (environment variables, a whole number each; README.md \"Limits\"):\n";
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
    sub->set_version_flag("--version", version);
    if (!sub->get_option_no_throw("--quiet")) {
      sub->add_flag("-q,--quiet")->description("print nothing on stderr on success (accepted by every subcommand)");
    }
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
