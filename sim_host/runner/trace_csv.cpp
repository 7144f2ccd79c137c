// trace.csv: one row per tick, every number as printf's %.7g writes it (format_g7: the bytes of the former ostream
// output without its per-number locale and stream machinery), assembled in a buffer that is written in large
// blocks (or returned whole); a long trace's second half is formatted on a second thread.
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <system_error>
#include <thread>

#include "runner/g7_format.hpp"
#include "runner/run_outputs.hpp"

namespace sim {

namespace {

class CsvText {
public:
    // sink == nullptr: the text grows in memory (take(), text()); otherwise it goes to sink in blocks of
    // kBlockBytes. The buffer is not zero-filled: every byte up to len_ is written before it is read.
    CsvText(std::FILE* sink, size_t reserve)
        : sink_(sink), cap_(sink != nullptr ? kBlockBytes : std::max(reserve, kNumberBytes)),
          text_(new char[cap_]) {}
    CsvText& num(double v) {
        room(kNumberBytes);
        len_ = static_cast<size_t>(format_g7(text_.get() + len_, v) - text_.get());
        return *this;
    }
    CsvText& num(uint32_t v) {
        room(kNumberBytes);
        len_ = static_cast<size_t>(std::to_chars(text_.get() + len_, text_.get() + len_ + kNumberBytes, v).ptr -
                                   text_.get());
        return *this;
    }
    CsvText& sep() {
        room(1U);
        text_[len_++] = ',';
        return *this;
    }
    CsvText& put(const std::string& s) {
        room(s.size());
        std::memcpy(text_.get() + len_, s.data(), s.size());
        len_ += s.size();
        return *this;
    }
    std::string take() const { return std::string(text_.get(), len_); }
    const char* data() const { return text_.get(); }
    size_t size() const { return len_; }
    bool flush() {
        const bool ok = len_ == 0U || std::fwrite(text_.get(), 1U, len_, sink_) == len_;
        len_ = 0U;
        return ok && ok_;
    }

private:
    static constexpr size_t kNumberBytes = 32U;    // format_g7's most
    static constexpr size_t kBlockBytes = 65536U;  // one write per block: few page faults, few system calls
    void room(size_t n) {
        if (len_ + n <= cap_) {
            return;
        }
        if (sink_ != nullptr && n <= cap_) {
            ok_ = flush();
            return;
        }
        const size_t cap = 2U * (len_ + n);
        std::unique_ptr<char[]> grown(new char[cap]);
        std::memcpy(grown.get(), text_.get(), len_);
        text_ = std::move(grown);
        cap_ = cap;
    }
    std::FILE* sink_;
    size_t cap_;
    std::unique_ptr<char[]> text_;  // written up to len_, sized ahead
    size_t len_ = 0U;
    bool ok_ = true;
};

// Bytes of one trace row: time and aircraft columns, then 15 per wheel (sizing the buffer once).
constexpr size_t kTraceRowBytes = 80U + 15U * 9U * kMaxBrakedWheels;

void emit_header(const RunResult& r, CsvText& o) {
    o.put("time_s,v_true_mps,v_hat_mps,distance_m,v_ref_mps,mode,alerts,faults");
    for (int i = 0; i < r.wheels; ++i) {
        const std::string p = "w" + std::to_string(i) + "_";
        o.put("," + p + "omega_true_rad_s," + p + "omega_meas_rad_s," + p + "slip_true," + p + "slip_hat," + p +
              "slip_setpoint," + p + "torque_cmd_Nm," + p + "torque_applied_Nm," + p + "psi_true_Nm," + p +
              "psi_hat_Nm," + p + "mu," + p + "mu_peak," + p + "fz_N," + p + "law," + p + "mode," + p + "faults");
    }
    const bool landing = r.landing.landing;
    if (landing) {
        o.put(",lateral_m,heading_deg,nose_steer_deg,rudder_deg,main_gear_load_N,nose_gear_load_N,spoilers_01,"
              "thrust_N,cg_height_m,decel_mps2,wow,autobrake_state");
    }
    o.put("\n");
}

// Rows [begin, end) of the trace.
void emit_rows(const RunResult& r, size_t begin, size_t end, CsvText& o) {
    const bool landing = r.landing.landing;
    for (size_t k = begin; k < end; ++k) {
        const TraceRow& row = r.trace[k];
        o.num(row.time_s).sep().num(row.v_true_mps).sep().num(row.v_hat_mps).sep().num(row.distance_m).sep();
        o.num(row.v_ref_mps).sep().num(static_cast<uint32_t>(row.mode)).sep().num(row.alerts).sep().num(row.faults);
        for (int i = 0; i < r.wheels; ++i) {
            const TraceWheel& w = row.wheel[i];
            for (const float f : {w.omega_true_rad_s, w.omega_meas_rad_s, w.slip_true, w.slip_hat, w.setpoint,
                                  w.torque_cmd_Nm, w.torque_applied_Nm, w.psi_true_Nm, w.psi_hat_Nm, w.mu, w.mu_peak,
                                  w.normal_load_N}) {
                o.sep().num(static_cast<double>(f));
            }
            o.sep().num(static_cast<uint32_t>(w.law)).sep().num(static_cast<uint32_t>(w.mode));
            o.sep().num(static_cast<uint32_t>(w.faults));
        }
        if (landing) {
            const TraceLanding& l = row.landing;
            for (const float f : {l.lateral_m, l.heading_deg, l.steer_deg, l.rudder_deg, l.main_load_N, l.nose_load_N,
                                  l.spoilers_01, l.thrust_N, l.height_m, l.decel_mps2}) {
                o.sep().num(static_cast<double>(f));
            }
            o.sep().num(static_cast<uint32_t>(l.wow)).sep().num(static_cast<uint32_t>(l.autobrake_state));
        }
        o.put("\n");
    }
}

void emit(const RunResult& r, CsvText& o) {
    emit_header(r, o);
    emit_rows(r, 0U, r.trace.size(), o);
}

// Rows from which the text of the second half is worth starting a thread for.
constexpr size_t kSplitRows = 1000U;

}  // namespace

std::string trace_csv(const RunResult& r) {
    CsvText o(nullptr, kTraceRowBytes * (r.trace.size() + 1U));
    emit(r, o);
    return o.take();
}

bool write_trace_csv(const std::string& dir, const RunResult& r, std::string& error) {
    const std::string final_path = dir + "/trace.csv";
    const std::string tmp_path = final_path + ".tmp";
    std::FILE* f = std::fopen(tmp_path.c_str(), "wb");
    if (f == nullptr) {
        error = "cannot write " + tmp_path;
        return false;
    }
    std::setvbuf(f, nullptr, _IONBF, 0U);  // the blocks are large: one write each, no copy through stdio
    CsvText o(f, 0U);
    // The second half of the rows is formatted on another core while this one writes the first half.
    const size_t half = r.trace.size() >= kSplitRows ? r.trace.size() / 2U : r.trace.size();
    CsvText tail(nullptr, kTraceRowBytes * (r.trace.size() - half));
    std::thread tail_worker;
    try {
        tail_worker = std::thread([&r, half, &tail] { emit_rows(r, half, r.trace.size(), tail); });
    } catch (const std::system_error&) {   // no thread: the whole text in line
    }
    emit_header(r, o);
    emit_rows(r, 0U, tail_worker.joinable() ? half : r.trace.size(), o);
    bool written = o.flush();
    if (tail_worker.joinable()) {
        tail_worker.join();
        written = written && std::fwrite(tail.data(), 1U, tail.size(), f) == tail.size();
    }
    const bool ok = (std::fclose(f) == 0) && written;
    if (!ok || std::rename(tmp_path.c_str(), final_path.c_str()) != 0) {
        error = ok ? "cannot rename " + tmp_path + " to " + final_path : "write failed: " + tmp_path;
        std::remove(tmp_path.c_str());
        return false;
    }
    return true;
}

}  // namespace sim
