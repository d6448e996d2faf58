// libFuzzer target: the problem-file parser and validator on arbitrary bytes. Every input
// either parses or is InvalidInput with one bounded line; anything else (a crash, another
// exception, a sanitizer report, a message of many lines or kilobytes) is a finding.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "gaitcycle/errors.hpp"
#include "gaitcycle/problem.hpp"
#include "gaitcycle/walkers/builtin_models.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const gaitcycle::ModelRegistry registry = gaitcycle::walkers::builtin_registry();
  const std::string text(reinterpret_cast<const char*>(data), size);
  // Ipopt options that write files or print (output_file, print_level, ...) are Ipopt's
  // business, not the parser's: such inputs are skipped so a run writes nothing.
  if (text.find("output") != std::string::npos || text.find("print") != std::string::npos ||
      text.find("option_file") != std::string::npos)
    return 0;
  try {
    gaitcycle::parse_problem(text, "fuzz.json", registry, {{"gamma", 0.01}});
  } catch (const gaitcycle::InvalidInput& e) {
    const std::string message = e.what();
    // The messages' promise: one line, bounded (a value is echoed in ~80 characters).
    if (message.find('\n') != std::string::npos || message.size() > 1000) {
      std::fprintf(stderr, "unbounded or multi-line message (%zu bytes): %.300s\n", message.size(),
                   message.c_str());
      std::abort();
    }
  }
  return 0;
}
