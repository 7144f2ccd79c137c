// Simulator speed benchmark (Google Benchmark; a report, not a test): a full aircraft RTO (dry, 70 -> 10 m/s)
// with the host firmware in the loop, on one core. The counter "realtime_x" is simulated seconds per CPU second
// (per wall-clock second for BM_BcuSimWorkDryRto, which uses three threads). Plant-only and single-wheel variants
// separate the plant's share; the minimum-distance reference and the trace text are timed on their own.
//   build/host/tools/bench_sim_speed [--benchmark_min_time=2]
#include <benchmark/benchmark.h>

#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <future>
#include <string>

#include "plant/plant.hpp"
#include "runner/lockstep_runner.hpp"
#include "runner/run_outputs.hpp"
#include "runner/trace_csv_writer.hpp"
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

// The minimum-distance reference of the dry RTO (peak hold, no firmware): its cost beside the closed loop.
void BM_AircraftMinDistance(benchmark::State& state) {
    const sim::Scenario sc = load("rto_dry.ini");
    double sim_s = 0.0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(sim::run_min_distance(sc));
        sim_s += 13.27;   // the closed loop's simulated time (rto_dry), so realtime_x compares with it
    }
    state.counters["realtime_x"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}

// trace.csv text of the dry RTO (1896 ticks, four wheels): what bcu_sim spends on its trace.
void BM_TraceCsvDryRto(benchmark::State& state) {
    const sim::Scenario sc = load("rto_dry.ini");
    const sim::RunResult r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), true);
    size_t bytes = 0;
    for (auto _ : state) {
        const std::string csv = sim::trace_csv(r);
        bytes += csv.size();
        benchmark::DoNotOptimize(csv.data());
    }
    state.SetBytesProcessed(static_cast<int64_t>(bytes));
}

// What bcu_sim rto_dry.ini does after start-up, in process: the closed loop streaming its trace.csv to a file (the
// text made and written on a second thread), the minimum-distance reference beside it on a third, the file put in
// place (real time: the threads overlap).
void BM_BcuSimWorkDryRto(benchmark::State& state) {
    const sim::Scenario sc = load("rto_dry.ini");
    char dir_template[] = "/tmp/bcu_bench_sim_speed.XXXXXX";
    const char* dir = ::mkdtemp(dir_template);
    if (dir == nullptr) {
        std::abort();
    }
    double sim_s = 0.0;
    for (auto _ : state) {
        std::future<double> min_distance = std::async(std::launch::async, [&sc] { return sim::run_min_distance(sc); });
        sim::TraceCsvWriter trace(dir);
        sim::RunResult r = sim::run_closed_loop(sc, sim::make_host_firmware_step(), trace);
        r.min_distance_m = min_distance.get();
        std::string error;
        if (!trace.commit(error)) {
            std::abort();
        }
        sim_s += r.sim_time_s;
    }
    std::remove((std::string(dir) + "/trace.csv").c_str());
    ::rmdir(dir);
    state.counters["realtime_x"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}

BENCHMARK(BM_AircraftRtoWithFirmware)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BcuSimWorkDryRto)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SingleWheelRtoWithFirmware)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AircraftPlantOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AircraftMinDistance)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TraceCsvDryRto)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
