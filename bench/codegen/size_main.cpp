// A small program with one Movement variant (RC_BENCH_RUN names its run function), for comparing
// binary sizes: it runs the benchmark input once and prints the log's checksum.
#include <cinttypes>
#include <cstdio>

#include "movement_variants.h"

int main() {
  const rc::bench::CallLog log = rc::bench::RC_BENCH_RUN(rc::bench::makeMissions(rc::bench::kInputSeed));
  std::printf("%016" PRIx64 " %" PRIu64 " cycles\n", log.checksum, log.cycles);
  return 0;
}
