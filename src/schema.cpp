#include "schema.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>

#include "echo.hpp"
#include "format.hpp"
#include "gaitcycle/errors.hpp"

namespace gaitcycle::schema {
namespace {

using nlohmann::json;

// 2^63: the first double beyond the 64-bit integers.
constexpr double kInt64End = 9223372036854775808.0;

std::string with_reason(std::string accepted, const char* why) {
  if (why) accepted += std::string(" (") + why + ")";
  return accepted;
}

// A flag's text in a message: as typed when it is a plain short number, else quoted.
std::string echo_flag_value(const std::string& text) {
  if (text.empty() || text.size() > kEchoLimit) return echo_text(text);
  for (char c : text)
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.' ||
          c == 'e' || c == 'E'))
      return echo_text(text);
  return text;
}

// Where a syntax error is, from nlohmann's byte offset (1-based line and column).
std::string position_of(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// nlohmann's explanation without its "[json.exception...] parse error at ...: " prefix,
// bounded (its "last read" token can be a whole 50 MB literal).
std::string explanation(const std::string& what) {
  std::string rest = what;
  const auto bracket = rest.find("] ");
  if (rest.rfind("[json.exception", 0) == 0 && bracket != std::string::npos) rest = rest.substr(bracket + 2);
  const auto colon = rest.find(": ");
  if (rest.rfind("parse error", 0) == 0 && colon != std::string::npos) rest = rest.substr(colon + 2);
  return echo_plain(rest, 2 * kEchoLimit);
}

// Tracks the keys of every open object while parsing, to reject a key given twice (the
// DOM keeps only the last value, so `{"model": "simplest", "model": "compass"}` would
// silently run compass).
class DuplicateKeyCheck {
 public:
  bool operator()(int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        frames_.push_back(child(event == json::parse_event_t::object_start));
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!frames_.empty()) frames_.pop_back();
        break;
      case json::parse_event_t::key: {
        Frame& top = frames_.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second)
          throw InvalidInput(echo_path(path()) + ": given twice (each field at most once: which value "
                             "was meant?)");
        break;
      }
      case json::parse_event_t::value:
        if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool object = false;
    std::string name;  // where it sits in its parent: a key, or "[i]" in an array
    std::set<std::string> keys;
    std::string key;        // the last key read (objects)
    std::size_t index = 0;  // elements read so far (arrays)
  };

  Frame child(bool object) {
    Frame f;
    f.object = object;
    if (!frames_.empty()) {
      Frame& top = frames_.back();
      f.name = top.object ? "." + key_name(top.key) : "[" + std::to_string(top.index++) + "]";
    }
    return f;
  }

  // The dotted name of the last key read, e.g. "shooting.reference.period".
  std::string path() const {
    std::string out;
    for (const Frame& f : frames_) out += f.name;
    out += "." + key_name(frames_.back().key);
    return out[0] == '.' ? out.substr(1) : out;
  }

  std::vector<Frame> frames_;
};

}  // namespace

bool RealRule::accepts(double value) const {
  if (!std::isfinite(value)) return false;
  const bool above_lower = lower_open ? value > lower : value >= lower;
  const bool below_upper = upper_open ? value < upper : value <= upper;
  return above_lower && below_upper;
}

std::string RealRule::accepted() const {
  std::string text;
  const bool has_lower = std::isfinite(lower), has_upper = std::isfinite(upper);
  if (!has_lower && !has_upper)
    text = "a finite number";
  else if (has_lower && !has_upper)
    text = std::string("a number ") + (lower_open ? "> " : ">= ") + format_number(lower);
  else if (!has_lower)
    text = std::string("a number ") + (upper_open ? "< " : "<= ") + format_number(upper);
  else
    text = std::string("a number in ") + (lower_open ? "(" : "[") + format_number(lower) + ", " +
           format_number(upper) + (upper_open ? ")" : "]");
  return with_reason(text, why);
}

std::string IntRule::accepted() const {
  std::string text;
  if (upper == std::numeric_limits<std::int64_t>::max())
    text = "an integer >= " + std::to_string(lower);
  else
    text = "an integer in [" + std::to_string(lower) + ", " + std::to_string(upper) + "]";
  return with_reason(text, why);
}

void reject(const std::string& field, const std::string& value, const std::string& accepted) {
  throw InvalidInput(echo_path(field) + " = " + value + ": must be " + accepted);
}

double check(const std::string& field, double value, const RealRule& rule) {
  if (!rule.accepts(value)) reject(field, format_number(value), rule.accepted());
  return value;
}

std::int64_t check(const std::string& field, std::int64_t value, const IntRule& rule) {
  if (!rule.accepts(value)) reject(field, std::to_string(value), rule.accepted());
  return value;
}

json parse_json(const std::string& text) {
  try {
    return json::parse(text, DuplicateKeyCheck());
  } catch (const json::parse_error& e) {
    throw InvalidInput("malformed JSON at " + position_of(text, e.byte) + ": " + explanation(e.what()));
  } catch (const json::exception& e) {  // out_of_range.406: a number beyond the doubles
    throw InvalidInput("malformed JSON: " + explanation(e.what()) +
                       " (a number beyond the largest double, 1.8e308)");
  }
}

JsonObject::JsonObject(const json& object, std::string path) : object_(object), path_(std::move(path)) {
  if (!object_.is_object()) reject(path_.empty() ? "the file" : path_, echo_json(object_), "a JSON object");
}

