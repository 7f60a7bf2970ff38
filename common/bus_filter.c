/* bus_filter: see bus_filter.h. */
#include "bus_filter.h"

#include <arpa/inet.h>
#include <dirent.h>
#include <ifaddrs.h>
#include <linux/filter.h>
#include <netinet/in.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>

#include "bus.h"
#include "bus_auth.h"

#define LC02        0x4c433032u   /* "LC02": an LCM short message */
#define CHANNEL_AT  16            /* offset of the channel name: UDP header 8, magic 4, sequence 4 */
#define MAX_INSNS   1024          /* our budget (the kernel's is 4096) */

typedef struct {
    char text[BUS_CHANNEL_LEN];
    int prefix;                   /* 1: a channel starting with text, 0: exactly text */
} pattern_t;

/* The process's subscriptions (host side; one bus per process). */
static pattern_t subs[BUS_FILTER_MAX_PATTERNS];
static int n_subs, open_bus, active, sources, attached_open;

/* "SIM_TICK" -> exact, "STATUS_R.*" -> prefix STATUS_R; 0, or -1 if the
 * pattern is another regular expression. */
static int parse(const char *channel, pattern_t *p)
{
    size_t n = strlen(channel);
    int prefix = n >= 2 && !strcmp(channel + n - 2, ".*");
    if (prefix)
        n -= 2;
    if (n == 0 || n >= sizeof p->text)
        return -1;
    for (size_t i = 0; i < n; i++)
        if (!((channel[i] >= 'A' && channel[i] <= 'Z') || (channel[i] >= 'a' && channel[i] <= 'z') ||
              (channel[i] >= '0' && channel[i] <= '9') || channel[i] == '_' || channel[i] == '-'))
            return -1;
    memcpy(p->text, channel, n);
    p->text[n] = '\0';
    p->prefix = prefix;
    return 0;
}

/* Does a pass for b already (b's channels a subset of a's)? */
static int covers(const pattern_t *a, const pattern_t *b)
{
    size_t n = strlen(a->text);
    return a->prefix ? strncmp(a->text, b->text, n) == 0 : !b->prefix && strcmp(a->text, b->text) == 0;
}

/* The patterns to compile: every subscription, exact names folded into
 * their prefix (digits stripped) when there are too many; none covered by
 * another. Returns how many went into out. */
static int effective(pattern_t *out)
{
    int exact = 0, n = 0;
    for (int i = 0; i < n_subs; i++)
        exact += !subs[i].prefix;
    out[n] = (pattern_t){ "LCM_", 1 };   /* LCM's own channels */
    n++;
    for (int i = 0; i < n_subs; i++) {
        pattern_t p = subs[i];
        size_t len = strlen(p.text);
        while (!p.prefix && exact > BUS_FILTER_MAX_EXACT && len > 1 && p.text[len - 1] >= '0' &&
               p.text[len - 1] <= '9')
            len--;
        if (len < strlen(p.text)) {   /* "TASK_R07" -> TASK_R* */
            p.text[len] = '\0';
            p.prefix = 1;
        }
        int dup = 0;
        for (int k = 0; k < n && !dup; k++)
            dup = covers(&out[k], &p);
        if (dup)
            continue;
        for (int k = 0; k < n; k++)   /* drop those the new one covers */
            if (covers(&p, &out[k]))
                out[k--] = out[--n];
        out[n++] = p;
    }
    return n;
}

/* Compare bytes [0, len) of text (len may reach its NUL, which is then
 * matched too) with the packet at CHANNEL_AT, a word at a time (the last
 * one masked); on a mismatch jump to `next` (an absolute index). */
static int emit_match(struct sock_filter *c, int at, const char *text, size_t len, int next)
{
    /* skip the pattern if the packet is too short to hold it: a load past
     * the end would end the program with "drop" */
    size_t words = (len + 3) / 4;
    c[at] = (struct sock_filter)BPF_STMT(BPF_LD | BPF_W | BPF_LEN, 0);
    at++;
    c[at] = (struct sock_filter)BPF_JUMP(BPF_JMP | BPF_JGE | BPF_K, (uint32_t)(CHANNEL_AT + 4 * words), 0,
                                         (uint8_t)(next - at - 1));
    at++;
    for (size_t w = 0; w < words; w++) {
        uint32_t want = 0, mask = 0;
        for (size_t b = 0; b < 4; b++) {
            size_t i = 4 * w + b;
            if (i < len) {
                want |= (uint32_t)(unsigned char)text[i] << (24 - 8 * b);
                mask |= 0xffu << (24 - 8 * b);
            }
        }
        c[at++] = (struct sock_filter)BPF_STMT(BPF_LD | BPF_W | BPF_ABS, (uint32_t)(CHANNEL_AT + 4 * w));
        if (mask != 0xffffffffu)
            c[at++] = (struct sock_filter)BPF_STMT(BPF_ALU | BPF_AND | BPF_K, mask);
        c[at] = (struct sock_filter)BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, want, 0, (uint8_t)(next - at - 1));
        at++;
    }
    return at;
}

