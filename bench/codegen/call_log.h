// What a Movement variant did to the platform: counts and a checksum of the operations it called
// and the events it sent, each with its control cycle and argument, in order. Two variants that
// did the same work have equal logs (polls aside: see `polls`).
#pragma once

#include <bit>
#include <cstdint>

namespace rc::bench {

enum class Operation : std::uint8_t { MoveForward, TurnLeft, TurnRight, Reverse, Stop, MoveTowards, Flash };

struct CallLog {
  std::uint64_t cycles = 0;        // control cycles run (the unit of ns/cycle)
  std::uint64_t senses = 0;        // Sense() calls
  std::uint64_t actuates = 0;      // Actuate() calls
  std::uint64_t operations = 0;    // operation calls and output events
  std::uint64_t terminations = 0;  // missions that ended with the machine terminated
  std::uint64_t reports = 0;       // missed deadlines, livelocks
  std::uint64_t checksum = 14695981039346656037ULL;  // FNV-1a offset basis
  // Input polls. Not compared: the generated code polls every input in Sense and again whenever
  // a machine is ready for one whose channel is empty; the other variants poll every input in
  // Sense and again only for the odometer, when an entry needs a reading and none is waiting.
  std::uint64_t polls = 0;

  void mix(std::uint64_t word) { checksum = (checksum ^ word) * 1099511628211ULL; }

  // The behaviour that must agree between variants.
  bool sameWorkAs(const CallLog& o) const {
    return cycles == o.cycles && senses == o.senses && actuates == o.actuates && operations == o.operations &&
           terminations == o.terminations && reports == o.reports && checksum == o.checksum;
  }
};

// Counts one call into `log`, mixing in the cycle and the argument's bits.
inline void logOperation(CallLog& log, Operation op, double argument = 0.0) {
  ++log.operations;
  log.mix(log.cycles << 8 | static_cast<std::uint64_t>(op));
  log.mix(std::bit_cast<std::uint64_t>(argument));
}

}  // namespace rc::bench
