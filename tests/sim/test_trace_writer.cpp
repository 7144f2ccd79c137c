// trace.csv streamed by TraceCsvWriter (what bcu_sim writes): the same bytes as printf("%.7g") of every column
// and as the text of the kept rows (trace_csv), for short and long runs, with twin wheels and without, with the
// landing columns; nothing is left behind by a trace that is not committed or cannot be written; replace_file
// puts a file in place of a former one, or none, and leaves a folder in the way alone.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "runner/lockstep_runner.hpp"
#include "runner/replace_file.hpp"
#include "runner/run_outputs.hpp"
#include "runner/trace_csv_writer.hpp"
#include "runner/trace_text.hpp"
#include "scenario/scenario.hpp"
#include "sim/shipped_scenario.hpp"

namespace {

std::string temp_dir() {
    char tmpl[] = "/tmp/bcu_trace_writer.XXXXXX";
    const char* d = ::mkdtemp(tmpl);
    EXPECT_NE(d, nullptr);
    return d != nullptr ? std::string(d) : std::string("/nonexistent");
}

bool exists(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0;
}

std::string read_file(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

void remove_tree(const std::string& dir) {
    for (const char* name : {"trace.csv", "trace.csv.tmp", "a", "a.tmp"}) {
        std::remove((dir + "/" + name).c_str());
    }
    ::rmdir((dir + "/a/sub").c_str());
    ::rmdir((dir + "/a").c_str());
    ::rmdir(dir.c_str());
}

// The reference: printf("%.7g") of each number, the columns in header order.
std::string printf_row(const sim::TraceRow& row, int wheels, bool landing) {
    std::string s;
    char b[64];
    auto g = [&](double v, bool first = false) {
        std::snprintf(b, sizeof b, "%s%.7g", first ? "" : ",", v);
        s += b;
    };
    auto u = [&](unsigned v) {
        std::snprintf(b, sizeof b, ",%u", v);
        s += b;
    };
    g(row.time_s, true);
    g(row.v_true_mps);
    g(row.v_hat_mps);
    g(row.distance_m);
    g(row.v_ref_mps);
    u(row.mode);
    u(row.alerts);
    u(row.faults);
    for (int i = 0; i < wheels; ++i) {
        const sim::TraceWheel& w = row.wheel[i];
        for (const float f : {w.omega_true_rad_s, w.omega_meas_rad_s, w.slip_true, w.slip_hat, w.setpoint,
                              w.torque_cmd_Nm, w.torque_applied_Nm, w.psi_true_Nm, w.psi_hat_Nm, w.mu, w.mu_peak,
                              w.normal_load_N}) {
            g(static_cast<double>(f));
        }
        u(w.law);
        u(w.mode);
        u(w.faults);
    }
    if (landing) {
        const sim::TraceLanding& l = row.landing;
        for (const float f : {l.lateral_m, l.heading_deg, l.steer_deg, l.rudder_deg, l.main_load_N, l.nose_load_N,
                              l.spoilers_01, l.thrust_N, l.height_m, l.decel_mps2}) {
            g(static_cast<double>(f));
        }
        u(l.wow);
        u(l.autobrake_state);
    }
    return s + "\n";
}

// Rows of random values; wheels 2 and 3 repeat wheels 1 and 0 in every other row (a symmetric roll).
std::vector<sim::TraceRow> random_rows(size_t n, uint32_t seed) {
    std::mt19937 g(seed);
    std::uniform_real_distribution<float> f(-3.0e5f, 3.0e5f);
    std::uniform_real_distribution<float> small(-1.0f, 1.0f);
    std::vector<sim::TraceRow> rows(n);
    for (size_t k = 0; k < n; ++k) {
        sim::TraceRow& r = rows[k];
        r = sim::TraceRow{};
        r.time_s = 0.007 * static_cast<double>(k);
        r.v_true_mps = static_cast<double>(f(g));
        r.v_hat_mps = static_cast<double>(small(g));
        r.distance_m = k % 3 == 0 ? 0.0 : static_cast<double>(f(g)) * 1e-3;
        r.v_ref_mps = -0.0;
        r.mode = static_cast<uint8_t>(g() % 5U);
        r.alerts = g();
        r.faults = g() % 7U;
        for (sim::TraceWheel& w : r.wheel) {
            w = sim::TraceWheel{f(g), small(g), small(g) * 1e-6f, small(g), 0.0f, f(g), f(g), f(g), f(g),
                                small(g), small(g), f(g), static_cast<uint8_t>(g() % 3U),
                                static_cast<uint8_t>(g() % 4U), static_cast<uint8_t>(g() % 8U)};
        }
        if (k % 2 == 0) {
            r.wheel[2] = r.wheel[1];
            r.wheel[3] = r.wheel[0];
        }
        r.landing = sim::TraceLanding{small(g), f(g), small(g), small(g), f(g), f(g), small(g), f(g), small(g),
                                      small(g), static_cast<uint8_t>(k % 2U), static_cast<uint8_t>(g() % 6U)};
    }
    return rows;
}

// The file the writer makes of rows (committed), and the commit's result.
std::string streamed(const std::vector<sim::TraceRow>& rows, int wheels, bool landing) {
    const std::string dir = temp_dir();
    std::string error;
    {
        sim::TraceCsvWriter w(dir);
        w.begin(wheels, landing);
        for (const sim::TraceRow& r : rows) {
            w.add(r);
        }
        EXPECT_TRUE(w.commit(error)) << error;
    }
    EXPECT_FALSE(exists(dir + "/trace.csv.tmp"));
    const std::string text = read_file(dir + "/trace.csv");
    remove_tree(dir);
    return text;
}

TEST(TraceWriter, StreamedRowsArePrintfG7OfEveryColumnForAnyNumberOfRows) {
    // Fewer rows than one hand-over, exactly one, one more, and many (the formatter then lags and catches up).
    for (const size_t n : {0U, 1U, 63U, 64U, 65U, 3000U}) {
        for (const int wheels : {1, 4}) {
            for (const bool landing : {false, true}) {
                const std::vector<sim::TraceRow> rows = random_rows(n, static_cast<uint32_t>(n) + 1U);
                std::string expected = sim::trace_header(wheels, landing);
                for (const sim::TraceRow& r : rows) {
                    expected += printf_row(r, wheels, landing);
                }
                ASSERT_EQ(streamed(rows, wheels, landing), expected)
                    << n << " rows, " << wheels << " wheels, landing " << landing;
            }
        }
    }
}

TEST(TraceWriter, StreamedRunIsTheTextOfTheKeptRowsAndTheSameRun) {
    for (const char* file : {"rto_dry.ini", "rto_single_wheel_dry.ini", "landing/split_pilot.ini"}) {
        const sim::Scenario sc = sim_test::shipped_scenario(file);
        const sim::RunResult kept = sim::run_closed_loop(sc, sim::make_host_firmware_step(sc), true);
        const std::string dir = temp_dir();
        std::string error;
        sim::RunResult r;
        {
            sim::TraceCsvWriter w(dir);
            r = sim::run_closed_loop(sc, sim::make_host_firmware_step(sc), w);
            ASSERT_TRUE(w.commit(error)) << error;
        }
        EXPECT_TRUE(r.trace.empty()) << file;
        EXPECT_EQ(r.ticks, kept.ticks) << file;
        EXPECT_EQ(r.stopping_distance_m, kept.stopping_distance_m) << file;
        EXPECT_EQ(r.efficiency_pct, kept.efficiency_pct) << file;
        EXPECT_EQ(read_file(dir + "/trace.csv"), sim::trace_csv(kept)) << file;
        remove_tree(dir);
    }
}

TEST(TraceWriter, TraceNotCommittedLeavesTheFormerFileAndNoPart) {
    const std::string dir = temp_dir();
    { std::ofstream(dir + "/trace.csv") << "former\n"; }
    {
        sim::TraceCsvWriter w(dir);
        w.begin(4, false);
        for (const sim::TraceRow& r : random_rows(200U, 3U)) {
            w.add(r);
        }
    }   // abandoned: the run failed before its outputs were written
    EXPECT_FALSE(exists(dir + "/trace.csv.tmp"));
    EXPECT_EQ(read_file(dir + "/trace.csv"), "former\n");
    remove_tree(dir);
}

TEST(TraceWriter, FolderThatCannotBeWrittenIsReportedAtCommit) {
    sim::TraceCsvWriter w("/nonexistent_bcu_dir");
    w.begin(4, false);
    w.add(sim::TraceRow{});
    std::string error;
    EXPECT_FALSE(w.commit(error));
    EXPECT_EQ(error, "cannot write /nonexistent_bcu_dir/trace.csv.tmp");
}

TEST(ReplaceFile, ReplacesAFormerFileOrNoneAndLeavesAFolderInTheWay) {
    const std::string dir = temp_dir();
    const std::string a = dir + "/a";
    std::string error;
    { std::ofstream(a + ".tmp") << "one"; }
    ASSERT_TRUE(sim::replace_file(a + ".tmp", a, error)) << error;   // nothing there before
    EXPECT_EQ(read_file(a), "one");
    { std::ofstream(a + ".tmp") << "two"; }
    ASSERT_TRUE(sim::replace_file(a + ".tmp", a, error)) << error;   // the former file replaced
    EXPECT_EQ(read_file(a), "two");
    EXPECT_FALSE(exists(a + ".tmp"));
    std::remove(a.c_str());
    ASSERT_EQ(::mkdir(a.c_str(), 0755), 0);
    ASSERT_EQ(::mkdir((a + "/sub").c_str(), 0755), 0);
    { std::ofstream(a + ".tmp") << "three"; }
    EXPECT_FALSE(sim::replace_file(a + ".tmp", a, error));
    EXPECT_EQ(error, "cannot rename " + a + ".tmp to " + a);
    EXPECT_TRUE(exists(a + "/sub"));    // the folder is where it was
    EXPECT_FALSE(exists(a + ".tmp"));   // and the new file is gone
    remove_tree(dir);
}

}  // namespace
