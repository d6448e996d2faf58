#pragma once
// Internal: reading a file the user named as input (a problem file, a basin CSV, a
// `continue` JSON) without ever blocking or swallowing something that is not a file. The
// path is opened non-blocking, so that a named pipe is seen for what it is instead of
// waiting forever for a writer; a directory, a FIFO, a device or a socket is InvalidInput
// naming the path and what is accepted, and so is a file larger than its kind can be.

#include <cstdint>
#include <string>

namespace gaitcycle {

/// Throws InvalidInput "PATH: ..." unless `path` is a readable regular file of at most
/// `max_bytes`; `what` names the kind of file ("problem file") in the message.
void check_input_file(const std::string& path, const std::string& what, std::int64_t max_bytes);

/// The whole content of `path`, after the checks of check_input_file.
std::string read_input_file(const std::string& path, const std::string& what, std::int64_t max_bytes);

}  // namespace gaitcycle
