#include "output_path.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>

#include "echo.hpp"
#include "gaitcycle/errors.hpp"

namespace gaitcycle::cli {
namespace {

[[noreturn]] void fail(const std::string& flag, const std::string& path, const std::string& why) {
  throw InvalidInput(flag + " = " + echo_text(path) + ": " + why);
}

}  // namespace

OutputFormat check_output_path(const std::string& path, const std::string& flag) {
  const std::string name = name_of(path);
  const auto dot = name.find_last_of('.');
  std::string ext = dot == std::string::npos ? std::string() : name.substr(dot);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext != ".json" && ext != ".csv")
    fail(flag, path, std::string(ext.empty() ? "no extension" : "extension " + echo_text(ext)) +
                         ": must end in .json (the --json object) or .csv (the table)");
  check_output_target(path, flag);
  return ext == ".json" ? OutputFormat::kJson : OutputFormat::kCsv;
}

void check_output_target(const std::string& path, const std::string& flag) {
  const std::string folder = folder_of(path);
  struct stat st {};
  if (::stat(folder.c_str(), &st) != 0)
    fail(flag, path, "its folder " + echo_text(folder) + " does not exist (" + std::strerror(errno) + ")");
  if (!S_ISDIR(st.st_mode)) fail(flag, path, echo_text(folder) + " is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    fail(flag, path, "its folder " + echo_text(folder) + " is not writable (" + std::strerror(errno) + ")");
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) fail(flag, path, "is a directory: give a file name");
    if (!S_ISREG(st.st_mode))
      fail(flag, path, "exists and is not a regular file (a device, pipe or socket would be replaced)");
  }
}

}  // namespace gaitcycle::cli