void JsonObject::only(std::initializer_list<const char*> known) const {
  for (const auto& item : object_.items()) {
    bool ok = false;
    std::string list;
    for (const char* k : known) {
      ok = ok || item.key() == k;
      list += (list.empty() ? "" : ", ") + std::string(k);
    }
    if (!ok)
      throw InvalidInput(echo_path((path_.empty() ? "" : path_ + ".") + key_name(item.key())) +
                         ": not a known field (accepted: " + list + ")");
  }
}

double JsonObject::number_value(const json& v, const std::string& field, const RealRule& rule) {
  if (!v.is_number()) reject(field, echo_json(v), rule.accepted());
  const double d = v.get<double>();
  if (!rule.accepts(d)) reject(field, echo_json(v), rule.accepted());
  return d;
}

std::int64_t JsonObject::integer_value(const json& v, const std::string& field, const IntRule& rule) {
  std::int64_t i = 0;
  if (v.is_number_unsigned()) {
    const std::uint64_t u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
      reject(field, std::to_string(u), rule.accepted());
    i = static_cast<std::int64_t>(u);
  } else if (v.is_number_integer()) {
    i = v.get<std::int64_t>();
  } else if (v.is_number_float()) {
    const double d = v.get<double>();
    if (!(std::floor(d) == d && std::abs(d) < kInt64End)) reject(field, echo_json(v), rule.accepted());
    i = static_cast<std::int64_t>(d);
  } else {
    reject(field, echo_json(v), rule.accepted());
  }
  if (!rule.accepts(i)) reject(field, echo_json(v), rule.accepted());
  return i;
}

double JsonObject::number(const char* key, const RealRule& rule) const {
  return number_value(object_.at(key), field(key), rule);
}

std::int64_t JsonObject::integer(const char* key, const IntRule& rule) const {
  return integer_value(object_.at(key), field(key), rule);
}

bool JsonObject::boolean(const char* key) const {
  const json& v = object_.at(key);
  if (!v.is_boolean()) reject(field(key), echo_json(v), "true or false");
  return v.get<bool>();
}

std::string JsonObject::text(const char* key) const {
  const json& v = object_.at(key);
  if (!v.is_string()) reject(field(key), echo_json(v), "a string");
  return v.get<std::string>();
}

std::string JsonObject::choice(const char* key, const std::vector<std::string>& choices) const {
  const json& v = object_.at(key);
  for (const std::string& c : choices)
    if (v.is_string() && v.get_ref<const std::string&>() == c) return c;
  reject(field(key), echo_json(v), "one of " + choice_list(choices));
}

std::vector<double> JsonObject::numbers(const char* key, std::size_t n, const RealRule& each,
                                        const std::string& names) const {
  const json& v = object_.at(key);
  if (!v.is_array() || v.size() != n)
    reject(field(key), echo_json(v), "an array of " + std::to_string(n) + " numbers (" + names + ")");
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i)
    out[i] = number_value(v[i], field(key) + "[" + std::to_string(i) + "]", each);
  return out;
}

double flag_number(const std::string& flag, const std::string& text, const RealRule& rule) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  const bool whole = !text.empty() && !std::isspace(static_cast<unsigned char>(text[0])) &&
                     end == text.c_str() + text.size();
  // ERANGE with a finite result is an underflow (1e-320 is a denormal, 1e-400 rounds to 0):
  // still a number, for the range check to judge.
  if (!whole || !std::isfinite(value) || !rule.accepts(value))
    reject(flag, echo_flag_value(text), rule.accepted());
  return value;
}

std::int64_t flag_integer(const std::string& flag, const std::string& text, const IntRule& rule) {
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  const bool whole = !text.empty() && !std::isspace(static_cast<unsigned char>(text[0])) &&
                     end == text.c_str() + text.size();
  std::int64_t i = value;
  if (!whole || errno == ERANGE) {
    // "1e5" is an integer too; anything else (2.5, 1e30, "ten") is not.
    errno = 0;
    const double d = std::strtod(text.c_str(), &end);
    const bool number = !text.empty() && !std::isspace(static_cast<unsigned char>(text[0])) &&
                        end == text.c_str() + text.size() && std::isfinite(d);
    if (!number || std::floor(d) != d || std::abs(d) >= kInt64End)
      reject(flag, echo_flag_value(text), rule.accepted());
    i = static_cast<std::int64_t>(d);
  }
  if (!rule.accepts(i)) reject(flag, echo_flag_value(text), rule.accepted());
  return i;
}

std::string flag_choice(const std::string& flag, const std::string& text,
                        const std::vector<std::string>& choices) {
  for (const std::string& c : choices)
    if (text == c) return c;
  reject(flag, echo_text(text), "one of " + choice_list(choices));
}

std::string key_name(const std::string& key) {
  const std::string quoted = echo_text(key);
  const bool plain = quoted.size() == key.size() + 2 && !key.empty() &&
                     key.find_first_of(" .[]\"") == std::string::npos;
  return plain ? key : quoted;
}

std::string choice_list(const std::vector<std::string>& choices) {
  std::string out;
  for (std::size_t i = 0; i < choices.size(); ++i)
    out += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
  return out;
}

}  // namespace gaitcycle::schema
