#include "hostile/clean_outcome.h"

#include <nlohmann/json.hpp>

#include "common/unsafe_characters.h"

namespace rc::hostile {

namespace {

// The first character of `text` a terminal would act on (common/unsafe_characters.h), as a
// description, or empty. Bytes that are not UTF-8 do not count: a terminal shows them as such.
std::string firstUnsafeCharacter(const std::string& text) {
  for (size_t i = 0; i < text.size();) {
    size_t len = utf8SequenceLength(std::string_view(text).substr(i));
    if (len == 0) {
      ++i;
      continue;
    }
    uint32_t cp = utf8CodePoint(std::string_view(text).substr(i), len);
    if (isUnsafeCodePoint(cp) && cp != '\r') {
      char buf[64];
      std::snprintf(buf, sizeof buf, "U+%04X at byte %zu", static_cast<unsigned>(cp), i);
      return buf;
    }
    i += len;
  }
  return "";
}

std::string head(const std::string& text, size_t n = 600) {
  return text.size() <= n ? text : text.substr(0, n) + "…";
}

}  // namespace

std::string problemWith(const Invocation& inv, const ChildOutcome& o) {
  std::string what;
  if (!o.started) what = "could not be started (" + o.startError + ")";
  else if (o.overMemory) what = "went past the memory limit";
  else if (o.timedOut) what = "was still running at the time limit (" + std::to_string(o.seconds) + " s)";
  else if (!o.exited) what = "died of signal " + std::to_string(o.signal);
  else if (o.status == 3 || o.err.find("internal error") != std::string::npos) what = "reported an internal error";
  // A sanitizer build's report ends the run with exit status 1, which is a documented status:
  // only its text tells it from a verdict (make test-sanitize runs this suite too).
  else if (o.err.find("ERROR: AddressSanitizer") != std::string::npos ||
           o.err.find("ERROR: LeakSanitizer") != std::string::npos || o.err.find(": runtime error: ") != std::string::npos)
    what = "was stopped by a sanitizer";
  else if (o.status > 2) what = "exited with the undocumented status " + std::to_string(o.status);
  else if (inv.json) {
    auto j = nlohmann::json::parse(o.out, nullptr, false);
    if (j.is_discarded() || !j.is_object()) what = "printed no JSON object on stdout";
  }
  if (what.empty()) {
    if (auto u = firstUnsafeCharacter(o.err); !u.empty()) what = "printed " + u + " raw on stderr";
    else if (auto v = inv.printsModelText ? "" : firstUnsafeCharacter(o.out); !v.empty())
      what = "printed " + v + " raw on stdout";
  }
  if (what.empty()) return "";
  return inv.label + " " + what + " (exit " + std::to_string(o.status) + ")\n  stdout: " + head(o.out) +
         "\n  stderr: " + head(o.err) + "\n";
}

}  // namespace rc::hostile
