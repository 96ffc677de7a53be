// Finding corpus files for tests. The corpus lives beside the project (../shared/corpus); when it
// is missing, corpus tests skip with a message so a plain clone still passes.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace rc::testing {

inline std::filesystem::path corpusDir() { return std::filesystem::path(RC_CORPUS_DIR); }
inline bool haveCorpus() { return std::filesystem::is_directory(corpusDir()); }

// Every file under the corpus with one of the extensions, skipping csp-gen/ folders, sorted.
inline std::vector<std::filesystem::path> corpusFiles(const std::vector<std::string>& extensions) {
  std::vector<std::filesystem::path> out;
  if (!haveCorpus()) return out;
  for (auto it = std::filesystem::recursive_directory_iterator(corpusDir());
       it != std::filesystem::recursive_directory_iterator(); ++it) {
    if (it->is_directory() && it->path().filename() == "csp-gen") {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file()) continue;
    std::string ext = it->path().extension().string();
    if (std::find(extensions.begin(), extensions.end(), ext) != extensions.end()) out.push_back(it->path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace rc::testing
