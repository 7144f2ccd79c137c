// PIL transport over semihosting files (fast default). The host runs QEMU in a private directory holding two
// FIFOs: pil.in (host -> target sensor frames) and pil.out (target -> host output frames).
#include "cm_target.hpp"
#include "semihosting.hpp"

namespace hal {
namespace cm {
namespace {
int32_t g_in = -1;
int32_t g_out = -1;
constexpr uint32_t kModeReadBinary = 1U;
constexpr uint32_t kModeWriteBinary = 5U;
}  // namespace

bool transport_open() {
    // The host holds the read end of pil.out open before QEMU starts, so this open does not block; pil.in
    // blocks until the host opens its write end.
    g_out = semihost::open("pil.out", kModeWriteBinary);
    g_in = semihost::open("pil.in", kModeReadBinary);
    return (g_in >= 0) && (g_out >= 0);
}

size_t transport_read(uint8_t* buf, const size_t len) {
    const int32_t not_read = semihost::read(g_in, buf, len);
    if ((not_read < 0) || (static_cast<size_t>(not_read) >= len)) {
        return 0U;  // error or end of file
    }
    return len - static_cast<size_t>(not_read);
}

bool transport_write(const uint8_t* buf, const size_t len) {
    size_t done = 0U;
    while (done < len) {
        const int32_t left = semihost::write(g_out, &buf[done], len - done);
        if ((left < 0) || (static_cast<size_t>(left) >= (len - done))) {
            return false;
        }
        done = len - static_cast<size_t>(left);
    }
    return true;
}

}  // namespace cm
}  // namespace hal
