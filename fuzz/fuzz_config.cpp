// The YAML config reader on arbitrary text: Config::from_string, then every value read the way
// the parsers read them (numbers, integers, bools, words, lists), every mesh section through
// the generators or the .msh reader, the unknown-key check and the resolved text. Bad input must
// end in core::InputError; any other exception, a crash, a hang or undefined behaviour is a
// finding. Seeds: the shipped configs/*.yaml.
#include <cstddef>
#include <cstdint>

#include "fuzz/FuzzSupport.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fsci::fuzz::set_up();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    // Named inside configs/ so that relative mesh paths resolve as for a shipped scene.
    const auto config = fsci::core::Config::from_string(fsci::fuzz::text(data, size),
                                                        FSCI_SOURCE_DIR "/configs/fuzz.yaml");
    fsci::fuzz::read_scene(config, FSCI_SOURCE_DIR "/configs");
  } catch (const fsci::core::InputError&) {
  }
  return 0;
}
