#pragma once
// Small helpers shared by the subcommands: value parsing with messages that
// name the flag and its valid range, and output formats.
#include <stdexcept>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
}

namespace bagnold::apps {

// A user error: printed as "bagnold <cmd>: error: <what>", exit status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class OutputFormat { table, csv, json };
OutputFormat parse_format(const std::string& flag, const std::string& value,
                          const std::vector<OutputFormat>& allowed);

// "0.52:0.58:0.01" (inclusive range), "0.52,0.55" (list) or "0.56".
std::vector<double> parse_number_list(const std::string& flag, const std::string& text);
// A fraction such as "2/7" or a plain number.
double parse_ratio(const std::string& flag, const std::string& text);
// A plain number; the whole text must parse.
double parse_number(const std::string& flag, const std::string& text);

// Refuses, before any work starts, an output file the run could not write at
// its end: an empty path, a directory, a missing or unwritable parent folder
// (probed by creating and removing a file beside the target).
void check_writable_file(const std::string& flag, const std::string& path);
// The same for an output folder (created if missing).
void check_writable_dir(const std::string& flag, const std::string& path);

// A file's bytes; throws std::runtime_error naming it when it cannot be read.
std::string read_whole_file(const std::string& path);

// Makes every option of cmd that takes a value refuse an empty one (CLI11
// would parse '' as 0 for a number, and an empty path would fall back to a
// default): call after the options are added.
void refuse_empty_values(CLI::App& cmd);
// The same for one option (one added after that call); returns it.
CLI::Option* refuse_empty_value(CLI::Option* opt);

}  // namespace bagnold::apps
