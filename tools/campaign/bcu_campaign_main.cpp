// bcu_campaign SPEC.ini [--runs N] [--seed S] [--law L] [--jobs J] [--shard K/N] [--out DIR] [--resume] [--no-plots]
// bcu_campaign --merge OUT DIR... [--no-plots]
// Runs a campaign of scenarios drawn from a spec (campaign_spec.hpp), in process on J worker processes, and
// writes runs.csv, campaign.json, worst/ and plots (campaign_outputs.hpp). Run i depends on (seed, i) alone.
// Exit status: 0 campaign complete (failed runs are data: rc and error in runs.csv), 1 I/O or worker-pool
// error or a failed output write (summary in campaign.json "error"; the journal kept), 2 bad command line, spec or
// folder, or a corrupt row in a shard or journal read back, or a merge into one of its inputs (nothing written),
// 130 interrupted (SIGINT, SIGTERM: the finished rows stay in DIR/runs.partial.csv and --resume continues).
#include <fcntl.h>
#include <unistd.h>

#include <climits>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <cstdio>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "campaign_console.hpp"
#include "campaign_format.hpp"
#include "campaign_outputs.hpp"
#include "campaign_pool.hpp"
#include "campaign_row_check.hpp"
#include "campaign_run.hpp"
#include "campaign_spec.hpp"
#include "campaign_stats.hpp"
#include "campaign_table.hpp"
#include "runner/run_outputs.hpp"

namespace {

using campaign::fmt;

const char* const kJournal = "runs.partial.csv";
constexpr int kExitInterrupted = 130;   // the shell's code for a run stopped by SIGINT
constexpr int64_t kJobsMax = 256;         // worker processes
constexpr int64_t kShardsMax = 100000;    // N of --shard K/N

struct Options {
    std::string spec_path, out_dir, law;
    int64_t runs = -1;
    int64_t seed = -1;
    int jobs = 1;
    int shard_k = 0, shard_n = 1;
    bool resume = false, plots = true;
    std::string merge_out;
    std::vector<std::string> merge_dirs;
};

void usage(std::ostream& o) {
    o << "usage: bcu_campaign SPEC.ini [--runs N] [--seed S] [--law slip|baseline] [--jobs J] [--shard K/N] [--out DIR] [--resume] "
         "[--no-plots]\n"
         "       bcu_campaign --merge OUT DIR... [--no-plots]\n";
}

int bad(const std::string& what) {
    std::cerr << "bcu_campaign: " << what << "\n";
    return 2;
}

bool parse_args(int argc, char** argv, Options& o, std::string& error) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const auto given = [&]() { return i + 1 < argc ? "'" + std::string(argv[i + 1]) + "'" : std::string("nothing"); };
        const auto value = [&](int64_t lo, int64_t hi, int64_t& out) {
            if (i + 1 >= argc || !campaign::parse_int(argv[i + 1], out) || out < lo || out > hi) {
                error = a + " needs an integer in [" + fmt(lo) + ", " + fmt(hi) + "], got " + given();
                return false;
            }
            ++i;
            return true;
        };
        const auto folder = [&](std::string& out) {
            if (i + 1 >= argc || argv[i + 1][0] == '-' || argv[i + 1][0] == '\0') {
                error = a + " needs a folder, got " + given() + " (a folder starting with '-': write ./-name)";
                return false;
            }
            out = argv[++i];
            return true;
        };
        int64_t v = 0;
        if (a == "--runs") {
            if (!value(1, campaign::kRunsMax, o.runs)) return false;
        } else if (a == "--seed") {
            if (!value(0, INT64_MAX, o.seed)) return false;
        } else if (a == "--jobs") {
            if (!value(1, kJobsMax, v)) return false;
            o.jobs = static_cast<int>(v);
        } else if (a == "--shard") {
            const std::string s = i + 1 < argc ? argv[++i] : "";
            const size_t slash = s.find('/');
            int64_t k = -1;
            int64_t n = 0;
            if (slash == std::string::npos || !campaign::parse_int(s.substr(0, slash), k) ||
                !campaign::parse_int(s.substr(slash + 1), n) || n < 1 || n > kShardsMax || k < 0 || k >= n) {
                error = "--shard needs K/N with 0 <= K < N <= " + fmt(kShardsMax) + ", got '" + s + "'";
                return false;
            }
            o.shard_k = static_cast<int>(k);
            o.shard_n = static_cast<int>(n);
        } else if (a == "--law") {
            if (i + 1 >= argc) {
                error = "--law needs slip or baseline";
                return false;
            }
            o.law = argv[++i];
        } else if (a == "--out") {
            if (!folder(o.out_dir)) return false;
        } else if (a == "--resume") {
            o.resume = true;
        } else if (a == "--no-plots") {
            o.plots = false;
        } else if (a == "--merge") {
            if (!folder(o.merge_out)) return false;
            while (i + 1 < argc && argv[i + 1][0] != '-') {
                o.merge_dirs.emplace_back(argv[++i]);
            }
            if (o.merge_dirs.empty()) {
                error = "--merge needs OUT and at least one campaign folder";
                return false;
            }
        } else if (!a.empty() && a[0] == '-') {
            error = "unknown option " + a;
            return false;
        } else if (o.spec_path.empty()) {
            o.spec_path = a;
        } else {
            error = "one spec file expected, got a second: " + a;
            return false;
        }
    }
    if (o.merge_out.empty() == o.spec_path.empty()) {
        error = o.spec_path.empty() ? "a spec file or --merge expected" : "--merge takes no spec file";
        return false;
    }
    return true;
}

