#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <new>

#include "hstsim/core/error.hpp"
#include "hstsim/io/results_file.hpp"
#include "temp_dir.hpp"

// Counts operator new calls, to check record()'s no-allocation contract.
static std::atomic<long> g_news{0};
// noinline on all three: once inlined, GCC 12 pairs the malloc/free inside them with the
// new/delete expressions outside and reports -Wmismatched-new-delete.
[[gnu::noinline]] void* operator new(std::size_t n) {
  ++g_news;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

using hstsim::IoError;
using hstsim::SeriesSpec;
using hstsim::io::ResultsFile;
using hstsim::io::ResultsOptions;
using hstsim::io::ResultsReader;

// Deterministic values, with the awkward ones a bitwise round trip must survive.
double value(int series, int row, int col) {
  switch ((row * 7 + col + series) % 23) {
    case 0: return std::numeric_limits<double>::quiet_NaN();
    case 1: return -0.0;
    case 2: return std::numeric_limits<double>::infinity();
    case 3: return std::numeric_limits<double>::denorm_min();
    default: return std::sin(0.1 * row + col) * std::pow(10.0, series - 3);
  }
}

std::vector<double> row(int series, int r, int cols) {
  std::vector<double> v(static_cast<std::size_t>(cols));
  for (int c = 0; c < cols; ++c) v[static_cast<std::size_t>(c)] = value(series, r, c);
  return v;
}

// Bitwise: NaN == NaN and -0.0 != 0.0 here, as a restart needs.
void expectBitwise(const Eigen::MatrixXd& m, int series, int rows, int cols, int first_row = 0) {
  ASSERT_EQ(m.rows(), rows);
  ASSERT_EQ(m.cols(), cols);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(m(r, c)), std::bit_cast<std::uint64_t>(value(series, first_row + r, c)))
          << "series " << series << " row " << r << " col " << c;
    }
  }
}

const std::vector<SeriesSpec> kSpecs = {
    {"bridge/midspan", "m", "midspan displacement", {"span_1", "span_2", "span_3"}},
    {"train/axles/left_force", "N", "left wheel forces", {"axle_1"}},
    {"energy", "J", "", {"kinetic", "potential", "damping", "work", "balance"}},
};
const int kRows[] = {100, 23, 0};

class ResultsFileTest : public TempDirTest {};

TEST_F(ResultsFileTest, RoundTripsSeveralSeriesBitwise) {
  for (int compression : {0, 4}) {
    const auto path = dir() / ("r" + std::to_string(compression) + ".h5");
    {
      auto rf = ResultsFile::create(path, ResultsOptions{.block_rows = 7, .compression = compression});
      std::vector<int> ids;
      for (const auto& s : kSpecs) ids.push_back(rf->declare(s));
      rf->setAttribute("case", "first");
      rf->setAttribute("case", "cases/bridge.yaml");  // overwrite
      rf->setAttribute("dt", 1e-4);
      rf->setAttribute("dt_or_name", "text");
      rf->setAttribute("dt_or_name", 2.5);  // overwrite with another type
      for (int r = 0; r < 100; ++r) {
        for (std::size_t i = 0; i < kSpecs.size(); ++i) {
          const int cols = static_cast<int>(kSpecs[i].columns.size());
          if (r < kRows[i]) rf->record(ids[i], row(static_cast<int>(i), r, cols));
        }
      }
      rf->flush();
      EXPECT_EQ(rf->rowCounts(), (std::map<std::string, std::int64_t>{
                                     {"bridge/midspan", 100}, {"train/axles/left_force", 23}, {"energy", 0}}));
      rf->close();
      rf->close();  // idempotent
    }
    ResultsReader rd(path);
    EXPECT_EQ(rd.seriesPaths(), (std::vector<std::string>{"bridge/midspan", "energy", "train/axles/left_force"}));
    for (std::size_t i = 0; i < kSpecs.size(); ++i) {
      const int cols = static_cast<int>(kSpecs[i].columns.size());
      expectBitwise(rd.read(kSpecs[i].path), static_cast<int>(i), kRows[i], cols);
      EXPECT_EQ(rd.columns(kSpecs[i].path), kSpecs[i].columns);
      EXPECT_EQ(rd.unit(kSpecs[i].path), kSpecs[i].unit);
      EXPECT_EQ(rd.description(kSpecs[i].path), kSpecs[i].description);
    }
    EXPECT_EQ(rd.attribute("case"), "cases/bridge.yaml");
    EXPECT_EQ(rd.numericAttribute("dt"), 1e-4);
    EXPECT_EQ(rd.numericAttribute("dt_or_name"), 2.5);
    EXPECT_TRUE(rd.hasAttribute("dt"));
    EXPECT_FALSE(rd.hasAttribute("missing"));
    EXPECT_THROW(rd.attribute("dt"), IoError);
    EXPECT_THROW(rd.numericAttribute("case"), IoError);
    EXPECT_THROW(rd.read("nope"), IoError);
  }
}

