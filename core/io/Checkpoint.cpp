// Checkpoint: one HDF5 file (see Checkpoint.hpp).
//
// Layout (version 1):
//   /                 attributes format = "fsci-checkpoint", version, step, time, dt,
//                     num_vectors, num_scalars, num_strings
//   /vectors/000000   float64 dataset, attribute name      (one per vector, names sorted)
//   /scalars/000000   group with attributes name, value
//   /strings/000000   group with attributes name, value
// Names live in attributes rather than in HDF5 paths so they may contain '/' ("structure/u").
// The counts on the root let read() tell a complete file from one that lost members.
//
// Atomicity: the file is written to "<path>.tmp", closed, fsync'ed, then renamed over <path>;
// rename() replaces the target atomically on POSIX, so a reader sees either the old or the new
// checkpoint, never a partial one. A stale "<path>.tmp" from a killed run is simply truncated by
// the next write and never read.
#include "core/io/Checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "core/io/Hdf5File.hpp"

namespace fsci::core {

namespace {

constexpr const char* kFormat = "fsci-checkpoint";
constexpr int64_t kVersion = 1;

std::string member(const char* group, size_t i) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "/%s/%06zu", group, i);
  return buf;
}

// Best effort: push the bytes to disk before the rename makes them the checkpoint.
void sync_path(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void Checkpoint::write(const std::string& path) const {
  const std::string tmp = path + ".tmp";
  try {
    Hdf5File f(tmp, Hdf5File::Mode::write_truncate);
    f.write_attribute("/", "format", std::string(kFormat));
    f.write_attribute("/", "version", kVersion);
    f.write_attribute("/", "step", static_cast<int64_t>(step));
    f.write_attribute("/", "time", time);
    f.write_attribute("/", "dt", dt);
    f.write_attribute("/", "num_vectors", static_cast<int64_t>(vectors.size()));
    f.write_attribute("/", "num_scalars", static_cast<int64_t>(scalars.size()));
    f.write_attribute("/", "num_strings", static_cast<int64_t>(strings.size()));
    size_t i = 0;
    for (const auto& [name, v] : vectors) {
      const std::string p = member("vectors", i++);
      f.write(p, v.data(), static_cast<int64_t>(v.size()), 1);
      f.write_attribute(p, "name", name);
    }
    i = 0;
    for (const auto& [name, v] : scalars) {
      const std::string p = member("scalars", i++);
      f.write_attribute(p, "name", name);
      f.write_attribute(p, "value", v);
    }
    i = 0;
    for (const auto& [name, v] : strings) {
      const std::string p = member("strings", i++);
      f.write_attribute(p, "name", name);
      f.write_attribute(p, "value", v);
    }
    f.flush();
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write checkpoint '" + path + "': " + e.what());
  }
  sync_path(tmp);
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot write checkpoint '" + path + "': rename from '" + tmp +
                             "' failed: " + std::strerror(errno));
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  sync_path(dir.empty() ? std::string(".") : dir.string());
}

Checkpoint Checkpoint::read(const std::string& path) {
  Checkpoint c;
  try {
    Hdf5File f(path, Hdf5File::Mode::read);
    std::string format;
    try {
      format = f.read_attribute_string("/", "format");
    } catch (const std::runtime_error&) {
      format = "(none)";
    }
    if (format != kFormat)
      throw std::runtime_error("not an fsci checkpoint (its 'format' attribute is " + format +
                               ", expected " + kFormat + ")");
    const int64_t version = f.read_attribute_int("/", "version");
    if (version != kVersion)
      throw std::runtime_error("checkpoint format version " + std::to_string(version) +
                               " is not supported (this build reads version " +
                               std::to_string(kVersion) + ")");
    c.step = static_cast<int>(f.read_attribute_int("/", "step"));
    c.time = f.read_attribute_double("/", "time");
    c.dt = f.read_attribute_double("/", "dt");
    const int64_t nv = f.read_attribute_int("/", "num_vectors");
    const int64_t ns = f.read_attribute_int("/", "num_scalars");
    const int64_t nt = f.read_attribute_int("/", "num_strings");
    if (nv < 0 || ns < 0 || nt < 0) throw std::runtime_error("negative member counts");
    for (int64_t i = 0; i < nv; ++i) {
      const std::string p = member("vectors", static_cast<size_t>(i));
      const std::string name = f.read_attribute_string(p, "name");
      int64_t rows = 0, cols = 0;
      const std::vector<double> v = f.read_doubles(p, &rows, &cols);
      if (cols != 1) throw std::runtime_error("'" + p + "' is not a vector");
      c.vectors[name] =
          Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(rows));
    }
    for (int64_t i = 0; i < ns; ++i) {
      const std::string p = member("scalars", static_cast<size_t>(i));
      c.scalars[f.read_attribute_string(p, "name")] = f.read_attribute_double(p, "value");
    }
    for (int64_t i = 0; i < nt; ++i) {
      const std::string p = member("strings", static_cast<size_t>(i));
      c.strings[f.read_attribute_string(p, "name")] = f.read_attribute_string(p, "value");
    }
    if (static_cast<int64_t>(c.vectors.size()) != nv ||
        static_cast<int64_t>(c.scalars.size()) != ns ||
        static_cast<int64_t>(c.strings.size()) != nt)
      throw std::runtime_error("duplicate member names");
  } catch (const std::exception& e) {
    throw std::runtime_error(
        "checkpoint '" + path +
        "' is unreadable (truncated, damaged or not a checkpoint): " + e.what());
  }
  return c;
}

const Eigen::VectorXd& Checkpoint::vector(const std::string& name) const {
  auto it = vectors.find(name);
  if (it == vectors.end()) {
    std::string list;
    for (const auto& [k, v] : vectors) list += (list.empty() ? "" : ", ") + k;
    throw std::out_of_range("checkpoint has no vector '" + name +
                            "' (available: " + (list.empty() ? "(none)" : list) + ")");
  }
  return it->second;
}

}  // namespace fsci::core
