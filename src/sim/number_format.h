// Fixed-point number text for the run outputs: a fixed number of decimals and never "-0", so
// the same values always give the same bytes.
#pragma once

#include <string>

#include "common/xml_escape.h"

namespace rc::sim {

std::string fixed(double value, int decimals);

// Escapes text for SVG/XML content and attribute values.
using ::rc::xmlEscape;

}  // namespace rc::sim
