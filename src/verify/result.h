// The outcome of verifying one assertion, independent of the transition system that produced
// it (counter-examples are rendered to names and configurations while the system is alive), so
// that the text and JSON printers need nothing else.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "semantics/system.h"

namespace rc::verify {

enum class AssertionVerdict { Holds, Fails, Unsupported, Error };
const char* verdictWord(AssertionVerdict v);
// "timed", "untimed" or "both" (no prefix): the semantics an assertion asks for.
const char* timingWord(ast::Timing t);

struct RenderedStep {
  std::string event;  // "" for the initial configuration; "τ", "✓", "tock" or an event name
  std::vector<semantics::MachineConfiguration> configuration;
};

// A behaviour that shows why an assertion fails (or, for a negated assertion that holds, the
// witness). A failure without any behaviour ("no such behaviour exists") has no steps.
struct RenderedBehaviour {
  std::string semantics;           // "untimed" or "timed"
  std::vector<std::string> trace;  // visible events in order (tock and ✓ included)
  std::vector<RenderedStep> steps; // the initial configuration, then one per transition (τ too)
  std::size_t loopStart = 0;       // steps[loopStart..] repeat forever (a τ-cycle, timed deadlock); 0: none
  std::string failure;             // what went wrong, in words
};

// One semantics (untimed or timed) of one assertion.
struct SemanticsResult {
  std::string semantics;  // "untimed" or "timed"
  AssertionVerdict verdict = AssertionVerdict::Error;
  std::uint64_t states = 0, transitions = 0;
  double seconds = 0;
  std::string message;                             // why error; notes otherwise
  std::optional<RenderedBehaviour> counterexample; // when verdict is Fails
  std::optional<RenderedBehaviour> witness;        // a holding negated / reachability assertion
};

struct AssertionResult {
  std::string name, file;
  unsigned line = 0;
  std::string semantics;  // "untimed", "timed" or "both"
  AssertionVerdict verdict = AssertionVerdict::Error;
  std::uint64_t states = 0, transitions = 0;
  double seconds = 0;
  std::string message;
  std::vector<SemanticsResult> results;
};

// Combines the per-semantics results of an assertion checked in both: it holds only if both
// hold; a definite failure wins over an error.
void combineResults(AssertionResult& result);

}  // namespace rc::verify
