// trace.csv streamed while the run goes: the runner hands each tick's row over (TraceSink), rows are passed in
// chunks to a formatter thread that turns them into text and writes it in large blocks, so the text and the
// file are made on a second core beside the closed loop and no run's rows are held in memory (unless the
// formatter falls behind: the closed loop never waits for it, it takes a new chunk). The file is written beside
// its final name and put in place only by commit(): an abandoned or failed trace leaves nothing.
#ifndef SIM_RUNNER_TRACE_CSV_WRITER_HPP
#define SIM_RUNNER_TRACE_CSV_WRITER_HPP

#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "runner/lockstep_runner.hpp"

namespace sim {

class TraceCsvWriter final : public TraceSink {
public:
    // Opens dir/trace.csv.tmp; if that fails, the rows are dropped and commit() says why.
    explicit TraceCsvWriter(const std::string& dir);
    ~TraceCsvWriter() override;   // without commit(): the partial file is removed
    TraceCsvWriter(const TraceCsvWriter&) = delete;
    TraceCsvWriter& operator=(const TraceCsvWriter&) = delete;

    void begin(int wheels, bool landing) override;
    void add(const TraceRow& row) override;
    // The rest of the text written and dir/trace.csv put in place; false with error set.
    bool commit(std::string& error);

private:
    static constexpr size_t kChunkRows = 64U;      // rows per hand-over: few wake-ups of the formatter
    static constexpr size_t kSpareChunks = 3U;     // made ready by the formatter at its start
    static constexpr size_t kBlockBytes = 65536U;  // one write per block: few system calls
    struct Chunk {
        TraceRow rows[kChunkRows];
        size_t n = 0U;
    };

    Chunk* new_chunk();            // owned by chunks_
    void hand_over();              // the chunk being filled to the formatter (or formatted here, without one)
    void format_chunks();          // the formatter thread
    void format(const Chunk& c);   // rows into the block, full blocks to the file
    void write_block();
    void stop_formatter();

    std::string tmp_path_;
    std::string final_path_;
    int fd_ = -1;
    int wheels_ = 0;
    bool landing_ = false;
    bool committed_ = false;
    Chunk* filling_ = nullptr;   // the closed loop's
    // Under mutex_: every chunk, those handed over and not yet formatted (oldest first, from queue_head_), those
    // free to fill, and the formatter's stop.
    std::mutex mutex_;
    std::vector<std::unique_ptr<Chunk>> chunks_;
    std::vector<Chunk*> queue_;
    size_t queue_head_ = 0U;
    std::vector<Chunk*> free_;
    bool closing_ = false;
    std::condition_variable ready_;   // a chunk was handed over, or closing_
    std::thread formatter_;
    // The formatter's own (the closed loop's before the formatter starts and after it stops).
    std::unique_ptr<char[]> block_;   // not zero-filled: written up to block_len_ before it is read
    size_t block_len_ = 0U;
    bool write_ok_ = true;
};

}  // namespace sim

#endif  // SIM_RUNNER_TRACE_CSV_WRITER_HPP
