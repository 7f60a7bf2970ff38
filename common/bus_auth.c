/* bus_auth: see bus_auth.h. Host side only (the firmware never links it). */
#include "bus_auth.h"

#include <errno.h>
#include <fcntl.h>
#include <sodium.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define MAX_ROBOT_ID 255
#define REPLAY_SLOTS 4096          /* (sender, channel) pairs remembered; a power of two */

static struct {
    int keyed;
    uint8_t key[BUS_AUTH_KEY_LEN];
    int64_t run_id;
    char sender[BUS_AUTH_SENDER_LEN + 1];
    char who[32];                  /* the program, for messages ("cc") */
    uint64_t seq;                  /* the last one sent */
    int n_owners;                  /* 0: owners by name */
    char owner[MAX_ROBOT_ID + 1][BUS_AUTH_SENDER_LEN + 1];   /* robot id -> hosting process */
    unsigned char *buf;            /* publish: payload + trailer */
    size_t cap;
    uint64_t last_rx;              /* the last message taken (rx token): repeats of it are no replays */
    uint64_t last_rb_seq;
    char last_rb_sender[BUS_AUTH_SENDER_LEN + 1];
} S;

typedef struct {
    uint64_t pair;                 /* hash of (sender, channel); 0: free */
    uint64_t seq;
} replay_slot_t;
static replay_slot_t replay[REPLAY_SLOTS];

static void put_u64(uint8_t *p, uint64_t v)
{
    for (int i = 7; i >= 0; i--, v >>= 8)
        p[i] = (uint8_t)v;
}

static uint64_t get_u64(const uint8_t *p)
{
    uint64_t v = 0;
    for (int i = 0; i < 8; i++)
        v = v << 8 | p[i];
    return v;
}

static void set_owners(const char *owners)
{
    S.n_owners = 0;
    memset(S.owner, 0, sizeof S.owner);
    for (const char *p = owners; p && *p;) {   /* "R01-R02=1,2;R03=3" */
        const char *eq = strchr(p, '='), *end = strchr(p, ';');
        if (!end)
            end = p + strlen(p);
        if (eq && eq < end && eq - p <= BUS_AUTH_SENDER_LEN) {
            char name[BUS_AUTH_SENDER_LEN + 1];
            memcpy(name, p, (size_t)(eq - p));
            name[eq - p] = '\0';
            for (const char *q = eq + 1; q < end;) {
                char *next;
                long id = strtol(q, &next, 10);
                if (next == q)
                    break;
                if (id >= 1 && id <= MAX_ROBOT_ID) {
                    snprintf(S.owner[id], sizeof S.owner[id], "%s", name);
                    S.n_owners++;
                }
                q = *next == ',' ? next + 1 : next;
            }
        }
        p = *end ? end + 1 : end;
    }
}

void bus_auth_setup(const uint8_t *key, int64_t run_id, const char *sender, const char *owners)
{
    S.keyed = key != NULL;
    if (key)
        memcpy(S.key, key, sizeof S.key);
    S.run_id = run_id;
    snprintf(S.sender, sizeof S.sender, "%s", sender ? sender : "");
    set_owners(owners);
    memset(replay, 0, sizeof replay);
    S.last_rx = 0;
}

int bus_auth_keyed(void) { return S.keyed; }

