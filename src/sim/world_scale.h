// Length scaling between the simulator's metres and Box2D units. Box2D 2.4.1's tolerances are
// compiled for metre-sized bodies (linear slop 5 mm, polygon skin 1 cm, b2_lengthUnitsPerMeter
// = 1); an e-puck has a 3.5 cm radius, below what those tolerances handle well. One Box2D unit
// is therefore 10 cm: the robot becomes a 0.35-unit disc, the slop 0.5 mm in real terms, and
// the 1.5 m arena 15 units. Only physics_world.cpp converts; everything else is in metres.
#pragma once

namespace rc::sim {

inline constexpr double kBox2dUnitsPerMetre = 10.0;

inline constexpr float toBox2d(double metres) { return static_cast<float>(metres * kBox2dUnitsPerMetre); }
inline constexpr double fromBox2d(float units) { return static_cast<double>(units) / kBox2dUnitsPerMetre; }

}  // namespace rc::sim
