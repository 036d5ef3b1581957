// A small XML 1.0 well-formedness checker (enough for the CLI's SVG): one root element, matching
// tags, quoted attributes without duplicates, no raw '<' or '&' outside markup and references,
// comments, processing instructions and CDATA sections closed.
#include "xml_check.hpp"

#include <cctype>
#include <set>
#include <vector>

namespace fieldstar::test {

namespace {

bool nameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':' || (c & 0x80); }
bool nameChar(char c) { return nameStart(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.'; }

struct Parser {
  const std::string& s;
  std::size_t i = 0;
  std::string error;

  bool fail(const std::string& what) {
    if (error.empty()) error = what + " at byte " + std::to_string(i);
    return false;
  }
  bool starts(const char* t) const { return s.compare(i, std::char_traits<char>::length(t), t) == 0; }
  void spaces() {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')) ++i;
  }
  bool name(std::string& out) {
    if (i >= s.size() || !nameStart(s[i])) return fail("expected a name");
    const std::size_t b = i;
    while (i < s.size() && nameChar(s[i])) ++i;
    out = s.substr(b, i - b);
    return true;
  }
  bool reference() {  // at '&'
    const std::size_t end = s.find(';', i);
    if (end == std::string::npos || end - i > 12) return fail("unterminated reference");
    const std::string ref = s.substr(i + 1, end - i - 1);
    static const std::set<std::string> named = {"amp", "lt", "gt", "quot", "apos"};
    bool ok = named.count(ref) > 0;
    if (!ok && ref.size() > 1 && ref[0] == '#') {
      ok = true;
      const bool hexRef = ref[1] == 'x';
      for (std::size_t k = hexRef ? 2 : 1; k < ref.size(); ++k)
        ok &= hexRef ? std::isxdigit(static_cast<unsigned char>(ref[k])) != 0
                     : std::isdigit(static_cast<unsigned char>(ref[k])) != 0;
      ok &= ref.size() > (hexRef ? 2u : 1u);
    }
    if (!ok) return fail("unknown reference &" + ref + ";");
    i = end + 1;
    return true;
  }
  bool skipPast(const char* terminator, const char* what) {
    const std::size_t end = s.find(terminator, i);
    if (end == std::string::npos) return fail(std::string("unterminated ") + what);
    i = end + std::char_traits<char>::length(terminator);
    return true;
  }
  bool misc() {  // comments, PIs and whitespace between top-level items
    for (;;) {
      spaces();
      if (starts("<!--")) {
        i += 4;
        if (!skipPast("-->", "comment")) return false;
      } else if (starts("<?")) {
        i += 2;
        if (!skipPast("?>", "processing instruction")) return false;
      } else {
        return true;
      }
    }
  }
  bool element() {
    if (i >= s.size() || s[i] != '<') return fail("expected an element");
    ++i;
    std::string tag;
    if (!name(tag)) return false;
    std::set<std::string> attrs;
    for (;;) {
      const std::size_t before = i;
      spaces();
      if (i >= s.size()) return fail("unterminated start tag <" + tag);
      if (s[i] == '/' || s[i] == '>') break;
      if (i == before) return fail("missing space before an attribute in <" + tag);
      std::string attr;
      if (!name(attr)) return false;
      if (!attrs.insert(attr).second) return fail("duplicate attribute " + attr + " in <" + tag);
      spaces();
      if (i >= s.size() || s[i] != '=') return fail("attribute " + attr + " without '='");
      ++i;
      spaces();
      if (i >= s.size() || (s[i] != '"' && s[i] != '\'')) return fail("unquoted attribute " + attr);
      const char quote = s[i++];
      while (i < s.size() && s[i] != quote) {
        if (s[i] == '<') return fail("'<' in attribute " + attr);
        if (s[i] == '&') {
          if (!reference()) return false;
        } else {
          ++i;
        }
      }
      if (i >= s.size()) return fail("unterminated attribute " + attr);
      ++i;
    }
    if (s[i] == '/') {
      if (!starts("/>")) return fail("bad empty-element tag <" + tag);
      i += 2;
      return true;
    }
    ++i;  // '>'
    for (;;) {
      if (i >= s.size()) return fail("unclosed element <" + tag + ">");
      if (starts("</")) {
        i += 2;
        std::string closing;
        if (!name(closing)) return false;
        if (closing != tag) return fail("</" + closing + "> closes <" + tag + ">");
        spaces();
        if (i >= s.size() || s[i] != '>') return fail("bad end tag </" + closing);
        ++i;
        return true;
      }
      if (starts("<!--")) {
        i += 4;
        if (!skipPast("-->", "comment")) return false;
      } else if (starts("<![CDATA[")) {
        i += 9;
        if (!skipPast("]]>", "CDATA section")) return false;
      } else if (starts("<?")) {
        i += 2;
        if (!skipPast("?>", "processing instruction")) return false;
      } else if (s[i] == '<') {
        if (!element()) return false;
      } else if (s[i] == '&') {
        if (!reference()) return false;
      } else {
        if (starts("]]>")) return fail("']]>' in text");
        ++i;
      }
    }
  }
};

}  // namespace

std::string xmlWellFormednessError(const std::string& text) {
  Parser p{text, 0, std::string()};
  if (text.empty()) return "empty document";
  if (!p.misc()) return p.error;
  if (p.starts("<!DOCTYPE")) return "DOCTYPE not supported by this checker";
  if (!p.element()) return p.error;
  if (!p.misc()) return p.error;
  if (p.i != text.size()) {
    p.fail("content after the root element");
    return p.error;
  }
  return "";
}

}  // namespace fieldstar::test
