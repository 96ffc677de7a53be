#pragma once
#include <gtest/gtest.h>

#include <string>

#include "csp/evaluator.h"
#include "csp/parser.h"
#include "syntax/diagnostics.h"
#include "syntax/source.h"

namespace rc::csp::test {

// A script in its own buffer plus an evaluator over it.
struct Loaded {
  SourceManager sm;
  DiagnosticEngine diags;
  FileId file = kNoFile;
  Script script;
  Evaluator eval{diags};

  explicit Loaded(std::string text) {
    file = sm.addBuffer("test.csp", std::move(text));
    script = parseScript(file, sm.text(file), 0, diags);
    eval.load(script);
  }
  std::string value(const std::string& name) {
    auto v = eval.value(name);
    return v ? toString(*v) : "<error>";
  }
  std::string firstMessage() const { return diags.all().empty() ? "" : diags.all()[0].message; }
  LineCol firstPos() const { return sm.lineCol(file, diags.all().at(0).range.begin); }
};

}  // namespace rc::csp::test
