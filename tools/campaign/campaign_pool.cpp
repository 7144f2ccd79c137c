#include "campaign_pool.hpp"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>

namespace campaign {

namespace {

volatile std::sig_atomic_t g_stop = 0;

void on_stop_signal(int) { g_stop = 1; }

void install_stop_handlers() {
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    struct sigaction old {};
    ::sigaction(SIGINT, nullptr, &old);
    if (old.sa_handler != SIG_IGN) {   // a background job keeps ignoring the terminal's interrupt
        ::sigaction(SIGINT, &sa, nullptr);
    }
    ::sigaction(SIGTERM, &sa, nullptr);
}

// Moves all n bytes with op(fd, p, k) (read or write), across short transfers and interrupts.
template <typename Ptr, typename Op>
bool transfer_all(int fd, Ptr p, size_t n, Op op) {
    while (n > 0U) {
        const ssize_t done = op(fd, p, n);
        if (done < 0 && errno == EINTR) {
            continue;
        }
        if (done <= 0) {
            return false;
        }
        p += done;
        n -= static_cast<size_t>(done);
    }
    return true;
}

bool write_all(int fd, const void* data, size_t n) {
    return transfer_all(fd, static_cast<const char*>(data), n, ::write);
}

bool read_all(int fd, void* data, size_t n) { return transfer_all(fd, static_cast<char*>(data), n, ::read); }

struct Worker {
    pid_t pid = -1;
    int task_fd = -1;     // parent writes run indices
    int result_fd = -1;   // parent reads (length, row)
    int64_t busy = -1;    // index in flight
};

[[noreturn]] void worker_loop(int task_fd, int result_fd, const PoolTasks& tasks) {
    int64_t index = 0;
    while (read_all(task_fd, &index, sizeof index)) {
        const std::string row = tasks.run(index);
        const uint32_t len = static_cast<uint32_t>(row.size());
        if (!write_all(result_fd, &len, sizeof len) || !write_all(result_fd, row.data(), row.size())) {
            break;
        }
    }
    ::_exit(0);
}

bool spawn(Worker& w, const PoolTasks& tasks, const std::vector<Worker>& all, std::string& error) {
    int task[2];
    int result[2];
    if (::pipe(task) != 0 || ::pipe(result) != 0) {
        error = std::string("pipe: ") + std::strerror(errno);
        return false;
    }
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) {
        error = std::string("fork: ") + std::strerror(errno);
        return false;
    }
    if (pid == 0) {
        std::signal(SIGTERM, SIG_DFL);
        std::signal(SIGINT, SIG_DFL);
        for (const Worker& o : all) {   // the other workers' pipe ends are not ours
            if (o.pid > 0) {
                ::close(o.task_fd);
                ::close(o.result_fd);
            }
        }
        ::close(task[1]);
        ::close(result[0]);
        worker_loop(task[0], result[1], tasks);
    }
    ::close(task[0]);
    ::close(result[1]);
    w.pid = pid;
    w.task_fd = task[1];
    w.result_fd = result[0];
    w.busy = -1;
    return true;
}

// Closes a worker's pipes and reaps it; true when it was stopped by an interrupt rather than lost in a run.
bool retire(Worker& w, std::string& why) {
    ::close(w.task_fd);
    ::close(w.result_fd);
    int status = 0;
    while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
    why = WIFSIGNALED(status) ? "worker killed by signal " + std::to_string(WTERMSIG(status))
                              : "worker exited with status " + std::to_string(WEXITSTATUS(status));
    w.pid = -1;
    return WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM);
}

void stop_all(std::vector<Worker>& workers) {
    for (Worker& w : workers) {
        if (w.pid > 0) {
            ::kill(w.pid, SIGKILL);
            std::string why;
            retire(w, why);
        }
    }
}

// Hands the next run of todo to w (busy -1 when none is left); false when the write fails.
bool feed(Worker& w, const std::vector<int64_t>& todo, size_t& next) {
    if (next < todo.size()) {
        w.busy = todo[next++];
        if (!write_all(w.task_fd, &w.busy, sizeof w.busy)) {
            return false;
        }
    } else {
        w.busy = -1;
    }
    return true;
}

// Reads the answer of w's run. A worker that died on its run has the run recorded as crashed and is replaced,
// unless the campaign is being stopped.
PoolResult collect(Worker& w, const PoolTasks& tasks, std::vector<Worker>& workers, std::string& error) {
    uint32_t len = 0;
    std::string row;
    bool ok = read_all(w.result_fd, &len, sizeof len);
    if (ok) {
        row.resize(len);
        ok = read_all(w.result_fd, &row[0], len);
    }
    if (ok) {
        tasks.done(w.busy, row);
        return PoolResult::kDone;
    }
    std::string why;
    const int64_t lost = w.busy;
    if (retire(w, why) || g_stop != 0) {
        return PoolResult::kInterrupted;
    }
    tasks.done(lost, tasks.crashed(lost, why));
    return spawn(w, tasks, workers, error) ? PoolResult::kDone : PoolResult::kError;
}

}  // namespace

PoolResult run_pool(int jobs, const std::vector<int64_t>& todo, const PoolTasks& tasks, std::string& error) {
    std::signal(SIGPIPE, SIG_IGN);   // a dead worker shows as a failed write, not a dead parent
    install_stop_handlers();
    const size_t n = std::max<size_t>(1U, std::min<size_t>(static_cast<size_t>(std::max(jobs, 1)), todo.size()));
    std::vector<Worker> workers(n);
    size_t next = 0;
    size_t finished = 0;
    for (Worker& w : workers) {
        if (!spawn(w, tasks, workers, error)) {
            stop_all(workers);
            return PoolResult::kError;
        }
        feed(w, todo, next);
    }
    std::vector<pollfd> fds(n);
    while (finished < todo.size()) {
        if (g_stop != 0) {
            stop_all(workers);
            return PoolResult::kInterrupted;
        }
        for (size_t k = 0; k < n; ++k) {
            fds[k] = pollfd{workers[k].busy >= 0 ? workers[k].result_fd : -1, POLLIN, 0};
        }
        if (::poll(fds.data(), static_cast<nfds_t>(n), -1) < 0) {
            if (errno == EINTR) {
                continue;
            }
            error = std::string("poll: ") + std::strerror(errno);
            stop_all(workers);
            return PoolResult::kError;
        }
        for (size_t k = 0; k < n; ++k) {
            Worker& w = workers[k];
            if (w.busy < 0 || fds[k].revents == 0) {
                continue;
            }
            const PoolResult collected = collect(w, tasks, workers, error);
            if (collected != PoolResult::kDone) {
                stop_all(workers);
                return collected;
            }
            ++finished;
            if (!feed(w, todo, next)) {
                error = "cannot hand a run to a worker";
                stop_all(workers);
                return PoolResult::kError;
            }
        }
    }
    for (Worker& w : workers) {
        std::string why;
        retire(w, why);
    }
    return PoolResult::kDone;
}

}  // namespace campaign
