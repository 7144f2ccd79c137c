#include "uart_cmsdk.hpp"

#include "cm_mmio.hpp"

namespace hal {
namespace cm {
namespace uart {
namespace {
constexpr uintptr_t kData = 0x00U;
constexpr uintptr_t kState = 0x04U;
constexpr uintptr_t kCtrl = 0x08U;
constexpr uintptr_t kBaudDiv = 0x10U;
constexpr uint32_t kStateTxFull = 1U;
constexpr uint32_t kStateRxFull = 2U;
constexpr uint32_t kCtrlTxRxEnable = 3U;
constexpr uint32_t kMinBaudDiv = 16U;
}  // namespace

void init(const uintptr_t base, const uint32_t clock_hz, const uint32_t baud) {
    const uint32_t div = (baud > 0U) ? (clock_hz / baud) : kMinBaudDiv;
    reg(base + kBaudDiv) = (div < kMinBaudDiv) ? kMinBaudDiv : div;
    reg(base + kCtrl) = kCtrlTxRxEnable;
}

void put(const uintptr_t base, const uint8_t byte) {
    while ((reg(base + kState) & kStateTxFull) != 0U) {
    }
    reg(base + kData) = byte;
}

uint8_t get(const uintptr_t base) {
    while ((reg(base + kState) & kStateRxFull) == 0U) {
    }
    return static_cast<uint8_t>(reg(base + kData) & 0xFFU);
}

void put_text(const uintptr_t base, const char* text) {
    for (const char* p = text; *p != '\0'; ++p) {
        put(base, static_cast<uint8_t>(*p));
    }
}

void put_decimal(const uintptr_t base, const uint32_t value) {
    char digits[11] = {};
    uint32_t n = 0U;
    uint32_t v = value;
    do {
        digits[n] = static_cast<char>('0' + static_cast<char>(v % 10U));
        v /= 10U;
        ++n;
    } while ((v != 0U) && (n < 10U));
    while (n > 0U) {
        --n;
        put(base, static_cast<uint8_t>(digits[n]));
    }
}

}  // namespace uart
}  // namespace cm
}  // namespace hal
