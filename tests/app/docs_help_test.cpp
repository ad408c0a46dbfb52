// The docs against the real command line. docs/commands.md has one section per command
// ("## `ppfxt verify`", "## `ppfxt model check`") with one table row per flag ("| `--samples N`
// | ..."); every flag `ppfxt CMD --help` lists has its row there and every row names a flag of
// that command. Every command line written in a fenced block or an inline code span of README.md,
// docs/*.md or bench/README.md (`ppfxt CMD --flag ...`, `ppfxt-mpi CMD ...`) names a command and
// flags that --help lists. `--help` itself is documented once, in the root section: every
// command takes it. A command whose page lists subcommands and no flag of its own (`model`) is a
// group: its subcommands have the sections.
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/app/run_exe.hpp"

namespace ppfxt::app::exe_test {
namespace {

namespace fs = std::filesystem;

using Flags = std::set<std::string>;
/// A command ("" = the root, "verify", "model check") and its flags.
using CommandFlags = std::map<std::string, Flags>;

const char* const kFlagPattern = "--[A-Za-z0-9][A-Za-z0-9-]*";

std::string join_words(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

struct HelpPage {
  Flags flags;
  std::vector<std::string> subcommands;
};

/// The long flags under "Options:" and the names under "Subcommands:" of one CLI11 help page.
HelpPage parse_help(const std::string& text) {
  static const std::regex option(std::string(R"(^\s+(?:-[A-Za-z0-9],)?()") + kFlagPattern + ")");
  static const std::regex subcommand(R"(^\s+([a-z][a-z0-9-]*)(\s|$))");
  enum class Part { other, options, subcommands } part = Part::other;
  HelpPage page;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (line == "Options:") {
      part = Part::options;
    } else if (line == "Subcommands:") {
      part = Part::subcommands;
    } else if (line.empty() || line[0] != ' ') {
      part = Part::other;
    } else if (part == Part::options && std::regex_search(line, m, option)) {
      page.flags.insert(m[1]);
    } else if (part == Part::subcommands && std::regex_search(line, m, subcommand)) {
      page.subcommands.push_back(m[1]);
    }
  }
  return page;
}

/// `help` of one command as the docs must show it: `--help` only at the root.
Flags documented_part(const std::vector<std::string>& words, Flags help) {
  if (!words.empty()) help.erase("--help");
  return help;
}

/// Every command of the real executable and its flags, from `ppfxt --help` down through every
/// subcommand's --help.
CommandFlags help_commands() {
  TempDir dir;
  CommandFlags out;
  std::vector<std::vector<std::string>> todo{{}};
  while (!todo.empty()) {
    const std::vector<std::string> words = todo.back();
    todo.pop_back();
    std::vector<std::string> args = words;
    args.push_back("--help");
    const ExeResult r = run_ppfxt(args, dir.path);
    EXPECT_EQ(r.exit_code, 0) << "ppfxt " << join_words(args) << ": " << r.err;
    const HelpPage page = parse_help(r.out);
    const Flags own = documented_part(words, page.flags);
    const bool group = !words.empty() && !page.subcommands.empty() && own.empty();
    if (!group) out[join_words(words)] = own;
    for (const auto& s : page.subcommands) {
      std::vector<std::string> next = words;
      next.push_back(s);
      todo.push_back(next);
    }
  }
  return out;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in.good()) << "cannot read " << p;
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// docs/commands.md: each section "## `ppfxt WORDS`" and the flags of its rows "| `--flag ...`".
CommandFlags documented_commands(const std::string& markdown) {
  static const std::regex heading(R"(^## `ppfxt((?: [a-z]+)*)`\s*$)");
  static const std::regex row(std::string(R"(^\| `()") + kFlagPattern + ")");
  CommandFlags out;
  std::optional<std::string> section;
  std::istringstream in(markdown);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_match(line, m, heading)) {
      section = m[1].str().empty() ? "" : m[1].str().substr(1);
      out[*section];
    } else if (line.rfind("## ", 0) == 0) {
      section.reset();
    } else if (section && std::regex_search(line, m, row)) {
      out[*section].insert(m[1]);
    }
  }
  return out;
}

/// What differs between the commands and flags of --help and those of docs/commands.md, one
/// message each; empty when they agree.
std::vector<std::string> differences(const CommandFlags& help, const CommandFlags& docs) {
  std::vector<std::string> out;
  const auto name = [](const std::string& c) {
    return "`ppfxt" + (c.empty() ? "" : " " + c) + "`";
  };
  for (const auto& [command, flags] : help) {
    const auto it = docs.find(command);
    if (it == docs.end()) {
      out.push_back(name(command) + " is in --help but has no section in docs/commands.md");
      continue;
    }
    for (const auto& f : flags) {
      if (!it->second.count(f)) {
        out.push_back(name(command) + " " + f + " is in --help but has no row in docs/commands.md");
      }
    }
    for (const auto& f : it->second) {
      if (!flags.count(f)) {
        out.push_back(name(command) + " " + f + " has a row in docs/commands.md but not in --help");
      }
    }
  }
  for (const auto& [command, flags] : docs) {
    if (!help.count(command)) {
      out.push_back(name(command) + " has a section in docs/commands.md but is not a command");
    }
  }
  return out;
}