// Progress on stderr, only when it is a terminal: runs done, runs/s, ETA, failures so far.
class Progress {
public:
    Progress(size_t total) : total_(total), tty_(::isatty(2) != 0), start_(std::chrono::steady_clock::now()) {}
    void row_done(bool failed) {
        ++done_;
        failed_ += failed ? 1U : 0U;
        const double t = elapsed_s();
        if (tty_ && (t - last_ >= 0.25 || done_ == total_)) {
            last_ = t;
            const double rate = t > 0.0 ? static_cast<double>(done_) / t : 0.0;
            const double eta = rate > 0.0 ? static_cast<double>(total_ - done_) / rate : 0.0;
            std::fprintf(stderr, "\rbcu_campaign: %zu/%zu runs, %.1f runs/s, ETA %.0f s, %zu failed   ", done_, total_,
                         rate, eta, failed_);
            if (done_ == total_) {
                std::fprintf(stderr, "\n");
            }
        }
    }
    double elapsed_s() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

private:
    size_t total_, done_ = 0, failed_ = 0;
    bool tty_;
    std::chrono::steady_clock::time_point start_;
    double last_ = -1.0;
};

// runs/campaigns/<name>[/shard-K-of-N] when --out is not given.
std::string campaign_dir(const Options& o, const campaign::Spec& spec) {
    if (!o.out_dir.empty()) {
        return o.out_dir;
    }
    return "runs/campaigns/" + spec.name +
           (o.shard_n > 1 ? "/shard-" + fmt(o.shard_k) + "-of-" + fmt(o.shard_n) : std::string());
}

// With --resume, the finished rows of dir (its journal, else its runs.csv) into done (its header set), each row
// checked; without it, a folder holding an interrupted campaign is refused. False with error set.
bool read_resumed(const campaign::Spec& spec, const campaign::RunInfo& info, const std::string& dir, bool resume,
                  campaign::Table& done, std::string& error) {
    const std::string journal = dir + "/" + kJournal;
    if (!resume) {
        if (campaign::file_exists(journal)) {
            error = dir + " holds an interrupted campaign (" + kJournal + "): --resume continues it";
            return false;
        }
        return true;
    }
    std::string text;
    std::string run_text;
    campaign::RunInfo old;
    if (!campaign::read_file(dir + "/spec.ini", text) || text != spec.text ||
        !campaign::read_file(dir + "/run.ini", run_text) ||
        !campaign::parse_run_ini(dir + "/run.ini", run_text, old, error) ||
        campaign::run_ini_text(old) != campaign::run_ini_text(info)) {
        error = "--resume: " + dir + " does not hold this campaign (spec.ini and run.ini must match the spec, "
                "--runs, --seed and --shard)";
        return false;
    }
    const std::vector<std::string> header = done.header;
    const std::string from = campaign::file_exists(journal) ? journal : dir + "/runs.csv";
    if (campaign::read_file(from, text) && !campaign::parse_table(from, text, true, done, error)) {
        return false;
    }
    if (done.header != header) {
        error = "--resume: " + from + " has other columns than this spec gives";
        return false;
    }
    if (!campaign::check_rows(spec, info, done, from, error)) {
        error = "--resume: " + error;
        return false;
    }
    return true;
}

