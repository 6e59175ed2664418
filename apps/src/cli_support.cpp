#include "cli_support.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include <unistd.h>

#include <CLI/CLI.hpp>

namespace bagnold::apps {

OutputFormat parse_format(const std::string& flag, const std::string& value,
                          const std::vector<OutputFormat>& allowed) {
  static const char* names[] = {"table", "csv", "json"};
  std::string valid;
  for (auto f : allowed) {
    const char* name = names[static_cast<int>(f)];
    if (value == name) return f;
    valid += (valid.empty() ? "" : "|") + std::string(name);
  }
  throw UsageError(flag + " = '" + value + "' is not a known format (valid: " + valid + ")");
}

double parse_number(const std::string& flag, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw UsageError(flag + " = '" + text + "' is not a finite number");
  return v;
}

double parse_ratio(const std::string& flag, const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) return parse_number(flag, text);
  const double num = parse_number(flag, text.substr(0, slash));
  const double den = parse_number(flag, text.substr(slash + 1));
  if (den == 0.0) throw UsageError(flag + " = '" + text + "' divides by zero");
  return num / den;
}

std::vector<double> parse_number_list(const std::string& flag, const std::string& text) {
  std::vector<double> out;
  if (text.empty()) throw UsageError(flag + " is empty (expected a number, a list a,b,c or a range start:stop:step)");
  if (text.find(':') != std::string::npos) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (std::size_t pos; (pos = text.find(':', start)) != std::string::npos; start = pos + 1)
      parts.push_back(text.substr(start, pos - start));
    parts.push_back(text.substr(start));
    if (parts.size() != 3)
      throw UsageError(flag + " = '" + text + "': a range is start:stop:step");
    const double a = parse_number(flag, parts[0]);
    const double b = parse_number(flag, parts[1]);
    const double step = parse_number(flag, parts[2]);
    if (!(step > 0.0)) throw UsageError(flag + " = '" + text + "': the step must be > 0");
    if (b < a) throw UsageError(flag + " = '" + text + "': stop must be >= start");
    const double count = std::floor((b - a) / step + 1e-9);
    if (count > 1e6) throw UsageError(flag + " = '" + text + "' has more than 1e6 points");
    for (long i = 0; i <= static_cast<long>(count); ++i) {
      // Round away the representation noise of a + i*step (0.5800000000000001).
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.12g", a + static_cast<double>(i) * step);
      out.push_back(std::strtod(buf, nullptr));
    }
    return out;
  }
  std::size_t start = 0;
  for (;;) {
    const auto pos = text.find(',', start);
    out.push_back(parse_number(flag, text.substr(start, pos == std::string::npos ? pos : pos - start)));
    if (pos == std::string::npos) break;
    start = pos + 1;
  }
  return out;
}

namespace {

namespace fs = std::filesystem;

// Creates and removes a probe file in dir; the reason it failed, or "".
std::string probe(const fs::path& dir) {
  const fs::path file = dir / (".bagnold-probe-" + std::to_string(::getpid()));
  {
    std::ofstream out(file);
    if (!out) return "cannot create a file in " + dir.string();
  }
  std::error_code ec;
  fs::remove(file, ec);
  return "";
}

// `--out= --list` hands "--list" to --out (CLI11 takes the next word for an
// empty =value): a path that starts with '-' is a flag that lost its place.
void refuse_flag_as_path(const std::string& flag, const std::string& path) {
  if (!path.empty() && path[0] == '-')
    throw UsageError(flag + " " + path + ": looks like a flag, not a path (for a file of that name write ./" + path +
                     ")");
}

}  // namespace

void check_writable_file(const std::string& flag, const std::string& path) {
  if (path.empty()) throw UsageError(flag + " is empty (expected a file path)");
  refuse_flag_as_path(flag, path);
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw UsageError(flag + " " + path + " is a directory, not a file");
  fs::path parent = fs::path(path).parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::is_directory(parent, ec)) throw UsageError(flag + " " + path + ": folder " + parent.string() + " does not exist");
  if (const auto why = probe(parent); !why.empty()) throw UsageError(flag + " " + path + ": " + why);
}

std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  if (in) text << in.rdbuf();
  if (!in || in.bad()) throw std::runtime_error("cannot read " + path);
  return text.str();
}

void check_writable_dir(const std::string& flag, const std::string& path) {
  if (path.empty()) throw UsageError(flag + " is empty (expected a folder)");
  refuse_flag_as_path(flag, path);
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_directory(path, ec)) throw UsageError(flag + " " + path + " is a file, not a folder");
  fs::create_directories(path, ec);
  if (ec) throw UsageError(flag + " " + path + ": cannot create the folder (" + ec.message() + ")");
  if (const auto why = probe(path); !why.empty()) throw UsageError(flag + " " + path + ": " + why);
}

CLI::Option* refuse_empty_value(CLI::Option* opt) {
  return opt->check(CLI::Validator(
      [](std::string& value) { return value.empty() ? std::string("is empty (expected a value)") : std::string(); },
      "", "non-empty"));
}

void refuse_empty_values(CLI::App& cmd) {
  for (CLI::Option* opt : cmd.get_options())
    if (opt->get_expected_min() > 0) refuse_empty_value(opt);
}

}  // namespace bagnold::apps
