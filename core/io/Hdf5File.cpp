// Hdf5File: RAII over the HDF5 1.10 C API (see Hdf5File.hpp).
//
// HDF5's own error printing is switched off (H5Eset_auto2) so that a failing call does not dump
// a stack trace on stderr; instead each failure throws std::runtime_error naming the file, the
// HDF5 path and what was attempted, followed by the innermost message of HDF5's error stack.
#include "core/io/Hdf5File.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace fsci::core {

static_assert(std::is_same_v<hid_t, int64_t>, "Hdf5File stores hid_t as int64_t (HDF5 >= 1.10)");

namespace {

// Closes an HDF5 identifier with the matching H5?close when it goes out of scope.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer close) : id_(id), close_(close) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      close_ = o.close_;
      o.id_ = -1;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = -1;
  }

 private:
  hid_t id_ = -1;
  Closer close_ = nullptr;
};

herr_t close_object(hid_t id) {
  return H5Oclose(id);
}

void silence_hdf5() {
  // Per process (per thread in thread-safe builds); cheap, so every file does it.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

// The most specific message on HDF5's error stack (where the error was detected), then clear it.
std::string hdf5_detail() {
  std::string out;
  auto walk = [](unsigned /*n*/, const H5E_error2_t* e, void* data) -> herr_t {
    auto* s = static_cast<std::string*>(data);
    if (s->empty() && e && e->desc && *e->desc) *s = e->desc;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, walk, &out);
  H5Eclear2(H5E_DEFAULT);
  return out;
}

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  std::string msg = "HDF5 file '" + file + "': " + what;
  const std::string detail = hdf5_detail();
  if (!detail.empty()) msg += " (HDF5: " + detail + ")";
  throw std::runtime_error(msg);
}

bool link_exists(hid_t file, const std::string& path) {
  if (path.empty() || path == "/") return true;
  // H5Lexists fails (rather than returning false) when an intermediate group is missing, so
  // walk the path one component at a time.
  size_t pos = path[0] == '/' ? 1 : 0;
  while (true) {
    const size_t next = path.find('/', pos);
    const std::string prefix = path.substr(0, next);
    if (!prefix.empty() && prefix != "/") {
      const htri_t e = H5Lexists(file, prefix.c_str(), H5P_DEFAULT);
      if (e <= 0) {
        H5Eclear2(H5E_DEFAULT);
        return false;
      }
    }
    if (next == std::string::npos) return true;
    pos = next + 1;
  }
}

Handle link_create_plist() {
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  if (lcpl.valid()) {
    H5Pset_create_intermediate_group(lcpl.get(), 1);
    H5Pset_char_encoding(lcpl.get(), H5T_CSET_UTF8);
  }
  return lcpl;
}

