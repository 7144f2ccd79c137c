// Simulator speed benchmark (Google Benchmark; a report, not a test): a full aircraft RTO (dry, 70 -> 10 m/s)
// with the host firmware in the loop, on one core. The counter "realtime_x" is simulated seconds per wall-clock
// second. Plant-only and single-wheel variants separate the plant's share.
//   build/host/tools/bench_sim_speed [--benchmark_min_time=2]
#include <benchmark/benchmark.h>

#include <string>

#include "plant/plant.hpp"
#include "runner/lockstep_runner.hpp"
#include "scenario/scenario.hpp"

#ifndef BCU_SOURCE_DIR
#define BCU_SOURCE_DIR "."
#endif

namespace {

sim::Scenario load(const char* file) {
    sim::Scenario sc;
    std::string err;
    if (!sim::load_scenario(std::string(BCU_SOURCE_DIR) + "/sim_host/scenarios/" + file, sc, err)) {
        std::abort();
    }
    return sc;
}

void closed_loop(benchmark::State& state, const char* file) {
    const sim::Scenario sc = load(file);
    double sim_s = 0.0;
    for (auto _ : state) {
        const sim::RunResult r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), false);
        benchmark::DoNotOptimize(r.stopping_distance_m);
        sim_s += r.sim_time_s;
    }
    state.counters["realtime_x"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}

void BM_AircraftRtoWithFirmware(benchmark::State& state) { closed_loop(state, "rto_dry.ini"); }
void BM_SingleWheelRtoWithFirmware(benchmark::State& state) { closed_loop(state, "rto_single_wheel_dry.ini"); }

void BM_AircraftPlantOnly(benchmark::State& state) {
    const sim::Scenario sc = load("rto_dry.ini");
    double sim_s = 0.0;
    for (auto _ : state) {
        auto plant = sim::make_plant(sc.plant);
        for (int i = 0; i < plant->braked_wheels(); ++i) {
            plant->set_valve_command(i, 8.0e6);
        }
        for (int k = 0; k < 2000; ++k) {
            plant->advance(sim::kTick_s);
        }
        sim_s += plant->time_s();
    }
    state.counters["realtime_x"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}

BENCHMARK(BM_AircraftRtoWithFirmware)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SingleWheelRtoWithFirmware)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AircraftPlantOnly)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
