// The --set override parser: each input line is one `--set KEY=VALUE`, applied to a shipped
// scene (configs/cantilever-dynamics.yaml) and read as fuzz_config reads a file. Bad input must
// end in core::InputError. Seeds: corpus/set/.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <vector>

#include "fuzz/FuzzSupport.hpp"

namespace {
std::string g_scene;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fsci::fuzz::set_up();
  std::ifstream in(FSCI_SOURCE_DIR "/configs/cantilever-dynamics.yaml");
  std::ostringstream s;
  s << in.rdbuf();
  g_scene = s.str();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<std::string> overrides;
  std::istringstream lines(fsci::fuzz::text(data, size));
  for (std::string line; std::getline(lines, line) && overrides.size() < 16;)
    overrides.push_back(line);
  try {
    const auto config = fsci::core::Config::from_string(
        g_scene, FSCI_SOURCE_DIR "/configs/cantilever-dynamics.yaml", overrides);
    fsci::fuzz::read_scene(config, FSCI_SOURCE_DIR "/configs");
  } catch (const fsci::core::InputError&) {
  }
  return 0;
}
