// The three implementations of the exploration robot's Movement machine, each in its own
// translation unit (so its compile time and object size can be measured alone). Each runs every
// mission on a fresh machine and returns the log of what it did to the platform.
#pragma once

#include <vector>

#include "call_log.h"
#include "movement_inputs.h"

namespace rc::bench {

CallLog runGenerated(const std::vector<Mission>& missions);   // robochart generate (generated_movement.cpp)
CallLog runSwitch(const std::vector<Mission>& missions);      // hand-written enum/switch (switch_movement.cpp)
CallLog runStatechart(const std::vector<Mission>& missions);  // Boost.Statechart (statechart_movement.cpp)
// Only the platform calls every variant makes each cycle, on every cycle of every mission
// (platform_only_movement.cpp): the floor under all three, not a fourth implementation.
CallLog runPlatform(const std::vector<Mission>& missions);

}  // namespace rc::bench
