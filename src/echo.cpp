#include "echo.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <vector>

#include "format.hpp"

namespace gaitcycle {
namespace {

using nlohmann::json;

// Characters that would break or disguise a one-line message: the C0 and C1 controls and
// DEL, the line and paragraph separators, the bidirectional controls (which reorder what
// a terminal shows), the byte-order mark.
bool printable(char32_t c) {
  if (c < 0x20 || (c >= 0x7F && c <= 0x9F)) return false;
  if (c == 0x200E || c == 0x200F || (c >= 0x2028 && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069))
    return false;
  return c != 0xFEFF;
}

// Appends the character at text[i] and returns its length in bytes: printable UTF-8 as it
// is, an unprintable one as \n, \t, \r, \xHH (ASCII) or \uXXXX, a byte that
// begins no well-formed sequence as \xHH (one byte at a time, so output is valid UTF-8);
// inside quotes also the quote and the backslash.
std::size_t append_escaped(std::string& out, const std::string& text, std::size_t i, bool quoted) {
  char32_t c = 0;
  const std::size_t n = utf8_sequence_length(text, i, &c);
  char buffer[12];
  if (n == 0) {
    std::snprintf(buffer, sizeof buffer, "\\x%02x", static_cast<unsigned char>(text[i]));
    out += buffer;
    return 1;
  }
  switch (c) {
    case '"': out += quoted ? "\\\"" : "\""; return 1;
    case '\\': out += quoted ? "\\\\" : "\\"; return 1;
    case '\n': out += "\\n"; return 1;
    case '\r': out += "\\r"; return 1;
    case '\t': out += "\\t"; return 1;
    default: break;
  }
  if (!printable(c)) {
    std::snprintf(buffer, sizeof buffer, c < 0x80 ? "\\x%02x" : "\\u%04x", static_cast<unsigned>(c));
    out += buffer;
    return n;
  }
  out.append(text, i, n);
  return n;
}

// The escaped form of text[begin, end), cut before `limit` output characters between two
// characters; `cut` says whether anything was left out.
std::string escaped_prefix(const std::string& text, std::size_t begin, std::size_t limit, bool* cut,
                           bool quoted) {
  std::string out;
  std::size_t i = begin;
  while (i < text.size() && out.size() < limit) i += append_escaped(out, text, i, quoted);
  *cut = i < text.size();
  return out;
}

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string scalar_text(const json& v) {
  switch (v.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return v.get<bool>() ? "true" : "false";
    case json::value_t::number_integer: return std::to_string(v.get<std::int64_t>());
    case json::value_t::number_unsigned: return std::to_string(v.get<std::uint64_t>());
    case json::value_t::number_float: return format_number(v.get<double>());
    case json::value_t::string: return echo_text(v.get_ref<const std::string&>());
    case json::value_t::binary: return "(binary)";
    default: return "";
  }
}

}  // namespace

std::size_t utf8_sequence_length(const std::string& text, std::size_t i, char32_t* code_point) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]); };
  const unsigned char b0 = byte(0);
  if (b0 < 0x80) {
    if (code_point) *code_point = b0;
    return 1;
  }
  std::size_t n;
  unsigned char lo = 0x80, hi = 0xBF;  // the second byte's range
  if (b0 >= 0xC2 && b0 <= 0xDF) n = 2;
  else if (b0 >= 0xE0 && b0 <= 0xEF) n = 3, lo = b0 == 0xE0 ? 0xA0 : 0x80, hi = b0 == 0xED ? 0x9F : 0xBF;
  else if (b0 >= 0xF0 && b0 <= 0xF4) n = 4, lo = b0 == 0xF0 ? 0x90 : 0x80, hi = b0 == 0xF4 ? 0x8F : 0xBF;
  else return 0;
  if (i + n > text.size() || byte(1) < lo || byte(1) > hi) return 0;
  char32_t c = b0 & (0x7F >> n);
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(k) & 0xC0) != 0x80) return 0;
    c = (c << 6) | (byte(k) & 0x3F);
  }
  if (code_point) *code_point = c;
  return n;
}


std::string echo_text(const std::string& text) {
  bool cut = false;
  const std::string body = escaped_prefix(text, 0, kEchoLimit, &cut, true);
  if (!cut) return "\"" + body + "\"";
  return "\"" + body + "...\" (" + plural(text.size(), "character", "characters") + ")";
}

std::string echo_plain(const std::string& text, std::size_t limit) {
  bool cut = false;
  const std::string body = escaped_prefix(text, 0, limit, &cut, false);
  return cut ? body + "..." : body;
}

std::string echo_path(const std::string& path) {
  constexpr std::size_t kLimit = 160, kKept = 157;
  bool cut = false;
  if (path.size() <= kLimit) return escaped_prefix(path, 0, 4 * kLimit, &cut, false);
  // Start at a character: past at most three continuation bytes (10xxxxxx).
  std::size_t begin = path.size() - kKept;
  for (int k = 0; k < 3 && (static_cast<unsigned char>(path[begin]) & 0xC0) == 0x80; ++k) ++begin;
  return "..." + escaped_prefix(path, begin, 4 * kLimit, &cut, false);
}

std::string json_kind(const json& v) {
  switch (v.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: return "an integer";
    case json::value_t::number_float: return "a number";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array of " + plural(v.size(), "element", "elements");
    case json::value_t::object: return "an object of " + plural(v.size(), "member", "members");
    default: return "a binary value";
  }
}

std::string echo_json(const json& value) {
  if (!value.is_structured()) return scalar_text(value);
  // Depth-first with an explicit stack of open containers, stopping at the limit.
  struct Open {
    json::const_iterator it, end;
    bool object, first;
  };
  std::vector<Open> stack;
  std::string out;
  auto open = [&](const json& v) {
    out += v.is_object() ? '{' : '[';
    stack.push_back({v.cbegin(), v.cend(), v.is_object(), true});
  };
  open(value);
  while (!stack.empty() && out.size() < kEchoLimit) {
    Open& top = stack.back();
    if (top.it == top.end) {
      out += top.object ? '}' : ']';
      stack.pop_back();
      continue;
    }
    if (!top.first) out += ',';
    top.first = false;
    const json::const_iterator item = top.it++;
    if (top.object) out += echo_text(item.key()) + ":";
    if (item->is_structured())
      open(*item);  // may reallocate the stack: `top` is not used after this
    else
      out += scalar_text(*item);
  }
  if (stack.empty() && out.size() <= kEchoLimit) return out;
  if (out.size() > kEchoLimit) {
    out.resize(kEchoLimit);
    while (!out.empty() && (static_cast<unsigned char>(out.back()) & 0x80)) out.pop_back();  // UTF-8
  }
  return out + "... (" + json_kind(value) + ")";
}

}  // namespace gaitcycle
