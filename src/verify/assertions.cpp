#include "verify/assertions.h"

#include <filesystem>
#include <set>

#include "csp/parser.h"

namespace rc::verify {

namespace {

std::string canonical(const std::string& path) {
  std::error_code ec;
  auto c = std::filesystem::weakly_canonical(path, ec);
  return ec ? path : c.string();
}

struct CspAssert {
  const csp::Decl* decl = nullptr;
  bool timed = false;  // inside a Timed section
};

// Assert declarations of a parsed csp script, nested `Timed(…) { … }` sections included.
void collectAsserts(const std::vector<csp::Decl>& decls, bool timed, std::vector<CspAssert>& out) {
  for (const auto& d : decls) {
    if (d.kind == csp::Decl::Kind::Other && d.name == "assert") out.push_back({&d, timed});
    if (d.kind == csp::Decl::Kind::Timed) collectAsserts(d.nested, true, out);
  }
}

}  // namespace

std::vector<AssertionEntry> collectAssertions(const sema::Model& model, const std::vector<std::string>& onlyFiles) {
  std::set<std::string> wanted;
  for (const auto& f : onlyFiles) wanted.insert(canonical(f));
  std::vector<AssertionEntry> entries;
  for (const auto& file : model.files) {
    if (!file->isAssertions || model.isBuiltin(file.get())) continue;
    const std::string& path = model.sources->path(file->id);
    if (!wanted.empty() && !wanted.count(canonical(path))) continue;
    for (const auto& item : file->items) {
      if (const auto* a = ast::as<ast::AssertionDecl>(item.get())) {
        AssertionEntry e;
        e.name = a->name.text;
        e.file = file.get();
        e.path = path;
        e.line = model.sources->lineCol(file->id, a->range.begin).line;
        e.assertion = a;
        entries.push_back(std::move(e));
      } else if (const auto* block = ast::as<ast::CspBlock>(item.get())) {
        // The block was parsed (and its errors reported) by the front end already; parse it
        // again here only to find its assert lines, ignoring diagnostics.
        DiagnosticEngine scratch;
        csp::Script script = csp::parseScript(file->id, block->text, block->textRange.begin, scratch);
        std::vector<CspAssert> asserts;
        collectAsserts(script.decls, false, asserts);
        for (std::size_t i = 0; i < asserts.size(); ++i) {
          AssertionEntry e;
          e.name = block->name.text + "#" + std::to_string(i + 1);
          e.file = file.get();
          e.path = path;
          e.line = model.sources->lineCol(file->id, asserts[i].decl->range.begin).line;
          e.block = block;
          e.cspText = asserts[i].decl->rawText;
          e.cspRange = asserts[i].decl->rawRange;
          e.cspTimed = asserts[i].timed;
          entries.push_back(std::move(e));
        }
      }
    }
  }
  return entries;
}

}  // namespace rc::verify
