// Every echoed value, and every message built from one, is valid UTF-8 with no character
// that would break or disguise the line, however hostile the bytes. Validity is judged by
// glibc's iconv (not by echo.cpp's own decoder); the characters refused are Unicode's
// controls (Cc), separators (Zl, Zp), bidirectional controls and the byte-order mark.

#include <gtest/gtest.h>
#include <iconv.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "../src/echo.hpp"
#include "cli_runner.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/problem.hpp"
#include "gaitcycle/walkers/builtin_models.hpp"

namespace gaitcycle::testing {
namespace {

// The code points of `text` if it is valid UTF-8 (iconv refuses ill-formed, overlong and
// surrogate sequences), else false.
bool decode_utf8(const std::string& text, std::u32string* code_points) {
  iconv_t cd = iconv_open("UTF-32LE", "UTF-8");
  if (cd == reinterpret_cast<iconv_t>(-1)) ADD_FAILURE() << "iconv cannot convert UTF-8";
  std::string in = text;
  std::vector<char> out(4 * text.size() + 4);
  char* in_ptr = in.data();
  char* out_ptr = out.data();
  std::size_t in_left = in.size(), out_left = out.size();
  const std::size_t result = iconv(cd, &in_ptr, &in_left, &out_ptr, &out_left);
  iconv_close(cd);
  if (result == static_cast<std::size_t>(-1) || in_left != 0) return false;
  const std::size_t n = (out.size() - out_left) / 4;
  code_points->clear();
  for (std::size_t i = 0; i < n; ++i) {
    const auto* b = reinterpret_cast<const unsigned char*>(out.data() + 4 * i);
    code_points->push_back(b[0] | b[1] << 8 | b[2] << 16 | static_cast<char32_t>(b[3]) << 24);
  }
  return true;
}

bool shown_on_one_line(char32_t c) {
  const bool control = c < 0x20 || (c >= 0x7F && c <= 0x9F);                         // Cc
  const bool separator = c == 0x2028 || c == 0x2029;                                 // Zl, Zp
  const bool bidi = c == 0x200E || c == 0x200F || (c >= 0x202A && c <= 0x202E) ||
                    (c >= 0x2066 && c <= 0x2069);
  return !control && !separator && !bidi && c != 0xFEFF;
}

// Empty if `text` is valid UTF-8 of characters shown on one line, else what is wrong.
std::string defect(const std::string& text) {
  std::u32string code_points;
  if (!decode_utf8(text, &code_points)) return "not valid UTF-8";
  for (char32_t c : code_points)
    if (!shown_on_one_line(c)) return "has the unprintable U+" + std::to_string(c);
  return "";
}

std::string hex(const std::string& bytes) {
  std::string out;
  char buffer[4];
  for (unsigned char c : bytes) {
    std::snprintf(buffer, sizeof buffer, "%02x ", c);
    out += buffer;
  }
  return out;
}

// The test's own UTF-8 encoder (c is a scalar value).
std::string utf8(char32_t c) {
  std::string s;
  if (c < 0x80) return std::string(1, static_cast<char>(c));
  if (c < 0x800) {
    s += static_cast<char>(0xC0 | c >> 6);
  } else if (c < 0x10000) {
    s += static_cast<char>(0xE0 | c >> 12);
    s += static_cast<char>(0x80 | (c >> 6 & 0x3F));
  } else {
    s += static_cast<char>(0xF0 | c >> 18);
    s += static_cast<char>(0x80 | (c >> 12 & 0x3F));
    s += static_cast<char>(0x80 | (c >> 6 & 0x3F));
  }
  s += static_cast<char>(0x80 | (c & 0x3F));
  return s;
}

// Hostile strings: random bytes mixed with well-formed characters of every length (the
// unprintable ones among them), sequences cut short and surrogates, so that both the
// escaping and the cutting at the length limits meet multi-byte characters.
std::string random_text(std::mt19937& rng) {
  std::uniform_int_distribution<int> length(0, 120), kind(0, 4), byte(0, 255);
  std::uniform_int_distribution<std::uint32_t> code_point(0, 0x10FFFF);
  const char32_t unprintable[] = {0x85, 0x9B, 0x2028, 0x2029, 0x202E, 0x2066, 0xFEFF, 0x7F, 0x1B};
  std::string s;
  for (int n = length(rng), i = 0; i < n; ++i) {
    switch (kind(rng)) {
      case 0: s += static_cast<char>(byte(rng)); break;
      case 1: {
        const char32_t c = code_point(rng);
        if (c < 0xD800 || c > 0xDFFF) s += utf8(c);
        break;
      }
      case 2: s += utf8(unprintable[byte(rng) % 9]); break;
      case 3: {
        const std::string c = utf8(0x800 + code_point(rng) % 0x7000);  // three bytes, cut short
        s += c.substr(0, 1 + byte(rng) % 2);
        break;
      }
      default: s += "\xED\xA0\x80" "\xC0\xAF" "\xF4\x90\x80\x80";  // surrogate, overlong, > U+10FFFF
    }
  }
  return s;
}

constexpr int kRandomStrings = 3000;

TEST(EchoUtf8, TheCheckerRefusesWhatItShould) {
  // The oracle itself: iconv must refuse the ill-formed sequences the test feeds in.
  EXPECT_EQ(defect("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x9A\xB6"), "");
  for (const char* bad : {"\xC2", "\xC0\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80", "\xE2\x82", "\xFF"})
    EXPECT_NE(defect(bad), "") << hex(bad);
  EXPECT_NE(defect("a\xC2\x85" "b"), "");  // NEL, a C1 control
  EXPECT_NE(defect("\xE2\x80\xAE"), "");   // right-to-left override
}

TEST(EchoUtf8, RandomBytesEchoAsValidPrintableUtf8) {
  std::mt19937 rng(20261218);
  for (int i = 0; i < kRandomStrings; ++i) {
    const std::string text = random_text(rng);
    for (const std::string& echoed :
         {echo_text(text), echo_plain(text, kEchoLimit), echo_plain(text, 7), echo_path(text),
          echo_path(std::string(200, 'p') + text), echo_json(nlohmann::json(text))})
      ASSERT_EQ(defect(echoed), "") << "input: " << hex(text) << "\necho: " << hex(echoed);
  }
}

TEST(EchoUtf8, PrintableCharactersAreKeptWhole) {
  // Well-formed printable text is echoed as it is, and a cut falls between characters.
  const std::string text = "\xCE\xB8_st \xE2\x86\x92 \xF0\x9F\x9A\xB6 caf\xC3\xA9";
  EXPECT_EQ(echo_plain(text, kEchoLimit), text);
  EXPECT_EQ(echo_text(text), "\"" + text + "\"");
  std::string many;
  for (int i = 0; i < 100; ++i) many += "\xE2\x82\xAC";  // euro signs, three bytes each
  for (std::size_t limit = 1; limit < 12; ++limit) {
    const std::string cut = echo_plain(many, limit);
    ASSERT_EQ(defect(cut), "") << hex(cut);
    EXPECT_EQ((cut.size() - 3) % 3, 0u) << "limit " << limit << ": " << hex(cut);  // "..." after whole euros
  }
}

TEST(EchoUtf8, UnprintableAndInvalidAreEscapedVisibly) {
  EXPECT_EQ(echo_plain("a\xC2" "b", kEchoLimit), "a\\xc2b");
  EXPECT_EQ(echo_plain("\xE2\x80\xAE" "x", kEchoLimit), "\\u202ex");
  EXPECT_EQ(echo_plain("\xC2\x85", kEchoLimit), "\\u0085");
  EXPECT_EQ(echo_plain("\x1B[31m", kEchoLimit), "\\x1b[31m");
  EXPECT_EQ(echo_text("a\"b\n"), "\"a\\\"b\\n\"");
}

// The whole message of a problem file whose bytes are hostile: malformed JSON (nlohmann's
// "last read: '...'" quotes the raw bytes), a model name, a field's name, a value.
std::string hostile_problem(std::mt19937& rng, int form) {
  const std::string bytes = random_text(rng);
  switch (form % 4) {
    case 0: return "{\"model\": \"" + bytes + "\"}";
    case 1: return "{\"" + bytes + "\": 1}";
    case 2: return "{\"model\": \"simplest\", \"params\": {\"gamma\": " + bytes + "}}";
    default: return bytes;
  }
}

TEST(EchoUtf8, MalformedProblemMessagesAreValidPrintableUtf8) {
  const auto& registry = walkers::builtin_registry();
  std::mt19937 rng(7);
  int refused = 0;
  for (int i = 0; i < kRandomStrings; ++i) {
    const std::string text = hostile_problem(rng, i);
    try {
      parse_problem(text, "hostile.json", registry);
    } catch (const InvalidInput& e) {
      ++refused;
      ASSERT_EQ(defect(e.what()), "") << "file: " << hex(text) << "\nmessage: " << e.what();
    }
  }
  EXPECT_GT(refused, kRandomStrings * 9 / 10);  // the test meets messages, not accepted files
}

TEST(EchoUtf8, NlohmannsLastReadByteIsEscaped) {
  try {
    parse_problem("{\"model\": \"\xC2\"}", "t.json", walkers::builtin_registry());
    FAIL() << "accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("last read: '\"\\xc2"), std::string::npos) << e.what();
    EXPECT_EQ(defect(e.what()), "");
  }
}

TEST(EchoUtf8, CliStderrOnHostileProblemFilesIsOneValidLine) {
  std::mt19937 rng(11);
  const std::string path = temp_path("hostile.json");
  for (int i = 0; i < 24; ++i) {
    const std::string text = hostile_problem(rng, i);
    std::ofstream(path, std::ios::binary) << text;
    const CliRun r = run("find " + path);
    EXPECT_EQ(r.exit_code, 2) << hex(text) << "\n" << r.err;
    ASSERT_EQ(lines(r.err), 1) << r.err;
    ASSERT_EQ(defect(r.err.substr(0, r.err.size() - 1)), "") << "file: " << hex(text) << "\n" << r.err;
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace gaitcycle::testing
