// Fixed-budget driver of the fuzz entry point without libFuzzer (gcc host build, CTest): pseudo-random inputs
// from a fixed seed, so the run is reproducible. Usage: fuzz_bcu_core_replay [inputs] [seed]
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int main(int argc, char** argv) {
    const unsigned long inputs = (argc > 1) ? std::strtoul(argv[1], nullptr, 10) : 2000UL;
    const unsigned long seed = (argc > 2) ? std::strtoul(argv[2], nullptr, 10) : 1UL;
    std::mt19937 rng(static_cast<uint32_t>(seed));
    std::vector<uint8_t> buf;
    for (unsigned long n = 0; n < inputs; ++n) {
        buf.resize(48U + (rng() % 2000U));
        for (uint8_t& b : buf) b = static_cast<uint8_t>(rng());
        LLVMFuzzerTestOneInput(buf.data(), buf.size());
    }
    return 0;
}
