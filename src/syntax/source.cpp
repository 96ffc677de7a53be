#include "syntax/source.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>
#include <sys/stat.h>

namespace rc {

SourceRange SourceRange::cover(SourceRange a, SourceRange b) {
  if (!a.valid()) return b;
  if (!b.valid()) return a;
  return SourceRange{a.file, std::min(a.begin, b.begin), std::max(a.end, b.end)};
}

FileId SourceManager::addBuffer(std::string path, std::string text) {
  File f{std::move(path), std::move(text), {0}};
  for (uint32_t i = 0; i < f.text.size(); ++i)
    if (f.text[i] == '\n') f.lineStarts.push_back(i + 1);
  std::unique_lock guard(lock_.mutex);
  files_.push_back(std::move(f));
  return static_cast<FileId>(files_.size() - 1);
}

const SourceManager::File& SourceManager::file(FileId id) const {
  std::shared_lock guard(lock_.mutex);
  return files_[id];  // the element stays where it is: only files_'s index moves
}

std::string_view SourceManager::text(FileId id) const { return file(id).text; }
const std::string& SourceManager::path(FileId id) const { return file(id).path; }
size_t SourceManager::fileCount() const {
  std::shared_lock guard(lock_.mutex);
  return files_.size();
}

FileId SourceManager::addFile(const std::string& path, std::string* error) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) {
    // Say why, as the project walk does (sema/project.cpp): a path inside an unreadable folder or
    // through a link loop exists, and "no such file" would send the user looking for a typo.
    const int why = errno;
    if (error)
      *error = why == EACCES   ? "cannot be read (permission denied on a folder of its path)"
               : why == ELOOP   ? "symbolic link loop (a link that leads back to itself)"
               : why == ENOTDIR ? "no such file or folder (a part of the path is a file, not a folder)"
               : why == ENOENT  ? "no such file or folder"
                                : std::string("cannot be read (") + std::strerror(why) + ")";
    return kNoFile;
  }
  if (S_ISDIR(st.st_mode)) {
    if (error) *error = "is a folder, not a file";
    return kNoFile;
  }
  // A device or a pipe (/dev/zero, a FIFO) could be read for ever: only regular files are read.
  if (!S_ISREG(st.st_mode)) {
    if (error) *error = "is not a regular file (a device, pipe or socket); give a model file";
    return kNoFile;
  }
  if (static_cast<std::uint64_t>(st.st_size) > kMaxFileBytes) {
    if (error)
      *error = "is larger than " + std::to_string(kMaxFileBytes >> 20) + " MiB, more than any model file; check the path";
    return kNoFile;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error) *error = "cannot be opened for reading (check its permissions)";
    return kNoFile;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) {
    if (error) *error = "could not be read";
    return kNoFile;
  }
  return addBuffer(path, std::move(buffer).str());
}

LineCol SourceManager::lineCol(FileId id, uint32_t offset) const {
  const auto& starts = file(id).lineStarts;
  auto it = std::upper_bound(starts.begin(), starts.end(), offset);
  uint32_t line = static_cast<uint32_t>(it - starts.begin());  // >= 1 since starts[0] == 0
  return LineCol{line, offset - starts[line - 1] + 1};
}

std::string_view SourceManager::lineText(FileId id, uint32_t line) const {
  const File& f = file(id);
  const auto& starts = f.lineStarts;
  if (line == 0 || line > starts.size()) return {};
  std::string_view text = f.text;
  uint32_t begin = starts[line - 1];
  uint32_t end = line < starts.size() ? starts[line] - 1 : static_cast<uint32_t>(text.size());
  if (end > begin && text[end - 1] == '\r') --end;
  return text.substr(begin, end - begin);
}

}  // namespace rc