int bus_auth_init(const char *sender, char *err, size_t err_len)
{
    const char *path = getenv("FTB_RUN_KEY"), *rid = getenv("FTB_RUN_ID");
    int64_t run_id = rid ? strtoll(rid, NULL, 10) : 0;
    if (sodium_init() < 0) {
        snprintf(err, err_len, "libsodium failed to start");
        return -1;
    }
    if (!path || !*path) {
        bus_auth_setup(NULL, run_id, sender, getenv("FTB_ACK_OWNERS"));
        return 0;
    }
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    struct stat st;
    if (fd < 0 || fstat(fd, &st) != 0) {
        snprintf(err, err_len, "FTB_RUN_KEY %s: %s", path, strerror(errno));
        if (fd >= 0)
            close(fd);
        return -1;
    }
    if (st.st_mode & (S_IRWXG | S_IRWXO)) {
        snprintf(err, err_len, "FTB_RUN_KEY %s: mode %03o: others may read it (it must be 0600)", path,
                 (unsigned)(st.st_mode & 0777));
        close(fd);
        return -1;
    }
    char hex[2 * BUS_AUTH_KEY_LEN + 2];
    ssize_t n = read(fd, hex, sizeof hex - 1);
    close(fd);
    uint8_t key[BUS_AUTH_KEY_LEN];
    size_t bin_len = 0;
    if (n < 2 * BUS_AUTH_KEY_LEN)
        n = -1;
    else
        hex[2 * BUS_AUTH_KEY_LEN] = '\0';
    if (n < 0 || sodium_hex2bin(key, sizeof key, hex, 2 * BUS_AUTH_KEY_LEN, NULL, &bin_len, NULL) != 0 ||
        bin_len != sizeof key) {
        snprintf(err, err_len, "FTB_RUN_KEY %s: not %d hex digits", path, 2 * BUS_AUTH_KEY_LEN);
        return -1;
    }
    bus_auth_setup(key, run_id, sender, getenv("FTB_ACK_OWNERS"));
    sodium_memzero(key, sizeof key);
    return 1;
}

void bus_auth_trailer(const uint8_t key[BUS_AUTH_KEY_LEN], int64_t run_id, const char *channel,
                      const char *sender, uint64_t seq, const void *data, size_t len, uint8_t *out)
{
    uint8_t head[8];
    crypto_generichash_state h;
    memcpy(out, BUS_AUTH_MAGIC, 4);
    memset(out + 4, 0, BUS_AUTH_SENDER_LEN);
    memcpy(out + 4, sender, strnlen(sender, BUS_AUTH_SENDER_LEN));
    put_u64(out + 4 + BUS_AUTH_SENDER_LEN, seq);
    crypto_generichash_init(&h, key, BUS_AUTH_KEY_LEN, BUS_AUTH_MAC_LEN);
    crypto_generichash_update(&h, (const uint8_t *)BUS_AUTH_MAGIC, 4);
    put_u64(head, (uint64_t)run_id);
    crypto_generichash_update(&h, head, 8);
    crypto_generichash_update(&h, (const uint8_t *)channel, strlen(channel) + 1);
    crypto_generichash_update(&h, out + 4, BUS_AUTH_SENDER_LEN + 8);
    crypto_generichash_update(&h, data, len);
    crypto_generichash_final(&h, out + 4 + BUS_AUTH_SENDER_LEN + 8, BUS_AUTH_MAC_LEN);
}

int bus_auth_publish(lcm_t *lcm, const char *channel, const void *data, unsigned int len)
{
    return bus_auth_publish_as(lcm, channel, data, len, S.sender);
}

int bus_auth_publish_as(lcm_t *lcm, const char *channel, const void *data, unsigned int len, const char *sender)
{
    if (!S.keyed)
        return lcm_publish(lcm, channel, data, len);
    size_t need = (size_t)len + BUS_AUTH_TRAILER_LEN;
    if (need > S.cap) {
        unsigned char *b = realloc(S.buf, need);
        if (!b)
            return -1;
        S.buf = b;
        S.cap = need;
    }
    memcpy(S.buf, data, len);
    bus_auth_trailer(S.key, S.run_id, channel, sender, ++S.seq, data, len, S.buf + len);
    return lcm_publish(lcm, channel, S.buf, (unsigned int)need);
}