/// A command line written in the docs: where, the command ("" = the root) and the flags given.
struct Mention {
  std::string where;
  std::string command;
  Flags flags;
};

/// The ppfxt command lines of one piece of code text: from each "ppfxt " or "ppfxt-mpi " to the
/// next one or to a shell separator (" | ", "&&", ";", " #").
void command_lines(const std::string& code, const std::string& where, std::vector<Mention>& out) {
  static const std::regex start(R"((^|[\s/$(`])ppfxt(-mpi)? +)");
  static const std::regex separator(R"( \| |&&|;| #)");
  static const std::regex word(R"(^([a-z]+)(?:\s+|$))");
  static const std::regex flag(std::string(R"((?:^|[\s\[(]))") + "(" + kFlagPattern + ")");
  std::vector<std::pair<std::size_t, std::size_t>> starts;  // (match position, text after it)
  for (auto it = std::sregex_iterator(code.begin(), code.end(), start);
       it != std::sregex_iterator(); ++it) {
    starts.emplace_back(it->position(), it->position() + it->length());
  }
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const std::size_t end = k + 1 < starts.size() ? starts[k + 1].first : code.size();
    std::string segment = code.substr(starts[k].second, end - starts[k].second);
    std::smatch m;
    if (std::regex_search(segment, m, separator)) segment = segment.substr(0, m.position());
    Mention mention{where, "", {}};
    std::smatch w;
    if (std::regex_search(segment, w, word)) {
      mention.command = w[1];
      segment = w.suffix();
      std::smatch sub;
      if (mention.command == "model" && std::regex_search(segment, sub, word) &&
          sub[1] == "check") {
        mention.command = "model check";
        segment = sub.suffix();
      }
    }
    for (auto it = std::sregex_iterator(segment.begin(), segment.end(), flag);
         it != std::sregex_iterator(); ++it) {
      mention.flags.insert((*it)[1]);
    }
    out.push_back(mention);
  }
}

/// Every ppfxt command line of a Markdown file: the lines of fenced blocks that start as one
/// (`$ `, `time` or `mpirun ...` may come first, and a path before `ppfxt`; a line ending in '\'
/// goes on with the next), and inline code spans. A fenced "$ ppfxt WORD" whose next line is the
/// refusal "'WORD' is not a subcommand" shows that refusal and is no command line.
std::vector<Mention> mentions(const std::string& markdown, const std::string& file) {
  std::vector<std::string> lines;
  std::istringstream in(markdown);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  static const std::regex refused_word(R"(^\$ ppfxt ([a-z]+)\s*$)");
  static const std::regex span("`([^`]+)`");
  static const std::regex invocation(
      R"(^\s*(\$\s+)?(time\s+|/usr/bin/time\s+(-f\s+"[^"]*"\s+)?|mpirun\s+(\S+\s+)*?)?)"
      R"((\S*/)?ppfxt(-mpi)?\s)");
  std::vector<Mention> out;
  bool fenced = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string where = file + ":" + std::to_string(i + 1);
    if (lines[i].rfind("```", 0) == 0) {
      fenced = !fenced;
      continue;
    }
    if (fenced) {
      std::smatch m;
      if (std::regex_match(lines[i], m, refused_word) && i + 1 < lines.size() &&
          lines[i + 1].find("'" + m[1].str() + "' is not a subcommand") != std::string::npos) {
        continue;
      }
      if (!std::regex_search(lines[i], invocation)) continue;
      std::string code = lines[i];
      while (!code.empty() && code.back() == '\\' && i + 1 < lines.size()) {
        code.pop_back();
        code += " " + lines[++i];
      }
      command_lines(code, where, out);
    } else {
      for (auto it = std::sregex_iterator(lines[i].begin(), lines[i].end(), span);
           it != std::sregex_iterator(); ++it) {
        command_lines((*it)[1], where, out);
      }
    }
  }
  return out;
}

