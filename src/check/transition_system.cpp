#include "check/transition_system.h"

namespace rc::check {

std::string TransitionSystem::describeState(std::string_view state) const {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  out.reserve(state.size() * 2);
  for (const char c : state) {
    const auto byte = static_cast<unsigned char>(c);
    out += kDigits[byte >> 4];
    out += kDigits[byte & 15];
  }
  return out;
}

const std::optional<std::string>& TransitionSystem::runtimeError() const {
  static const std::optional<std::string> kNone;
  return kNone;
}

std::string labelName(const TransitionSystem& system, Label label) {
  if (label == kTau) return "τ";
  if (label == kTick) return "✓";
  return std::string(system.eventName(label));
}

}  // namespace rc::check
