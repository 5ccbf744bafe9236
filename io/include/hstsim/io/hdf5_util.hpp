#pragma once
// Private to io/: RAII for HDF5 identifiers and conversion of HDF5 failures into IoError.
// Not included by the public io headers, so the rest of hstsim never sees <hdf5.h>.
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hstsim::io::h5 {

// Switches HDF5's automatic error printing off (errors reach the user as IoError instead).
// Idempotent; every entry point of io/ that touches HDF5 calls it first.
void init();

// Owns one identifier and closes it with the matching H5?close. Close errors are ignored:
// they only happen for identifiers that are already invalid.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      closer_ = o.closer_;
      o.id_ = H5I_INVALID_HID;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }

  operator hid_t() const { return id_; }  // NOLINT: implicit so handles pass straight to H5 calls
  explicit operator bool() const { return id_ >= 0; }
  void reset() {
    if (id_ >= 0) closer_(id_);
    id_ = H5I_INVALID_HID;
  }
  hid_t release() {
    const hid_t id = id_;
    id_ = H5I_INVALID_HID;
    return id;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// Where a failure happened, for the message: "<op> '<object>' in '<file>': <HDF5 stack>".
struct Where {
  const std::filesystem::path& file;
  std::string_view object = {};
};

// Throws IoError with `op`, the location and the current HDF5 error stack (then clears it).
[[noreturn]] void fail(std::string_view op, const Where& where);

// HDF5 reports failure with a negative hid_t/herr_t/htri_t.
template <class T>
T check(T result, std::string_view op, const Where& where) {
  if (result < 0) fail(op, where);
  return result;
}

// Checked constructors for the identifier kinds io/ uses.
Handle dataspace(std::span<const hsize_t> dims, const Where& where,
                 std::span<const hsize_t> maxdims = {});
Handle plist(hid_t cls, const Where& where);
Handle stringType(std::size_t size, const Where& where);  // size 0 = variable-length UTF-8
Handle openDataset(hid_t loc, const std::string& name, const Where& where);

// Path rules for series and checkpoint keys: "a/b/c", no empty, "." or ".." components.
// HDF5 would silently normalise "a//b" or "/a", breaking the name round trip.
bool isPlainPath(std::string_view path);

// Attributes. Writers replace an existing attribute of the same name (its type may change).
void writeAttribute(hid_t obj, const std::string& name, double value, const Where& where);
void writeAttribute(hid_t obj, const std::string& name, std::int64_t value, const Where& where);
void writeAttribute(hid_t obj, const std::string& name, const std::string& value, const Where& where);
void writeAttribute(hid_t obj, const std::string& name, const std::vector<std::string>& values,
                    const Where& where);
bool hasAttribute(hid_t obj, const std::string& name, const Where& where);
double readDoubleAttribute(hid_t obj, const std::string& name, const Where& where);
std::int64_t readIntAttribute(hid_t obj, const std::string& name, const Where& where);
std::vector<std::string> readStringsAttribute(hid_t obj, const std::string& name, const Where& where);

// Datasets reachable from `group` by hard links, as sorted paths relative to it.
std::vector<std::string> datasetPaths(hid_t group, const Where& where);

// Strings of a string dataset (fixed- or variable-length, any shape; H5S_NULL = none).
// Fixed-length elements lose their padding unless `exact`, which keeps every stored byte.
std::vector<std::string> readStrings(hid_t dataset, const Where& where, bool exact = false);

}  // namespace hstsim::io::h5
