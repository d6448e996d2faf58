// gaitcycle basin-merge: joins the parts of a sharded basin (`basin --shard I/N`) into the
// file one run writes. Rows are copied as text, so the merge is byte-exact; the parts must
// describe the same run (identical comment lines but the shard line), be complete (no
// `# interrupted` line), hold every shard 0..N-1 exactly once, and every row must be the
// one `basin` writes for its grid point (basin_rows.hpp): a torn, edited or foreign row
// is refused with its file and line, never copied.

#include <cstdint>
#include <fstream>
#include <limits>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "atomic_file_writer.hpp"
#include "basin_csv.hpp"
#include "basin_flags.hpp"
#include "basin_rows.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "echo.hpp"
#include "gaitcycle/errors.hpp"
#include "input_file.hpp"

namespace gaitcycle::cli {
namespace {

bool starts_with(const std::string& text, const char* prefix) {
  return text.rfind(prefix, 0) == 0;
}

// One part, open at its first row.
struct Part {
  std::string path;
  std::unique_ptr<std::ifstream> in;
  std::string description;  // the comment lines but the shard line, then the column line
  BasinShard shard;
  long points = 0;  // M, of the whole grid
  long rows_read = 0;
  long line = 0;  // lines read so far
};

InvalidInput part_error(const std::string& path, const std::string& what) {
  return InvalidInput("basin-merge part '" + echo_path(path) + "': " + what);
}

Part open_part(const std::string& path) {
  Part part;
  part.path = path;
  check_input_file(path, "basin part (CSV)", std::numeric_limits<std::int64_t>::max());  // never a FIFO
  part.in = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*part.in) throw part_error(path, "cannot read this file");
  std::string line;
  bool has_shard = false, has_points = false;
  while (std::getline(*part.in, line)) {
    ++part.line;
    if (starts_with(line, kShardPrefix)) {
      try {
        part.shard = parse_shard_flag(line.substr(std::string(kShardPrefix).size()));
      } catch (const InvalidInput&) {
        throw part_error(path, "unreadable line '" + line + "'");
      }
      has_shard = true;
      continue;
    }
    if (starts_with(line, kPointsPrefix)) {
      try {
        part.points = std::stol(line.substr(std::string(kPointsPrefix).size()));
      } catch (const std::exception&) {
        throw part_error(path, "unreadable line '" + line + "'");
      }
      has_points = true;
    }
    part.description += line + "\n";
    if (!starts_with(line, "#")) break;  // the column line ends the description
  }
  if (!has_points || starts_with(line, "#") || line.empty())
    throw part_error(path, "not a gaitcycle basin file (no '# points:' line and column line)");
  if (!has_shard)
    throw part_error(path, "no '# shard: I/N' line: it is a whole run, not a part of one");
  return part;
}

InvalidInput line_error(const Part& part, const std::string& what) {
  return part_error(part.path, "line " + std::to_string(part.line) + ": " + what);
}

// The part's next row, that of grid point `index`, checking that it has one and that it
// is that point's row, whole.
void copy_row(Part& part, const BasinLayout& layout, long index, std::string& out) {
  std::string line;
  const bool read = static_cast<bool>(std::getline(*part.in, line));
  if (read) ++part.line;
  if (!read || starts_with(line, "#"))
    throw part_error(part.path, "ends after " + std::to_string(part.rows_read) + " of its " +
                                    std::to_string(part.shard.size(part.points)) + " rows" +
                                    (starts_with(line, kInterruptedPrefix)
                                         ? " (" + line.substr(2) + "): rerun that shard"
                                         : std::string()));
  if (part.in->eof())  // getline met the end before a line end: a file cut mid-row
    throw line_error(part, "row " + echo_text(line) +
                               " has no line end: the file was cut short; rerun that shard");
  const std::string problem = basin_row_problem(layout, index, line);
  if (!problem.empty()) throw line_error(part, problem);
  ++part.rows_read;
  out += line;
  out += '\n';
}

void check_at_end(Part& part) {
  std::string line;
  if (std::getline(*part.in, line))
    throw part_error(part.path, starts_with(line, kInterruptedPrefix)
                                    ? line.substr(2) + ": rerun that shard"
                                    : "more lines than its " + std::to_string(part.rows_read) +
                                          " rows");
}

}  // namespace

int run_basin_merge(const BasinMergeArgs& args) {
  if (args.parts.empty()) throw InvalidInput("basin-merge: no parts given (PART.csv ...)");
  if (args.out.empty()) throw InvalidInput("--out is required: the merged CSV file");
  if (check_output_path(args.out) != OutputFormat::kCsv)
    throw InvalidInput("--out = " + echo_text(args.out) + ": the basin is a table: must end in .csv");

  std::vector<Part> parts;
  for (const std::string& path : args.parts) parts.push_back(open_part(path));
  const int count = parts.front().shard.count;
  if (static_cast<int>(parts.size()) != count)
    throw InvalidInput("basin-merge: " + std::to_string(parts.size()) + " parts given, '" +
                       parts.front().path + "' is one of " + std::to_string(count) +
                       "; accepted: all " + std::to_string(count) + " shards once each");
  std::vector<Part*> by_index(count, nullptr);
  for (Part& part : parts) {
    if (part.shard.count != count)
      throw part_error(part.path, "shard " + std::to_string(part.shard.index) + "/" +
                                      std::to_string(part.shard.count) + ", but '" +
                                      parts.front().path + "' is one of " + std::to_string(count));
    if (part.description != parts.front().description)
      throw part_error(part.path, "describes another run than '" + parts.front().path +
                                      "' (its comment or column lines differ)");
    if (by_index[part.shard.index])
      throw part_error(part.path, "shard " + std::to_string(part.shard.index) + " is also '" +
                                      by_index[part.shard.index]->path + "'");
    by_index[part.shard.index] = &part;
  }

  BasinLayout layout;
  try {
    layout = read_basin_layout(parts.front().description);
  } catch (const InvalidInput& e) {
    throw part_error(parts.front().path, e.what());
  }
  const std::string& description = parts.front().description;
  const std::size_t columns = description.rfind('\n', description.size() - 2) + 1;
  if (description.compare(columns, std::string::npos, layout_columns(layout) + "\n") != 0)
    throw part_error(parts.front().path, "column line " +
                                             echo_text(description.substr(columns, description.size() - columns - 1)) +
                                             "; accepted: " + layout_columns(layout));

  AtomicFileWriter file(args.out);
  file.write(parts.front().description);
  constexpr std::size_t kPiece = 1 << 16;  // bytes per write
  std::string text;
  for (long i = 0; i < layout.points; ++i) {
    copy_row(*by_index[i % count], layout, i, text);
    if (text.size() >= kPiece) {
      file.write(text);
      text.clear();
    }
  }
  file.write(text);
  for (Part& part : parts) check_at_end(part);
  file.commit();
  return kExitOk;
}

}  // namespace gaitcycle::cli
