// Runs a fuzz harness over the files named on the command line (the
// regression corpus), without libFuzzer: CTest's way to replay every input
// that ever made a harness fail.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv)
{
  for(int i = 1; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    if(!in) { std::fprintf(stderr, "run_corpus: cannot open %s\n", argv[i]); return 2; }
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("%d inputs replayed\n", argc - 1);
  return 0;
}