TEST_F(ResultsFileTest, ChunksStayBetween64KiBAnd1MiB) {
  const auto path = dir() / "chunks.h5";
  {
    auto rf = ResultsFile::create(path, {});
    rf->declare({"narrow", "m", "", {"a"}});
    rf->declare({"wide", "m", "", std::vector<std::string>(1000, "c")});
  }
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  for (const auto& [name, rows] : {std::pair{"narrow", 8192u}, std::pair{"wide", 131u}}) {
    const hid_t ds = H5Dopen2(file, name, H5P_DEFAULT);
    const hid_t dcpl = H5Dget_create_plist(ds);
    hsize_t chunk[2] = {};
    EXPECT_EQ(H5Pget_chunk(dcpl, 2, chunk), 2);
    EXPECT_EQ(chunk[0], rows) << name;
    H5Pclose(dcpl);
    H5Dclose(ds);
  }
  H5Fclose(file);
}

// Write `rows` rows of every spec, the first of them numbered `first`.
void writeRows(ResultsFile& rf, const std::vector<int>& ids, int first, int rows) {
  for (int r = first; r < first + rows; ++r) {
    for (std::size_t i = 0; i < ids.size(); ++i) {
      rf.record(ids[i], row(static_cast<int>(i), r, static_cast<int>(kSpecs[i].columns.size())));
    }
  }
}

std::vector<int> declareAll(ResultsFile& rf) {
  std::vector<int> ids;
  for (const auto& s : kSpecs) ids.push_back(rf.declare(s));
  return ids;
}

TEST_F(ResultsFileTest, RestartTruncatesThenAppendsExactly) {
  const ResultsOptions opt{.block_rows = 8, .compression = 4};
  const auto path = dir() / "run.h5";
  std::map<std::string, std::int64_t> at_checkpoint;
  {
    auto rf = ResultsFile::create(path, opt);
    const auto ids = declareAll(*rf);
    writeRows(*rf, ids, 0, 21);
    rf->flush();  // the checkpoint is taken here
    at_checkpoint = rf->rowCounts();
    writeRows(*rf, ids, 21, 30);  // rows past the checkpoint that reach the file, then "crash"
  }
  {
    ResultsReader rd(path);
    ASSERT_EQ(rd.read("energy").rows(), 51);
  }
  {
    auto rf = ResultsFile::reopenForRestart(path, opt, at_checkpoint);
    const auto ids = declareAll(*rf);
    writeRows(*rf, ids, 21, 40);
    rf->flush();
    EXPECT_EQ(rf->rowCounts().at("bridge/midspan"), 61);
  }
  ResultsReader rd(path);
  for (std::size_t i = 0; i < kSpecs.size(); ++i) {
    expectBitwise(rd.read(kSpecs[i].path), static_cast<int>(i), 61, static_cast<int>(kSpecs[i].columns.size()));
    EXPECT_EQ(rd.columns(kSpecs[i].path), kSpecs[i].columns);
  }
}

TEST_F(ResultsFileTest, RestartRejectsMismatchedFiles) {
  const auto path = dir() / "run.h5";
  {
    auto rf = ResultsFile::create(path, {});
    writeRows(*rf, declareAll(*rf), 0, 5);
  }
  const std::map<std::string, std::int64_t> ok = {{"bridge/midspan", 5}, {"train/axles/left_force", 5}, {"energy", 3}};
  auto with = [&](const std::string& key, std::int64_t rows) {
    auto m = ok;
    if (rows < 0) m.erase(key); else m[key] = rows;
    return m;
  };
  EXPECT_THROW(ResultsFile::reopenForRestart(path, {}, with("energy", 6)), IoError);       // file too short
  EXPECT_THROW(ResultsFile::reopenForRestart(path, {}, with("energy", -1)), IoError);      // not in counts
  EXPECT_THROW(ResultsFile::reopenForRestart(path, {}, with("bridge/other", 1)), IoError); // not in file
  EXPECT_THROW(ResultsFile::reopenForRestart(dir() / "absent.h5", {}, ok), IoError);
  auto rf = ResultsFile::reopenForRestart(path, {}, ok);
  EXPECT_THROW(rf->declare({"bridge/midspan", "m", "", {"only_one"}}), IoError);  // column count changed
  EXPECT_THROW(rf->declare({"bridge/new", "m", "", {"a"}}), IoError);             // not in the checkpoint
}

