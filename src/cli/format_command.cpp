// `robochart format FILE...`: rewrite model files in the canonical layout (docs/format.md).
#include <fmt/format.h>
#include <unistd.h>

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <optional>

#include "cli/commands.h"
#include "syntax/ast_dump.h"
#include "syntax/atomic_write.h"
#include "syntax/lexer.h"
#include "syntax/parser.h"
#include "syntax/printer.h"

namespace rc::cli {

namespace {

// The printer produced text that does not parse back to the same tree: a bug in the tool.
constexpr int kExitInternal = 3;

struct FormatOptions {
  std::vector<std::string> paths;
  bool inPlace = false;
  bool check = false;
  bool dropComments = false;
};

// Parses `text` as the file `path` would be parsed and returns its dump, or nothing on errors.
std::optional<std::string> reparseDump(const std::string& path, const std::string& text) {
  SourceManager sm;
  DiagnosticEngine diags;
  FileId id = sm.addBuffer(path, text);
  auto file = parseFile(sm, id, diags);
  if (diags.hasErrors() || !file) return std::nullopt;
  return dumpAst(*file);
}

// Formats one file; returns its exit status.
int formatOne(const std::string& path, const FormatOptions& opt, bool color) {
  SourceManager sm;
  std::string error;
  FileId id = sm.addFile(path, &error);
  if (id == kNoFile) {
    fmt::print(stderr, "robochart: error: {}: {}\n", path, error);
    return kExitUsage;
  }
  DiagnosticEngine diags;
  auto file = parseFile(sm, id, diags);
  if (diags.hasErrors() || !file) {
    diags.sort(sm);
    for (const auto& d : diags.all()) std::fputs(renderText(sm, d, color).c_str(), stderr);
    fmt::print(stderr, "robochart: {}: not formatted because it has syntax errors ({})\n", path,
               renderSummary(diags.errorCount(), diags.warningCount()));
    return kExitModelErrors;
  }
  // The printer does not keep comments yet: rewriting a file would delete them.
  const LexResult lexed = lex(sm.text(id), id, LexOptions{path.ends_with(".assertions")});
  if (lexed.comments > 0 && !opt.dropComments && opt.inPlace) {
    const LineCol at = sm.lineCol(id, lexed.firstComment);
    fmt::print(stderr,
               "robochart: error: {}:{}:{}: the file has {} comment{}, which the formatter does not keep; it is "
               "left untouched (pass --drop-comments to rewrite it without them)\n",
               path, at.line, at.column, lexed.comments, lexed.comments == 1 ? "" : "s");
    return kExitUsage;
  }
  if (lexed.comments > 0 && !opt.dropComments && !opt.check)
    fmt::print(stderr, "robochart: warning: {}: {} comment{} not printed (the formatter does not keep comments)\n",
               path, lexed.comments, lexed.comments == 1 ? "" : "s");
  std::string formatted = printFile(*file);
  // Never write (or claim) a layout that would change the model.
  if (reparseDump(path, formatted) != dumpAst(*file)) {
    fmt::print(stderr,
               "robochart: internal error: {}: the formatted text does not parse back to the same "
               "model; the file is left untouched (please report this)\n",
               path);
    return kExitInternal;
  }
  const bool unchanged = formatted == sm.text(id);
  if (opt.check) {
    if (unchanged) return kExitOk;
    fmt::print(stderr, "{}: not formatted (run `robochart format --in-place {}`)\n", path, path);
    return kExitModelErrors;
  }
  if (opt.inPlace) {
    if (unchanged) return kExitOk;
    if (!writeFileAtomically(path, formatted, &error)) {
      fmt::print(stderr, "robochart: error: {}: {}\n", path, error);
      return kExitUsage;
    }
    return kExitOk;
  }
  std::fwrite(formatted.data(), 1, formatted.size(), stdout);
  return kExitOk;
}

// The most serious status wins: internal > usage/IO > not formatted or syntax errors > ok.
int worse(int a, int b) {
  auto rank = [](int s) {
    return s == kExitInternal ? 3 : s == kExitUsage ? 2 : s == kExitModelErrors ? 1 : 0;
  };
  return rank(a) >= rank(b) ? a : b;
}

int runFormat(const FormatOptions& opt) {
  const bool color = isatty(fileno(stderr));
  int status = kExitOk;
  for (const auto& path : opt.paths) status = worse(status, formatOne(path, opt, color));
  std::fflush(stdout);
  return status;
}

}  // namespace

void addFormatCommand(CLI::App& app, Action& run) {
  auto opt = std::make_shared<FormatOptions>();
  CLI::App* cmd = app.add_subcommand(
      "format", "Print model files (.rct, .assertions) in the canonical layout (comments are dropped)");
  cmd->add_option("files", opt->paths, "model files to format")->required();
  auto* inPlace = cmd->add_flag("--in-place,-i", opt->inPlace, "rewrite the files instead of printing them");
  cmd->add_flag("--drop-comments", opt->dropComments, "with --in-place: rewrite files even though their comments are lost");
  cmd->add_flag("--check", opt->check,
                "print nothing; exit 1 if some file is not already formatted")
      ->excludes(inPlace);
  cmd->callback([opt, &run] { run = [opt] { return runFormat(*opt); }; });
}

}  // namespace rc::cli
