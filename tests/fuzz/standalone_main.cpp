// Runs a libFuzzer target on files without libFuzzer (gcc builds, ctest): every file named on
// the command line, or every file inside a folder named there. Used to replay the seed corpora
// and every input that once crashed (tests/fuzz/regressions/<target>/) in each normal and
// sanitizer build, so a fixed reader bug stays fixed.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::size_t runs = 0;
  auto run = [&](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    ++runs;
  };
  for (int i = 1; i < argc; ++i) {
    const fs::path p = argv[i];
    if (fs::is_directory(p)) {
      std::vector<fs::path> files;
      for (const auto& e : fs::recursive_directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
      std::sort(files.begin(), files.end());  // a fixed order: reproducible runs
      for (const auto& f : files) run(f);
    } else if (fs::is_regular_file(p)) {
      run(p);
    }
  }
  std::printf("%zu inputs ran without a crash or a non-VST error\n", runs);
  return 0;
}
