// Fuzz target: the simulator's scenario reader. Every input must give a scenario or located
// errors, never a crash or an exception.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto load = rc::sim::parseScenario(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  for (const auto& e : load.errors) (void)e.toString();
  return 0;
}
