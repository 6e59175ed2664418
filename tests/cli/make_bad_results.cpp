// make_bad_results GOOD.h5 DIR: from one good ED result file, writes the
// damaged, foreign and odd result files the CLI corpus hands to `bagnold
// report` and `bagnold ed --resume`, each alone in DIR/<case>/run.h5 (report
// reads a folder). Written with the HDF5 C API, as other programs (h5py,
// netCDF) write them, so the variants are real HDF5 and not our writer's.
#include <hdf5.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

namespace fs = std::filesystem;

namespace {

[[noreturn]] void die(const std::string& what) {
  std::fprintf(stderr, "make_bad_results: %s\n", what.c_str());
  std::exit(1);
}

void check(herr_t rc, const std::string& what) {
  if (rc < 0) die(what);
}

// A variable-length UTF-8 string attribute (what h5py writes for a str).
void set_vlen_string(hid_t obj, const char* name, const char* value) {
  if (H5Aexists(obj, name) > 0) check(H5Adelete(obj, name), std::string("delete ") + name);
  const hid_t type = H5Tcopy(H5T_C_S1);
  check(H5Tset_size(type, H5T_VARIABLE), "vlen size");
  check(H5Tset_cset(type, H5T_CSET_UTF8), "vlen cset");
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  if (attr < 0) die(std::string("create ") + name);
  check(H5Awrite(attr, type, &value), std::string("write ") + name);
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
}

void set_fixed_string(hid_t obj, const char* name, const std::string& value) {
  if (H5Aexists(obj, name) > 0) check(H5Adelete(obj, name), std::string("delete ") + name);
  const hid_t type = H5Tcopy(H5T_C_S1);
  check(H5Tset_size(type, value.size()), "size");
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  if (attr < 0) die(std::string("create ") + name);
  check(H5Awrite(attr, type, value.data()), std::string("write ") + name);
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
}

void set_double(hid_t obj, const char* name, double v) {
  if (H5Aexists(obj, name) > 0) check(H5Adelete(obj, name), std::string("delete ") + name);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(obj, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &v), std::string("write ") + name);
  H5Aclose(attr);
  H5Sclose(space);
}

void set_int(hid_t obj, const char* name, std::int64_t v) {
  if (H5Aexists(obj, name) > 0) check(H5Adelete(obj, name), std::string("delete ") + name);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(obj, name, H5T_NATIVE_INT64, space, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(attr, H5T_NATIVE_INT64, &v), std::string("write ") + name);
  H5Aclose(attr);
  H5Sclose(space);
}

void set_array(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) > 0) check(H5Adelete(obj, name), std::string("delete ") + name);
  const hsize_t dims[1] = {3};
  const double v[3] = {1, 2, 3};
  const hid_t space = H5Screate_simple(1, dims, nullptr);
  const hid_t attr = H5Acreate2(obj, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(attr, H5T_NATIVE_DOUBLE, v), std::string("write ") + name);
  H5Aclose(attr);
  H5Sclose(space);
}

void set_compound(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) > 0) check(H5Adelete(obj, name), std::string("delete ") + name);
  struct Pair {
    double a, b;
  } v{1, 2};
  const hid_t type = H5Tcreate(H5T_COMPOUND, sizeof(Pair));
  H5Tinsert(type, "a", HOFFSET(Pair, a), H5T_NATIVE_DOUBLE);
  H5Tinsert(type, "b", HOFFSET(Pair, b), H5T_NATIVE_DOUBLE);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(attr, type, &v), std::string("write ") + name);
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
}

// Copies GOOD to DIR/<name>/run.h5 and lets edit() change it in place.
void variant(const fs::path& good, const fs::path& dir, const std::string& name,
             const std::function<void(hid_t file)>& edit) {
  const fs::path d = dir / name;
  fs::create_directories(d);
  const fs::path f = d / "run.h5";
  fs::copy_file(good, f, fs::copy_options::overwrite_existing);
  const hid_t file = H5Fopen(f.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file < 0) die("cannot open " + f.string());
  edit(file);
  H5Fclose(file);
}

void in_group(hid_t file, const char* group, const std::function<void(hid_t)>& edit) {
  const hid_t g = H5Gopen2(file, group, H5P_DEFAULT);
  if (g < 0) die(std::string("no group ") + group);
  edit(g);
  H5Gclose(g);
}

