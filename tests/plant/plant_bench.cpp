// Wall-clock cost of the aircraft plant per 7 ms tick: repeated 40 s runs with modulated brake commands; prints
// the best and the median run (the best is the least disturbed by other load on the machine).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "plant/plant.hpp"

int main(int argc, char** argv) {
    const int runs = argc > 1 ? std::atoi(argv[1]) : 20;
    const int ticks = 5714;  // 40 s
    std::vector<double> us(static_cast<size_t>(runs));
    for (int r = 0; r < runs; ++r) {
        sim::PlantConfig c;
        c.model = sim::PlantConfig::Model::kAircraft;
        c.mass_kg = 64500.0;
        c.runway = {sim::RunwaySegment{0.0, sim::RunwayCondition::kDry},
                    sim::RunwaySegment{220.0, sim::RunwayCondition::kVeryWet}};
        auto p = sim::make_plant(c);
        p->mark_brake_onset();
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < ticks; ++i) {
            for (int w = 0; w < 4; ++w) p->set_valve_command(w, 6.0e6 + 2.0e6 * std::sin(0.05 * i + w));
            p->advance(0.007);
        }
        us[static_cast<size_t>(r)] =
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / ticks;
    }
    std::sort(us.begin(), us.end());
    std::printf("aircraft plant: best %.2f us, median %.2f us per 7 ms tick (%.0fx / %.0fx real time)\n", us.front(),
                us[us.size() / 2], 7000.0 / us.front(), 7000.0 / us[us.size() / 2]);
    return 0;
}
