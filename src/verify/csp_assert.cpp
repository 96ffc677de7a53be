#include "verify/csp_assert.h"

#include <fmt/format.h>

#include <optional>
#include <vector>

#include "verify/build.h"
#include "csp/lexer.h"

namespace rc::verify {

namespace {

using ast::AssertionKind;
using csp::Token;

// Reads the tokens of one assert line. Positions are those of the file (the line is lexed in
// place), so every message can name file:line:col.
class AssertReader {
 public:
  AssertReader(const SourceManager& sources, const AssertionEntry& entry) : sources_(sources), entry_(entry) {}

  CspAssertQuery read() {
    DiagnosticEngine diags;
    tokens_ = csp::lex(entry_.cspRange.file, entry_.cspText, entry_.cspRange.begin, diags);
    if (diags.hasErrors()) return error(diagnosticLine(sources_, diags.all().front()));
    std::size_t i = 1;  // tokens_[0] is `assert`
    if (i < end() && tokens_[i].isKw("not")) {
      out_.query.negated = true;
      ++i;
    }
    const std::optional<std::size_t> op = findOperator(i);
    if (!op) {
      return unsupported(fmt::format("'{}': this form of assert is not supported (expected [T=, [F=, [FD= or :[…])",
                                     entry_.cspText));
    }
    const Token& t = tokens_[*op];
    if (*op == i) return syntaxError(t.range, fmt::format("expected a process before '{}'", t.text));
    ProcessSide left = sideOf(i, *op);
    if (t.isOp(":[")) return property(std::move(left), *op + 1);
    if (*op + 1 >= end()) return syntaxError(t.range, fmt::format("expected a process after '{}'", t.text));
    // FDR: `assert Spec [T= Impl` — the left side is the specification.
    out_.query.form = ProcessQuery::Form::Refinement;
    out_.query.model = t.text == "[T=" ? check::RefinementModel::Traces
                     : t.text == "[F=" ? check::RefinementModel::Failures
                                       : check::RefinementModel::FailuresDivergences;
    out_.query.spec = std::move(left);
    out_.query.impl = sideOf(*op + 1, end());
    return ok();
  }

 private:
  std::size_t end() const { return tokens_.size() - 1; }  // the index of the End token

  // The first refinement operator or `:[` outside brackets, from token `from`.
  std::optional<std::size_t> findOperator(std::size_t from) const {
    int depth = 0;
    for (std::size_t j = from; j < end(); ++j) {
      const Token& t = tokens_[j];
      if (t.kind != csp::Tok::Op) continue;
      if (depth == 0 && (t.text == "[T=" || t.text == "[F=" || t.text == "[FD=" || t.text == ":[")) return j;
      if (t.text == "(" || t.text == "{" || t.text == "{|" || t.text == "[" || t.text == "[[" || t.text == "[|") ++depth;
      if (t.text == ")" || t.text == "}" || t.text == "|}" || t.text == "]" || t.text == "]]" || t.text == "|]") --depth;
    }
    return std::nullopt;
  }

  // Tokens [b, e) as a process expression, with its exact text and place.
  ProcessSide sideOf(std::size_t b, std::size_t e) const {
    ProcessSide s;
    s.range = SourceRange::cover(tokens_[b].range, tokens_[e - 1].range);
    s.text = entry_.cspText.substr(s.range.begin - entry_.cspRange.begin, s.range.end - s.range.begin);
    s.timed = entry_.cspTimed;
    return s;
  }

  // `P :[words [M]]` from token `i` (just after `:[`).
  CspAssertQuery property(ProcessSide subject, std::size_t i) {
    std::string words;
    const SourceRange at = tokens_[i < end() ? i : i - 1].range;
    for (; i < end(); ++i) {
      const Token& t = tokens_[i];
      if (t.kind == csp::Tok::Ident || t.kind == csp::Tok::Keyword) {
        if (!words.empty()) words += ' ';
        words += t.text;
      } else if (!t.isOp("-")) {
        break;  // `deadlock-free` is spelled with a minus
      }
    }
    std::string model;  // "", "T", "F" or "FD"
    bool closed = false;
    if (i < end() && tokens_[i].text == "[" && i + 2 < tokens_.size()) {
      model = tokens_[i + 1].text;
      const std::string& close = tokens_[i + 2].text;
      if (close != "]" && close != "]]")
        return syntaxError(tokens_[i + 2].range, fmt::format("expected ']' after the model '{}'", model));
      closed = close == "]]";
      i += 3;
    }
    if (!closed) {
      if (i >= end() || tokens_[i].text != "]")
        return syntaxError(tokens_[i < end() ? i : end() - 1].range, "expected ']' to close ':['");
      ++i;
    }
    if (model != "" && model != "T" && model != "F" && model != "FD")
      return syntaxError(at, fmt::format("unknown semantic model '{}' (expected T, F or FD)", model));
    const std::string modelSuffix = model.empty() ? "" : " [" + model + "]";
    if (words == "has trace") return hasTrace(std::move(subject), model, i);
    if (i < end()) return syntaxError(tokens_[i].range, fmt::format("unexpected '{}' after the property", tokens_[i].text));

    ProcessQuery& q = out_.query;
    q.form = ProcessQuery::Form::Property;
    q.spec = std::move(subject);
    if (words == "deadlock free") {
      if (model == "T") return unsupported("':[deadlock free [T]]' is not supported (FDR checks deadlock in F or FD)");
      q.property = AssertionKind::DeadlockFree;
      q.fdrDeadlock = true;
      q.deadlockModel = model == "F" ? check::Model::Failures : check::Model::FailuresDivergences;
      return ok();
    }
    if (words == "divergence free" || words == "livelock free") {
      if (!model.empty() && model != "FD")
        return unsupported(fmt::format("':[{}{}]' is not supported (divergence is observed in FD only)", words, modelSuffix));
      q.property = AssertionKind::DivergenceFree;
      return ok();
    }
    if (words == "deterministic") {
      if (!model.empty() && model != "FD")
        return unsupported(fmt::format("':[deterministic{}]' is not supported (determinism is checked in FD)", modelSuffix));
      q.property = AssertionKind::Deterministic;
      return ok();
    }
    return unsupported(fmt::format("the property ':[{}{}]' is not supported (expected deadlock free, divergence free, "
                                   "livelock free, deterministic or has trace)",
                                   words, modelSuffix));
  }

