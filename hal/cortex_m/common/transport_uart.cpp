// PIL transport over the board's CMSDK UART0 (realistic driver; QEMU -serial pipe:...). No end of stream on a
// UART: the host ends the run by stopping QEMU.
#include "board.hpp"
#include "cm_target.hpp"
#include "uart_cmsdk.hpp"

namespace hal {
namespace cm {

bool transport_open() {
    uart::init(board::kUart0Base, board::kCoreClockHz, board::kLinkBaud);
    return true;
}

size_t transport_read(uint8_t* buf, const size_t len) {
    if (len == 0U) {
        return 0U;
    }
    buf[0] = uart::get(board::kUart0Base);
    return 1U;
}

bool transport_write(const uint8_t* buf, const size_t len) {
    for (size_t i = 0U; i < len; ++i) {
        uart::put(board::kUart0Base, buf[i]);
    }
    return true;
}

}  // namespace cm
}  // namespace hal
