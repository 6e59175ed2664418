// Fuzz harness: our layer over HDF5 result files (analysis/src/result_file.cpp:
// ResultFile::read's attributes, groups and series, then the typed accessors).
// HDF5's own parser is not ours to fuzz: the input does not become the file's
// bytes but the values and types inside a file built here with HDF5, starting
// from a valid ED result (what `bagnold ed` writes): byte 0 drops groups,
// then each op (1 byte) writes one attribute or series over the valid ones,
// its target, type, name and value taken from the input. An empty input is
// the valid file. A bad file must end in ResultFileError; anything else is a
// finding.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

#include "bagnold/analysis/result_file.hpp"
#include "fuzz_support.hpp"

namespace {

using bagnold::fuzz::Bytes;

// The names a reader looks for, so ops hit them often.
const char* const kNames[] = {"format", "format_version", "kind", "status", "status_reason", "code_version",
                              "git_commit", "host", "created", "phi", "n", "en", "Bxy", "Bxy_err", "T", "columns",
                              "series", "rdf", "gc_rdf", "seed"};
constexpr std::size_t kNameCount = sizeof(kNames) / sizeof(kNames[0]);

std::string name_of(Bytes& in) {
  const std::uint8_t b = in.byte();
  if (b < 0xF0) return kNames[b % kNameCount];
  return in.string(12);
}

void put_scalar(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type, const void* value,
                hsize_t n = 1) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  const hid_t space = n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr);
  const hid_t attr = H5Acreate2(obj, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT);
  if (attr >= 0) {
    H5Awrite(attr, mem_type, value);
    H5Aclose(attr);
  }
  H5Sclose(space);
}

void put_string(hid_t obj, const std::string& name, const std::string& value, bool variable) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  if (variable) {
    H5Tset_size(type, H5T_VARIABLE);
    const char* p = value.c_str();
    put_scalar(obj, name, type, type, &p);
  } else {
    H5Tset_size(type, value.empty() ? 1 : value.size());
    std::string padded = value.empty() ? std::string(1, '\0') : value;
    put_scalar(obj, name, type, type, padded.data());
  }
  H5Tclose(type);
}

void put_series(hid_t group, const std::string& name, Bytes& in) {
  const std::uint8_t shape = in.byte();
  const int rank = shape % 4;  // 0 (scalar) .. 3: the reader takes 1 and 2
  hsize_t dims[3] = {static_cast<hsize_t>(in.byte() % 6), static_cast<hsize_t>(in.byte() % 6), 2};
  hsize_t maxdims[3] = {H5S_UNLIMITED, H5S_UNLIMITED, H5S_UNLIMITED};
  if (shape & 0x10) dims[0] = 1ull << (20 + in.byte() % 30);  // declared huge, stored sparsely (chunked)
  if (H5Lexists(group, name.c_str(), H5P_DEFAULT) > 0) H5Ldelete(group, name.c_str(), H5P_DEFAULT);
  const hid_t space = rank == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(rank, dims, maxdims);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  if (rank > 0) {
    hsize_t chunk[3] = {4, 4, 2};
    H5Pset_chunk(dcpl, rank, chunk);
  }
  const hid_t type = (shape & 0x20) ? H5T_NATIVE_INT32 : H5T_NATIVE_DOUBLE;
  const hid_t ds = H5Dcreate2(group, name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  if (ds >= 0) {
    if (!(shape & 0x10)) {
      hssize_t n = H5Sget_simple_extent_npoints(space);
      std::vector<double> values(static_cast<std::size_t>(n > 0 ? n : 0));
      for (auto& v : values) v = in.get<double>();
      if (!values.empty()) H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    }
    if (shape & 0x40) put_string(ds, "columns", in.string(20), (shape & 0x80) != 0);
    H5Dclose(ds);
  }
  H5Pclose(dcpl);
  H5Sclose(space);
}

void build(const std::string& path, Bytes& in) {
  const std::uint8_t drop = in.byte();
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) return;
  const std::int64_t version = 1;
  put_string(file, "format", "bagnold-result", true);
  put_scalar(file, "format_version", H5T_STD_I64LE, H5T_NATIVE_INT64, &version);
  put_string(file, "kind", "ed", true);
  put_string(file, "status", "complete", true);
  for (const char* key : {"status_reason", "code_version", "git_commit", "host", "created"})
    put_string(file, key, "x", true);
  hid_t groups[3] = {-1, -1, -1};
  const char* group_names[3] = {"parameters", "summary", "series"};
  for (int g = 0; g < 3; ++g)
    if (!(drop & (1u << g))) groups[g] = H5Gcreate2(file, group_names[g], H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const double phi = 0.55, bxy = 1.25;
  if (groups[0] >= 0) put_scalar(groups[0], "phi", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &phi);
  if (groups[1] >= 0) put_scalar(groups[1], "Bxy", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &bxy);
  for (int op = 0; op < 64 && !in.empty(); ++op) {
    const std::uint8_t code = in.byte();
    const int target = code % 4;  // root, parameters, summary, series
    hid_t obj = target == 0 ? file : groups[target - 1];
    if (obj < 0) continue;
    const std::string name = name_of(in);
    if (target == 3 && !(code & 0x80)) {
      put_series(obj, name, in);
      continue;
    }
    switch ((code >> 2) % 8) {
      case 0: {
        const double v = in.get<double>();
        put_scalar(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &v);
        break;
      }
      case 1: {
        const std::int64_t v = in.get<std::int64_t>();
        put_scalar(obj, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &v);
        break;
      }
      case 2: put_string(obj, name, in.string(24), false); break;
      case 3: put_string(obj, name, in.string(24), true); break;
      case 4: {
        const double v[2] = {in.get<double>(), in.get<double>()};
        put_scalar(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v, 2);
        break;
      }
      case 5: {
        const float v = in.get<float>();
        put_scalar(obj, name, H5T_IEEE_F32BE, H5T_NATIVE_FLOAT, &v);
        break;
      }
      case 6: {
        const std::uint8_t v = in.byte();
        put_scalar(obj, name, H5T_STD_U8LE, H5T_NATIVE_UINT8, &v);
        break;
      }
      default: {
        const std::uint64_t v = in.get<std::uint64_t>();
        put_scalar(obj, name, H5T_STD_U64BE, H5T_NATIVE_UINT64, &v);
        break;
      }
    }
  }
  for (hid_t g : groups)
    if (g >= 0) H5Gclose(g);
  H5Fclose(file);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace an = bagnold::analysis;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Bytes in(data, size);
  const std::string path = bagnold::fuzz::temp_path(".h5");
  build(path, in);
  try {
    const auto r = an::ResultFile::read(path);
    for (const auto& [name, value] : r.parameters()) {
      (void)value;
      try {
        (void)r.parameter_number(name);
      } catch (const an::ResultFileError&) {
      }
      try {
        (void)r.parameter_string(name);
      } catch (const an::ResultFileError&) {
      }
    }
    for (const auto& [name, value] : r.summary()) {
      (void)value;
      (void)r.summary_number_if(name);
    }
    for (const auto& [name, series] : r.series()) (void)r.series_named(name).data.size();
  } catch (const an::ResultFileError&) {
  }
  std::remove(path.c_str());
  return 0;
}
