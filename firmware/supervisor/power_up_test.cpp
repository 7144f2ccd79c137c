#include "supervisor/power_up_test.hpp"

namespace bcu {

namespace {
constexpr Real kRestPressureMax_Pa = 1.0e6f;    // zero command: anything above 1 MPa is implausible
constexpr uint8_t kBadSamplesToFail = 5U;       // of the 10 test ticks
constexpr uint32_t kPatternA = 0xA5A5A5A5U;
constexpr uint32_t kPatternB = 0x5A5A5A5AU;
}  // namespace

bool discrete_matrix_stable(const Mat2& phi) {
    const bool finite = is_finite(phi.a11) && is_finite(phi.a12) && is_finite(phi.a21) && is_finite(phi.a22);
    if (!finite) {
        return false;
    }
    const Real det = (phi.a11 * phi.a22) - (phi.a12 * phi.a21);
    const Real tr = phi.a11 + phi.a22;
    return (abs_of(det) < 1.0f) && (abs_of(tr) < (1.0f + det));
}

void PowerUpTest::reset(const bool params_ok) {
    ticks_ = 0U;
    params_ok_ = params_ok;
    unit_failed_ = false;
    for (uint8_t i = 0U; i < kMaxWheels; ++i) {
        bad_samples_[i] = 0U;
    }
    transducer_failed_ = 0U;
}

bool PowerUpTest::ram_pattern_ok() {
    // Walk two complementary patterns through the scratch words through a volatile view, so the stores and
    // loads really happen.
    volatile uint32_t* const words = scratch_;
    bool ok = true;
    for (uint8_t k = 0U; k < 4U; ++k) {
        words[k] = kPatternA;
        ok = ok && (words[k] == kPatternA);
        words[k] = kPatternB;
        ok = ok && (words[k] == kPatternB);
        words[k] = 0U;
    }
    return ok;
}

void PowerUpTest::update(const Mat2& phi, const Real pressure_Pa[kMaxWheels], const uint8_t wheels) {
    if (done()) {
        return;
    }
    if (ticks_ == 0U) {
        unit_failed_ = !params_ok_ || !discrete_matrix_stable(phi) || !ram_pattern_ok();
    }
    const uint8_t n = (wheels > kMaxWheels) ? kMaxWheels : wheels;
    // cppcheck-suppress knownConditionTrueFalse ; deviation D8 (CODING_RULES.md): n is a run-time value
    for (uint8_t i = 0U; i < n; ++i) {
        const Real p = pressure_Pa[i];
        const bool plausible = is_finite(p) && (p > -kRestPressureMax_Pa) && (p < kRestPressureMax_Pa);
        if (!plausible) {
            bad_samples_[i] = static_cast<uint8_t>(bad_samples_[i] + 1U);
        }
    }
    ticks_ = static_cast<uint8_t>(ticks_ + 1U);
    if (done()) {
        // cppcheck-suppress knownConditionTrueFalse ; deviation D8 (CODING_RULES.md)
        for (uint8_t i = 0U; i < n; ++i) {
            if (bad_samples_[i] >= kBadSamplesToFail) {
                transducer_failed_ = static_cast<uint8_t>(transducer_failed_ | (1U << i));
            }
        }
    }
}

}  // namespace bcu
