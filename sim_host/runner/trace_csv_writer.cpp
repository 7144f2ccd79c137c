#include "runner/trace_csv_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "runner/replace_file.hpp"
#include "runner/trace_text.hpp"

namespace sim {

TraceCsvWriter::TraceCsvWriter(const std::string& dir)
    : tmp_path_(dir + "/trace.csv.tmp"),
      final_path_(dir + "/trace.csv"),
      fd_(::open(tmp_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644)),
      chunks_(fd_ >= 0 ? new Chunk[kChunks] : nullptr),
      block_(fd_ >= 0 ? new char[kBlockBytes] : nullptr) {}

TraceCsvWriter::~TraceCsvWriter() {
    stop_formatter();
    if (fd_ >= 0) {
        ::close(fd_);
    }
    if (fd_ >= 0 && !committed_) {
        ::unlink(tmp_path_.c_str());
    }
}

void TraceCsvWriter::begin(int wheels, bool landing) {
    wheels_ = wheels;
    landing_ = landing;
    if (fd_ < 0) {
        return;
    }
    const std::string header = trace_header(wheels, landing);
    if (header.size() > kBlockBytes) {
        write_ok_ = false;
        return;
    }
    std::memcpy(block_.get(), header.data(), header.size());
    block_len_ = header.size();
    try {
        formatter_ = std::thread([this] { format_chunks(); });
    } catch (const std::system_error&) {   // no thread: hand_over() formats in line
    }
}

void TraceCsvWriter::add(const TraceRow& row) {
    if (fd_ < 0) {
        return;
    }
    Chunk& c = chunks_[handed_ % kChunks];
    c.rows[c.n++] = row;
    if (c.n == kChunkRows) {
        hand_over();
    }
}

void TraceCsvWriter::hand_over() {
    if (!formatter_.joinable()) {
        Chunk& c = chunks_[handed_ % kChunks];
        format(c);
        c.n = 0U;
        return;
    }
    std::unique_lock<std::mutex> lock(mutex_);
    ++handed_;
    ready_.notify_one();
    // The next chunk is filled only once the formatter is done with it.
    freed_.wait(lock, [this] { return handed_ - done_ < kChunks; });
    chunks_[handed_ % kChunks].n = 0U;
}

void TraceCsvWriter::format_chunks() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
        ready_.wait(lock, [this] { return done_ < handed_ || closing_; });
        if (done_ == handed_) {
            return;   // closing, every chunk formatted
        }
        const Chunk& c = chunks_[done_ % kChunks];
        lock.unlock();
        format(c);
        lock.lock();
        ++done_;
        freed_.notify_one();
    }
}

void TraceCsvWriter::format(const Chunk& c) {
    for (size_t k = 0; k < c.n; ++k) {
        if (block_len_ + kTraceRowMaxBytes > kBlockBytes) {
            write_block();
        }
        block_len_ = static_cast<size_t>(trace_row_text(block_.get() + block_len_, c.rows[k], wheels_, landing_) -
                                         block_.get());
    }
}

void TraceCsvWriter::write_block() {
    size_t at = 0U;
    while (write_ok_ && at < block_len_) {
        const ssize_t n = ::write(fd_, block_.get() + at, block_len_ - at);
        if (n > 0) {
            at += static_cast<size_t>(n);
        } else if (n < 0 && errno != EINTR) {
            write_ok_ = false;
        }
    }
    block_len_ = 0U;
}

void TraceCsvWriter::stop_formatter() {
    if (formatter_.joinable()) {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            closing_ = true;
        }
        ready_.notify_one();
        formatter_.join();
    }
}

bool TraceCsvWriter::commit(std::string& error) {
    if (fd_ < 0) {
        error = "cannot write " + tmp_path_;
        return false;
    }
    if (chunks_[handed_ % kChunks].n > 0U) {
        hand_over();
    }
    stop_formatter();
    write_block();
    const bool closed = ::close(fd_) == 0;
    fd_ = -1;
    if (!write_ok_ || !closed) {
        error = "write failed: " + tmp_path_;
        ::unlink(tmp_path_.c_str());
        return false;
    }
    committed_ = true;
    return replace_file(tmp_path_, final_path_, error);
}

}  // namespace sim
