// Fuzz target: the CSP dialect of csp blocks. The input is parsed as a script, loaded into an
// evaluator and a process library, every value definition is evaluated and every process is
// compiled and explored for a few hundred states. Any crash, hang or sanitizer report is a
// bug: every input must end in diagnostics or values.
#include <cstddef>
#include <cstdint>
#include <string>

#include "csp/evaluator.h"
#include "csp/parser.h"
#include "csp/process_library.h"
#include "csp/process_system.h"
#include "syntax/source.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  rc::SourceManager sources;
  const rc::FileId id = sources.addBuffer("fuzz.csp", std::string(reinterpret_cast<const char*>(data), size));
  rc::DiagnosticEngine diags;
  rc::csp::Script script = rc::csp::parseScript(id, sources.text(id), 0, diags);
  rc::csp::Evaluator evaluator(diags);
  evaluator.setDepthLimit(200);
  rc::csp::ProcessLibrary library(evaluator, diags);
  library.load(script);
  for (const auto& d : script.decls)
    if (d.kind == rc::csp::Decl::Kind::Definition && !d.hasParams && d.params.empty()) evaluator.value(d.name);
  for (const std::string& name : library.processNames()) {
    auto process = library.compile(name);
    if (!process) continue;
    // A bounded breadth-first walk: enough to run every operator's successor rules.
    std::string state;
    process->initialState(state);
    std::vector<std::string> frontier{state};
    std::size_t seen = 0;
    while (!frontier.empty() && seen < 300) {
      std::vector<std::string> next;
      for (const auto& s : frontier)
        process->forEachSuccessor(s, [&](rc::check::Label, std::string_view t) {
          if (++seen < 300) next.emplace_back(t);
        });
      frontier = std::move(next);
    }
  }
  return 0;
}
