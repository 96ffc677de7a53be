// The e-puck's sensor response laws as pure functions, so tests can compute expected readings
// by hand and the simulation only supplies distances and angles.
#pragma once

namespace rc::sim {

// Proximity: (1 - d/range)^2 for a hit at d metres from the sensor along its ray, 0 beyond the
// 5 cm range. A quadratic with the shape of the ARGoS/demiurge fit: 1 at contact, falling
// smoothly to 0 at 5 cm, always in [0, 1].
double proximityResponse(double hitDistance);

// Light, ARGoS/demiurge rule for one unoccluded source: exp(-2 d / I) for a source d metres
// from the sensor with intensity I (0 when d/I > 2.5), weighted by 1 - 2|offset|/pi where
// offset is the angle between the sensor's axis and the direction to the source (0 beyond
// ±90°). Sensor readings sum the sources' contributions and clamp to [0, 1].
double lightIntensityLaw(double sourceDistance, double intensity);
double lightAngularWeight(double offset);
double lightContribution(double sourceDistance, double intensity, double offset);

}  // namespace rc::sim
