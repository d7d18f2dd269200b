#pragma once
// A `fsci run` as a child process the test can signal or kill midway, and the checks that a
// stopped-and-restarted run ends like one never stopped: the fixture of tests/app/signal_test.cpp
// and tests/app/restart_test.cpp.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "core/io/Checkpoint.hpp"

namespace fsci::test {

inline int count_lines(const std::filesystem::path& p) {
  std::ifstream f(p);
  int n = 0;
  std::string line;
  while (std::getline(f, line)) ++n;
  return n;
}

// Starts the fsci executable with `args` (after the program name); stdout and stderr go to the
// given files, or stay the test's own when empty. Returns the child's pid (< 0 on failure).
inline pid_t spawn_app(std::vector<std::string> args, const std::filesystem::path& out = {},
                       const std::filesystem::path& err = {}) {
  args.insert(args.begin(), FSCI_APP);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    for (const auto& [path, fd] : {std::pair{out, 1}, std::pair{err, 2}}) {
      if (path.empty()) continue;
      const int f = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (f < 0 || dup2(f, fd) < 0) _exit(126);
    }
    execv(FSCI_APP, argv.data());
    _exit(127);
  }
  return pid;
}

// Waits until the run's monitor has `rows` data rows (or two minutes passed).
inline void wait_for_rows(const std::filesystem::path& monitor, int rows) {
  const auto start = std::chrono::steady_clock::now();
  while (count_lines(monitor) < rows + 1 &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
}

// The exit code of a finished child, or -signal when a signal killed it.
inline int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// Two checkpoints hold the same step, time and state vectors, bit for bit.
inline void expect_bitwise_equal_checkpoints(const std::filesystem::path& a_file,
                                             const std::filesystem::path& b_file) {
  const auto a = core::Checkpoint::read(a_file.string());
  const auto b = core::Checkpoint::read(b_file.string());
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  ASSERT_EQ(a.vectors.size(), b.vectors.size());
  ASSERT_FALSE(a.vectors.empty());
  for (const auto& [name, va] : a.vectors) {
    const auto& vb = b.vector(name);
    ASSERT_EQ(va.size(), vb.size()) << name;
    EXPECT_EQ(std::memcmp(va.data(), vb.data(), sizeof(double) * va.size()), 0)
        << name << " differs after the restart (max diff " << (va - vb).cwiseAbs().maxCoeff()
        << ")";
  }
}

}  // namespace fsci::test