/* Instructions emit_match() writes for len bytes. */
static int match_len(size_t len)
{
    size_t words = (len + 3) / 4;
    return (int)(2 + 2 * words + (len % 4 != 0));
}

/* The sources we take packets from: 127.0.0.0/8 and this host's own
 * addresses (a looped-back multicast packet carries its outgoing
 * interface's), plus FTB_BUS_PEERS ("10.231.1.2,10.231.1.1"); n_src -1:
 * FTB_BUS_PEERS=any, every source (the opt-in mode over several hosts). */
#define MAX_SOURCES 32
static uint32_t src[MAX_SOURCES];   /* host order */
static int n_src = -2;              /* -2: not read yet */

static void add_source(uint32_t a)
{
    for (int k = 0; k < n_src; k++)
        if (src[k] == a)
            return;
    if (n_src < MAX_SOURCES)
        src[n_src++] = a;
}

static void read_sources(void)
{
    const char *peers = getenv("FTB_BUS_PEERS");
    n_src = 0;
    if (peers && !strcmp(peers, "any")) {
        n_src = -1;
        return;
    }
    struct ifaddrs *ifs = NULL;
    if (getifaddrs(&ifs) == 0) {
        for (struct ifaddrs *i = ifs; i; i = i->ifa_next)
            if (i->ifa_addr && i->ifa_addr->sa_family == AF_INET)
                add_source(ntohl(((const struct sockaddr_in *)(const void *)i->ifa_addr)->sin_addr.s_addr));
        freeifaddrs(ifs);
    }
    char buf[512];
    snprintf(buf, sizeof buf, "%s", peers ? peers : "");
    for (char *t = strtok(buf, ", "); t; t = strtok(NULL, ", ")) {
        struct in_addr a;
        if (inet_pton(AF_INET, t, &a) == 1)
            add_source(ntohl(a.s_addr));
        else
            fprintf(stderr, "bus: FTB_BUS_PEERS: '%s' is not an IPv4 address: ignored\n", t);
    }
}

/* The source check: an IPv4 source of ours -> on to `at + len`, else drop. */
static int emit_sources(struct sock_filter *c, int at)
{
    if (n_src < 0)
        return at;
    int start = at, len = 1 + n_src + 3;   /* load, one test per address, mask, 127/8, drop */
    c[at++] = (struct sock_filter)BPF_STMT(BPF_LD | BPF_W | BPF_ABS, (uint32_t)(SKF_NET_OFF + 12));
    for (int k = 0; k < n_src; k++, at++)
        c[at] = (struct sock_filter)BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, src[k], (uint8_t)(start + len - at - 1), 0);
    c[at++] = (struct sock_filter)BPF_STMT(BPF_ALU | BPF_AND | BPF_K, 0xff000000u);
    c[at] = (struct sock_filter)BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, 0x7f000000u, 1, 0);
    at++;
    c[at++] = (struct sock_filter)BPF_STMT(BPF_RET | BPF_K, 0);   /* another host: drop */
    return at;
}

/* The program: a source that is not ours -> drop (unless FTB_BUS_PEERS=any);
 * then, if channels: not LC02 -> pass; a pattern matches -> pass; else
 * drop (channels 0: pass). Returns its length, or -1 if it would not fit. */
static int compile(struct sock_filter *c, int max, int channels)
{
    static pattern_t pats[BUS_FILTER_MAX_PATTERNS + 1];
    if (n_src == -2)
        read_sources();
    int n = channels ? effective(pats) : 0, len = 3 + (n_src < 0 ? 0 : 4 + n_src);
    for (int k = 0; k < n; k++)
        len += match_len(strlen(pats[k].text) + !pats[k].prefix) + 1;
    len += 1;
    if (len > max)
        return -1;
    int at = emit_sources(c, 0);
    if (!channels) {
        c[at++] = (struct sock_filter)BPF_STMT(BPF_RET | BPF_K, 0xffffffffu);
        return at;
    }
    c[at++] = (struct sock_filter)BPF_STMT(BPF_LD | BPF_W | BPF_ABS, 8);
    c[at++] = (struct sock_filter)BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, LC02, 1, 0);
    c[at++] = (struct sock_filter)BPF_STMT(BPF_RET | BPF_K, 0xffffffffu);   /* not a short message: pass */
    for (int k = 0; k < n; k++) {
        size_t l = strlen(pats[k].text) + !pats[k].prefix;   /* an exact name matches its NUL too */
        int next = at + match_len(l) + 1;
        at = emit_match(c, at, pats[k].text, l, next);
        c[at++] = (struct sock_filter)BPF_STMT(BPF_RET | BPF_K, 0xffffffffu);   /* matched: pass */
    }
    c[at++] = (struct sock_filter)BPF_STMT(BPF_RET | BPF_K, 0);               /* no pattern: drop */
    return at;
}

