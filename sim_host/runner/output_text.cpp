#include "runner/output_text.hpp"

#include <cstdint>
#include <cstdio>

namespace sim {

namespace {

constexpr const char* kReplacement = "\xEF\xBF\xBD";   // U+FFFD

// Length of the well-formed UTF-8 sequence at s[i] (RFC 3629, table 3-7 of the Unicode standard), 0 if none.
size_t sequence_length(const std::string& s, size_t i) {
    const auto at = [&](size_t k) { return static_cast<uint8_t>(s[k]); };
    const uint8_t b = at(i);
    if (b < 0x80U) {
        return 1U;
    }
    size_t n = 0U;
    uint8_t lo = 0x80U;   // bounds of the second byte
    uint8_t hi = 0xBFU;
    if (b >= 0xC2U && b <= 0xDFU) {
        n = 2U;
    } else if (b >= 0xE0U && b <= 0xEFU) {
        n = 3U;
        lo = (b == 0xE0U) ? 0xA0U : 0x80U;   // no overlong form
        hi = (b == 0xEDU) ? 0x9FU : 0xBFU;   // no surrogate
    } else if (b >= 0xF0U && b <= 0xF4U) {
        n = 4U;
        lo = (b == 0xF0U) ? 0x90U : 0x80U;
        hi = (b == 0xF4U) ? 0x8FU : 0xBFU;   // nothing above U+10FFFF
    } else {
        return 0U;
    }
    if (i + n > s.size() || at(i + 1U) < lo || at(i + 1U) > hi) {
        return 0U;
    }
    for (size_t k = 2U; k < n; ++k) {
        if (at(i + k) < 0x80U || at(i + k) > 0xBFU) {
            return 0U;
        }
    }
    return n;
}

}  // namespace

std::string utf8_text(const std::string& s) {
    std::string o;
    o.reserve(s.size());
    for (size_t i = 0U; i < s.size();) {
        const size_t n = sequence_length(s, i);
        if (n == 0U) {
            o += kReplacement;
            ++i;
        } else {
            o.append(s, i, n);
            i += n;
        }
    }
    return o;
}

std::string json_string(const std::string& s) {
    std::string o = "\"";
    for (const char c : utf8_text(s)) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            o += '\\';
            o += c;
        } else if (u < 0x20U || u == 0x7FU) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(u));
            o += buf;
        } else {
            o += c;
        }
    }
    return o + "\"";
}

}  // namespace sim
