// A driver for the fuzz targets where libFuzzer is not used (gcc builds, ctest): runs the target
// on every seed file, then on a fixed number of mutations of them (bit flips, byte changes,
// insertions and deletions, repeated chunks, splices of two seeds, interesting numbers), with a
// deterministic random generator so a failure repeats. Coverage-guided runs are `make fuzz`.
//
//   fuzz_csp_standalone [--mutations N] [--seed S] [--ext .csp,.assertions] PATH...
//
// A crash (or a sanitizer report) ends the process with the mutation's number printed just
// before, so `--mutations` up to it replays it.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace fs = std::filesystem;

namespace {

bool wanted(const fs::path& p, const std::vector<std::string>& extensions) {
  if (extensions.empty()) return true;
  const std::string name = p.filename().string();
  return std::any_of(extensions.begin(), extensions.end(), [&](const std::string& e) { return name.ends_with(e); });
}

void collect(const fs::path& path, const std::vector<std::string>& extensions, std::vector<std::string>& out) {
  std::error_code ec;
  auto add = [&](const fs::path& file) {
    if (!wanted(file, extensions) || fs::file_size(file, ec) > (1u << 20)) return;
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    out.push_back(text.str());
  };
  if (fs::is_regular_file(path, ec)) return add(path);
  if (!fs::is_directory(path, ec)) return;
  for (auto it = fs::recursive_directory_iterator(path, fs::directory_options::skip_permission_denied, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec))
    if (it->is_regular_file(ec)) add(it->path());
}

std::string mutate(const std::vector<std::string>& seeds, std::mt19937_64& random) {
  auto pick = [&](std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(random() % n); };
  std::string s = seeds[pick(seeds.size())];
  static const char* const kTokens[] = {"9223372036854775807", "-1", "1e999", "0", "((((", "]]]]", "\"", "\\",
                                        "{", "}", "\n", "\t", "\xEF\xBB\xBF", "\xE2\x80\xAE", "nan", "@@"};
  const int rounds = 1 + static_cast<int>(pick(4));
  for (int r = 0; r < rounds; ++r) {
    const std::size_t at = pick(s.size() + 1);
    switch (pick(7)) {
      case 0:  // flip a bit
        if (!s.empty()) s[pick(s.size())] ^= static_cast<char>(1u << pick(8));
        break;
      case 1:  // any byte
        if (!s.empty()) s[pick(s.size())] = static_cast<char>(random());
        break;
      case 2:  // delete a run
        if (!s.empty()) s.erase(at == s.size() ? 0 : at, 1 + pick(16));
        break;
      case 3:  // insert a token
        s.insert(at, kTokens[pick(sizeof kTokens / sizeof *kTokens)]);
        break;
      case 4: {  // repeat a chunk (deep nesting, long chains)
        if (s.empty()) break;
        const std::size_t from = pick(s.size()), len = 1 + pick(std::min<std::size_t>(32, s.size() - from));
        const std::string chunk = s.substr(from, len);
        std::string repeated;
        for (std::size_t k = 0, n = 2 + pick(64); k < n; ++k) repeated += chunk;
        s.insert(at, repeated);
        break;
      }
      case 5: {  // splice with another seed
        const std::string& other = seeds[pick(seeds.size())];
        s = s.substr(0, at) + other.substr(pick(other.size() + 1));
        break;
      }
      default:  // truncate
        s.resize(at);
        break;
    }
  }
  if (s.size() > (1u << 20)) s.resize(1u << 20);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  long mutations = 1000;
  unsigned long long seed = 1;
  std::vector<std::string> extensions;
  std::vector<fs::path> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--mutations" && i + 1 < argc) mutations = std::atol(argv[++i]);
    else if (a == "--seed" && i + 1 < argc) seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--ext" && i + 1 < argc) {
      std::stringstream list(argv[++i]);
      for (std::string e; std::getline(list, e, ',');) extensions.push_back(e);
    } else paths.emplace_back(a);
  }
  std::vector<std::string> seeds{""};
  for (const auto& p : paths) collect(p, extensions, seeds);
  for (const auto& s : seeds) LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(s.data()), s.size());
  std::mt19937_64 random(seed);
  for (long m = 0; m < mutations; ++m) {
    const std::string input = mutate(seeds, random);
    std::fprintf(stderr, "\rmutation %ld", m);
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(input.data()), input.size());
  }
  std::fprintf(stderr, "\n%s: %zu seeds and %ld mutations, no crash\n", argv[0], seeds.size(), mutations);
  return 0;
}