int run_campaign(const Options& o) {
    campaign::Spec spec;
    std::string error;
    if (!campaign::load_spec(o.spec_path, spec, error)) {
        return bad(error);
    }
    if (o.runs > 0) spec.runs = o.runs;
    if (o.seed >= 0) spec.seed = static_cast<uint64_t>(o.seed);
    if (!o.law.empty()) {
        if (!campaign::law_usable(o.law, error)) {
            return bad("--law: " + error);
        }
        spec.law = o.law;   // every run's law unless the spec samples or fixes [bcu] law
    }
    campaign::RunInfo info{spec.seed, spec.runs, o.shard_k, o.shard_n, spec.law};
    const std::string dir = campaign_dir(o, spec);
    const std::string journal = dir + "/" + kJournal;
    const std::vector<std::string> header = campaign::csv_header(spec);
    campaign::Table done;
    done.header = header;
    if (!read_resumed(spec, info, dir, o.resume, done, error)) {
        return bad(error);
    }
    std::vector<int64_t> todo;
    for (int64_t i = o.shard_k; i < spec.runs; i += o.shard_n) {
        if (done.rows.count(i) == 0U) {
            todo.push_back(i);
        }
    }
    if (campaign::file_exists(dir)) {
        campaign::remove_campaign_outputs(dir);   // a former campaign's figures never stand beside this one's rows
    }
    if (!campaign::make_dirs(dir, error) || !sim::write_file_atomic(dir, "spec.ini", spec.text, error) ||
        !sim::write_file_atomic(dir, "run.ini", campaign::run_ini_text(info), error) ||
        !sim::write_file_atomic(dir, kJournal, campaign::table_text(done), error)) {
        std::cerr << "bcu_campaign: " << error << "\n";
        return 1;
    }
    // The journal gets each row as it finishes, so an interrupted campaign keeps what it has done.
    const int fd = ::open(journal.c_str(), O_WRONLY | O_APPEND);
    if (fd < 0) {
        std::cerr << "bcu_campaign: cannot append to " << journal << "\n";
        return 1;
    }
    const size_t rc_col = static_cast<size_t>(done.column("rc"));
    campaign::RunEngine engine(spec);
    Progress progress(todo.size());
    bool journal_ok = true;
    campaign::PoolTasks tasks;
    tasks.run = [&](int64_t i) { return engine.row(i); };
    tasks.crashed = [&](int64_t i, const std::string& why) { return engine.crashed_row(i, why); };
    tasks.done = [&](int64_t i, const std::string& row) {
        done.rows[i] = row;
        const std::string line = row + "\n";
        journal_ok = journal_ok && ::write(fd, line.data(), line.size()) == static_cast<ssize_t>(line.size());
        progress.row_done(campaign::split_row(row).at(rc_col) != "0");
    };
    const campaign::PoolResult pool = campaign::run_pool(o.jobs, todo, tasks, error);
    ::close(fd);
    if (pool == campaign::PoolResult::kInterrupted) {
        std::cerr << "\nbcu_campaign: interrupted; " << done.rows.size() << " finished runs kept in " << journal
                  << ", --resume continues the campaign\n";
        return kExitInterrupted;
    }
    if (pool == campaign::PoolResult::kError || !journal_ok) {
        std::cerr << "bcu_campaign: " << (journal_ok ? error : "cannot append to " + journal) << "\n";
        return 1;
    }
    const double wall_s = progress.elapsed_s();
    if (!campaign::write_campaign_outputs(dir, spec, done, info, o.plots, error)) {
        std::cerr << "bcu_campaign: " << error << "; the finished runs stay in " << journal
                  << " (--resume writes the outputs again)\n";
        return 1;
    }
    std::remove(journal.c_str());
    std::printf("campaign %s (shard %s): %zu runs in %.2f s (%.1f runs/s, %d jobs)\n", spec.name.c_str(),
                info.shard_text().c_str(), todo.size(), wall_s, wall_s > 0.0 ? static_cast<double>(todo.size()) / wall_s : 0.0,
                o.jobs);
    campaign::print_summary(done, dir);
    return 0;
}

