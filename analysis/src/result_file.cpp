#include "bagnold/analysis/result_file.hpp"

#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <set>
#include <string_view>
#include <vector>

#include "bagnold/schema/atomic_file.hpp"

#ifndef BAGNOLD_VERSION
#define BAGNOLD_VERSION "unknown"
#endif
namespace bagnold::analysis {

const char* build_git_commit();  // generated at build time (cmake/git_commit.cmake)

namespace {

// Owns one HDF5 identifier.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void quiet_hdf5() {
  // Our own messages name the file; HDF5's stack dumps would only add noise.
  static const bool once = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)once;
}

void check(herr_t rc, const std::string& path, const std::string& what) {
  if (rc < 0) throw ResultFileError(path + ": HDF5 error while " + what);
}

hid_t checked(hid_t id, const std::string& path, const std::string& what) {
  if (id < 0) throw ResultFileError(path + ": HDF5 error while " + what);
  return id;
}

void write_attr(hid_t obj, const std::string& name, const Value& value, const std::string& path) {
  const std::string what = "writing attribute '" + name + "'";
  Handle space(checked(H5Screate(H5S_SCALAR), path, what), H5Sclose);
  if (const auto* d = std::get_if<double>(&value)) {
    Handle attr(checked(H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT, H5P_DEFAULT), path, what), H5Aclose);
    check(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, d), path, what);
  } else if (const auto* i = std::get_if<std::int64_t>(&value)) {
    Handle attr(checked(H5Acreate2(obj, name.c_str(), H5T_NATIVE_INT64, space.get(), H5P_DEFAULT, H5P_DEFAULT), path, what), H5Aclose);
    check(H5Awrite(attr.get(), H5T_NATIVE_INT64, i), path, what);
  } else {
    const auto& s = std::get<std::string>(value);
    Handle type(checked(H5Tcopy(H5T_C_S1), path, what), H5Tclose);
    check(H5Tset_size(type.get(), std::max<std::size_t>(1, s.size())), path, what);
    check(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), path, what);
    Handle attr(checked(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), path, what), H5Aclose);
    std::string buf = s.empty() ? std::string(1, '\0') : s;
    check(H5Awrite(attr.get(), type.get(), buf.data()), path, what);
  }
}

Value read_attr(hid_t attr, const std::string& name, const std::string& path) {
  const std::string what = "reading attribute '" + name + "'";
  Handle type(checked(H5Aget_type(attr), path, what), H5Tclose);
  Handle space(checked(H5Aget_space(attr), path, what), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    throw ResultFileError(path + ": attribute '" + name + "' is not a scalar");
  switch (H5Tget_class(type.get())) {
    case H5T_FLOAT: {
      double v = 0;
      check(H5Aread(attr, H5T_NATIVE_DOUBLE, &v), path, what);
      return v;
    }
    case H5T_INTEGER: {
      std::int64_t v = 0;
      check(H5Aread(attr, H5T_NATIVE_INT64, &v), path, what);
      return v;
    }
    case H5T_STRING: {
      if (H5Tis_variable_str(type.get()) > 0) {
        char* raw = nullptr;
        // In the file's character set: HDF5 does not convert UTF-8 (h5py's
        // default) to ASCII and the read would fail.
        Handle mem(checked(H5Tcopy(H5T_C_S1), path, what), H5Tclose);
        check(H5Tset_size(mem.get(), H5T_VARIABLE), path, what);
        check(H5Tset_cset(mem.get(), H5Tget_cset(type.get())), path, what);
        check(H5Aread(attr, mem.get(), &raw), path, what);
        std::string s = raw ? raw : "";
        H5free_memory(raw);
        return s;
      }
      const std::size_t n = H5Tget_size(type.get());
      std::string s(n, '\0');
      check(H5Aread(attr, type.get(), s.data()), path, what);
      s.erase(std::find(s.begin(), s.end(), '\0'), s.end());
      return s;
    }
    default:
      throw ResultFileError(path + ": attribute '" + name + "' has an unsupported type");
  }
}

std::map<std::string, Value> read_all_attrs(hid_t obj, const std::string& path) {
  std::map<std::string, Value> out;
  H5O_info_t info;
#if H5_VERSION_GE(1, 12, 0)
  check(H5Oget_info3(obj, &info, H5O_INFO_NUM_ATTRS), path, "listing attributes");
#else
  check(H5Oget_info2(obj, &info, H5O_INFO_NUM_ATTRS), path, "listing attributes");
#endif
  for (hsize_t k = 0; k < info.num_attrs; ++k) {
    Handle attr(checked(H5Aopen_by_idx(obj, ".", H5_INDEX_NAME, H5_ITER_INC, k, H5P_DEFAULT, H5P_DEFAULT), path, "opening attribute"), H5Aclose);
    const ssize_t len = H5Aget_name(attr.get(), 0, nullptr);
    std::string name(static_cast<std::size_t>(std::max<ssize_t>(len, 0)), '\0');
    H5Aget_name(attr.get(), name.size() + 1, name.data());
    out.emplace(name, read_attr(attr.get(), name, path));
  }
  return out;
}

std::string string_of(const std::map<std::string, Value>& attrs, const std::string& key,
                      const std::string& path) {
  auto it = attrs.find(key);
  if (it == attrs.end() || !std::holds_alternative<std::string>(it->second))
    throw ResultFileError(path + ": not a bagnold result file (no string attribute '" + key + "')");
  return std::get<std::string>(it->second);
}

}  // namespace