TEST_F(ResultsFileTest, RecordDoesNotAllocate) {
  auto rf = ResultsFile::create(dir() / "r.h5", {.block_rows = 64});
  const auto ids = declareAll(*rf);
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < ids.size(); ++i) rows.push_back(row(0, 0, static_cast<int>(kSpecs[i].columns.size())));
  const long before = g_news;
  for (int r = 0; r < 63; ++r) {
    for (std::size_t i = 0; i < ids.size(); ++i) rf->record(ids[i], rows[i]);
  }
  EXPECT_EQ(g_news - before, 0);
}

TEST_F(ResultsFileTest, ContractViolationsAreLogicErrors) {
  auto rf = ResultsFile::create(dir() / "r.h5", {});
  const int id = rf->declare(kSpecs[0]);
  EXPECT_THROW(rf->declare(kSpecs[0]), std::logic_error);
  EXPECT_THROW(rf->declare({"/abs", "m", "", {"a"}}), std::logic_error);
  EXPECT_THROW(rf->declare({"a//b", "m", "", {"a"}}), std::logic_error);
  EXPECT_THROW(rf->declare({"nocols", "m", "", {}}), std::logic_error);
  EXPECT_THROW(rf->record(id, std::vector<double>(2)), std::logic_error);
  EXPECT_THROW(rf->record(id + 1, std::vector<double>(3)), std::logic_error);
  EXPECT_THROW(ResultsFile::create(dir() / "x.h5", {.block_rows = 0}), std::invalid_argument);
  rf->close();
  EXPECT_THROW(rf->record(id, std::vector<double>(3)), std::logic_error);
  EXPECT_THROW(rf->setAttribute("a", 1.0), std::logic_error);
}

TEST_F(ResultsFileTest, UncreatableFileIsIoErrorNamingThePath) {
  const auto blocker = dir() / "not_a_dir";
  { std::ofstream(blocker) << "x"; }
  const auto path = blocker / "r.h5";  // the parent is a regular file: fails even as root
  try {
    ResultsFile::create(path, {});
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_EQ(e.exitCode(), hstsim::ExitCode::kIoFailure);
  }
  EXPECT_THROW(ResultsReader(dir() / "absent.h5"), IoError);
}

// The header's promise: a process killed between flushes leaves a readable file holding
// everything up to the last flush.
TEST_F(ResultsFileTest, KilledBetweenFlushesLeavesLastFlushedState) {
  const auto path = dir() / "killed.h5";
  const ResultsOptions opt{.block_rows = 16, .compression = 4};
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {  // nothing may escape into the child's copy of the test runner
      auto rf = ResultsFile::create(path, opt);
      const auto ids = declareAll(*rf);
      rf->setAttribute("state", "flushed");
      writeRows(*rf, ids, 0, 37);
      rf->flush();
      rf->setAttribute("state", "after flush");
      rf->declare({"late/series", "m", "", {"a"}});
      writeRows(*rf, ids, 37, 5000);  // many blocks and chunks reach the file after the flush
      ::kill(::getpid(), SIGKILL);
    } catch (...) {
    }
    ::_exit(1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  {
    ResultsReader rd(path);
    EXPECT_EQ(rd.seriesPaths(), (std::vector<std::string>{"bridge/midspan", "energy", "train/axles/left_force"}));
    EXPECT_EQ(rd.attribute("state"), "flushed");
    for (std::size_t i = 0; i < kSpecs.size(); ++i) {
      expectBitwise(rd.read(kSpecs[i].path), static_cast<int>(i), 37, static_cast<int>(kSpecs[i].columns.size()));
    }
  }
  // ... and one a restart can continue (no lock or "file open for writing" flag left behind).
  auto rf = ResultsFile::reopenForRestart(
      path, opt, {{"bridge/midspan", 37}, {"train/axles/left_force", 37}, {"energy", 37}});
  writeRows(*rf, declareAll(*rf), 37, 10);
  rf->close();
  expectBitwise(ResultsReader(path).read("energy"), 2, 47, 5);
}

}  // namespace