bus_auth_status_t bus_auth_open(const uint8_t key[BUS_AUTH_KEY_LEN], int64_t run_id, const char *channel,
                                const void *data, size_t len, bus_auth_msg_t *msg)
{
    if (len < BUS_AUTH_TRAILER_LEN)
        return BUS_AUTH_UNSIGNED;
    const uint8_t *t = (const uint8_t *)data + len - BUS_AUTH_TRAILER_LEN;
    if (memcmp(t, BUS_AUTH_MAGIC, 4) != 0)
        return BUS_AUTH_UNSIGNED;
    char sender[BUS_AUTH_SENDER_LEN + 1];
    memcpy(sender, t + 4, BUS_AUTH_SENDER_LEN);
    sender[BUS_AUTH_SENDER_LEN] = '\0';
    uint64_t seq = get_u64(t + 4 + BUS_AUTH_SENDER_LEN);
    uint8_t want[BUS_AUTH_TRAILER_LEN];
    bus_auth_trailer(key, run_id, channel, sender, seq, data, len - BUS_AUTH_TRAILER_LEN, want);
    /* the sender field as sent (its padding too) is what was signed */
    if (memcmp(want + 4, t + 4, BUS_AUTH_SENDER_LEN) != 0 ||
        sodium_memcmp(want + BUS_AUTH_TRAILER_LEN - BUS_AUTH_MAC_LEN, t + BUS_AUTH_TRAILER_LEN - BUS_AUTH_MAC_LEN,
                       BUS_AUTH_MAC_LEN) != 0)
        return BUS_AUTH_BAD_MAC;
    msg->payload_len = (int)(len - BUS_AUTH_TRAILER_LEN);
    memcpy(msg->sender, sender, sizeof msg->sender);
    msg->seq = seq;
    return BUS_AUTH_OK;
}

/* The robot nn of a channel "<prefix>nn" (nn 1..255, digits only), else -1. */
static int robot_of(const char *channel, const char *prefix)
{
    size_t n = strlen(prefix);
    if (strncmp(channel, prefix, n) != 0 || !channel[n])
        return -1;
    int id = 0;
    for (const char *p = channel + n; *p; p++) {
        if (*p < '0' || *p > '9' || id > MAX_ROBOT_ID)
            return -1;
        id = id * 10 + (*p - '0');
    }
    return id >= 1 && id <= MAX_ROBOT_ID ? id : -1;
}

/* Does process `sender` host robot id? */
static int hosts(const char *sender, int id)
{
    if (S.n_owners)
        return strcmp(S.owner[id], sender) == 0;
    int a = 0, b = 0, used = 0;   /* by name: Rnn, Raa-Rbb */
    if (sscanf(sender, "R%3d%n", &a, &used) == 1 && !sender[used])
        return a == id;
    used = 0;
    if (sscanf(sender, "R%3d-R%3d%n", &a, &b, &used) == 2 && !sender[used])
        return a <= id && id <= b;
    return 0;
}

static int is_controller(const char *sender) { return strncmp(sender, "CTL_", 4) == 0; }

int bus_auth_owner_ok(const char *channel, const char *sender)
{
    int id;
    if (!strcmp(channel, "SIM_TICK") || !strcmp(channel, "SIM_VALIDATOR"))
        return !strcmp(sender, "ARENA");
    if (!strcmp(channel, "SIM_CONTROL"))
        return !strcmp(sender, "ARENA") || is_controller(sender);
    if (!strncmp(channel, "SIM_ACK_", 8))
        return !strcmp(channel + 8, sender);
    if ((id = robot_of(channel, "STATUS_R")) > 0 || (id = robot_of(channel, "RADIO_R")) > 0)
        return hosts(sender, id);
    if (!strncmp(channel, "STATUS_R", 8) || !strncmp(channel, "RADIO_R", 7))
        return 0;   /* not a robot's channel: nobody owns it */
    if (robot_of(channel, "TASK_R") > 0 || robot_of(channel, "POSE_FIX_R") > 0)
        return !strcmp(sender, "CC");
    if (!strcmp(channel, "FORMATION_CMD"))
        return !strcmp(sender, "CC") || is_controller(sender);
    if (!strcmp(channel, "TASK_REQUEST"))
        return is_controller(sender);
    if (!strncmp(channel, "CAMERA_", 7))
        return !strcmp(sender, "CAMERA") || !strcmp(sender, "TRACKER");
    return 1;
}

