// runs.csv as a table: parsing (also of an interrupted campaign's journal, whose last line may be cut), rows
// by index, and the one way a table is written back, so that merged and unsharded campaigns give the same bytes.
#ifndef TOOLS_CAMPAIGN_CAMPAIGN_TABLE_HPP
#define TOOLS_CAMPAIGN_CAMPAIGN_TABLE_HPP

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace campaign {

struct Table {
    std::vector<std::string> header;
    std::map<int64_t, std::string> rows;   // index -> the row's line (no newline), sorted by index
    std::map<int64_t, int> lines;           // index -> its line number in the file it was parsed from

    int column(const std::string& name) const;   // -1 when absent
};

// Splits one row into its fields (runs.csv fields never hold separators: csv_safe).
std::vector<std::string> split_row(const std::string& line);

// Parses runs.csv text. Rows must have the header's field count and a unique integer index, and the text must
// end with a newline; with tolerate_cut_tail a last line without its newline (a killed campaign) is dropped
// instead of being an error. The figures of each row are checked by check_rows (campaign_row_check.hpp).
bool parse_table(const std::string& path, const std::string& text, bool tolerate_cut_tail, Table& out,
                 std::string& error);
std::string table_text(const Table& t);
std::string join_row(const std::vector<std::string>& fields);

}  // namespace campaign

#endif  // TOOLS_CAMPAIGN_CAMPAIGN_TABLE_HPP
