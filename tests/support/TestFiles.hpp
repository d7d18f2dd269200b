#pragma once
// Files a test writes and reads back: a fresh scratch folder per test under the build tree
// (FSCI_TEST_TMP, set by tests/CMakeLists.txt), and whole-file reads and writes.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fsci::test {

// The whole file as bytes; empty if it cannot be opened (the caller's assertion then says so).
inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// An empty folder FSCI_TEST_TMP/<name> (emptied if a previous run left it).
inline std::filesystem::path scratch_dir(const std::string& name) {
  std::filesystem::path d = std::filesystem::path(FSCI_TEST_TMP) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace fsci::test
