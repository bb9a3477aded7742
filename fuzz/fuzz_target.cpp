// One libFuzzer harness per target of targets.hpp: this file is compiled once
// for each, with SEASTRIP_FUZZ_TARGET its name (fuzz/CMakeLists.txt). With
// SEASTRIP_FUZZ_PRINT set it prints each input's error message (triage:
// `SEASTRIP_FUZZ_PRINT=1 build/fuzz/fuzz/fuzz_mesh_ply FILE...`).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool print = std::getenv("SEASTRIP_FUZZ_PRINT") != nullptr;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::string message = seastrip::fuzz::run_target(SEASTRIP_FUZZ_TARGET, bytes, "fuzz-input");
  if (print) std::fprintf(stderr, "seastrip: %s\n", message.empty() ? "accepted" : message.c_str());
  return 0;
}
