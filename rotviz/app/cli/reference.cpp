// SPDX-License-Identifier: MIT
#include "rotviz/app/cli/reference.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <memory>
#include <sstream>
#include <vector>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/limits.hpp"
#include "rotviz/version.hpp"

namespace rotviz::app {
namespace {

/// Visible subcommands (a hidden one has an empty group), in the order of --help.
std::vector<const CLI::App*> visible_commands(const CLI::App& app) {
  return app.get_subcommands([](const CLI::App* sub) { return !sub->get_group().empty(); });
}

std::vector<const CLI::Option*> visible_options(const CLI::App& app, bool positional) {
  return app.get_options([positional](const CLI::Option* opt) {
    return !opt->get_group().empty() && opt->get_positional() == positional;
  });
}

/// A flag expects no value (CLI11 2.1 gives flags a type size of 1 too, so that is no test).
bool takes_value(const CLI::Option* opt) { return opt->get_expected_max() > 0; }

/// Text for roff: backslashes escaped, a line that would start with a control character guarded.
std::string roff(const std::string& text) {
  std::string out;
  bool line_start = true;
  for (const char c : text) {
    if (line_start && (c == '.' || c == '\'')) out += "\\&";
    if (c == '\\') out += "\\e";
    else if (c == '-') out += "\\-";
    else out += c;
    line_start = c == '\n';
  }
  return out;
}

/// "-o,--output" → "\fB\-o\fR, \fB\-\-output\fR \fIFILE\fR".
std::string option_heading(const CLI::Option* opt) {
  std::string out;
  for (const auto& s : opt->get_snames()) out += (out.empty() ? "" : ", ") + std::string("\\fB\\-") + roff(s) + "\\fR";
  for (const auto& l : opt->get_lnames()) out += (out.empty() ? "" : ", ") + std::string("\\fB\\-\\-") + roff(l) + "\\fR";
  if (takes_value(opt)) {
    const std::string type = opt->get_type_name().empty() ? "VALUE" : opt->get_type_name();
    out += " \\fI" + roff(type) + "\\fR";
    if (opt->get_expected_max() > 1) out += " ...";
  }
  return out;
}

std::string positional_usage(const CLI::Option* opt) {
  std::string name = opt->get_name(true, false);
  if (opt->get_expected_max() > 1) name += "...";
  return opt->get_required() ? name : "[" + name + "]";
}

void man_options(std::ostringstream& out, const CLI::App& app) {
  for (const auto* opt : visible_options(app, true))
    out << ".TP\n\\fI" << roff(opt->get_name(true, false)) << "\\fR\n" << roff(opt->get_description()) << "\n";
  std::vector<std::string> groups;
  for (const auto* opt : visible_options(app, false))
    if (std::find(groups.begin(), groups.end(), opt->get_group()) == groups.end()) groups.push_back(opt->get_group());
  for (const auto& group : groups) {
    if (groups.size() > 1) out << ".PP\n\\fI" << roff(group) << ":\\fR\n";
    for (const auto* opt : visible_options(app, false)) {
      if (opt->get_group() != group) continue;
      out << ".TP\n" << option_heading(opt) << "\n" << roff(opt->get_description());
      if (!opt->get_default_str().empty()) out << " (default: " << roff(opt->get_default_str()) << ")";
      out << "\n";
    }
  }
}

/// A --help footer, kept as written: examples line up in columns. The ROTVIZ_* limits that
/// --help appends (rotviz/app/cli/conventions.cpp) are left out: ENVIRONMENT lists them.
void man_footer(std::ostringstream& out, const CLI::App& app) {
  std::string footer = app.get_footer();
  if (const auto limits = footer.find("Limits (environment variables"); limits != std::string::npos) footer.erase(limits);
  while (!footer.empty() && footer.back() == '\n') footer.pop_back();
  if (footer.empty()) return;
  out << ".PP\n.nf\n" << roff(footer) << "\n.fi\n";
}

std::string space_joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

/// An enumerated value name ("light|dark", "png|pdf|svg") as its words; empty for a placeholder
/// ("PX", "NAME|FILE"), whose value is a file name or free text.
std::vector<std::string> choices(const CLI::Option* opt) {
  const std::string name = opt->get_type_name();
  std::vector<std::string> words;
  std::string word;
  for (const char c : name + "|") {
    if (c != '|') {
      if (!(std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
        return {};
      word += c;
    } else if (word.empty()) {
      return {};
    } else {
      words.push_back(word);
      word.clear();
    }
  }
  return words.size() >= 2 ? words : std::vector<std::string>{};
}

/// What a shell completes for one command path ("render", "golden check"), read off its CLI11 tree.
struct Completion {
  std::string path;                 ///< "" for rotviz itself
  std::string description;
  std::vector<std::string> words;   ///< its subcommands, and the values of an enumerated positional
  std::vector<std::string> flags;   ///< every name: -o, --output, ...
  struct Valued {
    const CLI::Option* option;
    std::vector<std::string> names;
    std::vector<std::string> choices;  ///< empty: a file name
  };
  std::vector<Valued> valued;
  std::vector<const CLI::Option*> switches;  ///< the options without a value
  bool files = false;                        ///< positionals: file names
};

void collect(const CLI::App& app, const std::string& path, std::vector<Completion>& out) {
  Completion c;
  c.path = path;
  c.description = app.get_description();
  for (const auto* sub : visible_commands(app)) c.words.push_back(sub->get_name());
  for (const auto* opt : visible_options(app, false)) {
    std::vector<std::string> names;
    for (const auto& s : opt->get_snames()) names.push_back("-" + s);
    for (const auto& l : opt->get_lnames()) names.push_back("--" + l);
    c.flags.insert(c.flags.end(), names.begin(), names.end());
    if (takes_value(opt)) c.valued.push_back({opt, names, choices(opt)});
    else c.switches.push_back(opt);
  }
  for (const auto* opt : visible_options(app, true)) {  // a positional: its values, else file names
    const auto values = choices(opt);
    c.words.insert(c.words.end(), values.begin(), values.end());
    c.files = c.files || values.empty();
  }
  out.push_back(c);
  for (const auto* sub : visible_commands(app)) collect(*sub, (path.empty() ? "" : path + " ") + sub->get_name(), out);
}

std::vector<Completion> completions(const CLI::App& root) {
  std::vector<Completion> out;
  collect(root, "", out);
  return out;
}

/// 'text' for sh, bash, zsh and fish: ' closes, \' is a quote, ' reopens.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// Fish's quoting differs: inside '…' a backslash escapes ' and \.
std::string fish_quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'' || c == '\\') out += '\\';
    out += c;
  }
  return out + "'";
}

/// The shell case patterns of every command path: analyze|render|'golden check'|...
std::string path_patterns(const std::vector<Completion>& all) {
  std::string out;
  for (const auto& c : all)
    if (!c.path.empty()) out += (out.empty() ? "" : "|") + quoted(c.path);
  return out;
}

/// The case patterns of one valued flag under its command path: 'render -o'|'render --output'.
std::string flag_patterns(const Completion& c, const Completion::Valued& v) {
  std::string out;
  for (const auto& n : v.names) {
    if (!out.empty()) out += '|';
    out += quoted(c.path + " " + n);
  }
  return out;
}

/// The environment variables rotviz reads, for ENVIRONMENT: the limits of rotviz/app/base/limits.hpp
/// first, from the same table that checks them.
void man_environment(std::ostringstream& out) {
  out << ".SH ENVIRONMENT\n";
  for (const Limit* l : {&limits::kPixels, &limits::kFrames, &limits::kSceneBytes, &limits::kMeshBytes,
                         &limits::kMeshVertices, &limits::kMeshTriangles}) {
    out << ".TP\n\\fB" << roff(l->env) << "\\fR\nthe limit of " << roff(l->what) << ": a whole number, default "
        << l->fallback << ", at most " << l->ceiling << "\n";
  }
  out << ".TP\n\\fB" << roff(limits::kMemoryEnv) << "\\fR\n"
      << "the memory one figure or frame may use, in MB (default: MemAvailable of /proc/meminfo); a figure "
         "that needs more fails with exit status 1 before it is drawn\n"
      << ".TP\n\\fBROTVIZ_FFMPEG_STALL_SECONDS\\fR\n"
      << "\\fBanimate \\-\\-video\\fR: the seconds ffmpeg may go without progress before it counts as stalled "
         "and is stopped, 1..86400 (default 60)\n"
      << ".PP\nA limit variable that is set but not such a number is bad input (exit status 2), for every "
         "command.\n"
      << ".TP\n\\fBPATH\\fR\nwhere \\fBffmpeg\\fR is found (\\fBanimate \\-\\-video\\fR with .mp4 or .gif)\n"
      << ".TP\n\\fBFONTCONFIG_FILE\\fR\nfontconfig's configuration, through which the label font "
         "(\\fB\\-\\-label\\-font\\fR, default STIXGeneral) is found\n"
      << ".TP\n\\fBMESA_SHADER_CACHE_DIR\\fR, \\fBXDG_CACHE_HOME\\fR, \\fBHOME\\fR\n"
      << "where Mesa keeps compiled shaders (else $XDG_CACHE_HOME/mesa_shader_cache, else "
         "~/.cache/mesa_shader_cache); when that folder cannot be made or written, rotviz turns the cache "
         "off (\\fBMESA_SHADER_CACHE_DISABLE\\fR=true) instead of letting Mesa warn\n";
}

void man_exit_status(std::ostringstream& out) {
  out << ".SH EXIT STATUS\n"
      << ".TP\n" << kExitOk << "\nsuccess (\\fBdiff\\fR, \\fBgolden check\\fR: the images agree within the tolerance)\n"
      << ".TP\n" << kExitFailure
      << "\nthe environment failed: an output that cannot be written, too little memory, ffmpeg missing or "
         "failing; \\fBdiff\\fR, \\fBgolden check\\fR: the images differ\n"
      << ".TP\n" << kExitBadInput
      << "\nbad input: a flag, a number, a scene file, a mesh, a PNG, a limit exceeded (\\fBdiff\\fR, "
         "\\fBgolden check\\fR: every error)\n"
      << ".TP\n130, 143\n\\fBanimate\\fR stopped by SIGINT, SIGTERM; the manifest lists the complete frames\n"
      << ".PP\nEvery failure is one line on standard error, \\(lqrotviz: error: ...\\(rq, naming the flag, or "
         "the file, line and key.\n";
}

std::string page_name(const CLI::App& root, const CLI::App& cmd) { return root.get_name() + "-" + cmd.get_name(); }

std::string upper(std::string text) {
  for (char& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return text;
}

void man_synopsis_line(std::ostringstream& out, const std::string& words, const CLI::App& cmd) {
  out << "\\fB" << roff(words) << "\\fR [\\fIOPTIONS\\fR]";
  for (const auto* opt : visible_options(cmd, true)) out << " \\fI" << roff(positional_usage(opt)) << "\\fR";
  out << "\n.br\n";
}

/// The man page header: a .TH line and the note that it is generated.
void man_header(std::ostringstream& out, const std::string& name) {
  out << ".\\\" -*- coding: UTF-8 -*-\n"
      << ".\\\" Generated by `rotviz manpage` from rotviz's command-line definition "
         "(rotviz/app/cli/reference.cpp). Do not edit.\n"
      << ".TH " << roff(upper(name)) << " 1 \"\" \"rotviz " << kVersion << "\" \"User Commands\"\n";
}


}  // namespace

std::string man_page(const CLI::App& root) {
  std::string description = root.get_description();  // "rotviz — what it is": NAME gives the name already
  for (const auto& prefix : std::vector<std::string>{root.get_name() + " — ", root.get_name() + " - "})
    if (description.starts_with(prefix)) description.erase(0, prefix.size());
  std::ostringstream out;
  man_header(out, root.get_name());
  out << ".SH NAME\n" << root.get_name() << " \\- " << roff(description) << "\n.SH SYNOPSIS\n";
  for (const auto* cmd : visible_commands(root)) man_synopsis_line(out, root.get_name() + " " + cmd->get_name(), *cmd);
  out << "\\fB" << root.get_name() << "\\fR [\\fB\\-\\-help\\fR | \\fB\\-\\-version\\fR]\n"
      << ".SH DESCRIPTION\n\\fB" << root.get_name() << "\\fR is " << roff(description) << ".\n"
      << "Each command has its own page, below, and prints its own help with \\fB\\-\\-help\\fR.\n";
  man_footer(out, root);
  out << ".SH OPTIONS\n";
  man_options(out, root);
  out << ".SH COMMANDS\n";
  for (const auto* cmd : visible_commands(root))
    out << ".TP\n\\fB" << roff(page_name(root, *cmd)) << "\\fR(1)\n" << roff(cmd->get_description()) << "\n";
  man_exit_status(out);
  man_environment(out);
  out << ".SH FILES\n.TP\n/usr/share/rotviz/assets/scenes/\nthe scenes of the figures of the notes "
         "(copy them to try the examples: \\fBcp \\-r /usr/share/rotviz/assets .\\fR)\n"
      << ".TP\n/usr/lib/rotviz/rotviz\\-draw\nthe program of the commands that draw; \\fBrotviz\\fR runs it\n"
      << ".SH SEE ALSO\n";
  for (const auto* cmd : visible_commands(root)) out << "\\fB" << roff(page_name(root, *cmd)) << "\\fR(1), ";
  out << "\\fBffmpeg\\fR(1); /usr/share/doc/rotviz/README.md\n";
  return out.str();
}

std::string command_man_page(const CLI::App& root, const CLI::App& cmd) {
  const std::string name = page_name(root, cmd);
  const std::string words = root.get_name() + " " + cmd.get_name();
  std::ostringstream out;
  man_header(out, name);
  out << ".SH NAME\n" << roff(name) << " \\- " << roff(cmd.get_description()) << "\n.SH SYNOPSIS\n";
  const auto subs = visible_commands(cmd);
  if (subs.empty()) man_synopsis_line(out, words, cmd);
  for (const auto* sub : subs) man_synopsis_line(out, words + " " + sub->get_name(), *sub);
  out << ".SH DESCRIPTION\n\\fB" << roff(words) << "\\fR: " << roff(cmd.get_description()) << ".\n";
  out << ".SH OPTIONS\n";
  man_options(out, cmd);
  man_footer(out, cmd);
  for (const auto* sub : subs) {
    out << ".SS \"" << roff(words + " " + sub->get_name()) << "\"\n" << roff(sub->get_description()) << ".\n";
    man_options(out, *sub);
    man_footer(out, *sub);
  }
  man_exit_status(out);
  man_environment(out);
  out << ".SH SEE ALSO\n\\fB" << root.get_name() << "\\fR(1)";
  for (const auto* other : visible_commands(root))
    if (other != &cmd) out << ", \\fB" << roff(page_name(root, *other)) << "\\fR(1)";
  out << "\n";
  return out.str();
}

std::string bash_completion(const CLI::App& root) {
  const auto all = completions(root);
  std::ostringstream out;
  out << "# bash completion for rotviz " << kVersion
      << " — generated by `rotviz completion bash` from its command-line\n"
         "# definition (rotviz/app/cli/reference.cpp). Do not edit. Load it with\n"
         "#   source <(rotviz completion bash)\n"
         "_rotviz() {\n"
         "  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]} command= i w\n"
         "  for ((i = 1; i < COMP_CWORD; i++)); do  # the command path: render, golden check, ...\n"
         "    w=${COMP_WORDS[i]}\n"
         "    [[ $w == -* ]] && continue\n"
         "    case \"${command:+$command }$w\" in\n"
      << "      " << path_patterns(all) << ") command=\"${command:+$command }$w\" ;;\n"
      << "      *) [[ -n $command ]] && break ;;\n"
         "    esac\n"
         "  done\n"
         "  local flags= valued= words= files=\n"
         "  case $command in\n";
  for (const auto& c : all) {
    std::vector<std::string> valued;
    for (const auto& v : c.valued) valued.insert(valued.end(), v.names.begin(), v.names.end());
    out << "    " << (c.path.empty() ? "''" : quoted(c.path)) << ") flags=" << quoted(space_joined(c.flags))
        << " valued=" << quoted(space_joined(valued)) << " words=" << quoted(space_joined(c.words))
        << (c.files ? " files=1" : "") << " ;;\n";
  }
  out << "    *) return ;;\n"
         "  esac\n"
         "  if [[ -n $valued && \" $valued \" == *\" $prev \"* ]]; then  # a flag's value\n"
         "    case \"$command $prev\" in\n";
  for (const auto& c : all)
    for (const auto& v : c.valued) {
      if (v.choices.empty()) continue;
      const std::string patterns = flag_patterns(c, v);
      out << "      " << patterns << ") COMPREPLY=($(compgen -W " << quoted(space_joined(v.choices))
          << " -- \"$cur\")) ;;\n";
    }
  out << "      *) compopt -o filenames 2>/dev/null || true; COMPREPLY=($(compgen -f -- \"$cur\")) ;;\n"
         "    esac\n"
         "    return\n"
         "  fi\n"
         "  if [[ $cur == -* ]]; then COMPREPLY=($(compgen -W \"$flags\" -- \"$cur\")); return; fi\n"
         "  COMPREPLY=($(compgen -W \"$words\" -- \"$cur\"))\n"
         "  if [[ -n $files ]]; then compopt -o filenames 2>/dev/null || true; COMPREPLY+=($(compgen -f -- \"$cur\")); fi\n"
         "}\n"
         "complete -F _rotviz rotviz\n";
  return out.str();
}

std::string zsh_completion(const CLI::App& root) {
  const auto all = completions(root);
  std::ostringstream out;
  out << "#compdef rotviz\n"
         "# zsh completion for rotviz " << kVersion
      << " — generated by `rotviz completion zsh` from its command-line\n"
         "# definition (rotviz/app/cli/reference.cpp). Do not edit. Load it after compinit with\n"
         "#   source <(rotviz completion zsh)\n"
         "# or save it as _rotviz in a folder of $fpath.\n"
         "_rotviz() {\n"
         "  local cur=${words[CURRENT]} prev=${words[CURRENT-1]} command= i w\n"
         "  for ((i = 2; i < CURRENT; i++)); do  # the command path: render, golden check, ...\n"
         "    w=${words[i]}\n"
         "    [[ $w == -* ]] && continue\n"
         "    case \"${command:+$command }$w\" in\n"
      << "      (" << path_patterns(all) << ") command=\"${command:+$command }$w\" ;;\n"
      << "      (*) [[ -n $command ]] && break ;;\n"
         "    esac\n"
         "  done\n"
         "  local flags= valued= subcommands= files=\n"
         "  case $command in\n";
  for (const auto& c : all) {
    std::vector<std::string> valued;
    for (const auto& v : c.valued) valued.insert(valued.end(), v.names.begin(), v.names.end());
    out << "    (" << (c.path.empty() ? "''" : quoted(c.path)) << ") flags=" << quoted(space_joined(c.flags))
        << " valued=" << quoted(space_joined(valued)) << " subcommands=" << quoted(space_joined(c.words))
        << (c.files ? " files=1" : "") << " ;;\n";
  }
  out << "    (*) return 1 ;;\n"
         "  esac\n"
         "  if [[ -n $valued && \" $valued \" == *\" $prev \"* ]]; then  # a flag's value\n"
         "    case \"$command $prev\" in\n";
  for (const auto& c : all)
    for (const auto& v : c.valued) {
      if (v.choices.empty()) continue;
      const std::string patterns = flag_patterns(c, v);
      out << "      (" << patterns << ") compadd -- " << space_joined(v.choices) << " ;;\n";
    }
  out << "      (*) _files ;;\n"
         "    esac\n"
         "    return\n"
         "  fi\n"
         "  if [[ $cur == -* ]]; then compadd -- ${=flags}; return; fi\n"
         "  [[ -n $subcommands ]] && compadd -- ${=subcommands}\n"
         "  [[ -n $files ]] && _files\n"
         "  return 0\n"
         "}\n"
         "if [[ $funcstack[1] == _rotviz ]]; then _rotviz \"$@\"; else compdef _rotviz rotviz; fi\n";
  return out.str();
}

std::string fish_completion(const CLI::App& root) {
  const auto all = completions(root);
  std::ostringstream out;
  out << "# fish completion for rotviz " << kVersion
      << " — generated by `rotviz completion fish` from its command-line\n"
         "# definition (rotviz/app/cli/reference.cpp). Do not edit. Load it with\n"
         "#   rotviz completion fish | source\n"
         "# or save it as ~/.config/fish/completions/rotviz.fish.\n"
         "function __rotviz_command --description 'the command path on the line: render, golden check, ...'\n"
         "    set -l command ''\n"
         "    for w in (commandline -opc)[2..-1]\n"
         "        string match -q -- '-*' $w; and continue\n"
         "        set -l next (string trim -- \"$command $w\")\n"
         "        if contains -- $next";
  for (const auto& c : all)
    if (!c.path.empty()) out << " " << fish_quoted(c.path);
  out << "\n"
         "            set command $next\n"
         "        else if test -n \"$command\"\n"
         "            break\n"
         "        end\n"
         "    end\n"
         "    echo $command\n"
         "end\n"
         "function __rotviz_in --description 'the command path is $argv[1]'\n"
         "    test (__rotviz_command | string collect) = \"$argv[1]\"\n"
         "end\n"
         "complete -c rotviz -f\n";
  for (const auto& c : all) {
    const std::string when = "-n " + fish_quoted("__rotviz_in " + fish_quoted(c.path));
    const std::string prefix = "complete -c rotviz " + when;
    for (const auto& w : c.words) {
      const Completion* child = nullptr;
      for (const auto& d : all)
        if (d.path == (c.path.empty() ? w : c.path + " " + w)) child = &d;
      out << prefix << " -a " << fish_quoted(w) << " -d " << fish_quoted(child ? child->description : "") << "\n";
    }
    auto names = [](const CLI::Option* opt) {
      std::string text;
      for (const auto& s : opt->get_snames()) text += " -s " + s;
      for (const auto& l : opt->get_lnames()) text += " -l " + l;
      return text;
    };
    for (const auto* opt : c.switches)
      out << prefix << names(opt) << " -d " << fish_quoted(opt->get_description()) << "\n";
    for (const auto& v : c.valued) {
      out << prefix << names(v.option);
      if (v.choices.empty()) out << " -r -F";
      else out << " -x -a " << fish_quoted(space_joined(v.choices));
      out << " -d " << fish_quoted(v.option->get_description()) << "\n";
    }
    if (c.files) out << prefix << " -F\n";
  }
  return out.str();
}

void register_cli_reference(CLI::App& root, Action& action) {
  auto shell = std::make_shared<std::string>();
  auto* completion = root.add_subcommand(
      "completion", "Print a shell completion script for bash, zsh or fish: source <(rotviz completion bash)");
  completion->add_option("SHELL", *shell, "the shell")->required()->check(CLI::IsMember({"bash", "zsh", "fish"}));
  completion->footer("Examples:\n  source <(rotviz completion bash)                  this bash\n"
                     "  rotviz completion bash > ~/.local/share/bash-completion/completions/rotviz\n"
                     "  source <(rotviz completion zsh)                   this zsh (after compinit)\n"
                     "  rotviz completion fish > ~/.config/fish/completions/rotviz.fish");
  completion->callback([&action, &root, shell] {  // shell: the option writes into it while parsing
    action = [&root, shell] {
      const std::string script =
          *shell == "zsh" ? zsh_completion(root) : *shell == "fish" ? fish_completion(root) : bash_completion(root);
      std::fputs(script.c_str(), stdout);
      return kExitOk;
    };
  });
  auto page = std::make_shared<std::string>();
  auto* manpage = root.add_subcommand("manpage", "Print the man page rotviz(1), or rotviz-COMMAND(1) (roff)");
  manpage->group("");  // hidden: the build installs its output
  manpage->add_option("COMMAND", *page, "a subcommand: its page rotviz-COMMAND(1)");
  manpage->callback([&action, &root, page] {
    action = [&root, page] {
      if (page->empty()) {
        std::fputs(man_page(root).c_str(), stdout);
        return kExitOk;
      }
      for (const auto* cmd : visible_commands(root)) {
        if (cmd->get_name() != *page) continue;
        std::fputs(command_man_page(root, *cmd).c_str(), stdout);
        return kExitOk;
      }
      throw UsageError("manpage: no subcommand \"" + *page + "\"");
    };
  });
}

}  // namespace rotviz::app
