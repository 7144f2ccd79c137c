/*
 * QEMU TCG plugin: counts the guest instructions executed per BCU tick, deterministically (independent of host
 * speed and of -icount): every translated instruction adds 1 to a counter inline; the first instruction of the
 * marker functions (begin=, end= symbol names, default bcu_tick_begin / bcu_tick_end) snapshots it. One line per
 * tick, the instructions from the entry of begin to the entry of end, is written to out= as soon as the tick ends.
 *
 *   -plugin libbcu_insn_count.so,begin=bcu_tick_begin,end=bcu_tick_end,out=insns.txt
 */
#include <fcntl.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "qemu_plugin_api.h"

QEMU_PLUGIN_EXPORT int qemu_plugin_version = BCU_QEMU_PLUGIN_ABI_VERSION;

static uint64_t g_insns;
static uint64_t g_begin;
static int g_in_tick;
static int g_out_fd = -1;
static uint64_t g_ticks;
static char g_begin_name[128] = "bcu_tick_begin";
static char g_end_name[128] = "bcu_tick_end";

static void on_begin(unsigned int vcpu, void *udata) {
    (void)vcpu;
    (void)udata;
    g_begin = g_insns;
    g_in_tick = 1;
}

static void on_end(unsigned int vcpu, void *udata) {
    char line[32];
    (void)vcpu;
    (void)udata;
    if (!g_in_tick) {
        return;
    }
    g_in_tick = 0;
    ++g_ticks;
    const int n = snprintf(line, sizeof(line), "%" PRIu64 "\n", g_insns - g_begin);
    if (g_out_fd >= 0 && n > 0) {
        ssize_t w = write(g_out_fd, line, (size_t)n);
        (void)w;
    }
}

static int is_entry(const struct qemu_plugin_tb *tb, size_t i, const char *name) {
    const char *sym = qemu_plugin_insn_symbol(qemu_plugin_tb_get_insn(tb, i));
    if (sym == NULL || strcmp(sym, name) != 0) {
        return 0;
    }
    if (i == 0) {
        return 1;
    }
    /* Inside the same function as the previous instruction: not its entry. */
    const char *prev = qemu_plugin_insn_symbol(qemu_plugin_tb_get_insn(tb, i - 1));
    return prev == NULL || strcmp(prev, name) != 0;
}

static void on_tb_trans(qemu_plugin_id_t id, struct qemu_plugin_tb *tb) {
    const size_t n = qemu_plugin_tb_n_insns(tb);
    (void)id;
    for (size_t i = 0; i < n; ++i) {
        struct qemu_plugin_insn *insn = qemu_plugin_tb_get_insn(tb, i);
        qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &g_insns, 1);
        if (is_entry(tb, i, g_begin_name)) {
            qemu_plugin_register_vcpu_insn_exec_cb(insn, on_begin, QEMU_PLUGIN_CB_NO_REGS, NULL);
        } else if (is_entry(tb, i, g_end_name)) {
            qemu_plugin_register_vcpu_insn_exec_cb(insn, on_end, QEMU_PLUGIN_CB_NO_REGS, NULL);
        }
    }
}

static void on_plugin_exit(qemu_plugin_id_t id, void *udata) {
    char line[96];
    (void)id;
    (void)udata;
    snprintf(line, sizeof(line), "bcu_insn_count: %" PRIu64 " ticks, %" PRIu64 " instructions in all\n", g_ticks,
             g_insns);
    qemu_plugin_outs(line);
    if (g_out_fd >= 0) {
        close(g_out_fd);
    }
}

static void copy_arg(char *dst, size_t size, const char *value) {
    strncpy(dst, value, size - 1);
    dst[size - 1] = '\0';
}

QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info, int argc, char **argv) {
    const char *out = NULL;
    (void)info;
    for (int i = 0; i < argc; ++i) {
        if (strncmp(argv[i], "begin=", 6) == 0) {
            copy_arg(g_begin_name, sizeof(g_begin_name), argv[i] + 6);
        } else if (strncmp(argv[i], "end=", 4) == 0) {
            copy_arg(g_end_name, sizeof(g_end_name), argv[i] + 4);
        } else if (strncmp(argv[i], "out=", 4) == 0) {
            out = argv[i] + 4;
        } else {
            fprintf(stderr, "bcu_insn_count: unknown argument %s\n", argv[i]);
            return -1;
        }
    }
    if (out != NULL) {
        g_out_fd = open(out, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        if (g_out_fd < 0) {
            fprintf(stderr, "bcu_insn_count: cannot open %s\n", out);
            return -1;
        }
    }
    qemu_plugin_register_vcpu_tb_trans_cb(id, on_tb_trans);
    qemu_plugin_register_atexit_cb(id, on_plugin_exit, NULL);
    return 0;
}