// Opens the object at `path` (group or dataset); creates a group there when absent and asked.
Handle open_object(hid_t file, const std::string& filename, const std::string& path,
                   bool create_group) {
  const std::string p = path.empty() ? "/" : path;
  if (create_group && !link_exists(file, p)) {
    Handle lcpl = link_create_plist();
    Handle g(H5Gcreate2(file, p.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    if (!g.valid()) fail(filename, "cannot create group '" + p + "'");
  }
  Handle obj(H5Oopen(file, p.c_str(), H5P_DEFAULT), close_object);
  if (!obj.valid()) fail(filename, "no object '" + p + "'");
  return obj;
}

template <class T>
struct TypeInfo;
template <>
struct TypeInfo<double> {
  static hid_t memory() { return H5T_NATIVE_DOUBLE; }
  static hid_t file() { return H5T_IEEE_F64LE; }
  static constexpr const char* name = "double";
};
template <>
struct TypeInfo<int> {
  static hid_t memory() { return H5T_NATIVE_INT; }
  static hid_t file() { return H5T_STD_I32LE; }
  static constexpr const char* name = "int";
};

template <class T>
void write_dataset(hid_t file, const std::string& filename, const std::string& path, const T* data,
                   int64_t rows, int64_t cols) {
  if (path.empty() || path == "/") fail(filename, "cannot write a dataset at the root group");
  if (rows < 0 || cols < 1)
    fail(filename, "dataset '" + path + "': invalid shape " + std::to_string(rows) + " x " +
                       std::to_string(cols));
  if (rows * cols > 0 && data == nullptr)
    fail(filename, "dataset '" + path + "': null data pointer");
  const int rank = cols == 1 ? 1 : 2;
  const hsize_t dims[2] = {static_cast<hsize_t>(rows), static_cast<hsize_t>(cols)};

  Handle dset;
  if (link_exists(file, path)) {
    // Reuse the dataset when its shape and class match (no file growth on rewrite); otherwise
    // unlink it and create a new one.
    Handle old(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose);
    bool reuse = false;
    if (old.valid()) {
      Handle space(H5Dget_space(old.get()), H5Sclose);
      Handle type(H5Dget_type(old.get()), H5Tclose);
      hsize_t old_dims[2] = {0, 0};
      const int old_rank =
          space.valid() ? H5Sget_simple_extent_dims(space.get(), old_dims, nullptr) : -1;
      reuse = old_rank == rank && old_dims[0] == dims[0] && (rank == 1 || old_dims[1] == dims[1]) &&
              type.valid() && H5Tequal(type.get(), TypeInfo<T>::file()) > 0;
    }
    H5Eclear2(H5E_DEFAULT);
    if (reuse) {
      dset = std::move(old);
    } else {
      old.reset();
      if (H5Ldelete(file, path.c_str(), H5P_DEFAULT) < 0)
        fail(filename, "cannot replace existing object '" + path + "'");
    }
  }
  if (!dset.valid()) {
    Handle space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
    if (!space.valid()) fail(filename, "cannot create dataspace for '" + path + "'");
    Handle lcpl = link_create_plist();
    dset = Handle(H5Dcreate2(file, path.c_str(), TypeInfo<T>::file(), space.get(), lcpl.get(),
                             H5P_DEFAULT, H5P_DEFAULT),
                  H5Dclose);
    if (!dset.valid()) fail(filename, "cannot create dataset '" + path + "'");
  }
  if (rows * cols > 0 &&
      H5Dwrite(dset.get(), TypeInfo<T>::memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail(filename, "cannot write dataset '" + path + "'");
}

template <class T>
std::vector<T> read_dataset(hid_t file, const std::string& filename, const std::string& path,
                            int64_t* rows, int64_t* cols) {
  if (!link_exists(file, path)) fail(filename, "no dataset '" + path + "'");
  Handle dset(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose);
  if (!dset.valid()) fail(filename, "'" + path + "' is not a dataset");
  Handle type(H5Dget_type(dset.get()), H5Tclose);
  const H5T_class_t cls = type.valid() ? H5Tget_class(type.get()) : H5T_NO_CLASS;
  const bool ok_class =
      std::is_same_v<T, int> ? cls == H5T_INTEGER : (cls == H5T_FLOAT || cls == H5T_INTEGER);
  if (!ok_class) fail(filename, "dataset '" + path + "' cannot be read as " + TypeInfo<T>::name);
  Handle space(H5Dget_space(dset.get()), H5Sclose);
  const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
  if (rank < 0 || rank > 2)
    fail(filename,
         "dataset '" + path + "' has rank " + std::to_string(rank) + " (expected 1 or 2)");
  hsize_t dims[2] = {1, 1};
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  if (rank < 2) dims[1] = 1;
  std::vector<T> out(static_cast<size_t>(dims[0] * dims[1]));
  if (!out.empty() &&
      H5Dread(dset.get(), TypeInfo<T>::memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail(filename, "cannot read dataset '" + path + "'");
  if (rows) *rows = static_cast<int64_t>(dims[0]);
  if (cols) *cols = static_cast<int64_t>(dims[1]);
  return out;
}

// Creates (replacing) a scalar attribute `name` of type `file_type` on the object at `path`.
void write_scalar_attribute(hid_t file, const std::string& filename, const std::string& path,
                            const std::string& name, hid_t file_type, hid_t mem_type,
                            const void* value) {
  Handle obj = open_object(file, filename, path, /*create_group=*/true);
  const std::string where = "attribute '" + name + "' of '" + path + "'";
  const htri_t e = H5Aexists(obj.get(), name.c_str());
  if (e < 0) fail(filename, "cannot query " + where);
  if (e > 0 && H5Adelete(obj.get(), name.c_str()) < 0) fail(filename, "cannot replace " + where);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(obj.get(), name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose);
  if (!attr.valid()) fail(filename, "cannot create " + where);
  if (H5Awrite(attr.get(), mem_type, value) < 0) fail(filename, "cannot write " + where);
}

Handle open_attribute(hid_t file, const std::string& filename, const std::string& path,
                      const std::string& name, Handle& obj) {
  if (!link_exists(file, path)) fail(filename, "no object '" + path + "'");
  obj = open_object(file, filename, path, /*create_group=*/false);
  const htri_t e = H5Aexists(obj.get(), name.c_str());
  if (e <= 0) fail(filename, "no attribute '" + name + "' on '" + path + "'");
  Handle attr(H5Aopen(obj.get(), name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) fail(filename, "cannot open attribute '" + name + "' of '" + path + "'");
  return attr;
}

}  // namespace

Hdf5File::Hdf5File(const std::string& path, Mode mode) : filename_(path) {
  silence_hdf5();
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  if (!fapl.valid()) fail(filename_, "cannot create a file access property list");
  // Closing the file closes everything still open in it, so an exception can never leak ids
  // that keep the file open.
  H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG);
  // New objects in the 1.8 format (readable by any HDF5 since 2008): it lifts the original
  // format's 64 KiB limit on attributes, so long strings (a resolved config) fit in one.
  if (mode == Mode::write_truncate)
    H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_V18);
  if (mode == Mode::read_write) H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_LATEST);
#if H5_VERSION_GE(1, 10, 7)
  // Without this, a run holding its output open for writing locks ParaView (or h5ls) out of
  // the file; the writers flush after each step, so readers see consistent data between steps.
  H5Pset_file_locking(fapl.get(), false, true);
#endif
  hid_t id = -1;
  switch (mode) {
    case Mode::read:
    case Mode::read_write: {
      const htri_t is_h5 = H5Fis_hdf5(path.c_str());
      if (is_h5 < 0) {
        hdf5_detail();
        throw std::runtime_error("HDF5 file '" + path + "': cannot open (missing or unreadable)");
      }
      if (is_h5 == 0)
        throw std::runtime_error("HDF5 file '" + path +
                                 "': not an HDF5 file (no HDF5 signature found)");
      id = H5Fopen(path.c_str(), mode == Mode::read ? H5F_ACC_RDONLY : H5F_ACC_RDWR, fapl.get());
      if (id < 0)
        fail(filename_, std::string("cannot open for ") +
                            (mode == Mode::read ? "reading" : "reading and writing") +
                            " (truncated or damaged?)");
      break;
    }
    case Mode::write_truncate:
      id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get());
      if (id < 0) fail(filename_, "cannot create");
      break;
  }
  file_ = id;
}

Hdf5File::~Hdf5File() {
  if (file_ >= 0) H5Fclose(file_);
}

void Hdf5File::write(const std::string& path, const double* data, int64_t rows, int64_t cols) {
  write_dataset(file_, filename_, path, data, rows, cols);
}

void Hdf5File::write(const std::string& path, const int* data, int64_t rows, int64_t cols) {
  write_dataset(file_, filename_, path, data, rows, cols);
}

void Hdf5File::write_attribute(const std::string& path, const std::string& name, double value) {
  write_scalar_attribute(file_, filename_, path, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void Hdf5File::write_attribute(const std::string& path, const std::string& name, int64_t value) {
  write_scalar_attribute(file_, filename_, path, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}

void Hdf5File::write_attribute(const std::string& path, const std::string& name,
                               const std::string& v) {
  // Fixed-length, NUL-terminated UTF-8: what h5dump, h5py and ParaView read without fuss.
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), v.size() + 1);
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  write_scalar_attribute(file_, filename_, path, name, type.get(), type.get(), v.c_str());
}

bool Hdf5File::exists(const std::string& path) const {
  return link_exists(file_, path);
}

void Hdf5File::remove(const std::string& path) {
  if (path.empty() || path == "/") fail(filename_, "cannot remove the root group");
  if (!link_exists(file_, path)) return;
  if (H5Ldelete(file_, path.c_str(), H5P_DEFAULT) < 0)
    fail(filename_, "cannot remove '" + path + "'");
}

std::vector<double> Hdf5File::read_doubles(const std::string& path, int64_t* rows,
                                           int64_t* cols) const {
  return read_dataset<double>(file_, filename_, path, rows, cols);
}

std::vector<int> Hdf5File::read_ints(const std::string& path, int64_t* rows, int64_t* cols) const {
  return read_dataset<int>(file_, filename_, path, rows, cols);
}

double Hdf5File::read_attribute_double(const std::string& path, const std::string& name) const {
  Handle obj;
  Handle attr = open_attribute(file_, filename_, path, name, obj);
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER)
    fail(filename_, "attribute '" + name + "' of '" + path + "' is not a number");
  double v = 0;
  if (H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v) < 0)
    fail(filename_, "cannot read attribute '" + name + "' of '" + path + "'");
  return v;
}

int64_t Hdf5File::read_attribute_int(const std::string& path, const std::string& name) const {
  Handle obj;
  Handle attr = open_attribute(file_, filename_, path, name, obj);
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_INTEGER)
    fail(filename_, "attribute '" + name + "' of '" + path + "' is not an integer");
  int64_t v = 0;
  if (H5Aread(attr.get(), H5T_NATIVE_INT64, &v) < 0)
    fail(filename_, "cannot read attribute '" + name + "' of '" + path + "'");
  return v;
}

