#pragma once
// Runs the fsci executable as a user would, capturing exit code, stdout and stderr.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "support/TestFiles.hpp"

namespace fsci::test {

struct AppResult {
  int exit_code = -1;
  std::string out, err;
};

// `args` is appended to the fsci command line as is (quote paths yourself if needed).
inline AppResult run_app(const std::string& args, const std::filesystem::path& workdir) {
  const std::filesystem::path o = workdir / "app.stdout", e = workdir / "app.stderr";
  const std::string cmd = "cd '" + workdir.string() + "' && '" + std::string(FSCI_APP) + "' " +
                          args + " > '" + o.string() + "' 2> '" + e.string() + "'";
  const int status = std::system(cmd.c_str());
  AppResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(o);
  r.err = read_text(e);
  return r;
}

}  // namespace fsci::test
