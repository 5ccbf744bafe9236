#include "hstsim/io/checkpoint_store.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <set>
#include <stdexcept>
#include <utility>
#include <optional>

#include "hstsim/core/error.hpp"
#include "hstsim/io/hdf5_util.hpp"

namespace hstsim::io {

namespace fs = std::filesystem;
using h5::check;
using h5::Handle;
using h5::Where;

namespace {

constexpr std::string_view kPrefix = "checkpoint_", kSuffix = ".h5";

std::optional<std::int64_t> stepOf(const fs::path& p) {
  const std::string name = p.filename().string();
  if (name.size() <= kPrefix.size() + kSuffix.size() || !name.starts_with(kPrefix) || !name.ends_with(kSuffix)) {
    return std::nullopt;
  }
  const char* first = name.data() + kPrefix.size();
  const char* last = name.data() + name.size() - kSuffix.size();
  if (!std::all_of(first, last, [](char c) { return c >= '0' && c <= '9'; })) return std::nullopt;
  std::int64_t step = 0;
  if (std::from_chars(first, last, step).ptr != last) return std::nullopt;
  return step;
}

void fsyncPath(const fs::path& p, int flags) {
  const int fd = ::open(p.c_str(), flags | O_CLOEXEC);
  if (fd < 0) throw IoError("cannot open '" + p.string() + "' to fsync it: " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) throw IoError("cannot fsync '" + p.string() + "': " + std::strerror(err));
}

// Opens a checkpoint read-only once it is known to be ours and of the schema we read.
Handle openChecked(const fs::path& p) {
  h5::init();
  Handle file(check(H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "cannot open checkpoint", Where{p}), H5Fclose);
  const Where root{p, "/"};
  if (!h5::hasAttribute(file, "schema_version", root)) {
    throw IoError("'" + p.string() + "' is not an hstsim checkpoint (no schema_version attribute)");
  }
  const std::int64_t version = h5::readIntAttribute(file, "schema_version", root);
  if (version != kCheckpointSchemaVersion) {
    throw IoError("checkpoint " + p.string() + " has schema version " + std::to_string(version) +
                  ", this hstsim reads " + std::to_string(kCheckpointSchemaVersion));
  }
  return file;
}

template <class T>
void writeArray(hid_t file, hid_t lcpl, const std::string& key, const std::vector<T>& values, hid_t file_type,
                hid_t mem_type, const fs::path& p) {
  const Where w{p, key};
  const hsize_t n = values.size();
  const Handle space = h5::dataspace(std::span(&n, 1), w);
  const Handle ds(check(H5Dcreate2(file, key.c_str(), file_type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT),
                        "cannot create checkpoint entry", w),
                  H5Dclose);
  if (n > 0) {
    check(H5Dwrite(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "cannot write checkpoint entry", w);
  }
}

void writeString(hid_t file, hid_t lcpl, const std::string& key, const std::string& value, const fs::path& p) {
  const Where w{p, key};
  // Fixed length of exactly size() bytes keeps embedded and trailing NULs; HDF5 has no
  // zero-length fixed string, so "" is a null dataspace.
  const Handle type = h5::stringType(std::max<std::size_t>(value.size(), 1), w);
  const char* op = "cannot create checkpoint entry";
  const Handle space(check(H5Screate(value.empty() ? H5S_NULL : H5S_SCALAR), op, w), H5Sclose);
  const Handle ds(check(H5Dcreate2(file, key.c_str(), type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT), op, w), H5Dclose);
  if (!value.empty()) check(H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, value.data()), op, w);
}

void validateKeys(const StateArchive& a) {
  std::set<std::string> seen;
  auto add = [&](const std::string& key) {
    if (!h5::isPlainPath(key)) throw std::logic_error("checkpoint key '" + key + "' is not of the form a/b/c");
    if (!seen.insert(key).second) throw std::logic_error("checkpoint key '" + key + "' holds two kinds of value");
  };
  for (const auto& [k, v] : a.allReals()) add(k);
  for (const auto& [k, v] : a.allInts()) add(k);
  for (const auto& [k, v] : a.allStrings()) add(k);
}

std::vector<std::pair<std::int64_t, fs::path>> scan(const fs::path& dir) {
  std::vector<std::pair<std::int64_t, fs::path>> found;
  try {
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (const auto step = stepOf(entry.path())) found.emplace_back(*step, entry.path());
    }
  } catch (const fs::filesystem_error& e) {
    throw IoError("cannot list checkpoint directory '" + dir.string() + "': " + e.code().message());
  }
  std::sort(found.begin(), found.end());
  return found;
}

void removeCheckpoint(const fs::path& p) {
  std::error_code ec;
  fs::remove(p, ec);
  if (ec) throw IoError("cannot remove old checkpoint '" + p.string() + "': " + ec.message());
}

}  // namespace

CheckpointStore::CheckpointStore(fs::path dir, int keep) : dir_(std::move(dir)), keep_(keep) {
  if (keep_ < 1) throw std::invalid_argument("CheckpointStore: keep must be >= 1");
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) {
    throw IoError("cannot create checkpoint directory '" + dir_.string() + "': " +
                  (ec ? ec.message() : std::string("not a directory")));
  }
}

