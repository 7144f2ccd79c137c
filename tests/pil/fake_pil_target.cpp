// Fake PIL target for the host-side link tests: stands in for qemu-system-arm (PilOptions::qemu_path), ignores
// its QEMU arguments, opens pil.out / pil.in in its working directory like the semihosting transport, and answers
// every sensor frame with an output frame whose v_hat_mps is the sequence number. BCU_FAKE_TARGET selects how
// the first answer (sequence 0 by default, BCU_FAKE_TARGET_AT to change) is damaged:
//   good               no damage
//   truncate           half an output frame, then silence (keeps reading until the host closes the link)
//   cut_then_good      half an output frame, then the whole frame
//   garbage_then_good  64 bytes without the magic's first byte, then the frame
//   oversized          payload length 0xFFFF, CRC valid
//   babble             bytes without any magic, streamed until the host closes the link
//   die_mid_frame      half an output frame, then exit
#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "link/link_frame.hpp"

namespace {

using namespace hal::link;

bool write_all(const int fd, const uint8_t* p, size_t n) {
    while (n > 0U) {
        const ssize_t w = write(fd, p, n);
        if (w <= 0) {
            return false;
        }
        p += w;
        n -= static_cast<size_t>(w);
    }
    return true;
}

void reseal(uint8_t* f) {
    const uint32_t crc = crc32(f, kOutputFrameBytes - kCrcBytes);
    for (size_t i = 0U; i < kCrcBytes; ++i) {
        f[kOutputFrameBytes - kCrcBytes + i] = static_cast<uint8_t>(crc >> (8U * i));
    }
}

}  // namespace

int main() {
    const char* m = std::getenv("BCU_FAKE_TARGET");
    const std::string mode = (m != nullptr) ? m : "good";
    const char* at_env = std::getenv("BCU_FAKE_TARGET_AT");
    const uint32_t at = (at_env != nullptr) ? static_cast<uint32_t>(std::strtoul(at_env, nullptr, 10)) : 0U;
    const int out = open("pil.out", O_WRONLY);
    const int in = open("pil.in", O_RDONLY);
    if (out < 0 || in < 0) {
        return 1;
    }
    Framer framer(kSensorMagic, kSensorFrameBytes);
    uint8_t chunk[256];
    bool silent = false;
    for (;;) {
        const ssize_t n = read(in, chunk, sizeof(chunk));
        if (n <= 0) {
            return 0;  // host closed the link
        }
        for (ssize_t i = 0; i < n; ++i) {
            if (!framer.push(chunk[i]) || silent) {
                continue;
            }
            uint32_t seq = 0U;
            hal::SensorFrame s{};
            if (decode_sensor(framer.frame(), seq, s) != DecodeStatus::kOk) {
                return 2;
            }
            bcu::BcuOutput o{};
            o.v_hat_mps = static_cast<float>(seq);
            uint8_t f[kOutputFrameBytes];
            encode_output(seq, o, LinkCounters{seq + 1U, 0U, 0U, 0U, 0U}, f);
            const bool damage = (seq == at) && (mode != "good");
            if (damage && (mode == "truncate" || mode == "cut_then_good" || mode == "die_mid_frame")) {
                write_all(out, f, kOutputFrameBytes / 2U);
                if (mode == "die_mid_frame") {
                    return 3;
                }
                silent = (mode == "truncate");
                if (silent) {
                    continue;
                }
            } else if (damage && mode == "garbage_then_good") {
                uint8_t g[64];
                for (size_t k = 0U; k < sizeof(g); ++k) {
                    g[k] = static_cast<uint8_t>((k * 37U + 11U) & 0x3FU);
                }
                write_all(out, g, sizeof(g));
            } else if (damage && mode == "oversized") {
                f[8] = 0xFFU;
                f[9] = 0xFFU;
                reseal(f);
            } else if (damage && mode == "babble") {
                uint8_t g[512];
                std::memset(g, 0x11, sizeof(g));
                while (write_all(out, g, sizeof(g))) {
                }
                return 0;  // the host closed the link (EPIPE)
            }
            if (!write_all(out, f, kOutputFrameBytes)) {
                return 0;
            }
        }
    }
}
