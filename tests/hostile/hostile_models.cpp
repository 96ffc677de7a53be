#include "hostile/hostile_models.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>

namespace rc::hostile {

namespace fs = std::filesystem;
using namespace std::string_literals;

namespace {

std::string repeat(const std::string& s, size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (size_t i = 0; i < n; ++i) out += s;
  return out;
}

// How large each pathology is. Short: past every depth limit (500) yet quick under ASan.
struct Sizes {
  size_t terms, parens, unary, statements, ifs, nesting, states, literals, eventLiterals, cspOperands, cspParens,
      garbage, elements, machines;
};
constexpr Sizes kShort{2000, 2000, 2000, 2000, 800, 600, 2000, 2000, 300, 3000, 2000, 4096, 2000, 200};
constexpr Sizes kFull{15000, 10000, 10000, 20000, 5000, 2000, 40000, 100000, 2000, 20000, 10000, 1 << 20, 100000, 2000};
// Just inside the parser's nesting limit (256) and the expression depth limit (500), so that the
// model reaches every later pass: type checker, semantics, code generator, diagrams, printer.
constexpr size_t kAllowedNesting = 120, kAllowedTerms = 490;

// A machine S (its body given), in a controller C and a module M, and assertions that exercise
// both semantics on the machine and on the module.
HostileCase machineCase(std::string name, const std::string& top, const std::string& body,
                        const std::string& moreAssertions = "") {
  HostileCase c;
  c.name = std::move(name);
  c.files = {{"m.rct", top + "stm S {\n" + body + "}\ncontroller C { sref s = S }\nrobotic platform P { }\n" +
                           "module M { rref p = P cref c = C }\n"},
             {"m.assertions", "assertion a : S is deadlock-free\nuntimed assertion b : M is deadlock-free\n" +
                                  moreAssertions}};
  return c;
}

// A machine whose state A's entry action is `entry` (an action over `var x : int`, `var b`).
HostileCase entryCase(std::string name, const std::string& entry) {
  return machineCase(std::move(name), "",
                     "  var x : int\n  var b : boolean\n  initial i\n  state A { entry " + entry +
                         " }\n  transition t { from i to A }\n");
}

std::string ifChain(size_t n) {
  return repeat("if x > 0 then ", n) + "x = 1" + repeat(" else x = 2 end", n);
}

// States nested `n` deep, each composite with its own initial junction.
std::string nestedStates(size_t n) {
  std::string open, close;
  for (size_t i = 0; i < n; ++i) {
    const std::string k = std::to_string(i);
    open += "state N" + k + " {\ninitial j" + k + "\n";
    close = "transition u" + k + " { from j" + k + " to N" + std::to_string(i + 1) + " }\n}\n" + close;
  }
  return "  initial i\n" + open + "state N" + std::to_string(n) + " { }\n" + close + "  transition t { from i to N0 }\n";
}

// A ring of `n` states: one reachable state each (untriggered steps: τ, so no deadlock).
std::string ringOfStates(size_t n) {
  std::string s = "  initial i\n";
  for (size_t k = 0; k < n; ++k) s += "  state s" + std::to_string(k) + " { }\n";
  s += "  transition t { from i to s0 }\n";
  for (size_t k = 0; k < n; ++k)
    s += "  transition t" + std::to_string(k) + " { from s" + std::to_string(k) + " to s" + std::to_string((k + 1) % n) + " }\n";
  return s;
}

std::string enumeration(size_t n) {
  std::string s = "enumeration Big {";
  for (size_t k = 0; k < n; ++k) s += " L" + std::to_string(k);
  return s + " }\n";
}

// Deterministic bytes that are not a model (a linear congruential generator: same file each run).
std::string garbage(size_t n) {
  std::string s(n, '\0');
  uint32_t x = 12345;
  for (auto& ch : s) {
    x = x * 1103515245u + 12345u;
    ch = static_cast<char>(x >> 23);
  }
  return s;
}

const std::string kBidiAndControls = "\xe2\x80\xae\xe2\x81\xa6\xc2\x9b\xe2\x80\x8f\xd8\x9c";

}  // namespace

std::vector<HostileCase> hostileCases(bool full) {
  const Sizes& n = full ? kFull : kShort;
  std::vector<HostileCase> cases;

  // Deep expressions and statements: every recursive walk must bound its depth or not recurse.
  cases.push_back(entryCase("deep_sum", "x = 1" + repeat(" + 1", n.terms)));
  cases.push_back(entryCase("deep_parentheses", "x = " + repeat("(", n.parens) + "1" + repeat(")", n.parens)));
  cases.push_back(entryCase("deep_negation", "b = " + repeat("not ", n.unary) + "true"));
  cases.push_back(entryCase("deep_minus", "x = " + repeat("- ", n.unary) + "1"));
  cases.push_back(entryCase("long_statement_sequence", "x = 1" + repeat(" ; x = x + 1", n.statements)));
  cases.push_back(entryCase("deep_if", ifChain(n.ifs)));
  cases.push_back(machineCase("deep_state_nesting", "", nestedStates(n.nesting)));
  // The same just inside the limits: valid models that every command must go all the way through.
  cases.push_back(entryCase("allowed_sum", "x = 1" + repeat(" - 1 + 1", kAllowedTerms / 2)));
  cases.push_back(entryCase("allowed_parentheses",
                            "x = " + repeat("(1 + ", kAllowedNesting / 2) + "1" + repeat(")", kAllowedNesting / 2)));
  cases.push_back(entryCase("allowed_negation", "b = " + repeat("not ", kAllowedNesting) + "true"));
  cases.push_back(entryCase("allowed_if", ifChain(kAllowedNesting / 2)));
  cases.push_back(machineCase("allowed_state_nesting", "", nestedStates(kAllowedNesting / 2)));

  // Size: a machine of many states, an enumeration of many literals carried by an event.
  cases.push_back(machineCase("many_states", "", ringOfStates(n.states)));
  cases.push_back(machineCase("huge_enumeration", enumeration(n.literals),
                              "  var c : Big = Big::L1\n  initial i\n  state A { }\n"
                              "  transition t { from i to A }\n  transition u { from A to A action c = Big::L2 }\n"));
  // An event that carries an enumeration: as many transitions from a state as literals, so
  // the size is what a search can do in seconds.
  cases.push_back(machineCase("enumeration_event", enumeration(n.eventLiterals) + "interface I { event e : Big }\n",
                              "  uses I\n  var c : Big = Big::L1\n  initial i\n  state A { }\n"
                              "  transition t { from i to A }\n  transition u { from A to A trigger e ? c }\n"));

  // A controller of many machines: the product of their states is far beyond any search.
  {
    HostileCase c;
    c.name = "many_machines";
    std::string refs;
    for (size_t k = 0; k < n.machines; ++k) refs += " sref s" + std::to_string(k) + " = S";
    c.files = {{"m.rct", "interface I { event e }\nstm S { uses I initial i state A { } state B { }\n"
                         "  transition t { from i to A } transition u { from A to B trigger e }\n"
                         "  transition v { from B to A } }\n"
                         "controller C { uses I" + refs + " }\nrobotic platform P { }\nmodule M { rref p = P cref c = C }\n"},
               {"m.assertions", "assertion a : M is deadlock-free\nassertion b : C is deadlock-free\n"}};
    c.target = "C";
    cases.push_back(std::move(c));
  }

  // Collections written out in full, in the model and in csp blocks.
  {
    std::string seq = "<0", set = "{0";
    for (size_t k = 1; k < n.elements; ++k) seq += ", " + std::to_string(k % 7), set += ", " + std::to_string(k);
    seq += ">", set += "}";
    HostileCase c = machineCase("huge_collection_literals", "import sequence_toolkit::*\n",
                                "  var s : Seq(int) = " + seq + "\n  var t : Set(int) = " + set +
                                    "\n  var x : int\n  initial i\n  state A { entry x = size(t) }\n"
                                    "  transition t { from i to A }\n");
    c.files[1].second += "csp B csp-begin\nchannel c : {0.." + std::to_string(n.elements * 10) +
                         "}\nP = c?x -> P\nQ = " + repeat("if true then ", n.cspParens / 4) + "STOP" +
                         repeat(" else STOP", n.cspParens / 4) + "\nR = " + repeat("let X = ", n.cspParens / 4) +
                         "STOP" + repeat(" within X", n.cspParens / 4) +
                         "\nassert P :[deadlock free]\nassert Q :[deadlock free]\nassert R :[deadlock free]\n"
                         "csp-end\n";
    cases.push_back(std::move(c));
  }

  // Literals whose default bounds are far too large to build.
  cases.push_back(machineCase("huge_literals", "interface O { event out : nat }\n",
                              "  uses O\n  var count : nat\n  var big : int = 9223372036854775807\n  clock T\n"
                              "  initial i0\n  state s0 { }\n  state s1 { }\n  transition t0 { from i0 to s0 }\n"
                              "  transition t1 { from s0 to s0 condition count < 50000000 action count = count + 1 ; out ! count }\n"
                              "  transition t2 { from s0 to s1 condition since(T) >= 5000000 }\n"
                              "  transition t3 { from s1 to s0 action #T }\n",
                              "timed assertion c : S is timelock-free\n"));
  cases.push_back(entryCase("overflowing_literals",
                            "x = 99999999999999999999 ; x = -9223372036854775808 ; x = 18446744073709551616"));

  // Types that contain themselves.
  cases.push_back(machineCase("recursive_records",
                              "datatype D {\n  x : D\n}\ndatatype E {\n  y : F\n}\ndatatype F {\n  z : E\n}\n",
                              "  var v : D\n  var w : E\n  initial i\n  state A { }\n  transition t { from i to A }\n"));

  // csp blocks nested and chained far.
  {
    HostileCase c = entryCase("deep_csp_blocks", "x = 1");
    c.files[1].second += "csp P csp-begin\nchannel a\nP = a -> STOP" + repeat(" [] a -> STOP", n.cspOperands) +
                         "\nQ = " + repeat("(", n.cspParens) + "STOP" + repeat(")", n.cspParens) +
                         "\nR = " + repeat("a -> ", n.cspOperands) + "STOP\nassert Q :[deadlock free]\n"
                         "assert R :[deadlock free]\ncsp-end\n";
    cases.push_back(std::move(c));
  }

  // Definitions that lead back to themselves: an operation that calls itself, junctions in a
  // loop without a trigger, constants and functions defined by themselves, unguarded CSP.
  {
    HostileCase c;
    c.name = "recursive_operation";
    c.files = {{"m.rct", "interface OpsDef { Rec() }\n"
                         "operation Rec() {\n  requires OpsDef\n  initial i0\n  final f0\n"
                         "  transition t0 { from i0 to f0 action Rec() }\n}\n"
                         "stm S {\n  requires OpsDef\n  initial i\n  state A { entry Rec() }\n"
                         "  transition t { from i to A }\n}\n"
                         "controller C { opref r = Rec sref s = S }\nrobotic platform P { }\n"
                         "module M { rref p = P cref c = C }\n"},
               {"m.assertions", "assertion a : C is deadlock-free\nassertion b : M is deadlock-free\n"}};
    c.target = "C";
    cases.push_back(std::move(c));
  }
  cases.push_back(machineCase("junction_cycle", "",
                              "  var x : int\n  initial i\n  junction j1\n  junction j2\n  state A { }\n"
                              "  transition t { from i to j1 }\n  transition u { from j1 to j2 action x = 1 }\n"
                              "  transition v { from j2 to j1 }\n  transition w { from j2 to A condition x > 5 }\n"));
  cases.push_back(machineCase("self_referential_constants", "",
                              "  const c : int = c + 1\n  const d : int = e\n  const e : int = d\n  var x : int\n"
                              "  initial i\n  state A { entry x = c + d }\n  transition t { from i to A }\n"));
  cases.push_back(machineCase("recursive_function",
                              "function f(n : int) : int {\n  postcondition result == f(n + 1)\n}\n",
                              "  var x : int\n  initial i\n  state A { entry x = f(0) }\n  transition t { from i to A }\n"));
  {
    HostileCase c = entryCase("unguarded_csp_recursion", "x = 1");
    c.files[1].second += "csp B csp-begin\nchannel a\nf(n) = f(n + 1)\nP = P\nQ = Q [] a -> Q\n"
                         "R = if f(0) == 0 then STOP else STOP\nT = T ; a -> STOP\nU = U ||| a -> STOP\n"
                         "assert P :[deadlock free]\nassert Q :[deadlock free]\nassert R :[deadlock free]\n"
                         "assert T :[deadlock free]\nassert U :[deadlock free]\nassert P [T= Q\ncsp-end\n";
    cases.push_back(std::move(c));
  }
  {
    // Bounds far too large to build, given where the user gives them.
    HostileCase c = machineCase("huge_bounds", "interface I { event e : int }\n",
                                "  uses I\n  var x : int\n  initial i\n  state A { }\n  transition t { from i to A }\n"
                                "  transition u { from A to A trigger e ? x }\n");
    c.files[1].second += "csp B csp-begin\nnametype core_int = { -1000000000..1000000000}\ncsp-end\n";
    cases.push_back(std::move(c));
  }
  cases.push_back(machineCase("division_by_zero", "",
                              "  var x : int\n  var r : real\n  initial i\n  state A { entry r = 1 / 0 ; x = 1 % 0 ; "
                              "r = (x - x) / (x - x) }\n  transition t { from i to A }\n"));

  // Input files as hostile as the models: a trace and an animate script of garbage, huge
  // numbers, control characters and a very long line.
  {
    HostileCase c = machineCase("hostile_inputs", "interface I { event e : int }\n",
                                "  uses I\n  var x : int\n  initial i\n  state A { }\n  transition t { from i to A }\n"
                                "  transition u { from A to A trigger e ? x }\n");
    c.trace = "tock\ne.in.99999999999999999999999\ne.in.nan\n\x1b[2J\xe2\x80\xae\n" + garbage(2000) + "\n" +
              std::string(1 << 16, 'e') + "\n";
    c.target = "S";
    c.animateScript = "99999999999999999999\n-1\n0\n1e9\n\x1b[2J\xe2\x80\xae\n" + garbage(500) + "\n" +
                      std::string(1 << 16, '1') + "\nq\n";
    cases.push_back(std::move(c));
  }

  // Text a terminal would act on: in strings and comments (a valid model), and in names (not).
  cases.push_back(machineCase("controls_in_strings_and_comments", "// \x1b[2J" + kBidiAndControls + "\n",
                              "  var s : string = \"x" + kBidiAndControls + "y\"\n  /* " + kBidiAndControls +
                                  " */\n  initial i\n  state A { entry s = \"" + kBidiAndControls +
                                  "\" }\n  transition t { from i to A }\n"));
  cases.push_back(machineCase("controls_in_names", "",
                              "  var x" + kBidiAndControls + " : int\n  initial i\n  state A\x1b[31m { }\n"
                              "  transition t { from i to A }\n"));
  {
    HostileCase c = machineCase("bom_and_nul", "", "  initial i\n  state A { }\n  transition t { from i to A }\n");
    c.files[0].second = "\xef\xbb\xbf" + c.files[0].second;
    c.files[1].second = "\xef\xbb\xbf" + c.files[1].second;
    c.files.push_back({"nul.rct", "package Z\n// a NUL: \0 here\nstm Q { }\n"s});
    cases.push_back(std::move(c));
  }
  cases.push_back(machineCase("invalid_utf8_in_strings", "",
                              "  var s : string = \"a\xff\xfe\xc3\"\n  initial i\n  state A { }\n  transition t { from i to A }\n"));

  // Not models at all.
  {
    HostileCase c;
    c.name = "binary_garbage";
    c.files = {{"m.rct", garbage(n.garbage)}, {"m.assertions", garbage(n.garbage / 4)}};
    cases.push_back(std::move(c));
  }
  {
    HostileCase c;
    c.name = "empty_files";
    c.files = {{"m.rct", ""}, {"m.assertions", ""}};
    cases.push_back(std::move(c));
  }
  {
    HostileCase c = machineCase("long_identifier", "", "  initial i\n  state A { }\n  transition t { from i to A }\n");
    const std::string longName(full ? (1u << 20) : (64u << 10), 'S');
    c.files[0].second.replace(c.files[0].second.find("stm S"), 5, "stm " + longName);
    // Named through its module: one argument of more than 128 KiB cannot be passed to a program.
    c.target = "M";
    cases.push_back(std::move(c));
  }
  {
    HostileCase c;
    c.name = "dev_zero";
    c.path = "/dev/zero";
    cases.push_back(std::move(c));
  }

  // Model files that are not files: a link to a device, a named pipe (opening it would wait for
  // a writer for ever), a link loop.
  {
    HostileCase c = machineCase("devices_pipes_and_loops", "", "  initial i\n  state A { }\n  transition t { from i to A }\n");
    c.prepare = [](const fs::path& dir) {
      fs::create_symlink("/dev/zero", dir / "zero.rct");
      ::mkfifo((dir / "pipe.rct").c_str(), 0644);
      fs::create_symlink("loop2.rct", dir / "loop1.rct");
      fs::create_symlink("loop1.rct", dir / "loop2.rct");
    };
    c.forbidden = {"check passed"};
    c.alsoFormat = {"zero.rct", "pipe.rct", "loop1.rct"};
    cases.push_back(std::move(c));
  }

    // Unreadable parts of a project: an I/O error naming them, never a silent pass on the rest.
  {
    HostileCase c = machineCase("unreadable_parts", "", "  initial i\n  state A { }\n  transition t { from i to A }\n");
    c.files.push_back({"locked.rct", "package L\n"});
    c.files.push_back({"private/more.rct", "package K\n"});
    c.prepare = [](const fs::path& dir) {
      ::chmod((dir / "locked.rct").c_str(), 0);
      ::chmod((dir / "private").c_str(), 0);
    };
    c.asNobody = ::geteuid() == 0;
    c.unreadable = "locked.rct";
    c.forbidden = {"no such file", "check passed", "0 assertions"};
    cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace rc::hostile
