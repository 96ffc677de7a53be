#include "sim/sensor_models.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/epuck.h"
#include "sim/geometry.h"

namespace rc::sim {

double proximityResponse(double hitDistance) {
  if (hitDistance < 0.0) hitDistance = 0.0;
  if (hitDistance > epuck::kProximityRange) return 0.0;
  const double closeness = 1.0 - hitDistance / epuck::kProximityRange;
  return std::clamp(closeness * closeness, 0.0, 1.0);
}

double lightIntensityLaw(double sourceDistance, double intensity) {
  if (intensity <= 0.0) return 0.0;
  const double scaled = sourceDistance / intensity;
  if (scaled > epuck::kLightCutoff) return 0.0;
  return std::exp(-2.0 * scaled);
}

double lightAngularWeight(double offset) {
  const double magnitude = std::fabs(normalizeAngle(offset));
  if (magnitude >= std::numbers::pi / 2.0) return 0.0;
  return 1.0 - 2.0 * magnitude / std::numbers::pi;
}

double lightContribution(double sourceDistance, double intensity, double offset) {
  return lightIntensityLaw(sourceDistance, intensity) * lightAngularWeight(offset);
}

}  // namespace rc::sim
