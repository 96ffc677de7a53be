#include "semantics/frame.h"

namespace rc::semantics {

namespace {

constexpr unsigned char kIdleBit = 0x80;   // in a frame's mode byte (Mode needs 3 bits)
constexpr unsigned char kLatchBit = 0x40;  // the frame has a latched value (after the main thread)

void putVar(std::string& out, std::uint64_t v) {
  while (v >= 0x80) {
    out.push_back(static_cast<char>((v & 0x7F) | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<char>(v));
}
void putInt(std::string& out, std::int64_t v) {
  putVar(out, (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63));
}
std::uint64_t getVar(std::string_view& in) {
  std::uint64_t v = 0;
  int shift = 0;
  while (!in.empty()) {
    auto b = static_cast<unsigned char>(in.front());
    in.remove_prefix(1);
    v |= static_cast<std::uint64_t>(b & 0x7F) << shift;
    if (!(b & 0x80)) break;
    shift += 7;
  }
  return v;
}
std::int64_t getInt(std::string_view& in) {
  std::uint64_t u = getVar(in);
  return static_cast<std::int64_t>(u >> 1) ^ -static_cast<std::int64_t>(u & 1);
}

}  // namespace

void encodeStack(const std::vector<Frame>& stack, std::string& out) {
  putVar(out, stack.size());
  for (const Frame& f : stack) {
    if (&f != &stack.front()) {
      putVar(out, f.def);
      putVar(out, f.parent);
      putInt(out, f.caller);
    }
    putInt(out, f.leaf);
    // Most frames are idle between moves (stable, nothing on the main thread): the mode
    // byte's high bit says so and the five fields that then hold their defaults are left
    // out. The bit is computed from the fields themselves, so the encoding stays canonical.
    const bool idle = f.transition == kNone && f.exiting == kNone && f.enterDepth == 0 &&
                      f.main.pc == kNoPc && f.main.wait == 0;
    const bool latched = !idle && f.latched.has_value();
    out.push_back(static_cast<char>(static_cast<unsigned char>(f.mode) | (idle ? kIdleBit : 0) |
                                    (latched ? kLatchBit : 0)));
    if (!idle) {
      putInt(out, f.transition);
      putInt(out, f.exiting);
      putVar(out, f.enterDepth);
      putInt(out, f.main.pc);
      putVar(out, f.main.wait);
      if (latched) encodeValue(*f.latched, out);
    }
    for (const Thread& t : f.during) {
      putInt(out, t.pc);
      putVar(out, t.wait);
    }
    for (auto d : f.deadlines) putVar(out, d);
    for (auto k : f.clocks) putVar(out, k);
    for (auto k : f.entryClocks) putVar(out, k);
    for (auto k : f.enabledClocks) putVar(out, k);
    for (const Value& v : f.vars) encodeValue(v, out);
    for (const Value& v : f.params) encodeValue(v, out);
  }
}

void encodeTail(const Config& c, const Layout& layout, std::string& out) {
  for (const Value& v : c.shared) encodeValue(v, out);
  for (const auto& copy : c.copies) {
    encodeValue(copy.value, out);
    out.push_back(static_cast<char>((copy.unpublished ? 1 : 0) | (copy.stale ? 2 : 0)));
  }
  for (std::size_t i = 0; i < c.buffers.size(); ++i) {
    const auto& b = c.buffers[i];
    out.push_back(b ? 1 : 0);
    if (b && layout.bufferTypes[i]) encodeValue(*b, out);
  }
  if (layout.trackClock)
    out.push_back(static_cast<char>((c.clockResetSeen ? 1 : 0) | (c.clockReadBeforeReset ? 2 : 0)));
}

void encodeConfig(const Config& c, const Layout& layout, std::string& out) {
  out.clear();
  for (const auto& stack : c.instances) encodeStack(stack, out);
  encodeTail(c, layout, out);
}

void decodeConfig(std::string_view in, const Layout& layout, Config& c,
                  std::vector<std::size_t>* segmentEnds) {
  const auto& defs = *layout.defs;
  const std::size_t total = in.size();
  if (segmentEnds) segmentEnds->clear();
  c.instances.resize(layout.baseDefs.size());
  for (std::size_t inst = 0; inst < c.instances.size(); ++inst) {
    auto& stack = c.instances[inst];
    int base = layout.baseDefs[inst];
    std::size_t n = getVar(in);
    stack.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      Frame& f = stack[k];
      f.def = k == 0 ? base : static_cast<int>(getVar(in));
      f.parent = k == 0 ? -1 : static_cast<int>(getVar(in));
      f.caller = k == 0 ? -1 : static_cast<int>(getInt(in));
      const MachineDef& def = *defs[f.def];
      f.leaf = static_cast<int>(getInt(in));
      auto modeByte = static_cast<unsigned char>(in.front());
      in.remove_prefix(1);
      f.mode = static_cast<Mode>(modeByte & ~(kIdleBit | kLatchBit));
      f.latched.reset();
      if (modeByte & kIdleBit) {
        f.transition = kNone;
        f.exiting = kNone;
        f.enterDepth = 0;
        f.main = Thread{};
      } else {
        f.transition = static_cast<int>(getInt(in));
        f.exiting = static_cast<int>(getInt(in));
        f.enterDepth = static_cast<int>(getVar(in));
        f.main.pc = static_cast<int>(getInt(in));
        f.main.wait = static_cast<std::int64_t>(getVar(in));
        if (modeByte & kLatchBit) {
          // Typed by the expression of the instruction the main thread waits at.
          const Instr& at = def.code[f.main.pc];
          f.latched = decodeValue(layout.model->typeOf(*at.expr), in, layout.concreteReals, *layout.model);
        }
      }
      f.during.resize(def.hasDuring ? def.maxDepth : 0);
      for (Thread& t : f.during) {
        t.pc = static_cast<int>(getInt(in));
        t.wait = static_cast<std::int64_t>(getVar(in));
      }
      f.deadlines.resize(def.deadlineSlots);
      for (auto& d : f.deadlines) d = static_cast<std::int64_t>(getVar(in));
      f.clocks.resize(def.clocks.size());
      for (auto& x : f.clocks) x = static_cast<std::int64_t>(getVar(in));
      f.entryClocks.resize(def.usesSinceEntry ? def.maxDepth : 0);
      for (auto& x : f.entryClocks) x = static_cast<std::int64_t>(getVar(in));
      f.enabledClocks.resize(def.enabledSlots);
      for (auto& x : f.enabledClocks) x = static_cast<std::int64_t>(getVar(in));
      f.vars.resize(def.variables.size());
      for (std::size_t i = 0; i < f.vars.size(); ++i)
        f.vars[i] = decodeValue(def.variableTypes[i], in, layout.concreteReals, *layout.model);
      f.params.resize(def.params.size());
      for (std::size_t i = 0; i < f.params.size(); ++i)
        f.params[i] = decodeValue(def.paramTypes[i], in, layout.concreteReals, *layout.model);
    }
    if (segmentEnds) segmentEnds->push_back(total - in.size());
  }
  decodeTail(in, layout, c);
}

void decodeTail(std::string_view in, const Layout& layout, Config& c) {
  c.shared.resize(layout.sharedTypes.size());
  for (std::size_t i = 0; i < c.shared.size(); ++i)
    c.shared[i] = decodeValue(layout.sharedTypes[i], in, layout.concreteReals, *layout.model);
  c.copies.resize(layout.copies.size());
  for (std::size_t k = 0; k < c.copies.size(); ++k) {
    auto& copy = c.copies[k];
    copy.value = decodeValue(layout.sharedTypes[layout.copies[k].first], in, layout.concreteReals, *layout.model);
    auto flags = static_cast<unsigned char>(in.front());
    in.remove_prefix(1);
    copy.unpublished = flags & 1;
    copy.stale = flags & 2;
  }
  c.buffers.resize(layout.bufferTypes.size());
  for (std::size_t i = 0; i < c.buffers.size(); ++i) {
    bool full = !in.empty() && in.front() != 0;
    in.remove_prefix(1);
    if (full) {
      if (layout.bufferTypes[i]) c.buffers[i] = decodeValue(layout.bufferTypes[i], in, layout.concreteReals, *layout.model);
      else c.buffers[i] = Value::unit();
    } else {
      c.buffers[i].reset();
    }
  }
  if (layout.trackClock && !in.empty()) {
    auto b = static_cast<unsigned char>(in.front());
    c.clockResetSeen = b & 1;
    c.clockReadBeforeReset = b & 2;
  }
}

namespace {

// Skips one varint (at most ten bytes), giving its value.
bool skipVar(std::string_view& in, std::uint64_t* value = nullptr) {
  std::uint64_t v = 0;
  for (int shift = 0; shift < 70; shift += 7) {
    if (in.empty()) return false;
    const auto b = static_cast<unsigned char>(in.front());
    in.remove_prefix(1);
    v |= static_cast<std::uint64_t>(b & 0x7F) << (shift < 64 ? shift : 63);
    if (!(b & 0x80)) {
      if (value) *value = v;
      return true;
    }
  }
  return false;
}

// Skips one encoded value of `type` (the inverse of nothing: decodeValue without the Value).
// Scalars are one varint (8 bytes for a concrete real); other values are decoded and dropped,
// which is slower but cannot disagree with decodeValue.
bool skipValue(const sema::Type* type, std::string_view& in, const Layout& layout) {
  using sema::TypeKind;
  if (!type) return false;
  switch (type->kind) {
    case TypeKind::Real:
      if (layout.concreteReals) {
        if (in.size() < 8) return false;
        in.remove_prefix(8);
        return true;
      }
      [[fallthrough]];
    case TypeKind::Nat:
    case TypeKind::Int:
    case TypeKind::Boolean:
    case TypeKind::Enum:
    case TypeKind::Given:
      return skipVar(in);
    case TypeKind::Unit: return true;
    default: {
      bool ok = true;
      decodeValue(type, in, layout.concreteReals, *layout.model, &ok);
      return ok;
    }
  }
}

}  // namespace

std::size_t skipStack(std::string_view bytes, const Layout& layout, int instance) {
  constexpr std::size_t kBad = static_cast<std::size_t>(-1);
  const auto& defs = *layout.defs;
  std::string_view in = bytes;
  std::uint64_t frames = 0;
  if (!skipVar(in, &frames)) return kBad;
  for (std::uint64_t k = 0; k < frames; ++k) {
    std::uint64_t defIndex = static_cast<std::uint64_t>(layout.baseDefs[instance]);
    if (k > 0 && !(skipVar(in, &defIndex) && skipVar(in) && skipVar(in))) return kBad;  // def, parent, caller
    if (defIndex >= defs.size()) return kBad;
    const MachineDef& def = *defs[defIndex];
    if (!skipVar(in) || in.empty()) return kBad;  // leaf
    const auto modeByte = static_cast<unsigned char>(in.front());
    in.remove_prefix(1);
    if (!(modeByte & kIdleBit)) {
      std::uint64_t pc = 0;
      if (!(skipVar(in) && skipVar(in) && skipVar(in) && skipVar(in, &pc) && skipVar(in))) return kBad;
      if (modeByte & kLatchBit) {
        const auto mainPc = static_cast<std::int64_t>(pc >> 1) ^ -static_cast<std::int64_t>(pc & 1);
        if (mainPc < 0 || static_cast<std::size_t>(mainPc) >= def.code.size() || !def.code[mainPc].expr) return kBad;
        if (!skipValue(layout.model->typeOf(*def.code[mainPc].expr), in, layout)) return kBad;
      }
    }
    std::size_t varints = (def.hasDuring ? 2 * static_cast<std::size_t>(def.maxDepth) : 0) + def.deadlineSlots +
                          def.clocks.size() + (def.usesSinceEntry ? def.maxDepth : 0) + def.enabledSlots;
    for (; varints > 0; --varints)
      if (!skipVar(in)) return kBad;
    for (const sema::Type* t : def.variableTypes)
      if (!skipValue(t, in, layout)) return kBad;
    for (const sema::Type* t : def.paramTypes)
      if (!skipValue(t, in, layout)) return kBad;
  }
  return bytes.size() - in.size();
}

}  // namespace rc::semantics
