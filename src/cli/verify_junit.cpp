#include "cli/verify_junit.h"

#include <fmt/format.h>

#include <filesystem>
#include <map>

#include "cli/verify_report.h"
#include "common/xml_escape.h"

namespace rc::cli {

namespace {

// One <testcase>: an assertion in one semantics, or the whole assertion when it never reached a
// semantics (a name that does not resolve, an interrupted run).
struct Case {
  std::string name, classname;
  double seconds = 0;
  AssertionVerdict verdict = AssertionVerdict::Error;
  std::string message;                     // error / unsupported reason, or notes
  const RenderedBehaviour* counterexample = nullptr;
  std::string location;                    // file:line, for the body
};

struct Suite {
  std::string name;
  std::vector<Case> cases;
  double seconds = 0;
  std::size_t failures = 0, errors = 0, skipped = 0;
};

std::string attr(const std::string& name, const std::string& value) {
  return fmt::format(" {}=\"{}\"", name, xmlEscape(value));
}

std::string seconds(double s) { return fmt::format("{:.3f}", s); }

// The counter-example in one line for the message attribute: what failed and the trace.
std::string failureSummary(const RenderedBehaviour& b) {
  if (b.trace.empty()) return b.failure;
  return fmt::format("{} (trace: <{}>)", b.failure, fmt::join(b.trace, ", "));
}

void addCase(Suite& suite, Case c) {
  suite.seconds += c.seconds;
  if (c.verdict == AssertionVerdict::Fails) ++suite.failures;
  if (c.verdict == AssertionVerdict::Error) ++suite.errors;
  if (c.verdict == AssertionVerdict::Unsupported) ++suite.skipped;
  suite.cases.push_back(std::move(c));
}

std::string caseXml(const Case& c) {
  std::string out = "    <testcase" + attr("name", c.name) + attr("classname", c.classname) + attr("time", seconds(c.seconds));
  switch (c.verdict) {
    case AssertionVerdict::Holds: return out + "/>\n";
    case AssertionVerdict::Fails: {
      out += ">\n      <failure type=\"counterexample\"";
      if (c.counterexample) {
        out += attr("message", failureSummary(*c.counterexample)) + ">";
        out += xmlEscape(c.location + "\n" + behaviourText(*c.counterexample, "", true));
      } else {
        out += attr("message", c.message) + ">" + xmlEscape(c.location);
      }
      return out + "</failure>\n    </testcase>\n";
    }
    case AssertionVerdict::Error:
      return out + ">\n      <error type=\"error\"" + attr("message", c.message) + ">" + xmlEscape(c.location) +
             "</error>\n    </testcase>\n";
    case AssertionVerdict::Unsupported:
      return out + ">\n      <skipped" + attr("message", c.message) + "/>\n    </testcase>\n";
  }
  return out + "/>\n";
}

}  // namespace

std::string renderJUnitReport(const std::vector<JUnitProject>& projects, double totalSeconds) {
  // Suites in the order their first assertion comes (files are read in order).
  std::vector<Suite> suites;
  std::map<std::string, std::size_t> suiteOf;
  for (const auto& project : projects) {
    for (const auto& r : project.results) {
      const std::string suiteName = project.label.empty() ? r.file : project.label + ": " + r.file;
      auto [it, fresh] = suiteOf.emplace(suiteName, suites.size());
      if (fresh) suites.push_back(Suite{suiteName, {}, 0, 0, 0, 0});
      Suite& suite = suites[it->second];
      const std::string classname = std::filesystem::path(r.file).stem().string();
      const std::string location = fmt::format("{}:{}", r.file, r.line);
      if (r.results.empty()) {
        addCase(suite, Case{r.name, classname, r.seconds, r.verdict, r.message, nullptr, location});
        continue;
      }
      for (const auto& s : r.results) {
        Case c{fmt::format("{} ({})", r.name, s.semantics), classname, s.seconds, s.verdict, s.message, nullptr, location};
        if (s.counterexample) c.counterexample = &*s.counterexample;
        addCase(suite, std::move(c));
      }
    }
  }
  std::size_t tests = 0, failures = 0, errors = 0, skipped = 0;
  for (const auto& s : suites) {
    tests += s.cases.size();
    failures += s.failures;
    errors += s.errors;
    skipped += s.skipped;
  }
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format("<testsuites name=\"robochart verify\" tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"{}\" time=\"{}\">\n",
                     tests, failures, errors, skipped, seconds(totalSeconds));
  for (const auto& s : suites) {
    out += "  <testsuite" + attr("name", s.name) +
           fmt::format(" tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"{}\" time=\"{}\">\n", s.cases.size(),
                       s.failures, s.errors, s.skipped, seconds(s.seconds));
    for (const auto& c : s.cases) out += caseXml(c);
    out += "  </testsuite>\n";
  }
  out += "</testsuites>\n";
  return out;
}

}  // namespace rc::cli
