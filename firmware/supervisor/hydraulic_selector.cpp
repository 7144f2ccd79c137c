#include "supervisor/hydraulic_selector.hpp"

#include "supervisor/supervisor_types.hpp"

namespace bcu {

namespace {
uint16_t count_while(const bool cond, const uint16_t n) {
    return cond ? ((n < 0xFFFFU) ? static_cast<uint16_t>(n + 1U) : n) : 0U;
}

// A supply reading below the threshold; a reading outside the transducer's range is neither low nor high (it is
// reported, and judged by nothing). NaN fails both range comparisons, infinities one of them.
bool reads_below(const Real x_Pa, const Real threshold_Pa, const Real high_Pa, const BcuParams& p, bool& bad) {
    const bool ok = (x_Pa >= p.monitor_range_low_Pa) && (x_Pa <= high_Pa);
    bad = bad || !ok;
    return ok && (x_Pa < threshold_Pa);
}

// Every reading in range and above its threshold: nothing to count.
bool all_high(const HydraulicInput& in, const Real high_Pa, const BcuParams& p) {
    return (in.normal_supply_Pa >= p.hyd_supply_low_Pa) && (in.normal_supply_Pa <= high_Pa) &&
           (in.alternate_supply_Pa >= p.hyd_supply_low_Pa) && (in.alternate_supply_Pa <= high_Pa) &&
           (in.accumulator_Pa >= p.hyd_accu_low_Pa) && (in.accumulator_Pa <= high_Pa);
}
}  // namespace

void HydraulicSelector::reset() {
    faults_ = 0U;
    alternate_ = false;
    chain_fault_ = false;
    normal_low_ticks_ = 0U;
    alternate_low_ticks_ = 0U;
    disagree_ticks_ = 0U;
}

bool HydraulicSelector::update(const HydraulicInput& in, const BcuParams& p) {
    const bool brake_chain_fault = chain_fault_;
    if (!in.alternate_installed) {
        return false;  // one-path installation: the normal path whatever happens (a valve fault is metered)
    }
    const Real high_Pa = p.monitor_range_high_ratio * p.pressure_max_Pa;
    if (!alternate_ && !brake_chain_fault && all_high(in, high_Pa, p)) {
        normal_low_ticks_ = 0U;  // the healthy tick: six comparisons
        alternate_low_ticks_ = 0U;
        return false;
    }
    bool bad = false;
    const bool normal_low = reads_below(in.normal_supply_Pa, p.hyd_supply_low_Pa, high_Pa, p, bad);
    const bool alternate_low = reads_below(in.alternate_supply_Pa, p.hyd_supply_low_Pa, high_Pa, p, bad);
    const bool accu_low = reads_below(in.accumulator_Pa, p.hyd_accu_low_Pa, high_Pa, p, bad);
    // On normal a low normal supply is a loss; on alternate the shut selector makes it low, and a supply that
    // stays up says the selector did not move.
    normal_low_ticks_ = count_while(normal_low && !alternate_, normal_low_ticks_);
    disagree_ticks_ = count_while(!normal_low && alternate_, disagree_ticks_);
    alternate_low_ticks_ = count_while(alternate_low, alternate_low_ticks_);
    uint8_t f = faults_;
    f |= (normal_low_ticks_ >= p.hyd_supply_low_ticks) ? hyd_fault::kNormalSupplyLow : 0U;
    f |= (alternate_low_ticks_ >= p.hyd_supply_low_ticks) ? hyd_fault::kAlternateSupplyLow : 0U;
    f |= (disagree_ticks_ >= p.hyd_disagree_ticks) ? hyd_fault::kSelectorDisagree : 0U;
    f |= accu_low ? hyd_fault::kAccumulatorLow : 0U;
    f |= bad ? hyd_fault::kSupplySensor : 0U;
    const bool change = !alternate_ && (brake_chain_fault || ((f & hyd_fault::kNormalSupplyLow) != 0U));
    alternate_ = alternate_ || change;
    faults_ = static_cast<uint8_t>(f | (change ? hyd_fault::kChangeover : 0U));
    return change;
}

bool HydraulicSelector::accumulator_only() const {
    return alternate_ && ((faults_ & hyd_fault::kAlternateSupplyLow) != 0U);
}

Real HydraulicSelector::pressure_limit_Pa(const BcuParams& p) const {
    return accumulator_only() ? min_of(p.hyd_accu_only_pressure_max_Pa, p.pressure_max_Pa) : p.pressure_max_Pa;
}

uint32_t HydraulicSelector::alerts() const {
    if ((faults_ == 0U) && !alternate_) {
        return 0U;
    }
    uint32_t a = alternate_ ? alert::kBrakesAltn : 0U;
    a |= ((faults_ & hyd_fault::kAlternateSupplyLow) != 0U) ? alert::kBrakeSource : 0U;
    a |= ((faults_ & hyd_fault::kAccumulatorLow) != 0U) ? alert::kAccuLow : 0U;
    const uint8_t sys = hyd_fault::kNormalSupplyLow | hyd_fault::kSelectorDisagree | hyd_fault::kSupplySensor;
    a |= ((faults_ & sys) != 0U) ? alert::kBrakeSystem : 0U;
    return a;
}

}  // namespace bcu
