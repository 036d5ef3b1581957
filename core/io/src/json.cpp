// fieldstar::io: bounded JSON parsing and quoting.
#include "fieldstar/io/json.hpp"

#include <algorithm>
#include <vector>

namespace fieldstar::io {

using nlohmann::json;

JsonDepth jsonNestingDepth(std::string_view text, int stopAt) {
  JsonDepth deepest;
  int depth = 0;
  long line = 1;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (inString) {
      if (c == '\\') ++i;  // the escaped character cannot end the string (a "\u" escape is 4 hex digits)
      else if (c == '"') inString = false;
      continue;
    }
    if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > deepest.depth) deepest.depth = depth;
      if (depth > stopAt) {
        deepest.line = line;
        return deepest;
      }
    } else if (c == ']' || c == '}') {
      depth = std::max(depth - 1, 0);
    }
  }
  return deepest;
}

json parseJson(std::string_view text, const std::string& source, int maxDepth) {
  const JsonDepth nesting = jsonNestingDepth(text, maxDepth);
  if (nesting.depth > maxDepth)
    throw ReadError(source, nesting.line, "JSON nested deeper than " + std::to_string(maxDepth) + " levels");
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    const std::size_t at = std::min<std::size_t>(e.byte, text.size());
    const long line = long(std::count(text.begin(), text.begin() + std::ptrdiff_t(at ? at - 1 : 0), '\n')) + 1;
    const std::string what = e.what();
    const auto pos = what.find("parse error");
    throw ReadError(source, line, "invalid JSON: " + (pos == std::string::npos ? what : what.substr(pos)));
  } catch (const json::exception& e) {  // e.g. out_of_range 406: a number too large for a double
    const std::string what = e.what();
    const auto pos = what.find("] ");
    throw ReadError(source, 0, "invalid JSON: " + (pos == std::string::npos ? what : what.substr(pos + 2)));
  }
}

namespace {
// JSON text of a string, from at most `limit` of its characters. error_handler_t::replace: a string
// cut inside a UTF-8 sequence must not throw.
std::string stringText(const std::string& s, std::size_t limit) {
  return json(s.size() > limit ? s.substr(0, limit) : s).dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string scalarText(const json& v, std::size_t limit) {
  if (v.is_string()) return stringText(v.get_ref<const std::string&>(), limit);
  return v.dump(-1, ' ', false, json::error_handler_t::replace);  // a number, a boolean or null
}
}  // namespace

std::string shortJson(const json& value, std::size_t maxChars) {
  maxChars = std::max<std::size_t>(maxChars, 4);
  std::string out;
  // One frame per open array or object; the loop ends once the text is longer than maxChars.
  struct Frame {
    const json* node;
    json::const_iterator next;
    bool first;
  };
  std::vector<Frame> stack;
  auto emit = [&](const json& v) {
    if (v.is_array() || v.is_object()) {
      out += v.is_array() ? '[' : '{';
      stack.push_back(Frame{&v, v.cbegin(), true});
    } else {
      out += scalarText(v, maxChars);
    }
  };
  emit(value);
  while (!stack.empty() && out.size() <= maxChars) {
    Frame& f = stack.back();
    if (f.next == f.node->cend()) {
      out += f.node->is_array() ? ']' : '}';
      stack.pop_back();
      continue;
    }
    if (!f.first) out += ',';
    f.first = false;
    const json::const_iterator it = f.next++;
    if (f.node->is_object()) out += stringText(it.key(), maxChars) + ":";
    emit(*it);  // may grow the stack: `f` is not used after this
  }
  if (out.size() > maxChars) {
    out.resize(maxChars - 3);
    // Drop a UTF-8 sequence the cut left incomplete (the message stays valid UTF-8).
    std::size_t lead = out.size();
    int continuation = 0;
    while (lead > 0 && continuation < 3 && (static_cast<unsigned char>(out[lead - 1]) & 0xC0) == 0x80) --lead, ++continuation;
    if (lead > 0) {
      const unsigned char c = static_cast<unsigned char>(out[lead - 1]);
      const int length = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 1;
      if (length > 1 && continuation + 1 < length) out.resize(lead - 1);
    }
    out += "...";
  }
  return out;
}

}  // namespace fieldstar::io
