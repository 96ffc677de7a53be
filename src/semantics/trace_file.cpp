#include "semantics/trace_file.h"

#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "semantics/value.h"

namespace rc::semantics {

namespace {

constexpr std::size_t kBufferBytes = 64 * 1024;
constexpr const char* kMagic = "robochart trace";

bool oneLine(const std::string& s) { return s.find_first_of("\r\n") == std::string::npos; }

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// `NAME=VALUE` → the pair; false without `=`.
bool splitAssignment(const std::string& text, std::pair<std::string, std::string>& out) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) return false;
  out = {trim(text.substr(0, eq)), trim(text.substr(eq + 1))};
  return !out.first.empty();
}

}  // namespace

std::vector<std::string> traceHeaderLines(const TraceHeader& h) {
  std::vector<std::string> out{std::string("# ") + kMagic};
  for (const auto& p : h.projects)
    if (oneLine(p)) out.push_back("# project: " + p);
  if (!h.module.empty() && oneLine(h.module)) out.push_back("# module: " + h.module);
  if (!h.types.empty()) out.push_back("# types: " + h.types);
  for (const auto& [name, value] : h.sets)
    if (oneLine(name) && oneLine(value)) out.push_back("# set: " + name + "=" + value);
  for (const auto& [name, value] : h.constants)
    if (oneLine(name) && oneLine(value)) out.push_back("# constant: " + name + "=" + value);
  return out;
}

bool readTraceHeaderLine(const std::string& comment, TraceHeader& h) {
  // `comment` is the whole line, starting with '#'.
  const std::string body = trim(comment.substr(1));
  if (body == kMagic) {
    h.present = true;
    return true;
  }
  const auto colon = body.find(": ");
  if (colon == std::string::npos) return false;
  const std::string key = body.substr(0, colon), value = trim(body.substr(colon + 2));
  std::pair<std::string, std::string> pair;
  if (key == "project" && !value.empty()) h.projects.push_back(value);
  else if (key == "module") h.module = value;
  else if (key == "types") h.types = value;
  else if (key == "set" && splitAssignment(value, pair)) h.sets.push_back(pair);
  else if (key == "constant" && splitAssignment(value, pair)) h.constants.push_back(pair);
  else return false;
  return true;
}

TraceReader::TraceReader() : buffer_(new char[kBufferBytes]) {}

TraceReader::~TraceReader() {
  if (file_) std::fclose(file_);
}

bool TraceReader::open(const std::string& path) {
  path_ = path;
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    error_ = path + ": is not a regular file (a folder, device or pipe); give a trace file";
    return false;
  }
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) {
    error_ = path + ": cannot read the trace file";
    return false;
  }
  // The header: comment and blank lines before the first event. Its keys count only after the
  // magic line, so that a hand-written comment is never taken for one.
  std::string text;
  for (;;) {
    const Line kind = readLine(text);
    if (kind == Line::Error) return false;
    if (kind == Line::End) return true;
    bool comment = false;
    TraceEvent e;
    if (lineEvent(text, e, comment)) {
      first_ = std::move(e);
      pending_ = true;
      return true;
    }
    if (!error_.empty()) return false;
    if (comment && (header_.present || trim(text.substr(text.find('#') + 1)) == kMagic))
      readTraceHeaderLine(text.substr(text.find('#')), header_);
  }
}

bool TraceReader::next(TraceEvent& out) {
  if (pending_) {
    pending_ = false;
    out = std::move(first_);
    return true;
  }
  if (!file_) return false;
  std::string text;
  for (;;) {
    const Line kind = readLine(text);
    if (kind != Line::Text) return false;
    bool comment = false;
    if (lineEvent(text, out, comment)) return true;
    if (!error_.empty()) return false;
  }
}

TraceReader::Line TraceReader::readLine(std::string& text) {
  text.clear();
  bool any = false;
  for (;;) {
    if (begin_ == end_) {
      begin_ = 0;
      end_ = std::fread(buffer_.get(), 1, kBufferBytes, file_);
      if (end_ == 0) {
        if (std::ferror(file_)) {
          error_ = path_ + ": cannot read the trace file";
          return Line::Error;
        }
        if (!any) return Line::End;
        ++line_;
        return Line::Text;  // a last line without a line break
      }
    }
    any = true;
    const char* from = buffer_.get() + begin_;
    const void* nl = std::memchr(from, '\n', end_ - begin_);
    const std::size_t n = nl ? static_cast<const char*>(nl) - from : end_ - begin_;
    if (text.size() + n > kMaxLineBytes) {
      error_ = fmt::format("{}:{}: the line is longer than {} MiB: this is not a trace file (one event per line)",
                           path_, line_ + 1, kMaxLineBytes >> 20);
      return Line::Error;
    }
    text.append(from, n);
    begin_ += n;
    if (nl) {
      ++begin_;
      ++line_;
      return Line::Text;
    }
  }
}

bool TraceReader::lineEvent(const std::string& text, TraceEvent& out, bool& comment) {
  const auto begin = text.find_first_not_of(" \t\r");
  comment = false;
  if (begin == std::string::npos) return false;
  if (text[begin] == '#') {  // no event starts with '#' (decisions.md §3)
    comment = true;
    return false;
  }
  const auto end = text.find_last_not_of(" \t\r");
  std::string event = text.substr(begin, end - begin + 1);
  // Values spell spaces inside brackets (`receive.in.(0, 1)`, `s.in.<1.5, 2>`); only a space
  // outside them separates two events.
  if (event.find('\t') != std::string::npos || splitOutsideBrackets(event, ' ').size() > 1) {
    error_ = fmt::format("{}:{}:{}: one event per line, but this line holds '{}'", path_, line_, begin + 1, event);
    return false;
  }
  out.event = std::move(event);
  out.line = line_;
  return true;
}

}  // namespace rc::semantics
