#pragma once
// Internal: a user's value as it appears in a message. Every echo is bounded (a 50 MB
// string or a 5-million-element array gives a line of about 100 characters, not of 50 MB)
// and one line (control characters escaped), and no echo recurses (a value nested 100000
// deep is described, not dumped: nlohmann's dump() recurses and overflows the stack).
// Every echo is valid UTF-8 of printable characters: a byte that begins no well-formed
// UTF-8 sequence is shown as \xHH, an unprintable character (a control, a line separator, a
// bidirectional control) escaped, and a cut falls between two characters.

#include <cstddef>
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace gaitcycle {

/// The length of the well-formed UTF-8 sequence at text[i] (Unicode 15, Table 3-7: no
/// overlong forms, no surrogates, nothing above U+10FFFF), or 0 if none starts there;
/// `code_point`, if given, receives its value.
std::size_t utf8_sequence_length(const std::string& text, std::size_t i, char32_t* code_point = nullptr);

/// Characters of a value echoed in a message: enough to recognise it, short enough that
/// every message stays one readable line.
inline constexpr std::size_t kEchoLimit = 80;

/// `text` in double quotes, escaped, cut to about kEchoLimit bytes (then followed by its
/// full length).
std::string echo_text(const std::string& text);

/// `text` unquoted, escaped, cut to about `limit` bytes (then ending in "...").
std::string echo_plain(const std::string& text, std::size_t limit);

/// A file path, a field's dotted path or another name in a message: unquoted, escaped; a
/// path longer than 160 bytes keeps its last 157 (the file's own name is the telling part).
std::string echo_path(const std::string& path);

/// Any JSON value: scalars as written, containers as their first kEchoLimit characters
/// followed by "... (an array of N elements)". Iterative, so depth costs no stack.
std::string echo_json(const nlohmann::json& value);

/// What kind of JSON value this is, e.g. "an array of 3 elements", "a string".
std::string json_kind(const nlohmann::json& value);

}  // namespace gaitcycle