fs::path plain(const fs::path& dir, const std::string& name) {
  const fs::path d = dir / name;
  fs::create_directories(d);
  return d / "run.h5";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) die("usage: make_bad_results GOOD.h5 DIR");
  const fs::path good = argv[1], dir = argv[2];
  fs::create_directories(dir);

  // Not HDF5 at all: text, empty, a truncated copy of a good file.
  std::ofstream(plain(dir, "text")) << "this is not HDF5\n";
  std::ofstream(plain(dir, "empty")).close();
  {
    const fs::path cut = plain(dir, "truncated");
    fs::copy_file(good, cut, fs::copy_options::overwrite_existing);
    fs::resize_file(cut, fs::file_size(good) / 2);
  }
  {  // The first kilobyte of a good file: the superblock survives, the rest is gone.
    const fs::path cut = plain(dir, "header_only");
    fs::copy_file(good, cut, fs::copy_options::overwrite_existing);
    fs::resize_file(cut, 1024);
  }
  {  // HDF5 with nothing in it (another program's file).
    const hid_t f = H5Fcreate(plain(dir, "hdf5_empty").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    H5Fclose(f);
  }
  {  // A foreign file as h5py writes it: format a variable-length UTF-8 string.
    const hid_t f = H5Fcreate(plain(dir, "vlen_foreign").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    set_vlen_string(f, "format", "netcdf4");
    H5Fclose(f);
  }
  // A good result whose strings were rewritten by h5py: still our result, read as such.
  variant(good, dir, "vlen_format_ok", [](hid_t f) {
    set_vlen_string(f, "format", "bagnold-result");
    set_vlen_string(f, "kind", "ed");
  });
  variant(good, dir, "vlen_format_foreign", [](hid_t f) { set_vlen_string(f, "format", "something-else"); });
  variant(good, dir, "format_number", [](hid_t f) { set_double(f, "format", 1.0); });
  variant(good, dir, "format_missing", [](hid_t f) { check(H5Adelete(f, "format"), "delete format"); });
  variant(good, dir, "format_array", [](hid_t f) { set_array(f, "format"); });
  variant(good, dir, "version_future", [](hid_t f) { set_int(f, "format_version", 7); });
  variant(good, dir, "version_string", [](hid_t f) { set_fixed_string(f, "format_version", "1"); });
  variant(good, dir, "kind_unknown", [](hid_t f) { set_fixed_string(f, "kind", "frobnicate"); });
  variant(good, dir, "kind_equilibrium", [](hid_t f) { set_fixed_string(f, "kind", "ed-equilibrium"); });
  variant(good, dir, "status_unknown", [](hid_t f) { set_fixed_string(f, "status", "half-done"); });
  // "running" is a status of the schema that no finished file may carry.
  variant(good, dir, "status_running", [](hid_t f) { set_fixed_string(f, "status", "running"); });
  variant(good, dir, "summary_inf", [](hid_t f) { in_group(f, "summary", [](hid_t g) { set_double(g, "Byy", HUGE_VAL); }); });
  variant(good, dir, "summary_minus_inf",
          [](hid_t f) { in_group(f, "summary", [](hid_t g) { set_double(g, "Bxy", -HUGE_VAL); }); });
  variant(good, dir, "summary_string",
          [](hid_t f) { in_group(f, "summary", [](hid_t g) { set_fixed_string(g, "Bxy", "lots"); }); });
  variant(good, dir, "summary_compound", [](hid_t f) { in_group(f, "summary", [](hid_t g) { set_compound(g, "Bxy"); }); });
  variant(good, dir, "parameter_inf", [](hid_t f) { in_group(f, "parameters", [](hid_t g) { set_double(g, "phi", HUGE_VAL); }); });
  variant(good, dir, "parameter_nan", [](hid_t f) { in_group(f, "parameters", [](hid_t g) { set_double(g, "en", NAN); }); });
  variant(good, dir, "parameter_array", [](hid_t f) { in_group(f, "parameters", [](hid_t g) { set_array(g, "phi"); }); });
  variant(good, dir, "no_summary", [](hid_t f) { check(H5Ldelete(f, "summary", H5P_DEFAULT), "delete summary"); });
  variant(good, dir, "no_series", [](hid_t f) { check(H5Ldelete(f, "series", H5P_DEFAULT), "delete series"); });
  {  // Two copies of one run.
    const fs::path d = dir / "duplicate";
    fs::create_directories(d);
    fs::copy_file(good, d / "a.h5", fs::copy_options::overwrite_existing);
    fs::copy_file(good, d / "b.h5", fs::copy_options::overwrite_existing);
  }
  {  // Entries that are not regular files.
    const fs::path d = dir / "folder_named_h5";
    fs::create_directories(d / "run.h5");
    const fs::path l = dir / "dangling_link";
    fs::create_directories(l);
    fs::remove(l / "run.h5");
    fs::create_symlink("/nonexistent/bagnold/run.h5", l / "run.h5");
  }
  return 0;
}
