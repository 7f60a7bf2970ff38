/* transport: see transport.h. */
#include "transport.h"

#include <lcm/eventlog.h>
#include <stdio.h>
#include <string.h>

#include "bus.h"
#include "bus_auth.h"
#include "bus_filter.h"

#define TX_MAX_SUBS    4096   /* subscriptions of one transport */
#define TX_CHAN_SLOTS  8192   /* channels remembered (open addressing; a power of two) */
#define TX_CHAN_SUBS   6      /* subscriptions remembered per channel; more: matched each time */
#define TX_DEPTH       4      /* publishes from inside a handler, nested */

typedef struct {
    tx_t *t;
    tx_handler_t handler;
    void *user;
    char text[BUS_CHANNEL_LEN];
    int prefix;               /* 1: channels starting with text; 0: exactly text */
} tx_sub_t;

typedef struct {              /* a channel seen: the subscriptions it matches */
    char name[BUS_CHANNEL_LEN];
    int16_t subs[TX_CHAN_SUBS];
    int8_t n;                 /* -1: more than TX_CHAN_SUBS */
    int8_t used;
} tx_chan_t;

struct tx {
    lcm_t *lcm;
    tx_sub_t *subs[TX_MAX_SUBS];   /* each allocated once: LCM keeps a pointer */
    int n_subs;
    tx_chan_t *chans;         /* one process: the dispatch cache */
    void *buf[TX_DEPTH + 1];
    int cap[TX_DEPTH + 1];
    int depth;                /* handlers running (one process) */
    lcm_eventlog_t *log;
    int64_t utime;
    long events;
};

static tx_t *tx_new(lcm_t *lcm)
{
    tx_t *t = calloc(1, sizeof *t);
    if (!t)
        return NULL;
    t->lcm = lcm;
    if (!lcm && !(t->chans = calloc(TX_CHAN_SLOTS, sizeof *t->chans))) {
        free(t);
        return NULL;
    }
    return t;
}

tx_t *tx_lcm(lcm_t *lcm) { return lcm ? tx_new(lcm) : NULL; }
tx_t *tx_inproc(void) { return tx_new(NULL); }
lcm_t *tx_lcm_of(const tx_t *t) { return t->lcm; }

void tx_destroy(tx_t *t)
{
    if (!t)
        return;
    if (t->log)
        lcm_eventlog_destroy(t->log);
    for (int i = 0; i <= TX_DEPTH; i++)
        free(t->buf[i]);
    for (int i = 0; i < t->n_subs; i++)
        free(t->subs[i]);
    free(t->chans);
    free(t);
}

static void on_lcm(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    const tx_sub_t *s = user;
    s->handler(s->user, channel, rb->data, (int)rb->data_size);
}

/* "SIM_TICK" -> exact, "STATUS_R.*" -> prefix; -1 for other patterns. */
static int parse(const char *pattern, tx_sub_t *s)
{
    size_t n = strlen(pattern);
    s->prefix = n >= 2 && !strcmp(pattern + n - 2, ".*");
    if (s->prefix)
        n -= 2;
    if (n == 0 || n >= sizeof s->text || strpbrk(pattern, "[]()|+?\\^$") || memchr(pattern, '.', n) ||
        memchr(pattern, '*', n))
        return -1;
    memcpy(s->text, pattern, n);
    s->text[n] = '\0';
    return 0;
}

static int matches(const tx_sub_t *s, const char *channel)
{
    return s->prefix ? !strncmp(channel, s->text, strlen(s->text)) : !strcmp(channel, s->text);
}

int tx_subscribe(tx_t *t, const char *pattern, tx_handler_t handler, void *user, int queue)
{
    if (t->n_subs == TX_MAX_SUBS)
        return -1;
    tx_sub_t *s = malloc(sizeof *s);
    if (!s)
        return -1;
    *s = (tx_sub_t){ .t = t, .handler = handler, .user = user };
    if (parse(pattern, s)) {
        free(s);
        return -1;
    }
    if (t->lcm) {
        lcm_subscription_t *sub = bus_subscribe(t->lcm, pattern, on_lcm, s);
        if (!sub) {
            free(s);
            return -1;
        }
        if (queue > 0)
            lcm_subscription_set_queue_capacity(sub, queue);
    } else {
        for (int i = 0; i < TX_CHAN_SLOTS; i++)   /* the cache is for the old subscriptions */
            t->chans[i].used = 0;
    }
    t->subs[t->n_subs++] = s;
    return 0;
}

static void deliver_all(tx_t *t, const char *channel, const void *data, int len)
{
    for (int i = 0; i < t->n_subs; i++)
        if (matches(t->subs[i], channel))
            t->subs[i]->handler(t->subs[i]->user, channel, data, len);
}

/* The channel's entry in the dispatch cache (made on first sight), or NULL
 * (a name too long, or the cache full: then matched every time). */
static const tx_chan_t *chan_of(tx_t *t, const char *channel)
{
    uint64_t h = 0xcbf29ce484222325ULL;
    for (const char *p = channel; *p; p++)
        h = (h ^ (unsigned char)*p) * 0x100000001b3ULL;
    size_t len = strlen(channel);
    if (len >= BUS_CHANNEL_LEN)
        return NULL;
    for (unsigned k = 0; k < TX_CHAN_SLOTS / 2; k++) {
        tx_chan_t *c = &t->chans[(h + k) & (TX_CHAN_SLOTS - 1)];
        if (c->used && !strcmp(c->name, channel))
            return c;
        if (!c->used) {
            memcpy(c->name, channel, len + 1);
            c->n = 0;
            for (int i = 0; i < t->n_subs && c->n >= 0; i++)
                if (matches(t->subs[i], channel)) {
                    if (c->n == TX_CHAN_SUBS)
                        c->n = -1;
                    else
                        c->subs[c->n++] = (int16_t)i;
                }
            c->used = 1;
            return c;
        }
    }
    return NULL;
}

int tx_publish(tx_t *t, const char *channel, const void *data, int len)
{
    if (t->lcm)
        return bus_auth_publish(t->lcm, channel, data, (unsigned)len) == 0 ? 0 : -1;   /* signed */
    if (t->log) {
        lcm_eventlog_event_t ev = { .eventnum = t->events, .timestamp = t->utime,
                                    .channellen = (int32_t)strlen(channel), .datalen = len,
                                    .channel = (char *)channel, .data = (void *)data };
        if (lcm_eventlog_write_event(t->log, &ev) == 0)
            t->events++;
    }
    if (t->depth == TX_DEPTH)
        return -1;
    const tx_chan_t *c = chan_of(t, channel);
    t->depth++;
    if (!c || c->n < 0)
        deliver_all(t, channel, data, len);
    else
        for (int k = 0; k < c->n; k++)
            t->subs[c->subs[k]]->handler(t->subs[c->subs[k]]->user, channel, data, len);
    t->depth--;
    return 0;
}

void *tx_buffer(tx_t *t, int n)
{
    int d = t->depth;
    if (n < 0)
        return NULL;
    if (n > t->cap[d]) {
        int cap = n < 4096 ? 4096 : n * 2;
        void *b = realloc(t->buf[d], (size_t)cap);
        if (!b)
            return NULL;
        t->buf[d] = b;
        t->cap[d] = cap;
    }
    return t->buf[d];
}

int tx_log_open(tx_t *t, const char *path)
{
    if (t->lcm || t->log)
        return -1;
    t->log = lcm_eventlog_create(path, "w");
    return t->log ? 0 : -1;
}

void tx_set_utime(tx_t *t, int64_t utime) { t->utime = utime; }
long tx_log_events(const tx_t *t) { return t->events; }
