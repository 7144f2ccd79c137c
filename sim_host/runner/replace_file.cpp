#include "runner/replace_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>

namespace sim {

bool replace_file(const std::string& tmp_path, const std::string& final_path, std::string& error) {
#ifdef RENAME_EXCHANGE
    // The former file is swapped out and then unlinked: a rename over it would make ext4 (auto_da_alloc) write
    // the new file back inside the rename call, which takes longer than writing the file did.
    if (::renameat2(AT_FDCWD, tmp_path.c_str(), AT_FDCWD, final_path.c_str(), RENAME_EXCHANGE) == 0) {
        if (::unlink(tmp_path.c_str()) == 0) {
            return true;
        }
        // What was swapped out cannot be unlinked (a folder): back as it was, and the error a rename gives.
        ::renameat2(AT_FDCWD, tmp_path.c_str(), AT_FDCWD, final_path.c_str(), RENAME_EXCHANGE);
    }
#endif
    // No former file (or no exchange on this file system): a plain rename.
    if (std::rename(tmp_path.c_str(), final_path.c_str()) != 0) {
        error = "cannot rename " + tmp_path + " to " + final_path;
        std::remove(tmp_path.c_str());
        return false;
    }
    return true;
}

}  // namespace sim
