// The run-time configuration of a system, decoded from a state's bytes: per machine instance a
// tree of frames (the machine at the root, an operation frame per running call, child of the
// frame whose thread called it), the shared variables and the asynchronous buffers. Each thread
// of a frame (its main thread, each during thread) has at most one call running, so every
// thread runs its operations on a stack of its own, beside the other threads (RoboTool's CSP
// makes each call a process of its own, run in parallel with the rest of the state). Encoding
// is canonical: fields that do not matter in a frame's mode are always zero, and the frames of
// an instance are stored in pre-order, the children of a frame ordered by the calling thread
// (main first, then during threads by depth).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "semantics/machine_def.h"
#include "semantics/value.h"

namespace rc::semantics {

enum class Mode : std::uint8_t {
  AtPseudo,     // the leaf is an initial junction or a junction: its transitions are offered
  Entering,     // running the entry action of the leaf (main thread)
  Stable,       // every node of the path entered; transitions and during actions run
  Exiting,      // running the exit action of node `exiting`, for transition `transition`
  Action,       // running the action of `transition`
  Terminating,  // a top-level final state was entered: `terminate` is offered
  Done,         // terminated: ✓ follows
  Announcing,   // visible states (VS_O__): `…::S::entered` of node `exiting` is offered, then
                // of its newly entered ancestors up to depth enterDepth, innermost first
};

inline constexpr int kNoPc = -1;

struct Thread {
  int pc = kNoPc;          // instruction index, kNoPc: not running
  std::int64_t wait = 0;   // remaining tocks of a wait(n) at pc
};

struct Frame {
  int def = 0;             // index into the system's MachineDefs
  int leaf = kNone;
  Mode mode = Mode::AtPseudo;
  int transition = kNone;  // Exiting / Action
  int exiting = kNone;     // Exiting
  int enterDepth = 0;      // Entering: depth of the first node entered by this transition
  int parent = -1;         // an operation frame: the index of the calling frame in the instance's vector
  int caller = -1;         // an operation frame: the parent's during thread (depth) that called it, or -1 (main thread)
  Thread main;
  // The value an output (or a visible `set_x` write) on the main thread will carry, fixed when
  // the thread reached it — in systems whose shared variables propagate (Config::copies), where
  // the value would otherwise change under the waiting offer. RoboTool reads the variables when
  // the statement starts; a stable state then offers exactly that value (test8, rp-var-visible).
  std::optional<Value> latched;
  std::vector<Thread> during;              // per depth, when the def has during actions
  std::vector<std::int64_t> deadlines;     // remaining + 1; 0 = inactive
  std::vector<std::int64_t> clocks;
  std::vector<std::int64_t> entryClocks;   // per depth, when sinceEntry/deadlines are used
  // Per transition with a deadline: the tocks it has been available for (its source entered
  // and stable, its guard true), since it last became so; saturating at the clock bound.
  std::vector<std::int64_t> enabledClocks;
  std::vector<Value> vars;
  std::vector<Value> params;
};

struct Config {
  std::vector<std::vector<Frame>> instances;  // frame trees in pre-order, [0] = the machine itself
  std::vector<Value> shared;                  // shared variables of the system
  std::vector<std::optional<Value>> buffers;  // asynchronous connections
  // Shared variables used by several machines (or set by the platform) propagate (semantics.md
  // §5): each user reads and writes its own copy; a write is published to `shared` (the
  // memory) and then refreshed into the other users' copies by internal steps, all before time
  // passes. One entry per (slot, user) of Layout::copies, in that order.
  struct Copy {
    Value value;
    bool unpublished = false;  // written by its user, not yet in the memory
    bool stale = false;        // the memory holds a newer value
  };
  std::vector<Copy> copies;
  bool clockResetSeen = false;                // SystemOptions::observedClock
  bool clockReadBeforeReset = false;
};

// Types needed to decode values, per def and for the system's shared slots and buffers.
struct Layout {
  const std::vector<std::unique_ptr<MachineDef>>* defs = nullptr;
  std::vector<int> baseDefs;  // per instance: the def of its bottom frame
  const sema::Model* model = nullptr;  // field types of records
  std::vector<const sema::Type*> sharedTypes;
  std::vector<const sema::Type*> bufferTypes;  // null: untyped event (the buffer holds a unit)
  std::vector<std::pair<int, int>> copies;      // (shared slot, instance) of Config::copies
  bool concreteReals = false;
  bool trackClock = false;
};

// The encoding is the concatenation of one segment per instance (its frame stack) and a
// tail (shared variables, buffers, clock flags), so a successor that differs from its source
// in one instance only is encoded by re-encoding that instance's segment and the tail.
void encodeConfig(const Config& c, const Layout& layout, std::string& out);
// Appends the segment of one instance's frame tree.
void encodeStack(const std::vector<Frame>& stack, std::string& out);
// Appends the tail.
void encodeTail(const Config& c, const Layout& layout, std::string& out);
// Decodes into `c`, reusing its vectors. `segmentEnds` (optional) receives, per instance, the
// offset just past its segment in `bytes`.
void decodeConfig(std::string_view bytes, const Layout& layout, Config& c,
                  std::vector<std::size_t>* segmentEnds = nullptr);
// Decodes only the tail (`bytes` starts where the last instance's segment ends) into `c`'s
// shared variables, copies, buffers and clock flags.
void decodeTail(std::string_view bytes, const Layout& layout, Config& c);
// The length of the segment of instance `instance` at the front of `bytes`, found without
// decoding it (scalar values are skipped as varints); size_t(-1) when the bytes are not a
// segment.
std::size_t skipStack(std::string_view bytes, const Layout& layout, int instance);

}  // namespace rc::semantics
