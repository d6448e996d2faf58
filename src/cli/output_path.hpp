#pragma once
// Output files (--out) are checked before any work: their format from the extension, their
// folder writable. They are then written whole or not at all (atomic_file_writer.hpp).

#include <string>

namespace gaitcycle::cli {

/// What an --out file holds, decided by its extension.
enum class OutputFormat { kJson, kCsv };

/// The folder a path names its file in ("." for a bare name, "/" at the root).
inline std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

/// The file's own name: the path after its last slash.
inline std::string name_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// Checks that `path` can be written, before any work: .json or .csv (case-insensitive),
/// its folder exists and is writable, and it is not a directory. Anything else is
/// InvalidInput naming `flag`, the path and what is accepted.
OutputFormat check_output_path(const std::string& path, const std::string& flag = "--out");

/// Checks that `path` can be made or replaced by a file: its folder exists and is
/// writable, and the path is not a directory, device, pipe or socket (a symbolic link is
/// followed). InvalidInput naming `flag` and the path otherwise.
void check_output_target(const std::string& path, const std::string& flag);

}  // namespace gaitcycle::cli
