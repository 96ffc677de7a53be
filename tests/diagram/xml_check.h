// A tiny XML well-formedness checker for the diagram tests: balanced and properly nested tags,
// quoted attributes (no duplicates), known entity references only, one root element, no stray
// `<` or `&`. It also collects every element's attributes and parent, so tests can look up ids
// and check a document's structure (the JUnit test of tests/cli).
#pragma once

#include <cctype>
#include <map>
#include <string>
#include <vector>

namespace rc::testing {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attrs;  // as written (entities not decoded)
  std::string parent;                         // the enclosing element's name; "" for the root
};

struct XmlCheck {
  bool ok = true;
  std::string error;                 // the first problem, with its byte offset
  std::vector<XmlElement> elements;  // in document order
};

inline XmlCheck checkXml(const std::string& s) {
  XmlCheck r;
  std::vector<std::string> open;
  size_t roots = 0, i = 0;
  auto fail = [&](const std::string& why) {
    r.ok = false;
    r.error = why + " at byte " + std::to_string(i);
    return r;
  };
  auto isNameChar = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == ':' ||
           (static_cast<unsigned char>(c) >= 0x80);
  };
  auto checkText = [&](size_t from, size_t to) -> bool {
    for (size_t k = from; k < to; ++k) {
      if (s[k] == '<') return false;
      if (s[k] != '&') continue;
      size_t semi = s.find(';', k);
      if (semi == std::string::npos || semi > to) return false;
      std::string ent = s.substr(k + 1, semi - k - 1);
      bool known = ent == "amp" || ent == "lt" || ent == "gt" || ent == "quot" || ent == "apos" ||
                   (ent.size() > 1 && ent[0] == '#');
      if (!known) return false;
      k = semi;
    }
    return true;
  };
  if (s.compare(0, 5, "<?xml") == 0) {
    i = s.find("?>");
    if (i == std::string::npos) return fail("unterminated XML declaration");
    i += 2;
  }
  while (i < s.size()) {
    size_t lt = s.find('<', i);
    size_t textEnd = lt == std::string::npos ? s.size() : lt;
    if (!checkText(i, textEnd)) return fail("bad character data");
    if (open.empty())
      for (size_t k = i; k < textEnd; ++k)
        if (!std::isspace(static_cast<unsigned char>(s[k]))) return fail("text outside the root element");
    if (lt == std::string::npos) break;
    i = lt;
    if (s.compare(i, 4, "<!--") == 0) {
      size_t end = s.find("-->", i);
      if (end == std::string::npos) return fail("unterminated comment");
      i = end + 3;
      continue;
    }
    bool closing = s.compare(i, 2, "</") == 0;
    i += closing ? 2 : 1;
    size_t nameStart = i;
    while (i < s.size() && isNameChar(s[i])) ++i;
    std::string name = s.substr(nameStart, i - nameStart);
    if (name.empty()) return fail("tag without a name");
    if (closing) {
      while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
      if (i >= s.size() || s[i] != '>') return fail("bad closing tag");
      ++i;
      if (open.empty() || open.back() != name) return fail("</" + name + "> does not close the open element");
      open.pop_back();
      continue;
    }
    XmlElement el;
    el.name = name;
    el.parent = open.empty() ? "" : open.back();
    bool selfClosing = false;
    for (;;) {
      while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
      if (i >= s.size()) return fail("unterminated tag");
      if (s[i] == '>') {
        ++i;
        break;
      }
      if (s.compare(i, 2, "/>") == 0) {
        i += 2;
        selfClosing = true;
        break;
      }
      size_t an = i;
      while (i < s.size() && isNameChar(s[i])) ++i;
      std::string attr = s.substr(an, i - an);
      if (attr.empty()) return fail("bad attribute name");
      while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
      if (i >= s.size() || s[i] != '=') return fail("attribute without a value");
      ++i;
      while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
      if (i >= s.size() || (s[i] != '"' && s[i] != '\'')) return fail("unquoted attribute value");
      char q = s[i++];
      size_t end = s.find(q, i);
      if (end == std::string::npos) return fail("unterminated attribute value");
      if (!checkText(i, end)) return fail("bad attribute value");
      if (el.attrs.count(attr)) return fail("duplicate attribute " + attr);
      el.attrs[attr] = s.substr(i, end - i);
      i = end + 1;
    }
    if (open.empty()) {
      if (++roots > 1) return fail("more than one root element");
    }
    r.elements.push_back(el);
    if (!selfClosing) open.push_back(name);
  }
  if (!open.empty()) return fail("<" + open.back() + "> is not closed");
  if (roots != 1) return fail("no root element");
  return r;
}

}  // namespace rc::testing
