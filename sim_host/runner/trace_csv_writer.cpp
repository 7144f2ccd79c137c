#include "runner/trace_csv_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "runner/replace_file.hpp"
#include "runner/trace_text.hpp"
#include "runner/write_fault.hpp"

namespace sim {

namespace {
constexpr size_t kPageBytes = 4096U;

// Writes a byte into every page of [p, p + n): the memory is written before it is read.
void touch(void* p, size_t n) {
    volatile char* const c = static_cast<char*>(p);
    for (size_t k = 0U; k < n; k += kPageBytes) {
        c[k] = 0;
    }
}
}  // namespace

TraceCsvWriter::TraceCsvWriter(const std::string& dir)
    : tmp_path_(dir + "/trace.csv.tmp"),
      final_path_(dir + "/trace.csv"),
      fd_(::open(tmp_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644)) {
    if (fd_ >= 0) {
        block_.reset(new char[kBlockBytes]);
        filling_ = new_chunk();
    }
}

TraceCsvWriter::~TraceCsvWriter() {
    stop_formatter();
    if (fd_ >= 0) {
        ::close(fd_);
        if (!committed_) {
            ::unlink(tmp_path_.c_str());
        }
    }
}

TraceCsvWriter::Chunk* TraceCsvWriter::new_chunk() {
    std::unique_ptr<Chunk> c(new Chunk);   // not zero-filled: rows are written before they are read
    Chunk* const p = c.get();
    const std::lock_guard<std::mutex> lock(mutex_);
    chunks_.push_back(std::move(c));
    return p;
}

void TraceCsvWriter::begin(int wheels, bool landing) {
    if (fd_ < 0 || formatter_.joinable()) {
        return;   // no file, or begun already
    }
    wheels_ = wheels;
    landing_ = landing;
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
    filling_->rows[filling_->n++] = row;
    if (filling_->n == kChunkRows) {
        hand_over();
    }
}

void TraceCsvWriter::hand_over() {
    if (!formatter_.joinable()) {
        format(*filling_);
        filling_->n = 0U;
        return;
    }
    Chunk* next = nullptr;
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        queue_.push_back(filling_);
        if (!free_.empty()) {
            next = free_.back();
            free_.pop_back();
        }
    }
    ready_.notify_one();
    filling_ = (next != nullptr) ? next : new_chunk();   // the formatter is behind: one chunk more, no wait
    filling_->n = 0U;
}

void TraceCsvWriter::format_chunks() {
    // The first touch of each page is a page fault: taken here, beside the closed loop, for the spare chunks
    // and the block (past the header, which is in it already).
    touch(block_.get() + block_len_, kBlockBytes - block_len_);
    for (size_t i = 0U; i < kSpareChunks; ++i) {
        Chunk* const c = new_chunk();
        touch(c, sizeof(Chunk));
        const std::lock_guard<std::mutex> lock(mutex_);
        free_.push_back(c);
    }
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
        ready_.wait(lock, [this] { return queue_head_ < queue_.size() || closing_; });
        if (queue_head_ == queue_.size()) {
            return;   // closing, every chunk formatted
        }
        const Chunk* const c = queue_[queue_head_];
        lock.unlock();
        format(*c);
        lock.lock();
        free_.push_back(queue_[queue_head_++]);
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
    if (filling_->n > 0U) {
        hand_over();
    }
    stop_formatter();
    write_block();
    const bool closed = ::close(fd_) == 0;
    fd_ = -1;
    if (!write_ok_ || !closed || write_fault_injected(final_path_)) {
        error = "write failed: " + tmp_path_;
        ::unlink(tmp_path_.c_str());
        return false;
    }
    committed_ = true;
    return replace_file(tmp_path_, final_path_, error);
}

}  // namespace sim