/// The mentions that name a command or a flag --help does not list, one message each.
std::vector<std::string> unknown(const CommandFlags& help, const std::vector<Mention>& all) {
  std::vector<std::string> out;
  for (const auto& m : all) {
    const auto it = help.find(m.command);
    if (it == help.end()) {
      out.push_back(m.where + ": `ppfxt " + m.command + "` is not a command of ppfxt --help");
      continue;
    }
    for (const auto& f : m.flags) {
      if (f != "--help" && !it->second.count(f)) {
        out.push_back(m.where + ": `ppfxt" + (m.command.empty() ? "" : " " + m.command) +
                      "` has no " + f + " in its --help");
      }
    }
  }
  return out;
}

/// The Markdown files whose command lines are checked, relative to the source tree.
std::vector<fs::path> doc_files() {
  const fs::path root = PPFXT_SOURCE_DIR;
  std::vector<fs::path> out{"README.md", "bench/README.md"};
  for (const auto& e : fs::directory_iterator(root / "docs")) {
    if (e.path().extension() == ".md") out.push_back(fs::relative(e.path(), root));
  }
  return out;
}

std::string lines_of(const std::vector<std::string>& messages) {
  std::string out;
  for (const auto& m : messages) out += m + "\n";
  return out;
}

TEST(DocsMatchHelp, EveryFlagOfHelpHasItsRowAndEveryRowItsFlag) {
  const CommandFlags help = help_commands();
  ASSERT_TRUE(help.count("verify") && help.count("model check") && help.count(""));
  const CommandFlags docs =
      documented_commands(read_text(fs::path(PPFXT_SOURCE_DIR) / "docs/commands.md"));
  const auto diff = differences(help, docs);
  EXPECT_TRUE(diff.empty()) << lines_of(diff);
}

TEST(DocsMatchHelp, EveryCommandLineOfTheDocsNamesCommandsAndFlagsOfHelp) {
  const CommandFlags help = help_commands();
  std::size_t lines = 0;
  for (const auto& file : doc_files()) {
    const auto all = mentions(read_text(fs::path(PPFXT_SOURCE_DIR) / file), file.string());
    lines += all.size();
    const auto bad = unknown(help, all);
    EXPECT_TRUE(bad.empty()) << lines_of(bad);
  }
  EXPECT_GT(lines, 20u) << "the docs' command lines were not found";
}

// docs/commands.md shows the refusal of a word that is no command as ppfxt prints it, with the
// list of every command.
TEST(DocsMatchHelp, TheRefusalOfAWordThatIsNoCommandIsShownAsPrinted) {
  const std::string docs = read_text(fs::path(PPFXT_SOURCE_DIR) / "docs/commands.md");
  const std::string shown = "$ ppfxt frobnicate\n";
  const auto at = docs.find(shown);
  ASSERT_NE(at, std::string::npos) << "docs/commands.md shows no `$ ppfxt frobnicate`";
  const auto line = at + shown.size();
  TempDir dir;
  const ExeResult r = run_ppfxt({"frobnicate"}, dir.path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(docs.substr(line, docs.find('\n', line) + 1 - line), r.err);
}

// The checks above on the real --help with one change each: a flag that --help gains without a
// row, a row for a flag that --help lacks, command lines with a flag the command lacks (run
// directly and through mpirun) and one with a command that does not exist. Each must be reported.
TEST(DocsMatchHelp, EachKindOfMismatchIsReported) {
  const CommandFlags help = help_commands();
  const CommandFlags docs =
      documented_commands(read_text(fs::path(PPFXT_SOURCE_DIR) / "docs/commands.md"));
  ASSERT_TRUE(differences(help, docs).empty());

  CommandFlags grown = help;
  grown.at("certify").insert("--frobnicate");
  EXPECT_EQ(differences(grown, docs),
            std::vector<std::string>{
                "`ppfxt certify` --frobnicate is in --help but has no row in docs/commands.md"});

  CommandFlags stale = docs;
  stale.at("merge").insert("--gone");
  EXPECT_EQ(differences(help, stale),
            std::vector<std::string>{
                "`ppfxt merge` --gone has a row in docs/commands.md but not in --help"});

  // Line 3 is a folder listing, not a command line; line 4 runs ppfxt-mpi through mpirun.
  const std::string page =
      "```\n$ ppfxt certify --only 'lemma8*' --frobnicate\napp/  ppfxt, ppfxt-mpi  flag parsing\n"
      "mpirun -np 2 build/bin/ppfxt-mpi verify --frobnicate\n```\n"
      "and `ppfxt frob --out x`, but `ppfxt model check m.toml --json`\n";
  EXPECT_EQ(
      unknown(help, mentions(page, "page.md")),
      (std::vector<std::string>{"page.md:2: `ppfxt certify` has no --frobnicate in its --help",
                                "page.md:4: `ppfxt verify` has no --frobnicate in its --help",
                                "page.md:6: `ppfxt frob` is not a command of ppfxt --help"}));
}

}  // namespace
}  // namespace ppfxt::app::exe_test
