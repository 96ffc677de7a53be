// The e-puck-like robot's fixed parameters (platform-and-codegen-facts.md §B, demiurge plugin
// column; speed limit from decisions.md §9). All lengths in metres.
#pragma once

#include <array>
#include <cstddef>
#include <numbers>

namespace rc::sim::epuck {

inline constexpr double kBodyRadius = 0.035;
inline constexpr double kInterWheelDistance = 0.053;
inline constexpr double kWheelRadius = 0.0205;
// The real e-puck's top speed; the ±30 cm/s of the ARGoS plug-in is not physical.
inline constexpr double kMaxWheelSpeed = 0.128;  // m/s

inline constexpr std::size_t kSensorCount = 8;
// Proximity and light sensors share one ring just outside the body, so rays start outside
// the robot's own fixture.
inline constexpr double kSensorRingRadius = 0.036;
inline constexpr double kProximityRange = 0.05;
// Light readings vanish beyond this distance divided by the light's intensity (ARGoS rule).
inline constexpr double kLightCutoff = 2.5;

// Sensor i looks at pi/16 + i*pi/4 relative to the heading (the facts file's layout), so
// sensors 0-3 face the left half (angles in (0, pi)) and 4-7 the right half.
inline constexpr double sensorAngle(std::size_t index) {
  return std::numbers::pi / 16.0 + static_cast<double>(index) * std::numbers::pi / 4.0;
}

using SensorArray = std::array<double, kSensorCount>;

}  // namespace rc::sim::epuck
