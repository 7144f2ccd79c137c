// PIL options: defaults from the build tree and the environment, their resolution for a run, and the checks a run
// makes before anything is written (the image and QEMU exist).
#include <unistd.h>

#include <cstdlib>
#include <sstream>
#include <string>

#include "link/firmware_link.hpp"

namespace sim {

namespace {

std::string env_value(const char* name, const std::string& fallback) {
    const char* v = std::getenv(name);
    return (v != nullptr && v[0] != '\0') ? std::string(v) : fallback;
}

// An executable named without a '/' is looked up on PATH, as execvp does.
bool executable_found(const std::string& name) {
    if (name.find('/') != std::string::npos) {
        return ::access(name.c_str(), X_OK) == 0;
    }
    std::istringstream path(env_value("PATH", "/usr/bin:/bin"));
    std::string dir;
    while (std::getline(path, dir, ':')) {
        const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + name;
        if (::access(candidate.c_str(), X_OK) == 0) {
            return true;
        }
    }
    return false;
}

}  // namespace

std::string pil_board_of_image(const std::string& image_path) {
    const size_t slash = image_path.find_last_of('/');
    const std::string name = image_path.substr(slash == std::string::npos ? 0U : slash + 1U);
    for (const char* board : {"an385", "an386", "an500"}) {
        if (name.find(std::string("_") + board + ".elf") != std::string::npos) {
            return board;
        }
    }
    return "";
}

PilOptions default_pil_options() {
    PilOptions o;
    o.qemu_path = env_value("BCU_QEMU", "qemu-system-arm");
    o.image_path = env_value("BCU_PIL_IMAGE", BCU_PIL_DEFAULT_IMAGE);
    o.plugin_path = BCU_PIL_DEFAULT_PLUGIN;
    return o;
}

PilOptions resolve_pil_options(const PilOptions& options) {
    PilOptions o = options;
    const PilOptions d = default_pil_options();
    if (o.qemu_path.empty()) {
        o.qemu_path = d.qemu_path;
    }
    if (o.image_path.empty()) {
        o.image_path = (o.transport == PilTransport::kUart)
                           ? env_value("BCU_PIL_UART_IMAGE", BCU_PIL_DEFAULT_UART_IMAGE)
                           : d.image_path;
    }
    if (o.plugin_path.empty()) {
        o.plugin_path = d.plugin_path;
    }
    // The default machine follows a bcu_pil_<board>.elf image of another board (the cortex-m3 preset's an385).
    const std::string board = pil_board_of_image(o.image_path);
    if ((o.machine == PilOptions{}.machine) && !board.empty()) {
        o.machine = "mps2-" + board;
    }
    return o;
}

bool pil_preflight(const PilOptions& options, std::string& error) {
    const PilOptions o = resolve_pil_options(options);
    if (::access(o.image_path.c_str(), R_OK) != 0) {
        error = "PIL image not found: " + o.image_path +
                " (build it: cmake --preset cortex-m4f && cmake --build --preset cortex-m4f, or set BCU_PIL_IMAGE)";
        return false;
    }
    if (!executable_found(o.qemu_path)) {
        error = "QEMU not found: " + o.qemu_path + " (install qemu-system-arm, or set BCU_QEMU)";
        return false;
    }
    if (o.insn_report && ::access(o.plugin_path.c_str(), R_OK) != 0) {
        error = "QEMU instruction-count plugin not found: " + o.plugin_path + " (or run with --no-insn)";
        return false;
    }
    return true;
}

}  // namespace sim
