// Result files: round trip, atomicity, and clear errors on foreign, truncated
// or version-mismatched files (shared/DESIGN.md "Data flow").
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "bagnold/analysis/result_file.hpp"

namespace a = bagnold::analysis;
namespace fs = std::filesystem;

class ResultFileTest : public ::testing::Test {
 protected:
  fs::path dir;
  void SetUp() override {
    dir = fs::path(::testing::TempDir()) / ("bagnold_rf_" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string file(const char* name) const { return (dir / name).string(); }

  void expect_error_mentions(const std::string& path, const std::string& needle) {
    try {
      a::ResultFile::read(path);
      FAIL() << "no error reading " << path;
    } catch (const a::ResultFileError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find(needle), std::string::npos) << what;
    }
  }
};

TEST_F(ResultFileTest, RoundTrip) {
  const auto path = file("run.h5");
  {
    a::ResultWriter w(path, "ed");
    w.set_status(bagnold::schema::Status::complete);
    w.parameter("phi", 0.55);
    w.parameter("n", std::int64_t{500});
    w.parameter("boundary", std::string("lees-edwards"));
    w.summary("Bxy", 3.25);
    w.series("T", {1.0, 2.0, 3.0});
    w.matrix("profile", 2, 3, {1, 2, 3, 4, 5, 6}, "y,ux,phi");
    w.commit();
  }
  const auto r = a::ResultFile::read(path);
  EXPECT_EQ(r.kind(), "ed");
  EXPECT_EQ(r.status(), bagnold::schema::Status::complete);
  EXPECT_EQ(r.status_reason(), "");
  EXPECT_DOUBLE_EQ(r.parameter_number("phi"), 0.55);
  EXPECT_DOUBLE_EQ(r.parameter_number("n"), 500.0);
  EXPECT_EQ(r.parameter_string("boundary"), "lees-edwards");
  EXPECT_DOUBLE_EQ(r.summary_number("Bxy"), 3.25);
  EXPECT_FALSE(r.summary_number_if("Byy").has_value());
  EXPECT_EQ(r.series_named("T").data, (std::vector<double>{1, 2, 3}));
  const auto& p = r.series_named("profile");
  EXPECT_EQ(p.rows, 2u);
  EXPECT_EQ(p.cols, 3u);
  EXPECT_EQ(p.columns, "y,ux,phi");
  EXPECT_DOUBLE_EQ(p.data[5], 6.0);
  EXPECT_FALSE(r.provenance().code_version.empty());
  EXPECT_THROW(r.summary_number("nope"), a::ResultFileError);
  EXPECT_THROW(r.parameter_string("phi"), a::ResultFileError);
}

TEST_F(ResultFileTest, UncommittedWriterLeavesNothing) {
  const auto path = file("never.h5");
  {
    a::ResultWriter w(path, "ed");
    w.summary("x", 1.0);
  }
  EXPECT_FALSE(fs::exists(path));
  for (const auto& entry : fs::directory_iterator(dir)) ADD_FAILURE() << "left behind: " << entry.path();
}

TEST_F(ResultFileTest, FailedStatusKeepsReason) {
  const auto path = file("failed.h5");
  a::ResultWriter w(path, "chute");
  w.set_status(bagnold::schema::Status::failed, "bagnold-lmp exited with status 1");
  w.commit();
  const auto r = a::ResultFile::read(path);
  EXPECT_EQ(r.status(), bagnold::schema::Status::failed);
  EXPECT_EQ(r.status_reason(), "bagnold-lmp exited with status 1");
  EXPECT_THROW(w.set_status(bagnold::schema::Status::running), a::ResultFileError);  // a run has no result before its end
}

TEST_F(ResultFileTest, ForeignTruncatedAndMissingFiles) {
  const auto text = file("foreign.h5");
  std::ofstream(text) << "this is not HDF5\n";
  expect_error_mentions(text, "not an HDF5 file");
  expect_error_mentions(file("missing.h5"), "cannot read");

  const auto good = file("good.h5");
  {
    a::ResultWriter w(good, "ed");
    w.set_status(bagnold::schema::Status::complete);
    w.series("x", std::vector<double>(2000, 1.0));
    w.commit();
  }
  const auto cut = file("cut.h5");
  fs::copy_file(good, cut);
  fs::resize_file(cut, fs::file_size(good) / 2);
  try {
    a::ResultFile::read(cut);
    FAIL() << "truncated file was read";
  } catch (const a::ResultFileError& e) {
    EXPECT_NE(std::string(e.what()).find(cut), std::string::npos) << e.what();
  }
}

TEST_F(ResultFileTest, OtherHdf5FilesAndVersionsAreRefused) {
  const auto plain = file("plain.h5");
  H5Fclose(H5Fcreate(plain.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  expect_error_mentions(plain, "not a bagnold result file");

  const auto future = file("future.h5");
  {
    a::ResultWriter w(future, "ed");
    w.set_status(bagnold::schema::Status::complete);
    w.commit();
  }
  hid_t f = H5Fopen(future.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  hid_t attr = H5Aopen(f, "format_version", H5P_DEFAULT);
  const std::int64_t v2 = 2;
  H5Awrite(attr, H5T_NATIVE_INT64, &v2);
  H5Aclose(attr);
  H5Fclose(f);
  expect_error_mentions(future, "version 2");
}

// A series whose dataset declares more values than any run writes (chunked and
// never written, the file is a few kB) is refused before its memory is taken:
// the reader sized its buffer from the declared extent (found writing the
// fuzz seeds, tests/fuzz/corpus/result_file; 2^23 x 4, under the first cap of
// 2^27 values, by the fuzzer: 20 s and 1 GiB for a few-kB file).
TEST_F(ResultFileTest, HugeDeclaredSeriesIsRefused) {
  for (const hsize_t rows : {hsize_t{1} << 23, hsize_t{1} << 40, hsize_t{1} << 62}) {
    const auto path = file("huge.h5");
    {
      a::ResultWriter w(path, "ed");
      w.set_status(bagnold::schema::Status::complete);
      w.commit();
    }
    hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    hid_t g = H5Gopen2(f, "series", H5P_DEFAULT);
    const hsize_t dims[2] = {rows, 4}, maxdims[2] = {H5S_UNLIMITED, 4}, chunk[2] = {16, 4};
    hid_t space = H5Screate_simple(2, dims, maxdims);
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(dcpl, 2, chunk);
    hid_t ds = H5Dcreate2(g, "huge", H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    ASSERT_GE(ds, 0);
    H5Dclose(ds);
    H5Pclose(dcpl);
    H5Sclose(space);
    H5Gclose(g);
    H5Fclose(f);
    ASSERT_LT(fs::file_size(path), 100000u);
    expect_error_mentions(path, "series 'huge' declares " + std::to_string(rows) + " x 4 values");
  }
}
