#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstring>
#include <fstream>
#include <limits>

#include "hstsim/core/error.hpp"
#include "hstsim/io/checkpoint_store.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using hstsim::IoError;
using hstsim::StateArchive;
using hstsim::io::CheckpointStore;

class CheckpointStoreTest : public TempDirTest {};

double nanWithPayload() {
  const std::uint64_t bits = 0x7ff8'0000'dead'beefULL;
  double d;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

// StateArchive::operator== compares doubles with ==, so NaN never equals itself: compare bits.
void expectBitwiseEqual(const StateArchive& a, const StateArchive& b) {
  ASSERT_EQ(a.allInts(), b.allInts());
  ASSERT_EQ(a.allStrings(), b.allStrings());
  ASSERT_EQ(a.allReals().size(), b.allReals().size());
  for (const auto& [key, v] : a.allReals()) {
    ASSERT_TRUE(b.has(key)) << key;
    const auto& w = b.reals(key);
    ASSERT_EQ(v.size(), w.size()) << key;
    if (v.empty()) continue;  // data() may be null, which memcmp must not get
    EXPECT_EQ(std::memcmp(v.data(), w.data(), v.size() * sizeof(double)), 0) << key;
  }
}

StateArchive sampleArchive() {
  StateArchive a;
  const std::vector<double> q = {1.0, -0.0, std::numeric_limits<double>::denorm_min(),
                                 std::numeric_limits<double>::infinity(), 1.0 / 3.0, 6.02214076e23};
  a.putReals("bridge/q", q);
  a.putReals("bridge/empty", {});
  a.putReals("couplings/axles_on_bridge/f_prev", std::vector<double>(1000, 0.125));
  a.putReal("t", 12.5);
  a.putInts("scheduler/counters", std::vector<std::int64_t>{std::numeric_limits<std::int64_t>::min(), -1, 0,
                                                            std::numeric_limits<std::int64_t>::max()});
  a.putInts("scheduler/none", {});
  a.putInt("step", 42);
  a.putString("rng/state", "1234 5678 91011");
  a.putString("meta/empty", "");
  a.putString("meta/binary", std::string("a\0b\0", 4));  // embedded and trailing NUL
  a.putString("meta/utf8", "Brücke ∆t");
  return a;
}

TEST_F(CheckpointStoreTest, RoundTripsBitwise) {
  CheckpointStore store(dir() / "ckpt", 3);
  const StateArchive a = sampleArchive();
  const fs::path p = store.write(a, 0.75, 1500);
  EXPECT_EQ(p, dir() / "ckpt" / "checkpoint_000000001500.h5");
  const StateArchive b = CheckpointStore::read(p);
  EXPECT_EQ(a, b);
  expectBitwiseEqual(a, b);
  EXPECT_EQ(CheckpointStore::time(p), 0.75);
  EXPECT_EQ(CheckpointStore::step(p), 1500);

  StateArchive nan;  // a NaN payload, which == cannot check
  nan.putReals("x", std::vector<double>{nanWithPayload(), -std::numeric_limits<double>::quiet_NaN()});
  expectBitwiseEqual(nan, CheckpointStore::read(store.write(nan, 1.0, 1501)));
}

std::vector<std::int64_t> steps(const CheckpointStore& store) {
  std::vector<std::int64_t> out;
  for (const auto& p : store.list()) out.push_back(CheckpointStore::step(p));
  return out;
}

TEST_F(CheckpointStoreTest, KeepsTheNewestK) {
  CheckpointStore store(dir(), 3);
  EXPECT_FALSE(store.latest());
  StateArchive a;
  for (std::int64_t s : {10, 20, 30, 40, 50}) store.write(a, 0.1 * static_cast<double>(s), s);
  EXPECT_EQ(steps(store), (std::vector<std::int64_t>{30, 40, 50}));
  EXPECT_EQ(store.latest(), dir() / "checkpoint_000000000050.h5");
}

TEST_F(CheckpointStoreTest, RestartFromOlderCheckpointDropsTheAbandonedOnes) {
  CheckpointStore store(dir(), 5);
  StateArchive a;
  for (std::int64_t s : {10, 20, 30}) store.write(a, 0.0, s);
  store.write(a, 0.0, 15);  // the run restarted from step 10
  EXPECT_EQ(steps(store), (std::vector<std::int64_t>{10, 15}));
}

TEST_F(CheckpointStoreTest, IgnoresTmpLeftovers) {
  CheckpointStore store(dir(), 2);
  StateArchive a;
  a.putReal("x", 1.0);
  const fs::path good = store.write(a, 1.0, 10);
  { std::ofstream(dir() / "checkpoint_000000000020.h5.tmp") << "half-written"; }
  { std::ofstream(dir() / "notes.txt") << "unrelated"; }
  EXPECT_EQ(store.list(), std::vector<fs::path>{good});
  EXPECT_EQ(store.latest(), good);
  // A later write at that step replaces the leftover and leaves no .tmp behind.
  store.write(a, 2.0, 20);
  EXPECT_FALSE(fs::exists(dir() / "checkpoint_000000000020.h5.tmp"));
  EXPECT_EQ(steps(store), (std::vector<std::int64_t>{10, 20}));
}

TEST_F(CheckpointStoreTest, RejectsOtherSchemaVersions) {
  const fs::path p = dir() / "checkpoint_000000000001.h5";
  {
    const hid_t file = H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2(file, "schema_version", H5T_STD_I32LE, space, H5P_DEFAULT, H5P_DEFAULT);
    const int version = 2;
    ASSERT_GE(H5Awrite(attr, H5T_NATIVE_INT, &version), 0);
    H5Aclose(attr);
    H5Sclose(space);
    H5Fclose(file);
  }
  const std::string expected = "checkpoint " + p.string() + " has schema version 2, this hstsim reads 1";
  try {
    CheckpointStore::read(p);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_EQ(e.what(), expected);
  }
  EXPECT_THROW(CheckpointStore::time(p), IoError);
  EXPECT_THROW(CheckpointStore::step(p), IoError);
}

TEST_F(CheckpointStoreTest, UnreadableFilesAreIoErrors) {
  const fs::path garbage = dir() / "garbage.h5";
  { std::ofstream(garbage) << "not hdf5"; }
  try {
    CheckpointStore::read(garbage);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(garbage.string()), std::string::npos) << e.what();
  }
  const fs::path plain = dir() / "plain.h5";
  H5Fclose(H5Fcreate(plain.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  EXPECT_THROW(CheckpointStore::read(plain), IoError);
  EXPECT_THROW(CheckpointStore::read(dir() / "absent.h5"), IoError);
}

TEST_F(CheckpointStoreTest, UnwritableDirectoryIsIoError) {
  const fs::path blocker = dir() / "file";
  { std::ofstream(blocker) << "x"; }
  EXPECT_THROW(CheckpointStore(blocker / "ckpt", 2), IoError);  // parent is a file: fails even as root
  EXPECT_THROW(CheckpointStore(blocker, 2), IoError);
  EXPECT_THROW(CheckpointStore(dir(), 0), std::invalid_argument);

  CheckpointStore store(dir() / "gone", 2);
  fs::remove(dir() / "gone");
  { std::ofstream(dir() / "gone") << "x"; }
  try {
    store.write(StateArchive{}, 0.0, 1);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find((dir() / "gone").string()), std::string::npos) << e.what();
  }
}

TEST_F(CheckpointStoreTest, BadKeysAreLogicErrorsAndLeaveNoFile) {
  CheckpointStore store(dir(), 2);
  for (const char* key : {"/abs", "a//b", "trailing/", "a/./b", ""}) {
    StateArchive a;
    a.putReal(key, 1.0);
    EXPECT_THROW(store.write(a, 0.0, 1), std::logic_error) << key;
  }
  StateArchive twice;
  twice.putReal("x", 1.0);
  twice.putInt("x", 1);
  EXPECT_THROW(store.write(twice, 0.0, 1), std::logic_error);
  StateArchive nested;  // "a" cannot be both a dataset and a group: HDF5 refuses
  nested.putReal("a", 1.0);
  nested.putReal("a/b", 1.0);
  EXPECT_THROW(store.write(nested, 0.0, 1), IoError);
  EXPECT_TRUE(fs::is_empty(dir()));
}

}  // namespace
