// Test support, compiled by heapProbe() (generated_project.h) against one generated project:
// the project's control loop with the global operator new counted while the module runs.
// Sense is left out (it is the platform's: the scripted one parses its script text), so what is
// counted is the machines' own work: Execute (moves, communications, operation calls, trace
// recording), Actuate and tock. The generator promises no heap use there after start-up
// (docs/codegen-library.md).
//   usage: heap_probe SCRIPT TRACE CYCLES
// Prints "allocations: N in C cycles" and exits 0 when N is 0, 1 otherwise, 2 on bad use.
#include <cstdio>
#include <cstdlib>
#include <new>

#include "module.h"
#include "robochart/cycle.h"
#include "robochart/script.h"
#include "scripted_platform.h"

namespace {
bool counting = false;
unsigned long allocations = 0;

void* allocate(std::size_t n) {
  if (counting) ++allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

int main(int argc, char** argv) {
  if (argc != 4) return 2;
  robochart::ScriptReader script;
  if (!script.load(argv[1])) return 2;
  robochart::TraceRecorder trace;
  if (!trace.open(argv[2])) return 2;
  const unsigned long cycles = std::strtoul(argv[3], nullptr, 10);
  robochart::CycleReporter reporter;
  reporter.setQuiet(true);
  static ScriptedPlatform platform(script);
  static Module module(platform, trace, reporter);
  module.start();
  unsigned long done = 0;
  for (; done < cycles; ++done) {
    reporter.setCycle(done);
    module.sense();
    counting = true;
    const bool ok = module.execute(100000);
    if (ok) module.actuate();
    const bool over = !ok || module.terminated();
    if (!over) module.tock();
    counting = false;
    if (over) break;
  }
  trace.close();
  std::printf("allocations: %lu in %lu cycles\n", allocations, done);
  return allocations == 0 ? 0 : 1;
}