Provenance current_provenance() {
  Provenance p;
  p.code_version = BAGNOLD_VERSION;
  p.git_commit = build_git_commit();
  char host[256] = {0};
  if (gethostname(host, sizeof host - 1) == 0) p.host = host;
  std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  p.created = buf;
  return p;
}

ResultWriter::ResultWriter(std::string path, std::string kind)
    : path_(std::move(path)), kind_(std::move(kind)) {
  if (path_.empty()) throw ResultFileError("result file path is empty");
}

ResultWriter::~ResultWriter() = default;

void ResultWriter::set_status(Status s, const std::string& reason) {
  if (s == Status::running) throw ResultFileError(path_ + ": a running run has no result yet");
  status_ = s;
  reason_ = reason;
}

void ResultWriter::parameter(const std::string& name, const Value& value) { parameters_[name] = value; }
void ResultWriter::summary(const std::string& name, const Value& value) { summary_[name] = value; }

void ResultWriter::series(const std::string& name, const std::vector<double>& data,
                          const std::string& columns) {
  series_[name] = Series{data, data.size(), 1, columns};
}

void ResultWriter::matrix(const std::string& name, std::size_t rows, std::size_t cols,
                          const std::vector<double>& row_major, const std::string& columns) {
  if (rows * cols != row_major.size())
    throw ResultFileError(path_ + ": series '" + name + "' has " + std::to_string(row_major.size()) +
                          " values, expected rows*cols = " + std::to_string(rows * cols));
  series_[name] = Series{row_major, rows, cols, columns};
}