std::string Hdf5File::read_attribute_string(const std::string& path,
                                            const std::string& name) const {
  Handle obj;
  Handle attr = open_attribute(file_, filename_, path, name, obj);
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING)
    fail(filename_, "attribute '" + name + "' of '" + path + "' is not a string");
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    fail(filename_, "attribute '" + name + "' of '" + path + "' is not a single string");
  const htri_t vlen = H5Tis_variable_str(type.get());
  if (vlen > 0) {
    // Variable-length strings (as h5py writes them): HDF5 allocates, we free.
    char* p = nullptr;
    if (H5Aread(attr.get(), type.get(), &p) < 0)
      fail(filename_, "cannot read attribute '" + name + "' of '" + path + "'");
    std::string s = p ? std::string(p) : std::string();
    if (p) H5free_memory(p);
    return s;
  }
  const size_t size = H5Tget_size(type.get());
  std::string buf(size, '\0');
  if (size > 0 && H5Aread(attr.get(), type.get(), buf.data()) < 0)
    fail(filename_, "cannot read attribute '" + name + "' of '" + path + "'");
  buf.resize(strnlen(buf.data(), size));
  return buf;
}

std::vector<std::string> Hdf5File::list(const std::string& group) const {
  const std::string g = group.empty() ? "/" : group;
  if (!link_exists(file_, g)) fail(filename_, "no group '" + g + "'");
  Handle gid(H5Gopen2(file_, g.c_str(), H5P_DEFAULT), H5Gclose);
  if (!gid.valid()) fail(filename_, "'" + g + "' is not a group");
  H5G_info_t info;
  if (H5Gget_info(gid.get(), &info) < 0) fail(filename_, "cannot list group '" + g + "'");
  std::vector<std::string> names;
  names.reserve(info.nlinks);
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t len =
        H5Lget_name_by_idx(gid.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (len < 0) fail(filename_, "cannot list group '" + g + "'");
    std::string name(static_cast<size_t>(len) + 1, '\0');
    H5Lget_name_by_idx(gid.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(),
                       H5P_DEFAULT);
    name.resize(static_cast<size_t>(len));
    names.push_back(std::move(name));
  }
  return names;
}

void Hdf5File::flush() {
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) fail(filename_, "cannot flush");
}

}  // namespace fsci::core