// The input folder of a merge that is its output folder (the same folder by canonical path), or nullptr.
const std::string* merge_input_named_as_output(const Options& o) {
    char out_real[PATH_MAX];
    if (::realpath(o.merge_out.c_str(), out_real) == nullptr) {
        return nullptr;   // no such folder yet: it is none of the inputs
    }
    for (const std::string& d : o.merge_dirs) {
        char in_real[PATH_MAX];
        if (::realpath(d.c_str(), in_real) != nullptr && std::strcmp(in_real, out_real) == 0) {
            return &d;
        }
    }
    return nullptr;
}

// Rebuilds one campaign folder from the folders of its shards: the merged runs.csv is the unsharded one.
int merge_campaigns(const Options& o) {
    campaign::Spec spec;
    campaign::RunInfo info;
    campaign::Table merged;
    std::set<int> shards;
    std::string error;
    if (const std::string* same = merge_input_named_as_output(o)) {
        return bad("--merge: the output folder " + o.merge_out + " is the input folder " + *same +
                   "; expected a new or other folder (the merge would overwrite its own input)");
    }
    for (const std::string& d : o.merge_dirs) {
        std::string spec_text, run_text, csv_text;
        campaign::Spec s;
        campaign::RunInfo ri;
        campaign::Table t;
        if (campaign::file_exists(d + "/" + kJournal)) {
            return bad(d + " is an unfinished campaign (" + kJournal + "): finish it with --resume first");
        }
        if (!campaign::read_file(d + "/spec.ini", spec_text) || !campaign::read_file(d + "/run.ini", run_text) ||
            !campaign::read_file(d + "/runs.csv", csv_text)) {
            return bad(d + " is not a campaign folder (spec.ini, run.ini, runs.csv)");
        }
        if (!campaign::parse_spec(d + "/spec.ini", spec_text, s, error) ||
            !campaign::parse_run_ini(d + "/run.ini", run_text, ri, error) ||
            !campaign::parse_table(d + "/runs.csv", csv_text, false, t, error)) {
            return bad(error);
        }
        s.seed = ri.seed;   // the runs as this folder made them (--seed, --runs, --law over the spec's)
        s.runs = ri.runs;
        s.law = ri.law;
        if (!campaign::check_rows(s, ri, t, d + "/runs.csv", error)) {
            return bad(error);
        }
        if (merged.header.empty()) {
            spec = s;
            info = campaign::RunInfo{ri.seed, ri.runs, 0, 1, ri.law};
            merged.header = t.header;
        } else if (s.text != spec.text || ri.seed != info.seed || ri.runs != info.runs || ri.law != info.law ||
                   t.header != merged.header) {
            return bad(d + " holds another campaign (spec, seed, runs, law or columns differ from " + o.merge_dirs[0] +
                       ")");
        }
        if (ri.shard_n > 1 && !shards.insert(ri.shard_k + 100000 * ri.shard_n).second) {
            return bad(d + ": shard " + ri.shard_text() + " given twice");
        }
        for (const auto& kv : t.rows) {
            if (!merged.rows.emplace(kv.first, kv.second).second) {
                return bad(d + ": run " + fmt(kv.first) + " is in more than one folder");
            }
        }
    }
    for (int64_t i = 0; i < info.runs; ++i) {
        if (merged.rows.count(i) == 0U) {
            return bad("the folders do not hold run " + fmt(i) + " (" + fmt(info.runs - static_cast<int64_t>(merged.rows.size())) +
                       " of " + fmt(info.runs) + " runs missing)");
        }
    }
    if (!campaign::make_dirs(o.merge_out, error) ||
        !sim::write_file_atomic(o.merge_out, "spec.ini", spec.text, error) ||
        !sim::write_file_atomic(o.merge_out, "run.ini", campaign::run_ini_text(info), error) ||
        !campaign::write_campaign_outputs(o.merge_out, spec, merged, info, o.plots, error)) {
        std::cerr << "bcu_campaign: " << error << "\n";
        return 1;
    }
    std::printf("campaign %s: merged %zu folders\n", spec.name.c_str(), o.merge_dirs.size());
    campaign::print_summary(merged, o.merge_out);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    std::string error;
    if (!parse_args(argc, argv, o, error)) {
        usage(std::cerr);
        return bad(error);
    }
    return o.merge_out.empty() ? run_campaign(o) : merge_campaigns(o);
}