/* Attach prog (or detach with prog NULL) to LCM's receive socket(s). */
static int attach(const struct sock_fprog *prog)
{
    int done = 0;
    DIR *d = opendir("/proc/self/fd");
    if (!d)
        return 0;
    struct dirent *ent;
    while ((ent = readdir(d))) {
        int fd = atoi(ent->d_name), type = 0, reuse = 0;
        socklen_t len = sizeof type, rlen = sizeof reuse;
        struct sockaddr_in a;
        socklen_t alen = sizeof a;
        if (ent->d_name[0] < '0' || ent->d_name[0] > '9' || fd == dirfd(d) ||
            getsockopt(fd, SOL_SOCKET, SO_TYPE, &type, &len) || type != SOCK_DGRAM ||
            getsockname(fd, (struct sockaddr *)&a, &alen) || a.sin_family != AF_INET || a.sin_port == 0 ||
            getsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &reuse, &rlen) || !reuse)
            continue;
        if (prog)
            done += setsockopt(fd, SOL_SOCKET, SO_ATTACH_FILTER, prog, sizeof *prog) == 0;
        else
            done += setsockopt(fd, SOL_SOCKET, SO_DETACH_FILTER, &reuse, sizeof reuse) == 0;   /* any int */
    }
    closedir(d);
    return done;
}

typedef struct {
    lcm_msg_handler_t handler;
    void *user;
} checked_t;

static bus_drop_hook_t drop_hook;
static void *drop_user;

void bus_set_drop_hook(bus_drop_hook_t hook, void *user)
{
    drop_hook = hook;
    drop_user = user;
}

/* Every subscription's first step: the signature, owner and replay check
 * (bus_auth.h); the handler gets the payload alone. */
static void on_checked(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    const checked_t *c = user;
    bus_auth_msg_t m;
    char why[160];
    uint64_t rx = (uint64_t)rb->recv_utime ^ ((uint64_t)(uintptr_t)rb->data << 20);
    bus_auth_status_t st = bus_auth_accept(channel, rb->data, rb->data_size, rx, &m, why, sizeof why);
    if (st != BUS_AUTH_OK) {
        if (drop_hook) {
            drop_hook(drop_user, channel, bus_auth_reason(st), why);
        } else {
            char text[200];
            snprintf(text, sizeof text, "%s: %s", bus_auth_reason(st), why);
            bus_reject(bus_auth_who(), channel, text);
        }
        return;
    }
    lcm_recv_buf_t payload = *rb;
    payload.data_size = (uint32_t)m.payload_len;
    c->handler(&payload, channel, c->user);
}

lcm_subscription_t *bus_subscribe(lcm_t *lcm, const char *channel, lcm_msg_handler_t handler, void *user)
{
    /* the (handler, user) pairs live as long as the process: one entry each, reused by a
     * subscription of the same pair (another channel, or a bus made again) */
    static checked_t pairs[4 * BUS_FILTER_MAX_PATTERNS];
    static int n_pairs;
    checked_t *c = NULL;
    for (int k = 0; k < n_pairs && !c; k++)
        if (pairs[k].handler == handler && pairs[k].user == user)
            c = &pairs[k];
    if (!c && n_pairs == (int)(sizeof pairs / sizeof pairs[0]))
        return NULL;
    if (!c) {
        c = &pairs[n_pairs++];
        *c = (checked_t){ handler, user };
    }
    lcm_subscription_t *s = lcm_subscribe(lcm, channel, on_checked, c);
    const char *e = getenv("FTB_BUS_FILTER");
    if (!s || lcm_get_fileno(lcm) < 0)
        return s;
    if (e && !strcmp(e, "0"))
        open_bus = 1;          /* channels off by request; the source check stays */
    pattern_t p;
    if (!open_bus && parse(channel, &p) == 0)
        for (int k = 0; k < n_subs; k++)
            if (covers(&subs[k], &p))
                return s;      /* already passed (another robot's FORMATION_CMD) */
    if (!open_bus && (n_subs == BUS_FILTER_MAX_PATTERNS || parse(channel, &subs[n_subs]) < 0))
        open_bus = 1;          /* a pattern we cannot compile: every channel passes */
    else if (!open_bus)
        n_subs++;
    else if (attached_open)
        return s;              /* the source check alone is on already */
    static struct sock_filter code[MAX_INSNS];
    int n = open_bus ? -1 : compile(code, MAX_INSNS, 1);
    if (n < 0) {
        open_bus = 1;
        n = compile(code, MAX_INSNS, 0);
    }
    struct sock_fprog prog = { (unsigned short)n, code };
    int done = attach(&prog) > 0;
    active = done && !open_bus;
    sources = done && n_src >= 0;
    attached_open = done && open_bus;
    return s;
}

int bus_filter_sources(void)
{
    return sources;
}

int bus_filter_active(void)
{
    return active;
}
