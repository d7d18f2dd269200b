#pragma once
// A thin RAII wrapper over the HDF5 C API for what fsci writes and reads back: named 1D/2D
// double and int datasets, string and scalar attributes. Paths are "/group/sub/dataset";
// missing groups are created on write. Errors throw std::runtime_error with the HDF5 path.
#include <cstdint>
#include <string>
#include <vector>

namespace fsci::core {

class Hdf5File {
 public:
  enum class Mode { read, write_truncate, read_write };
  Hdf5File(const std::string& path, Mode mode);
  ~Hdf5File();
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;

  // rows x cols, row-major; cols = 1 for vectors. Overwrites an existing dataset.
  void write(const std::string& path, const double* data, int64_t rows, int64_t cols = 1);
  void write(const std::string& path, const int* data, int64_t rows, int64_t cols = 1);
  void write(const std::string& path, const std::vector<double>& v) {
    write(path, v.data(), static_cast<int64_t>(v.size()), 1);
  }
  void write_attribute(const std::string& path, const std::string& name, double value);
  void write_attribute(const std::string& path, const std::string& name, int64_t value);
  void write_attribute(const std::string& path, const std::string& name, const std::string& v);

  bool exists(const std::string& path) const;
  void remove(const std::string& path);
  // Reads a dataset; rows/cols receive its shape (cols = 1 for 1D).
  std::vector<double> read_doubles(const std::string& path, int64_t* rows = nullptr,
                                   int64_t* cols = nullptr) const;
  std::vector<int> read_ints(const std::string& path, int64_t* rows = nullptr,
                             int64_t* cols = nullptr) const;
  double read_attribute_double(const std::string& path, const std::string& name) const;
  int64_t read_attribute_int(const std::string& path, const std::string& name) const;
  std::string read_attribute_string(const std::string& path, const std::string& name) const;
  std::vector<std::string> list(const std::string& group) const;  // member names

  void flush();
  const std::string& filename() const { return filename_; }

 private:
  int64_t file_ = -1;  // hid_t
  std::string filename_;
};

}  // namespace fsci::core