void ResultWriter::commit() {
  if (committed_) throw ResultFileError(path_ + ": committed twice");
  quiet_hdf5();
  // The file is built in memory (HDF5's core driver, no backing store) and
  // written by the one checked atomic writer: a full disk or a read-only
  // folder is named with its cause, and the old file stays whole.
  std::vector<char> image;
  {
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    if (!fapl.valid() || H5Pset_fapl_core(fapl.get(), 1 << 16, 0) < 0)
      throw ResultFileError(path_ + ": cannot set up the in-memory HDF5 file");
    const std::string image_name = schema::temporary_of(path_);  // never touches the disk
    Handle file(H5Fcreate(image_name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
    if (!file.valid()) throw ResultFileError(path_ + ": cannot create the in-memory HDF5 file");
    const auto prov = current_provenance();
    write_attr(file.get(), "format", std::string(kResultFormat), path_);
    write_attr(file.get(), "format_version", std::int64_t{kResultFormatVersion}, path_);
    write_attr(file.get(), "kind", kind_, path_);
    write_attr(file.get(), "status", std::string(schema::to_string(status_)), path_);
    write_attr(file.get(), "status_reason", reason_, path_);
    write_attr(file.get(), "code_version", prov.code_version, path_);
    write_attr(file.get(), "git_commit", prov.git_commit, path_);
    write_attr(file.get(), "host", prov.host, path_);
    write_attr(file.get(), "created", prov.created, path_);
    for (const auto* group : {"parameters", "summary"}) {
      Handle g(checked(H5Gcreate2(file.get(), group, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path_, std::string("creating /") + group), H5Gclose);
      for (const auto& [k, v] : (std::string(group) == "parameters" ? parameters_ : summary_))
        write_attr(g.get(), k, v, path_);
    }
    Handle g(checked(H5Gcreate2(file.get(), "series", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path_, "creating /series"), H5Gclose);
    for (const auto& [name, s] : series_) {
      const std::string what = "writing series '" + name + "'";
      hsize_t dims[2] = {s.rows, s.cols};
      Handle space(checked(H5Screate_simple(s.cols == 1 ? 1 : 2, dims, nullptr), path_, what), H5Sclose);
      Handle ds(checked(H5Dcreate2(g.get(), name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path_, what), H5Dclose);
      if (!s.data.empty())
        check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.data.data()), path_, what);
      if (!s.columns.empty()) write_attr(ds.get(), "columns", s.columns, path_);
    }
    check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), path_, "flushing");
    const ssize_t size = H5Fget_file_image(file.get(), nullptr, 0);
    if (size <= 0) throw ResultFileError(path_ + ": cannot take the in-memory HDF5 file's image");
    image.resize(static_cast<std::size_t>(size));
    if (H5Fget_file_image(file.get(), image.data(), image.size()) != size)
      throw ResultFileError(path_ + ": cannot take the in-memory HDF5 file's image");
  }
  schema::write_file_atomically(path_, std::string_view(image.data(), image.size()));
  committed_ = true;
}

namespace {
// The largest series a reader takes: 2^24 doubles (128 MiB). A run's longest
// series (the ED time series, the chute's profiles) are ~1e4-1e5 values; at
// 2^27 a few-kB file still took the reader 20 s and 1 GiB (found by fuzzing).
constexpr hsize_t kMaxSeriesValues = hsize_t{1} << 24;
}  // namespace

ResultFile ResultFile::read(const std::string& path) {
  quiet_hdf5();
  if (access(path.c_str(), R_OK) != 0) throw ResultFileError(path + ": cannot read (missing or no permission)");
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw ResultFileError(path + ": not an HDF5 file (foreign or truncated)");
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) throw ResultFileError(path + ": cannot open as HDF5 (truncated or corrupt)");
  ResultFile r;
  r.path_ = path;
  const auto root = read_all_attrs(file.get(), path);
  if (string_of(root, "format", path) != kResultFormat)
    throw ResultFileError(path + ": not a bagnold result file (format '" + string_of(root, "format", path) + "')");
  auto ver = root.find("format_version");
  if (ver == root.end() || !std::holds_alternative<std::int64_t>(ver->second))
    throw ResultFileError(path + ": no integer 'format_version'");
  if (std::get<std::int64_t>(ver->second) != kResultFormatVersion)
    throw ResultFileError(path + ": result format version " + std::to_string(std::get<std::int64_t>(ver->second)) +
                          ", this bagnold reads version " + std::to_string(kResultFormatVersion));
  r.kind_ = string_of(root, "kind", path);
  const std::string status = string_of(root, "status", path);
  const auto known = schema::parse_status(status);
  if (!known)
    throw ResultFileError(path + ": unknown run status '" + status + "' (expected one of " +
                          schema::status_spellings() + ")");
  if (*known == Status::running)
    throw ResultFileError(path + ": run status 'running': the run had not finished when the file was written, "
                          "so it holds no result; run it again or move the file out of the folder");
  r.status_ = *known;
  r.reason_ = string_of(root, "status_reason", path);
  r.provenance_ = {string_of(root, "code_version", path), string_of(root, "git_commit", path),
                   string_of(root, "host", path), string_of(root, "created", path)};
  for (const char* group : {"parameters", "summary"}) {
    Handle g(H5Gopen2(file.get(), group, H5P_DEFAULT), H5Gclose);
    if (!g.valid()) throw ResultFileError(path + ": missing group /" + group + " (truncated?)");
    (std::string(group) == "parameters" ? r.parameters_ : r.summary_) = read_all_attrs(g.get(), path);
  }
  // A parameter is an input, checked finite before the run: one that is not
  // was not written by a run.
  for (const auto& [key, value] : r.parameters_)
    if (const auto* d = std::get_if<double>(&value); d && !std::isfinite(*d))
      throw ResultFileError(path + ": parameter '" + key + "' = " + (std::isnan(*d) ? "nan" : *d > 0 ? "inf" : "-inf") +
                            " is not a finite number (not written by a bagnold run)");
  Handle g(H5Gopen2(file.get(), "series", H5P_DEFAULT), H5Gclose);
  if (!g.valid()) throw ResultFileError(path + ": missing group /series (truncated?)");
  H5G_info_t ginfo;
  check(H5Gget_info(g.get(), &ginfo), path, "listing /series");
  for (hsize_t k = 0; k < ginfo.nlinks; ++k) {
    const ssize_t len = H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
    std::string name(static_cast<std::size_t>(std::max<ssize_t>(len, 0)), '\0');
    H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), name.size() + 1, H5P_DEFAULT);
    const std::string what = "reading series '" + name + "'";
    Handle ds(checked(H5Dopen2(g.get(), name.c_str(), H5P_DEFAULT), path, what), H5Dclose);
    Handle space(checked(H5Dget_space(ds.get()), path, what), H5Sclose);
    hsize_t dims[2] = {0, 1};
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 1 || rank > 2) throw ResultFileError(path + ": series '" + name + "' has rank " + std::to_string(rank));
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    // A dataset declares its extent in a few bytes (chunked and never written,
    // it takes no space): the extent is checked before memory is taken for it.
    if (dims[0] > kMaxSeriesValues || dims[1] > kMaxSeriesValues || dims[0] * dims[1] > kMaxSeriesValues)
      throw ResultFileError(path + ": series '" + name + "' declares " + std::to_string(dims[0]) + " x " +
                            std::to_string(dims[1]) + " values, more than a result file holds (at most " +
                            std::to_string(kMaxSeriesValues) + ")");
    Series s;
    s.rows = dims[0];
    s.cols = rank == 2 ? dims[1] : 1;
    s.data.resize(s.rows * s.cols);
    if (!s.data.empty())
      check(H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.data.data()), path, what);
    const auto attrs = read_all_attrs(ds.get(), path);
    if (auto c = attrs.find("columns"); c != attrs.end() && std::holds_alternative<std::string>(c->second))
      s.columns = std::get<std::string>(c->second);
    r.series_.emplace(name, std::move(s));
  }
  return r;
}

