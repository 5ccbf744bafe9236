#include "hstsim/io/hdf5_util.hpp"

#include <algorithm>
#include <exception>

#include "hstsim/core/error.hpp"

namespace hstsim::io::h5 {

void init() {
  static const bool silenced = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)silenced;
}

namespace {

// Collects the stack's descriptions, outermost (the API call) first.
herr_t collectError(unsigned, const H5E_error2_t* err, void* data) noexcept {
  try {
    static_cast<std::vector<std::string>*>(data)->emplace_back(err->desc ? err->desc : "");
  } catch (...) {
    return -1;
  }
  return 0;
}

// Replaces `name` on `obj` with a fresh attribute of the given type and dataspace.
Handle createAttribute(hid_t obj, const std::string& name, hid_t type, hid_t space, const Where& w) {
  if (hasAttribute(obj, name, w)) check(H5Adelete(obj, name.c_str()), "cannot replace attribute", w);
  return {check(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                "cannot create attribute '" + name + "' on", w),
          H5Aclose};
}

Handle openAttribute(hid_t obj, const std::string& name, const Where& w) {
  return {check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "cannot open attribute '" + name + "' on", w),
          H5Aclose};
}

template <class T>
T readScalarAttribute(hid_t obj, const std::string& name, hid_t mem_type, const Where& w) {
  const Handle attr = openAttribute(obj, name, w);
  const Handle type(check(H5Aget_type(attr), "cannot read attribute '" + name + "' of", w), H5Tclose);
  const Handle space(check(H5Aget_space(attr), "cannot read attribute '" + name + "' of", w), H5Sclose);
  const H5T_class_t cls = H5Tget_class(type);
  if ((cls != H5T_INTEGER && cls != H5T_FLOAT) || H5Sget_simple_extent_npoints(space) != 1) {
    throw IoError("attribute '" + name + "' of '" + std::string(w.object) + "' in '" + w.file.string() +
                  "' is not a single number");
  }
  T value{};
  check(H5Aread(attr, mem_type, &value), "cannot read attribute '" + name + "' of", w);
  return value;
}

template <class Read>
std::vector<std::string> readStringData(hid_t file_type, hid_t space, Read read, const std::string& op,
                                        const std::string& what, const Where& w, bool exact) {
  if (H5Tget_class(file_type) != H5T_STRING) {
    throw IoError(what + " in '" + w.file.string() + "' does not hold strings");
  }
  const auto n = static_cast<std::size_t>(check(H5Sget_simple_extent_npoints(space), op, w));
  std::vector<std::string> out;
  if (n == 0) return out;
  out.reserve(n);
  if (check(H5Tis_variable_str(file_type), op, w) > 0) {
    // The memory type keeps the file's character set: HDF5 refuses to convert between csets.
    Handle mem_type = stringType(0, w);
    check(H5Tset_cset(mem_type, H5Tget_cset(file_type)), op, w);
    std::vector<char*> ptrs(n, nullptr);
    check(read(mem_type, ptrs.data()), op, w);
    std::exception_ptr error;
    try {
      for (const char* p : ptrs) out.emplace_back(p ? p : "");
    } catch (...) {
      error = std::current_exception();
    }
    for (char* p : ptrs) H5free_memory(p);
    if (error) std::rethrow_exception(error);
  } else {
    const std::size_t size = H5Tget_size(file_type);
    const Handle mem_type(check(H5Tcopy(file_type), op, w), H5Tclose);
    std::string buffer(n * size, '\0');
    check(read(mem_type, buffer.data()), op, w);
    const H5T_str_t pad = H5Tget_strpad(file_type);
    for (std::size_t i = 0; i < n; ++i) {
      std::string s = buffer.substr(i * size, size);
      if (!exact && pad == H5T_STR_NULLTERM) s.resize(std::min(s.find('\0'), s.size()));
      if (!exact && pad != H5T_STR_NULLTERM) s.erase(s.find_last_not_of(pad == H5T_STR_SPACEPAD ? ' ' : '\0') + 1);
      out.push_back(std::move(s));
    }
  }
  return out;
}

}  // namespace

void fail(std::string_view op, const Where& where) {
  std::vector<std::string> stack;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collectError, &stack);
  H5Eclear2(H5E_DEFAULT);
  std::string msg(op);
  if (!where.object.empty()) msg += " '" + std::string(where.object) + "' in";
  msg += " '" + where.file.string() + "'";
  // The API call says what failed, the innermost entry why (errno text, "doesn't exist"); the
  // entries in between repeat the first in HDF5's internal terms.
  if (!stack.empty()) msg += ": " + stack.front();
  if (stack.size() > 1 && stack.back() != stack.front()) msg += ": " + stack.back();
  std::replace(msg.begin(), msg.end(), '\n', ' ');
  throw IoError(msg);
}

Handle dataspace(std::span<const hsize_t> dims, const Where& w, std::span<const hsize_t> maxdims) {
  return {check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(),
                                 maxdims.empty() ? nullptr : maxdims.data()),
                "cannot create dataspace for", w),
          H5Sclose};
}

Handle plist(hid_t cls, const Where& w) {
  return {check(H5Pcreate(cls), "cannot create property list for", w), H5Pclose};
}

