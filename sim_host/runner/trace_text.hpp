// The text of trace.csv, row by row: the header of a run's columns and one tick's row, every number as printf's
// %.7g writes it (format_g7). Shared by the in-memory text (trace_csv) and the streaming file (TraceCsvWriter).
#ifndef SIM_RUNNER_TRACE_TEXT_HPP
#define SIM_RUNNER_TRACE_TEXT_HPP

#include <cstddef>
#include <string>

#include "runner/lockstep_runner.hpp"

namespace sim {

// Numbers in a row at most: time and aircraft columns, 15 per wheel, the landing columns.
constexpr size_t kTraceRowNumbers = 8U + 15U * static_cast<size_t>(kMaxBrakedWheels) + 12U;
// Bytes a row may need, with each number's separator (format_g7 writes at most 32 bytes) and the newline.
constexpr size_t kTraceRowMaxBytes = kTraceRowNumbers * 33U + 1U;

std::string trace_header(int wheels, bool landing);
// Writes the row at out (room for kTraceRowMaxBytes) and returns the end of its text.
char* trace_row_text(char* out, const TraceRow& row, int wheels, bool landing);

}  // namespace sim

#endif  // SIM_RUNNER_TRACE_TEXT_HPP
