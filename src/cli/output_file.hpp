#pragma once
// Output files (--out): checked before any work, written whole or not at all. The content
// goes to a temporary file with a unique name in the target's own folder
// (".NAME.PID.XXXXXX.tmp": the same file system, so the rename is atomic), which is then
// renamed over the target. The temporary is removed on every path the process controls
// (errors, exceptions, a second SIGINT/SIGTERM); concurrent writers of one path each
// write their own temporary, and the last rename wins with a complete file. A file named
// like the target with ".partial" appended is never touched.

#include <string>

namespace gaitcycle::cli {

/// What an --out file holds, decided by its extension.
enum class OutputFormat { kJson, kCsv };

/// Checks that `path` can be written, before any work: .json or .csv (case-insensitive),
/// its folder exists and is writable, and it is not a directory. Anything else is
/// InvalidInput naming `flag`, the path and what is accepted.
OutputFormat check_output_path(const std::string& path, const std::string& flag = "--out");

/// Writes `content` to `path` through a unique temporary file and a rename; a failure is
/// InvalidInput naming `flag` and leaves neither a temporary nor a half-written target.
void write_output_file(const std::string& path, const std::string& content,
                       const std::string& flag = "--out");

/// Removes the temporary file being written, if any. Async-signal-safe (unlink only): the
/// interrupt handler calls it before ending the process at once.
void remove_temporary_output() noexcept;

}  // namespace gaitcycle::cli
