// Table-driven state machines of the supervisor: a transition row is taken when the machine is in its source
// state and its guard bit is set in the tick's guard set; rows are scanned in order, first match wins, at most
// one transition per tick.
#ifndef BCU_SUPERVISOR_TRANSITION_TABLE_HPP
#define BCU_SUPERVISOR_TRANSITION_TABLE_HPP

#include <cstdint>

namespace bcu {

template <typename State>
struct Transition {
    State from;
    uint32_t guard;
    State to;
};

// Returns true (and updates state) when a row fired.
template <typename State, uint32_t N>
bool take_transition(const Transition<State> (&table)[N], const uint32_t guards, State& state) {
    for (uint32_t k = 0U; k < N; ++k) {
        const Transition<State>& t = table[k];
        if ((t.from == state) && ((guards & t.guard) != 0U)) {
            state = t.to;
            return true;
        }
    }
    return false;
}

}  // namespace bcu

#endif  // BCU_SUPERVISOR_TRANSITION_TABLE_HPP