  // `P :[has trace]: <e1, …, en>` is `P [T= e1 -> … -> en -> STOP`: P can do the trace iff
  // that process's traces are among P's.
  CspAssertQuery hasTrace(ProcessSide subject, const std::string& model, std::size_t i) {
    if (!model.empty() && model != "T")
      return unsupported(fmt::format("':[has trace [{}]]' is not supported (only traces)", model));
    if (i >= end() || !tokens_[i].isOp(":")) return syntaxError(tokens_[i < end() ? i : end() - 1].range, "expected ': <trace>' after ':[has trace]'");
    ++i;
    if (i >= end() || !tokens_[i].isOp("<") || !tokens_[end() - 1].isOp(">"))
      return syntaxError(tokens_[i < end() ? i : end() - 1].range, "expected a trace '<e1, …>' after ':[has trace]:'");
    const std::size_t open = i, close = end() - 1;
    std::string process;
    int depth = 0;
    std::size_t first = open + 1;
    for (std::size_t j = open + 1; j <= close; ++j) {
      const std::string& t = tokens_[j].text;
      const bool separator = j == close || (depth == 0 && tokens_[j].isOp(","));
      if (!separator) {
        if (t == "(" || t == "{" || t == "{|" || t == "<") ++depth;
        if (t == ")" || t == "}" || t == "|}" || t == ">") --depth;
        continue;
      }
      if (j == first) {
        if (j == close && j == open + 1) break;  // `<>`
        return syntaxError(tokens_[j].range, "expected an event in the trace");
      }
      process += sideOf(first, j).text + " -> ";
      first = j + 1;
    }
    process += "STOP";
    ProcessQuery& q = out_.query;
    q.form = ProcessQuery::Form::Refinement;
    q.model = check::RefinementModel::Traces;
    q.spec = std::move(subject);
    q.impl.text = process;
    q.impl.range = SourceRange::cover(tokens_[open].range, tokens_[close].range);
    q.impl.timed = false;  // the trace lists its tocks itself
    q.failureText = fmt::format("{} cannot perform the last event of this trace", q.spec.text);
    q.refinesText = fmt::format("{} can perform the trace {}", q.spec.text, sideOf(open, close + 1).text);
    return ok();
  }

  CspAssertQuery ok() {
    out_.ok = true;
    return std::move(out_);
  }
  CspAssertQuery error(std::string message) {
    CspAssertQuery r;
    r.verdict = AssertionVerdict::Error;
    r.message = std::move(message);
    return r;
  }
  CspAssertQuery syntaxError(SourceRange at, std::string message) {
    Diagnostic d;
    d.code = "CSPASSERT";
    d.range = at;
    d.message = std::move(message);
    return error(diagnosticLine(sources_, d));
  }
  CspAssertQuery unsupported(std::string message) {
    CspAssertQuery r;
    r.verdict = AssertionVerdict::Unsupported;
    r.message = std::move(message);
    return r;
  }

  const SourceManager& sources_;
  const AssertionEntry& entry_;
  std::vector<Token> tokens_;
  CspAssertQuery out_;
};

}  // namespace

CspAssertQuery readCspAssert(const SourceManager& sources, const AssertionEntry& entry) {
  return AssertReader(sources, entry).read();
}

AssertionResult verifyCspAssert(const sema::Project& project, const AssertionEntry& entry,
                                const VerifySettings& settings) {
  AssertionResult result;
  result.name = entry.name;
  result.file = entry.path;
  result.line = entry.line;
  result.semantics = timingWord(entry.block->timing);
  const CspAssertQuery read = readCspAssert(project.sources, entry);
  if (!read.ok) {
    result.verdict = read.verdict;
    result.message = read.message;
    return result;
  }
  // The block's timing is the semantics: its processes and the model elements they use.
  std::vector<bool> semantics;
  if (entry.block->timing != ast::Timing::Timed) semantics.push_back(false);
  if (entry.block->timing != ast::Timing::Untimed) semantics.push_back(true);
  for (const bool timed : semantics)
    result.results.push_back(verifyProcessQuery(project, entry, read.query, settings, timed));
  combineResults(result);
  return result;
}

}  // namespace rc::verify
