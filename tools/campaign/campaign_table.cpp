#include "campaign_table.hpp"

#include "campaign_format.hpp"
#include "scenario/value_text.hpp"

namespace campaign {

int Table::column(const std::string& name) const {
    for (size_t k = 0; k < header.size(); ++k) {
        if (header[k] == name) {
            return static_cast<int>(k);
        }
    }
    return -1;
}

std::vector<std::string> split_row(const std::string& line) {
    std::vector<std::string> f;
    size_t pos = 0;
    for (;;) {
        const size_t c = line.find(',', pos);
        f.push_back(line.substr(pos, c == std::string::npos ? std::string::npos : c - pos));
        if (c == std::string::npos) {
            return f;
        }
        pos = c + 1;
    }
}

std::string join_row(const std::vector<std::string>& fields) {
    std::string s;
    for (size_t k = 0; k < fields.size(); ++k) {
        s += (k ? "," : "") + fields[k];
    }
    return s;
}

bool parse_table(const std::string& path, const std::string& text, bool tolerate_cut_tail, Table& out,
                 std::string& error) {
    Table t;
    size_t pos = 0;
    int line_no = 0;
    while (pos < text.size()) {
        const size_t nl = text.find('\n', pos);
        ++line_no;
        if (nl == std::string::npos && tolerate_cut_tail) {
            break;   // the row being written when the campaign was stopped
        }
        if (nl == std::string::npos) {
            error = path + ":" + std::to_string(line_no) + ": expected a newline at the end of the last row (a cut "
                    "file?), got " + sim::shown(text.substr(pos));
            return false;
        }
        const std::string line = text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
        pos = (nl == std::string::npos) ? text.size() : nl + 1;
        const std::vector<std::string> f = split_row(line);
        const std::string where = path + ":" + std::to_string(line_no) + ": ";
        if (t.header.empty()) {
            if (f.empty() || f[0] != "index") {
                error = where + "expected the runs.csv header (index,seed,law,model,...)";
                return false;
            }
            t.header = f;
            continue;
        }
        int64_t index = 0;
        if (f.size() != t.header.size() || !parse_int(f[0], index) || index < 0) {
            error = where + "expected " + std::to_string(t.header.size()) + " fields starting with a run index, got " +
                    std::to_string(f.size()) + " fields starting with " + sim::shown(f[0]);
            return false;
        }
        t.lines[index] = line_no;
        if (!t.rows.emplace(index, line).second) {
            error = where + "run " + std::to_string(index) + " appears twice";
            return false;
        }
    }
    if (t.header.empty()) {
        error = path + ":1: expected the runs.csv header (index,seed,law,model,...)";
        return false;
    }
    out = t;
    return true;
}

std::string table_text(const Table& t) {
    std::string s = join_row(t.header) + "\n";
    for (const auto& kv : t.rows) {
        s += kv.second + "\n";
    }
    return s;
}

}  // namespace campaign
