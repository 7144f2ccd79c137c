// Normal / alternate brake path (A320 layout, FAULTS.md "Hydraulic brake system"): the normal (green) path brakes
// through the per-wheel normal servo valves behind the normal selector valve; the BCU shuts that valve, and the
// automatic selector then connects the alternate (yellow) supply, backed by the accumulator, to the per-wheel
// alternate servo valves. The same antiskid runs on either path: each wheel keeps its command, which goes to the
// valve of the active path, and its pressure is read from that path's transducer.
// Changeover (latched, once): a wheel's normal valve suspect (a brake-chain disagreement the transducer does not
// explain), or the normal brake supply low. On alternate: the alternate supply low means the accumulator is the last
// source, and the brake pressure is limited to hyd_accu_only_pressure_max_Pa. Run once per tick before the wheels'
// input checks: a few comparisons, no per-wheel work.
#ifndef BCU_SUPERVISOR_HYDRAULIC_SELECTOR_HPP
#define BCU_SUPERVISOR_HYDRAULIC_SELECTOR_HPP

#include <cstdint>

#include "common/bcu_io.hpp"
#include "common/real.hpp"
#include "config/bcu_params.hpp"
#include "supervisor/supervisor_types.hpp"

namespace bcu {

class HydraulicSelector {
public:
    void reset();
    // Returns true on the changeover tick: the wheel monitors then re-arm on the alternate chains.
    bool update(const HydraulicInput& in, const BcuParams& p);
    // The tick's latched fault word (BcuOutput::faults): a wheel's brake-chain bits start next tick's changeover.
    void note_faults(uint32_t faults) { chain_fault_ = (faults & fault::kBrakeChainAnyWheel) != 0U; }
    bool alternate() const { return alternate_; }
    bool accumulator_only() const;
    // Brake-pressure limit of the active source: p_max, or the accumulator-only limit.
    Real pressure_limit_Pa(const BcuParams& p) const;
    uint8_t faults() const { return faults_; }
    uint32_t alerts() const;

private:
    uint8_t faults_{0U};
    bool alternate_{false};
    bool chain_fault_{false};
    uint16_t normal_low_ticks_{0U};
    uint16_t alternate_low_ticks_{0U};
    uint16_t disagree_ticks_{0U};
};

}  // namespace bcu

#endif  // BCU_SUPERVISOR_HYDRAULIC_SELECTOR_HPP
