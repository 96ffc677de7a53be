// Source files and positions. A position is a byte offset into one file; line and column
// (1-based, columns counting bytes as clang does) are computed on demand from a line table.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <deque>
#include <shared_mutex>
#include <vector>

namespace rc {

using FileId = uint32_t;
inline constexpr FileId kNoFile = UINT32_MAX;

// A half-open byte range [begin, end) in one file.
struct SourceRange {
  FileId file = kNoFile;
  uint32_t begin = 0;
  uint32_t end = 0;

  bool valid() const { return file != kNoFile; }
  // The smallest range covering both (same file assumed; an invalid side is ignored).
  static SourceRange cover(SourceRange a, SourceRange b);
};

struct LineCol {
  uint32_t line = 1;    // 1-based
  uint32_t column = 1;  // 1-based, in bytes
};

// Owns the text of every file of a project. Files are never removed, so a FileId and a
// string_view into its text stay valid for the manager's lifetime. Safe to use from several
// threads at once: checks side by side add the buffers of their instantiations (`--set`
// values, bounds) while others read (a lock keeps the file list whole).
// The largest file read as a model or trace source (docs/check.md): 64 MiB.
inline constexpr std::uint64_t kMaxFileBytes = 64ull << 20;

class SourceManager {
 public:
  // Adds a file held in memory (tests, standard library, stdin). `path` is what diagnostics print.
  FileId addBuffer(std::string path, std::string text);
  // Reads a file from disk. Returns kNoFile and sets `error` when it cannot be read.
  FileId addFile(const std::string& path, std::string* error);

  std::string_view text(FileId id) const;
  const std::string& path(FileId id) const;
  size_t fileCount() const;

  LineCol lineCol(FileId id, uint32_t offset) const;
  // The text of line `line` (1-based) without its line break.
  std::string_view lineText(FileId id, uint32_t line) const;

 private:
  struct File {
    std::string path;
    std::string text;
    std::vector<uint32_t> lineStarts;  // the offset of each line's first byte
  };
  const File& file(FileId id) const;
  std::deque<File> files_;  // a deque: adding a file moves no other (short texts live inside their string)
  // Guards files_ (not the files, which never change once added). A copy gets a lock of its own.
  struct Lock {
    Lock() = default;
    Lock(const Lock&) {}
    Lock& operator=(const Lock&) { return *this; }
    mutable std::shared_mutex mutex;
  } lock_;
};

}  // namespace rc