fs::path CheckpointStore::write(const StateArchive& archive, double time, std::int64_t step) {
  if (step < 0) throw std::invalid_argument("CheckpointStore::write: step must be >= 0");
  validateKeys(archive);
  h5::init();
  char name[40];
  std::snprintf(name, sizeof name, "checkpoint_%012lld.h5", static_cast<long long>(step));
  const fs::path final_path = dir_ / name;
  const fs::path tmp = dir_ / (std::string(name) + ".tmp");
  const Where w{tmp};
  try {
    // SEMI makes H5Fclose fail rather than silently keep the file open (and unflushed) if an
    // object were still open: the fsync below must see the complete file.
    const Handle fapl = h5::plist(H5P_FILE_ACCESS, w);
    check(H5Pset_fclose_degree(fapl, H5F_CLOSE_SEMI), "cannot create checkpoint", w);
    Handle file(check(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), "cannot create checkpoint", w),
                H5Fclose);
    const Where root{tmp, "/"};
    h5::writeAttribute(file, "schema_version", std::int64_t{kCheckpointSchemaVersion}, root);
    h5::writeAttribute(file, "time", time, root);
    h5::writeAttribute(file, "step", step, root);
    const Handle lcpl = h5::plist(H5P_LINK_CREATE, w);
    check(H5Pset_create_intermediate_group(lcpl, 1), "cannot create checkpoint", w);
    for (const auto& [key, v] : archive.allReals()) {
      writeArray(file, lcpl, key, v, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, tmp);
    }
    for (const auto& [key, v] : archive.allInts()) writeArray(file, lcpl, key, v, H5T_STD_I64LE, H5T_NATIVE_INT64, tmp);
    for (const auto& [key, v] : archive.allStrings()) writeString(file, lcpl, key, v, tmp);
    check(H5Fclose(file.release()), "cannot close checkpoint", w);

    fsyncPath(tmp, O_RDONLY);
    std::error_code ec;
    fs::rename(tmp, final_path, ec);
    if (ec) throw IoError("cannot rename '" + tmp.string() + "' to '" + final_path.string() + "': " + ec.message());
    fsyncPath(dir_, O_RDONLY | O_DIRECTORY);  // makes the rename itself durable
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }

  // Newest first: anything past `step` is stale, then the first `keep_` survive.
  const auto existing = scan(dir_);
  int kept = 0;
  for (auto it = existing.rbegin(); it != existing.rend(); ++it) {
    if (it->first > step || ++kept > keep_) removeCheckpoint(it->second);
  }
  return final_path;
}

StateArchive CheckpointStore::read(const fs::path& checkpoint) {
  const Handle file = openChecked(checkpoint);
  StateArchive archive;
  for (const auto& key : h5::datasetPaths(file, Where{checkpoint})) {
    const Where w{checkpoint, key};
    const Handle ds = h5::openDataset(file, key, w);
    const Handle type(check(H5Dget_type(ds), "cannot read checkpoint entry", w), H5Tclose);
    const Handle space(check(H5Dget_space(ds), "cannot read checkpoint entry", w), H5Sclose);
    const auto n =
        static_cast<std::size_t>(check(H5Sget_simple_extent_npoints(space), "cannot read checkpoint entry", w));
    const auto readInto = [&](auto& values, hid_t mem_type) {
      values.resize(n);
      if (n > 0) {
        check(H5Dread(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "cannot read checkpoint entry", w);
      }
    };
    switch (H5Tget_class(type)) {
      case H5T_FLOAT: {
        std::vector<double> v;
        readInto(v, H5T_NATIVE_DOUBLE);
        archive.putReals(key, v);
        break;
      }
      case H5T_INTEGER: {
        std::vector<std::int64_t> v;
        readInto(v, H5T_NATIVE_INT64);
        archive.putInts(key, v);
        break;
      }
      case H5T_STRING: {
        const auto s = h5::readStrings(ds, w, /*exact=*/true);
        if (s.size() > 1) {
          throw IoError("checkpoint entry '" + key + "' in '" + checkpoint.string() + "' holds several strings");
        }
        archive.putString(key, s.empty() ? std::string() : s.front());
        break;
      }
      default:
        throw IoError("checkpoint entry '" + key + "' in '" + checkpoint.string() + "' has an unsupported type");
    }
  }
  return archive;
}

double CheckpointStore::time(const fs::path& checkpoint) {
  return h5::readDoubleAttribute(openChecked(checkpoint), "time", Where{checkpoint, "/"});
}

std::int64_t CheckpointStore::step(const fs::path& checkpoint) {
  return h5::readIntAttribute(openChecked(checkpoint), "step", Where{checkpoint, "/"});
}

std::vector<fs::path> CheckpointStore::list() const {
  std::vector<fs::path> out;
  for (auto& [step, p] : scan(dir_)) out.push_back(std::move(p));
  return out;
}

std::optional<fs::path> CheckpointStore::latest() const {
  auto all = list();
  if (all.empty()) return std::nullopt;
  return std::move(all.back());
}

}  // namespace hstsim::io
