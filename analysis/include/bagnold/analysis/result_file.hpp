#pragma once
// One run = one result file (shared/DESIGN.md). HDF5 layout, format version 1:
//
//   /                attributes: format = "bagnold-result", format_version = 1,
//                    kind ("ed", "chute", ...), status, status_reason,
//                    code_version, git_commit, host, created (UTC ISO 8601)
//   /parameters      one attribute per input parameter (double, int64 or string)
//   /summary         one attribute per summary value (double or string); the
//                    names are exactly the keys of the command's `--format json`
//                    summary (ED: phi, n, en, et, shear, T, Trot, Bxx, Bxx_err, ...,
//                    gc_collision, gc_rdf, gc_rdf_err, Q6, q6, overlaps; chute:
//                    theta, kn, phi, gammadot, B.., B.._err, Z, force_ratio,
//                    tan_theta_check), so `bagnold report` reads every route alike
//   /series/<name>   1-D or 2-D double datasets (time series, profiles),
//                    optional string attribute "columns" (comma-separated)
//
// Writes are atomic: commit() builds the file in memory and writes it through
// schema::write_file_atomically ("<path>.tmp-<pid>", renamed onto <path>), so
// an interrupted run never leaves a file that looks complete, and a full disk
// or read-only folder throws schema::WriteError and leaves the old file whole.
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "bagnold/schema/status.hpp"

namespace bagnold::analysis {

inline constexpr const char* kResultFormat = "bagnold-result";
inline constexpr int kResultFormatVersion = 1;

// Error reading or writing a result file; the message names the file.
class ResultFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using schema::Status;

using Value = std::variant<double, std::int64_t, std::string>;

struct Series {
  std::vector<double> data;  // row-major
  std::size_t rows = 0;
  std::size_t cols = 1;      // 1 for a 1-D series
  std::string columns;       // optional, comma-separated column names
};

struct Provenance {
  std::string code_version;
  std::string git_commit;
  std::string host;
  std::string created;
};
// This build's version and commit, this host, now.
Provenance current_provenance();

class ResultWriter {
 public:
  ResultWriter(std::string path, std::string kind);
  ~ResultWriter();
  ResultWriter(const ResultWriter&) = delete;
  ResultWriter& operator=(const ResultWriter&) = delete;

  void set_status(Status status, const std::string& reason = "");
  void parameter(const std::string& name, const Value& value);
  void summary(const std::string& name, const Value& value);
  void series(const std::string& name, const std::vector<double>& data,
              const std::string& columns = "");
  void matrix(const std::string& name, std::size_t rows, std::size_t cols,
              const std::vector<double>& row_major, const std::string& columns = "");
  // Writes everything to the temporary file and renames it onto the path;
  // throws schema::WriteError (naming the file and the cause) when it cannot.
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_, kind_;
  Status status_ = Status::failed;
  std::string reason_ = "not committed";
  std::map<std::string, Value> parameters_, summary_;
  std::map<std::string, Series> series_;
  bool committed_ = false;
};

class ResultFile {
 public:
  // Throws ResultFileError naming the file if it is missing, not HDF5,
  // truncated, not a bagnold result, or of another format version.
  static ResultFile read(const std::string& path);

  const std::string& path() const { return path_; }
  const std::string& kind() const { return kind_; }
  Status status() const { return status_; }
  const std::string& status_reason() const { return reason_; }
  const Provenance& provenance() const { return provenance_; }
  const std::map<std::string, Value>& parameters() const { return parameters_; }
  const std::map<std::string, Value>& summary() const { return summary_; }
  const std::map<std::string, Series>& series() const { return series_; }

  // Typed access; throws ResultFileError naming file and key when absent or of another type.
  double parameter_number(const std::string& name) const;
  std::string parameter_string(const std::string& name) const;
  double summary_number(const std::string& name) const;
  std::optional<double> summary_number_if(const std::string& name) const;
  const Series& series_named(const std::string& name) const;

 private:
  std::string path_, kind_, reason_;
  Status status_ = Status::failed;
  Provenance provenance_;
  std::map<std::string, Value> parameters_, summary_;
  std::map<std::string, Series> series_;
};

}  // namespace bagnold::analysis
