// The Gmsh .msh 4.1 reader (ASCII and binary) on arbitrary bytes. Malformed files must end in
// core::InputError; a crash, a hang, an allocation far beyond the file's size or undefined
// behaviour is a finding. Seeds: corpus/msh/ (small Gmsh-written and hand-made files).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "core/config/InputError.hpp"
#include "core/io/MshReader.hpp"
#include "fuzz/FuzzSupport.hpp"

namespace {
std::string g_path;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fsci::fuzz::set_up();
  // The reader takes a path: one scratch file per fuzzing process, in memory when possible.
  const char* dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : P_tmpdir;
  g_path = std::string(dir) + "/fsci_fuzz_msh_" + std::to_string(getpid()) + ".msh";
  std::atexit([] { std::remove(g_path.c_str()); });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  {
    std::ofstream out(g_path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)fsci::core::read_msh(g_path);
  } catch (const fsci::core::InputError&) {
  }
  return 0;
}