static uint64_t pair_hash(const char *sender, const char *channel)
{
    uint64_t h = 0xcbf29ce484222325ULL;
    for (const char *p = sender; *p; p++)
        h = (h ^ (unsigned char)*p) * 0x100000001b3ULL;
    h = (h ^ 0xff) * 0x100000001b3ULL;
    for (const char *p = channel; *p; p++)
        h = (h ^ (unsigned char)*p) * 0x100000001b3ULL;
    return h ? h : 1;
}

bus_auth_status_t bus_auth_accept(const char *channel, const void *data, size_t len, uint64_t rx,
                                  bus_auth_msg_t *msg, char *why, size_t why_len)
{
    if (!S.keyed) {
        msg->payload_len = (int)len;
        msg->sender[0] = '\0';
        msg->seq = 0;
        return BUS_AUTH_OK;
    }
    bus_auth_status_t st = bus_auth_open(S.key, S.run_id, channel, data, len, msg);
    if (st == BUS_AUTH_UNSIGNED) {
        snprintf(why, why_len, "%zu bytes without a trailer", len);
        return st;
    }
    if (st == BUS_AUTH_BAD_MAC) {
        snprintf(why, why_len, "%zu bytes, the MAC does not match this run's key", len);
        return st;
    }
    if (!bus_auth_owner_ok(channel, msg->sender)) {
        snprintf(why, why_len, "from %s, which does not own %s", msg->sender[0] ? msg->sender : "(no name)", channel);
        return BUS_AUTH_NOT_OWNER;
    }
    if (rx && rx == S.last_rx && msg->seq == S.last_rb_seq && !strcmp(msg->sender, S.last_rb_sender))
        return BUS_AUTH_OK;   /* the same message, for another subscription */
    uint64_t pair = pair_hash(msg->sender, channel);
    size_t i = (size_t)(pair & (REPLAY_SLOTS - 1));
    for (size_t probe = 0; probe < REPLAY_SLOTS; probe++, i = (i + 1) & (REPLAY_SLOTS - 1)) {
        replay_slot_t *s = &replay[i];
        if (s->pair == 0)
            s->pair = pair;   /* a new pair: take the slot (seq 0: anything above) */
        if (s->pair != pair)
            continue;
        if (msg->seq <= s->seq) {
            snprintf(why, why_len, "seq %llu from %s, last taken %llu", (unsigned long long)msg->seq,
                     msg->sender, (unsigned long long)s->seq);
            return BUS_AUTH_REPLAYED;
        }
        s->seq = msg->seq;
        S.last_rx = rx;
        S.last_rb_seq = msg->seq;
        memcpy(S.last_rb_sender, msg->sender, sizeof S.last_rb_sender);
        return BUS_AUTH_OK;
    }
    snprintf(why, why_len, "no room to remember sender %s on %s", msg->sender, channel);
    return BUS_AUTH_REPLAYED;
}

const char *bus_auth_reason(bus_auth_status_t st)
{
    switch (st) {
    case BUS_AUTH_OK: return "ok";
    case BUS_AUTH_UNSIGNED: return "unsigned";
    case BUS_AUTH_BAD_MAC: return "bad signature";
    case BUS_AUTH_REPLAYED: return "replayed";
    case BUS_AUTH_NOT_OWNER: return "not the channel's owner";
    }
    return "?";
}

const char *bus_auth_sender(void) { return S.sender; }

const char *bus_auth_who(void) { return S.who[0] ? S.who : S.sender[0] ? S.sender : "bus"; }

int bus_auth_start(const char *sender, const char *who)
{
    char err[256];
    int rc = bus_auth_init(sender, err, sizeof err);
    snprintf(S.who, sizeof S.who, "%s", who);
    if (rc < 0)
        fprintf(stderr, "%s: %s\n", who, err);
    return rc < 0 ? -1 : 0;
}
