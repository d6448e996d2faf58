#pragma once
// Internal: the one validator of problem files and flags. A rule says what a field
// accepts (type, range and why); reading a JSON field or a flag's text through it either
// gives the value or throws InvalidInput with one line
//     FIELD = VALUE: must be ACCEPTED (WHY)
// where VALUE is echoed bounded (echo.hpp). The problem parser puts "FILE: " in front of
// the file's own fields; flags are named as typed ("--step"). Integers are range-checked
// as 64-bit values before any narrowing cast, so 4294967296 is never 0 and 2^64 - 1
// never -1.

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace gaitcycle::schema {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// The real numbers a field accepts: an interval, and why its ends are where they are.
struct RealRule {
  double lower = -kInf;      ///< lower end (-inf: none)
  double upper = kInf;       ///< upper end (inf: none)
  bool lower_open = false;   ///< whether `lower` itself is excluded
  bool upper_open = false;   ///< whether `upper` itself is excluded
  const char* why = nullptr; ///< the reason for the ends, shown in the message

  bool accepts(double value) const;
  /// e.g. "a number in [1e-15, 1)", "a number > 0", "a finite number".
  std::string accepted() const;
};

/// The integers a field accepts.
struct IntRule {
  std::int64_t lower = std::numeric_limits<std::int64_t>::min();  ///< smallest accepted
  std::int64_t upper = std::numeric_limits<std::int64_t>::max();  ///< largest accepted
  const char* why = nullptr;  ///< the reason for the ends, shown in the message

  bool accepts(std::int64_t value) const { return lower <= value && value <= upper; }
  /// e.g. "an integer in [1, 4096]".
  std::string accepted() const;
};

/// (lower, inf)
constexpr RealRule above(double lower, const char* why = nullptr) {
  return {lower, kInf, true, false, why};
}
/// [lower, inf)
constexpr RealRule at_least(double lower, const char* why = nullptr) {
  return {lower, kInf, false, false, why};
}
/// [lower, upper)
constexpr RealRule from_below(double lower, double upper, const char* why = nullptr) {
  return {lower, upper, false, true, why};
}
/// [lower, upper]
constexpr RealRule closed(double lower, double upper, const char* why = nullptr) {
  return {lower, upper, false, false, why};
}
/// [lower, upper]
constexpr IntRule integers(std::int64_t lower, std::int64_t upper, const char* why = nullptr) {
  return {lower, upper, why};
}

/// Throws InvalidInput "FIELD = VALUE: must be ACCEPTED"; `value` is already echoed.
[[noreturn]] void reject(const std::string& field, const std::string& value,
                         const std::string& accepted);

/// `value` if the rule accepts it, else InvalidInput naming `field`.
double check(const std::string& field, double value, const RealRule& rule);
/// `value` if the rule accepts it, else InvalidInput naming `field`.
std::int64_t check(const std::string& field, std::int64_t value, const IntRule& rule);

/// Parses a whole JSON document: a syntax error is InvalidInput "malformed JSON at line L,
/// column C: ...", a key given twice in one object "FIELD: key K given twice (each field
/// once: which one was meant?)".
nlohmann::json parse_json(const std::string& text);

/// Reads the fields of one JSON object, named by their dotted path ("shooting.reference").
/// Holds a reference: the object must outlive the reader.
class JsonObject {
 public:
  /// `path` is the object's own dotted name ("" for the document).
  JsonObject(const nlohmann::json& object, std::string path);

  /// Rejects any key outside `known` (a typo is never silently ignored).
  void only(std::initializer_list<const char*> known) const;
  /// Whether `key` is present.
  bool has(const char* key) const { return object_.contains(key); }
  /// The dotted name of `key`.
  std::string field(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  /// The present field's raw value.
  const nlohmann::json& at(const char* key) const { return object_.at(key); }
  /// The underlying object.
  const nlohmann::json& object() const { return object_; }

  /// A present field as a number the rule accepts.
  double number(const char* key, const RealRule& rule) const;
  /// A present field as an integer the rule accepts.
  std::int64_t integer(const char* key, const IntRule& rule) const;
  /// A present field as true or false.
  bool boolean(const char* key) const;
  /// A present field as a string.
  std::string text(const char* key) const;
  /// A present field as one of `choices`.
  std::string choice(const char* key, const std::vector<std::string>& choices) const;
  /// A present field as an array of exactly `n` numbers (each accepted by `each`);
  /// `names` lists what they are, for the message (e.g. the state's names).
  std::vector<double> numbers(const char* key, std::size_t n, const RealRule& each,
                              const std::string& names) const;
  /// A present field as an object.
  JsonObject child(const char* key) const { return JsonObject(object_.at(key), field(key)); }

  /// Field values of any JSON type, as read by the functions above.
  static double number_value(const nlohmann::json& v, const std::string& field, const RealRule& rule);
  /// An integer-valued JSON number (integral floats such as 1e5 included), range-checked
  /// as a 64-bit value first.
  static std::int64_t integer_value(const nlohmann::json& v, const std::string& field,
                                    const IntRule& rule);

 private:
  const nlohmann::json& object_;
  std::string path_;
};

/// A flag's text as a finite number the rule accepts ("1e-320" included: denormals are
/// numbers), else InvalidInput naming the flag.
double flag_number(const std::string& flag, const std::string& text, const RealRule& rule);
/// A flag's text as an integer the rule accepts ("1e5" included when integral).
std::int64_t flag_integer(const std::string& flag, const std::string& text, const IntRule& rule);
/// A flag's text as one of `choices`.
std::string flag_choice(const std::string& flag, const std::string& text,
                        const std::vector<std::string>& choices);
/// "a, b or c".
std::string choice_list(const std::vector<std::string>& choices);

/// A key as part of a dotted field name: as is when short and printable, else echoed
/// (quoted and cut), so that a 50 MB key gives a short message.
std::string key_name(const std::string& key);

}  // namespace gaitcycle::schema
