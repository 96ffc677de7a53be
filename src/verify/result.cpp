#include "verify/result.h"

namespace rc::verify {

const char* timingWord(ast::Timing t) {
  switch (t) {
    case ast::Timing::Timed: return "timed";
    case ast::Timing::Untimed: return "untimed";
    case ast::Timing::Default: return "both";
  }
  return "both";
}

const char* verdictWord(AssertionVerdict v) {
  switch (v) {
    case AssertionVerdict::Holds: return "holds";
    case AssertionVerdict::Fails: return "fails";
    case AssertionVerdict::Unsupported: return "unsupported";
    case AssertionVerdict::Error: return "error";
  }
  return "error";
}

void combineResults(AssertionResult& result) {
  if (result.results.empty()) return;
  bool anyFails = false, anyError = false, anyUnsupported = false;
  result.states = result.transitions = 0;
  result.seconds = 0;
  std::string messages;
  for (const auto& r : result.results) {
    anyFails |= r.verdict == AssertionVerdict::Fails;
    anyError |= r.verdict == AssertionVerdict::Error;
    anyUnsupported |= r.verdict == AssertionVerdict::Unsupported;
    result.states += r.states;
    result.transitions += r.transitions;
    result.seconds += r.seconds;
  }
  // One message when every semantics says the same (e.g. the element cannot be built).
  bool same = true;
  for (const auto& r : result.results) same &= r.message == result.results.front().message;
  for (const auto& r : result.results) {
    if (r.message.empty()) continue;
    if (!messages.empty()) messages += "; ";
    messages += same || result.results.size() == 1 ? r.message : r.semantics + ": " + r.message;
    if (same) break;
  }
  result.verdict = anyFails ? AssertionVerdict::Fails
                 : anyError ? AssertionVerdict::Error
                 : anyUnsupported ? AssertionVerdict::Unsupported
                 : AssertionVerdict::Holds;
  if (!messages.empty()) result.message = result.message.empty() ? messages : result.message + "; " + messages;
}

}  // namespace rc::verify
