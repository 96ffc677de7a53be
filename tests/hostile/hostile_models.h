// The pathological projects of the hostile-input suite (issue 18), generated at a size chosen by
// the caller: the short slice of the default test run uses sizes that still cross every limit
// the tool has (expression depth 500, …) but run in seconds under the sanitizers; the long run
// uses the sizes (15,000 terms, 40,000 states, …).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace rc::hostile {

struct HostileCase {
  std::string name;
  // Files of the project, relative to its folder; contents are bytes (NUL, BOM, garbage allowed).
  std::vector<std::pair<std::string, std::string>> files;
  // The path the commands are given: empty for the project folder, else a path inside it or an
  // absolute one (/dev/zero).
  std::string path;
  std::string target = "S";  // for explore, animate, conform
  std::string module = "M";  // for generate, simulate
  std::string trace = "tock\ntock\n";
  // animate's stdin: take the first choice twice, print the trace, undo, restart, a bad number.
  std::string animateScript = "1\n1\nt\nu\nr\n99\nq\n";
  // Run after the files are written (chmod 000); `asNobody` when it needs a user without
  // root's way past permissions.
  std::function<void(const std::filesystem::path&)> prepare;
  bool asNobody = false;
  std::string unreadable;  // a file `prepare` makes unreadable: when it is not, the case is skipped
  std::vector<std::string> alsoFormat;  // files `prepare` makes, given to `format` too
  // Text no command may print for this case (a silent pass, a wrong reason).
  std::vector<std::string> forbidden;
};

// The cases at the short slice's sizes (`full` false) or the (`full` true).
std::vector<HostileCase> hostileCases(bool full);

}  // namespace rc::hostile
