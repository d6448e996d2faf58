#include "echo.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <vector>

#include "format.hpp"

namespace gaitcycle {
namespace {

using nlohmann::json;

// Appends one byte, escaping what would break a one-line message (and, inside quotes,
// the quote and the backslash).
void append_escaped(std::string& out, unsigned char c, bool quoted) {
  switch (c) {
    case '"': out += quoted ? "\\\"" : "\""; return;
    case '\\': out += quoted ? "\\\\" : "\\"; return;
    case '\n': out += "\\n"; return;
    case '\r': out += "\\r"; return;
    case '\t': out += "\\t"; return;
    default: break;
  }
  if (c < 0x20 || c == 0x7f) {
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "\\x%02x", c);
    out += buffer;
    return;
  }
  out += static_cast<char>(c);
}

// The escaped form of text[begin, end), cut before `limit` output characters at a UTF-8
// character boundary; `cut` says whether anything was left out.
std::string escaped_prefix(const std::string& text, std::size_t begin, std::size_t limit, bool* cut,
                           bool quoted) {
  std::string out;
  std::size_t i = begin;
  for (; i < text.size() && out.size() < limit; ++i)
    append_escaped(out, static_cast<unsigned char>(text[i]), quoted);
  // Do not end inside a multi-byte character (continuation bytes are 10xxxxxx).
  while (i < text.size() && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80 && !out.empty()) {
    out.pop_back();
    --i;
  }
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
  std::size_t begin = path.size() - kKept;
  while (begin < path.size() && (static_cast<unsigned char>(path[begin]) & 0xC0) == 0x80) ++begin;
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
