// The model's functions (none in the exploration robot): the file `robochart generate` expects.
#include "functions.h"

namespace fn {}  // namespace fn
