// libFuzzer target: the whole front end (lexer, parser, resolution, type checking, rules) on one
// input, read once as a model file and once as an assertions file. Any crash, hang or sanitizer
// report is a bug: every input must end in diagnostics.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sema/driver.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  rc::sema::checkBuffers({{"fuzz.rct", text}});
  rc::sema::checkBuffers({{"fuzz.assertions", text}});
  return 0;
}