namespace {
double number_in(const std::map<std::string, Value>& m, const std::string& key, const std::string& path,
                 const char* group) {
  auto it = m.find(key);
  if (it == m.end()) throw ResultFileError(path + ": no /" + group + " value '" + key + "'");
  if (const auto* d = std::get_if<double>(&it->second)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(&it->second)) return static_cast<double>(*i);
  throw ResultFileError(path + ": /" + group + " value '" + key + "' is a string, expected a number");
}
}  // namespace

double ResultFile::parameter_number(const std::string& name) const {
  return number_in(parameters_, name, path_, "parameters");
}

std::string ResultFile::parameter_string(const std::string& name) const {
  auto it = parameters_.find(name);
  if (it == parameters_.end() || !std::holds_alternative<std::string>(it->second))
    throw ResultFileError(path_ + ": no string /parameters value '" + name + "'");
  return std::get<std::string>(it->second);
}

double ResultFile::summary_number(const std::string& name) const {
  return number_in(summary_, name, path_, "summary");
}

std::optional<double> ResultFile::summary_number_if(const std::string& name) const {
  if (summary_.find(name) == summary_.end()) return std::nullopt;
  return summary_number(name);
}

const Series& ResultFile::series_named(const std::string& name) const {
  auto it = series_.find(name);
  if (it == series_.end()) throw ResultFileError(path_ + ": no series '" + name + "'");
  return it->second;
}

}  // namespace bagnold::analysis
