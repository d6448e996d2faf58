// libFuzzer target: what `gaitcycle plot` reads from someone else's files, a `continue`
// JSON (plot branch, plot multipliers) or a basin CSV (plot basin), on arbitrary bytes, as
// far as the gnuplot script it would run. Every input is either refused (InvalidInput, one
// bounded line) or gives scripts that command gnuplot to do nothing but draw: no quoted
// string left open at the end of a line, and outside quoted strings none of gnuplot's
// ways to run or read another command (system, backquotes, `!`, load, call, a pipe).
// Anything else is a finding. The first byte chooses the reader.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "basin_file.hpp"
#include "branch_file.hpp"
#include "gaitcycle/errors.hpp"
#include "plot_kinds.hpp"

namespace {

[[noreturn]] void finding(const char* what, const std::string& text) {
  std::fprintf(stderr, "%s:\n%.2000s\n", what, text.c_str());
  std::abort();
}

// The script with its quoted strings removed, line by line; a finding if one is left open.
std::string unquoted(const std::string& script) {
  std::string out;
  char quote = 0;
  for (std::size_t i = 0; i < script.size(); ++i) {
    const char c = script[i];
    if (c == '\n' && quote) finding("a quoted string runs past the end of its line", script);
    if (quote == '\'') {
      if (c == '\'' && i + 1 < script.size() && script[i + 1] == '\'') ++i;  // '' is a quote
      else if (c == '\'') quote = 0;
      continue;
    }
    if (quote == '"') {
      if (c == '\\') ++i;
      else if (c == '"') quote = 0;
      continue;
    }
    if (c == '\'' || c == '"') {
      quote = c;
      continue;
    }
    if (c == '#') {  // a comment, to the end of the line (a backslash there would go on)
      const std::size_t end = script.find('\n', i);
      if (end != std::string::npos && end > i && script[end - 1] == '\\')
        finding("a comment continued onto the next line", script);
      i = end == std::string::npos ? script.size() : end - 1;
      continue;
    }
    out += c;
  }
  return out;
}

void check_script(const std::string& script) {
  const std::string code = unquoted(script);
  for (const char* word : {"system", "`", "load", "call", "shell", "pipe", "<", "\n!"})
    if (code.find(word) != std::string::npos) finding((std::string("the script runs '") + word + "'").c_str(), script);
  if (!code.empty() && code[0] == '!') finding("the script starts with '!'", script);
}

void check_message(const std::string& message) {
  if (message.find('\n') != std::string::npos || message.size() > 1000)
    finding("unbounded or multi-line message", message);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  using namespace gaitcycle::cli;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    if (data[0] % 2 == 0) {
      const auto json = nlohmann::ordered_json::parse(text, nullptr, /*allow_exceptions=*/false);
      if (json.is_discarded() || !is_branch_json(json)) return 0;
      const BranchFile branches = read_branch_json(json, "fuzz.json");
      check_script(branch_picture(branches, picture_files("fuzz.png", "branch")).script);
      check_script(branch_multipliers_picture(branches, picture_files("fuzz.png", "multipliers")).script);
    } else {
      const BasinFile basin = parse_basin_csv(text, "fuzz.csv");
      check_script(basin_picture(basin, picture_files("fuzz.png", "basin")).script);
    }
  } catch (const gaitcycle::InvalidInput& e) {
    check_message(e.what());
  }
  return 0;
}
