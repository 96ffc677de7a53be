// Writing a file so that a failure never leaves it damaged (format -i, generate).
#pragma once

#include <string>

namespace rc {

// Replaces the file at `path` by `text` atomically: a temporary file in the same folder is
// written, flushed to disk and renamed over the original, so a full disk or a crash leaves the
// original untouched. The original's permissions are kept. False with `error` set ("…; the file
// is unchanged") on failure.
bool writeFileAtomically(const std::string& path, const std::string& text, std::string* error);

}  // namespace rc
