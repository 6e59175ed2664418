// The corpus replay: feeds every file of the given files and directories to
// the harness's LLVMFuzzerTestOneInput, as libFuzzer would, so the committed
// corpus (tests/fuzz/corpus/<harness>) is re-checked by the default gcc build
// without a fuzzer. A crash or sanitizer report ends the process; a missing
// or empty corpus is a failure too (a replay of nothing checks nothing).
// The fuzz runs' memory limit (-rss_limit_mb=2048) holds here too: without
// AddressSanitizer (which reserves terabytes of shadow) the address space is
// capped at 2 GiB above what the process maps at start, so an input that
// allocates more ends in std::bad_alloc, which no harness accepts.
#include <sys/resource.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

#if !defined(__SANITIZE_ADDRESS__)
// VmSize of /proc/self/status, in bytes (0 if unreadable).
std::uint64_t mapped_bytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmSize:") {
      std::uint64_t kib = 0;
      status >> kib;
      return kib * 1024;
    }
    status.ignore(1 << 16, '\n');
  }
  return 0;
}
#endif

void limit_memory() {
#if !defined(__SANITIZE_ADDRESS__)
  constexpr std::uint64_t kFuzzLimit = std::uint64_t(2048) << 20;
  const rlimit r{mapped_bytes() + kFuzzLimit, RLIM_INFINITY};
  if (::setrlimit(RLIMIT_AS, &r) != 0) std::perror("replay: setrlimit(RLIMIT_AS)");
#endif
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  limit_memory();
  std::vector<fs::path> files;
  for (int k = 1; k < argc; ++k) {
    const fs::path p(argv[k]);
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      for (const auto& e : fs::directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
    } else if (fs::is_regular_file(p, ec)) {
      files.push_back(p);
    } else {
      std::fprintf(stderr, "replay: '%s' is neither a file nor a directory\n", argv[k]);
      return 2;
    }
  }
  if (files.empty()) {
    std::fprintf(stderr, "replay: no corpus files given (usage: %s <file|dir>...)\n", argv[0]);
    return 2;
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) {
      std::fprintf(stderr, "replay: cannot read %s\n", f.c_str());
      return 2;
    }
    std::fprintf(stderr, "replay: %s (%zu bytes)\n", f.c_str(), bytes.size());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("replayed %zu inputs\n", files.size());
  return 0;
}