Handle stringType(std::size_t size, const Where& w) {
  Handle type(check(H5Tcopy(H5T_C_S1), "cannot create string type for", w), H5Tclose);
  check(H5Tset_size(type, size == 0 ? H5T_VARIABLE : size), "cannot create string type for", w);
  if (size == 0) {
    check(H5Tset_cset(type, H5T_CSET_UTF8), "cannot create string type for", w);
  } else {
    check(H5Tset_strpad(type, H5T_STR_NULLPAD), "cannot create string type for", w);
  }
  return type;
}

Handle openDataset(hid_t loc, const std::string& name, const Where& w) {
  return {check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), "cannot open dataset", Where{w.file, name}),
          H5Dclose};
}

bool isPlainPath(std::string_view path) {
  if (path.empty()) return false;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = std::min(path.find('/', begin), path.size());
    const std::string_view part = path.substr(begin, end - begin);
    if (part.empty() || part == "." || part == "..") return false;
    if (end == path.size()) return true;
    begin = end + 1;
  }
}

void writeAttribute(hid_t obj, const std::string& name, double value, const Where& w) {
  const Handle space(check(H5Screate(H5S_SCALAR), "cannot create dataspace for", w), H5Sclose);
  const Handle attr = createAttribute(obj, name, H5T_IEEE_F64LE, space, w);
  check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), "cannot write attribute '" + name + "' on", w);
}

void writeAttribute(hid_t obj, const std::string& name, std::int64_t value, const Where& w) {
  const Handle space(check(H5Screate(H5S_SCALAR), "cannot create dataspace for", w), H5Sclose);
  const Handle attr = createAttribute(obj, name, H5T_STD_I64LE, space, w);
  check(H5Awrite(attr, H5T_NATIVE_INT64, &value), "cannot write attribute '" + name + "' on", w);
}

void writeAttribute(hid_t obj, const std::string& name, const std::string& value, const Where& w) {
  const Handle type = stringType(0, w);
  const Handle space(check(H5Screate(H5S_SCALAR), "cannot create dataspace for", w), H5Sclose);
  const Handle attr = createAttribute(obj, name, type, space, w);
  const char* data = value.c_str();
  check(H5Awrite(attr, type, &data), "cannot write attribute '" + name + "' on", w);
}

void writeAttribute(hid_t obj, const std::string& name, const std::vector<std::string>& values,
                    const Where& w) {
  const Handle type = stringType(0, w);
  const hsize_t n = values.size();
  const Handle space(n == 0 ? check(H5Screate(H5S_NULL), "cannot create dataspace for", w)
                            : dataspace(std::span(&n, 1), w).release(),
                     H5Sclose);
  const Handle attr = createAttribute(obj, name, type, space, w);
  if (n == 0) return;
  std::vector<const char*> data;
  for (const auto& v : values) data.push_back(v.c_str());
  check(H5Awrite(attr, type, data.data()), "cannot write attribute '" + name + "' on", w);
}

bool hasAttribute(hid_t obj, const std::string& name, const Where& w) {
  return check(H5Aexists(obj, name.c_str()), "cannot look up attribute '" + name + "' on", w) > 0;
}

double readDoubleAttribute(hid_t obj, const std::string& name, const Where& w) {
  return readScalarAttribute<double>(obj, name, H5T_NATIVE_DOUBLE, w);
}

std::int64_t readIntAttribute(hid_t obj, const std::string& name, const Where& w) {
  return readScalarAttribute<std::int64_t>(obj, name, H5T_NATIVE_INT64, w);
}

std::vector<std::string> readStringsAttribute(hid_t obj, const std::string& name, const Where& w) {
  const Handle attr = openAttribute(obj, name, w);
  const std::string op = "cannot read attribute '" + name + "' of";
  const std::string what = "attribute '" + name + "' of '" + std::string(w.object) + "'";
  const Handle type(check(H5Aget_type(attr), op, w), H5Tclose);
  const Handle space(check(H5Aget_space(attr), op, w), H5Sclose);
  return readStringData(
      type, space, [&](hid_t mem_type, void* buf) { return H5Aread(attr, mem_type, buf); }, op, what, w, false);
}

std::vector<std::string> readStrings(hid_t dataset, const Where& w, bool exact) {
  const Handle type(check(H5Dget_type(dataset), "cannot read", w), H5Tclose);
  const Handle space(check(H5Dget_space(dataset), "cannot read", w), H5Sclose);
  // append(), not "'" + std::string: GCC 12 -O3 reports a false -Wrestrict for the latter.
  const std::string what = std::string("'").append(w.object).append("'");
  return readStringData(
      type, space,
      [&](hid_t mem_type, void* buf) { return H5Dread(dataset, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf); },
      "cannot read", what, w, exact);
}

namespace {
herr_t collectHardLink(hid_t, const char* name, const H5L_info_t* info, void* data) noexcept {
  try {
    if (info->type == H5L_TYPE_HARD) static_cast<std::vector<std::string>*>(data)->emplace_back(name);
  } catch (...) {
    return -1;
  }
  return 0;
}
}  // namespace

std::vector<std::string> datasetPaths(hid_t group, const Where& w) {
  std::vector<std::string> links, out;
  check(H5Lvisit(group, H5_INDEX_NAME, H5_ITER_INC, collectHardLink, &links), "cannot list", w);
  for (const auto& name : links) {
    const Handle obj(check(H5Oopen(group, name.c_str(), H5P_DEFAULT), "cannot open", Where{w.file, name}),
                     H5Oclose);
    if (H5Iget_type(obj) == H5I_DATASET) out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace hstsim::io::h5
