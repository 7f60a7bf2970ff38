/* acks: see acks.h. */
#include "acks.h"

#include "channel.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "msg_sim_ack_lcm.h"   /* generated (proto/msggen.py) */
#include "lockstep.h"
#include "medium.h"
#include "msg_sim_tick.h"
#include "msg_sim_radio_rx.h"
#include "scenario.h"

/* The lockstep messages' [max] counts (lcmtypes/sim_*.lcm, checked by the
 * generated code) are the arena's own limits: a change of one is a build
 * error here until the other follows. */
typedef char lockstep_limits_agree[MSG_SIM_TICK_N_ROBOTS_MAX == SCN_MAX_ROBOTS &&
                                   MSG_SIM_ACK_N_ROBOTS_MAX == SCN_MAX_ROBOTS &&
                                   MSG_SIM_RADIO_RX_N_MASK_MAX == (SCN_MAX_ROBOTS + 15) / 16 &&
                                   MSG_SIM_TICK_N_RADIO_MAX == MEDIUM_MAX_PER_TICK ? 1 : -1];

static part_t *add_part(acks_t *a, const char *name, int robot_index, double period_ms)
{
    part_t *p = &a->parts[a->n_parts++];
    memset(p, 0, sizeof *p);
    snprintf(p->name, sizeof p->name, "%s", name);
    p->robot_index = robot_index;
    p->acked_tick = -1;
    p->period_ms = period_ms;
    return p;
}

/* "R01-R02=1,2;R03=3" into a->owner[]. */
static int parse_owners(acks_t *a, const char *text, char *err, int err_len)
{
    const scenario_t *s = a->scn;
    char buf[2048];
    snprintf(buf, sizeof buf, "%s", text);
    char *save_group = NULL;
    for (char *g = strtok_r(buf, ";", &save_group); g; g = strtok_r(NULL, ";", &save_group)) {
        char *eq = strchr(g, '=');
        if (!eq || eq == g || eq - g >= ACKS_NAME_LEN) {
            snprintf(err, (size_t)err_len, "FTB_ACK_OWNERS: '%s' is not NAME=ID,ID", g);
            return -1;
        }
        *eq = '\0';
        char *save_id = NULL;
        for (char *t = strtok_r(eq + 1, ",", &save_id); t; t = strtok_r(NULL, ",", &save_id)) {
            char *end;
            long id = strtol(t, &end, 10);
            int idx = *end ? -1 : scenario_robot_index(s, (int)id);
            if (idx < 0) {
                snprintf(err, (size_t)err_len, "FTB_ACK_OWNERS: '%s' is not a robot of the scenario", t);
                return -1;
            }
            snprintf(a->owner[idx], ACKS_NAME_LEN, "%s", g);
        }
    }
    for (int i = 0; i < s->n_robots; i++)
        if (!a->owner[i][0]) {
            snprintf(err, (size_t)err_len, "FTB_ACK_OWNERS: no process hosts robot %d", s->robots[i].id);
            return -1;
        }
    a->n_owners = s->n_robots;
    return 0;
}

int acks_init(acks_t *a, const scenario_t *s, int64_t run_id, const char *owners, rejects_t *rejects,
              char *err, int err_len)
{
    memset(a, 0, sizeof *a);
    a->scn = s;
    a->run_id = run_id;
    a->rejects = rejects;
    for (int i = 0; i < s->n_robots; i++) {
        char name[8];
        channel_robot(name, sizeof name, "", s->robots[i].id);
        add_part(a, name, i, s->tick_ms);
    }
    if (s->camera.enabled)   /* the camera emulator acks the ticks its frames fall in */
        add_part(a, "CAMERA", -1, 1000.0 / s->camera.fps);
    /* The command center acts at the robots' status rate: one ack fewer on
     * the bus in most ticks (see host/cc/main.c). */
    add_part(a, "CC", -1, s->status_period_ms);
    return owners && owners[0] ? parse_owners(a, owners, err, err_len) : 0;
}

int acks_all_in(const acks_t *a, int32_t tick, char *missing, size_t len)
{
    int ok = 1;
    size_t at = 0;   /* the names' end: appended there, not searched for (strncat) on every ack */
    missing[0] = '\0';
    for (int i = 0; i < a->n_parts; i++) {
        const part_t *p = &a->parts[i];
        if (lockstep_takes_part(tick, a->scn->tick_ms, p->period_ms) && p->acked_tick != tick) {
            if (at + 1 < len) {
                int n = snprintf(missing + at, len - at, "%s%s", ok ? "" : ", ", p->name);
                at = n < 0 || at + (size_t)n >= len ? len - 1 : at + (size_t)n;
            }
            ok = 0;
        }
    }
    return ok;
}

part_t *acks_part(acks_t *a, const char *name)
{
    for (int i = 0; i < a->n_parts; i++)
        if (strcmp(a->parts[i].name, name) == 0)
            return &a->parts[i];
    return NULL;
}

/* The robots a process named `proc` hosts by its name (no FTB_ACK_OWNERS):
 * Rnn the robot nn, Raa-Rbb the robots aa..bb; *lo > *hi: none. Read once
 * per ack, not once per robot in it. */
static void name_range(const char *proc, int *lo, int *hi)
{
    int used = 0;
    char c;
    if (sscanf(proc, "R%3d%n%c", lo, &used, &c) == 1 && proc[used] == '\0') {
        *hi = *lo;
        return;
    }
    used = 0;
    if (sscanf(proc, "R%3d-R%3d%n", lo, hi, &used) == 2 && used > 0 && proc[used] == '\0')
        return;
    *lo = 1;
    *hi = 0;
}

/* Does the process acking as `proc` (robots lo..hi by its name) host robot index idx? */
static int owns(const acks_t *a, const char *proc, int lo, int hi, int idx)
{
    if (a->n_owners)
        return strcmp(a->owner[idx], proc) == 0;
    int id = a->scn->robots[idx].id;
    return lo <= id && id <= hi;
}

void acks_take(acks_t *a, const char *channel, const void *data, int len, int32_t tick)
{
    ftb_sim_ack_t m;
    char detail[96];
    /* the generated checked decoder: n_robots against the bytes and its
     * limit before lcm-gen's decoder allocates (a trailer is allowed) */
    if (len >= 8 && proto_hash_is(data, MSG_SIM_ACK_HASH_HI, MSG_SIM_ACK_HASH_LO) && !msg_sim_ack_fits(data, len)) {
        snprintf(detail, sizeof detail, "%d bytes", len);
        rejects_add(a->rejects, channel, "robot count out of range or wrong size", detail);
        return;
    }
    if (msg_sim_ack_decode_lcm(&m, data, len) < 0) {
        snprintf(detail, sizeof detail, "%d bytes", len);
        rejects_add(a->rejects, channel, "not a sim_ack_t or truncated", detail);
        return;
    }
    const char *proc = strncmp(channel, "SIM_ACK_", 8) == 0 ? channel + 8 : channel;
    if (m.run_id != a->run_id) {
        snprintf(detail, sizeof detail, "run_id %lld, ours %lld", (long long)m.run_id, (long long)a->run_id);
        rejects_add(a->rejects, channel, "another run_id", detail);
    } else if (m.tick > tick) {
        snprintf(detail, sizeof detail, "tick %d while the arena is at %d", (int)m.tick, (int)tick);
        rejects_add(a->rejects, channel, "tick from the future", detail);
    } else if (m.tick == tick) {
        part_t *named = acks_part(a, proc);
        if (named && named->robot_index < 0) {   /* CAMERA, CC */
            if (m.n_robots > 0) {
                rejects_add(a->rejects, channel, "motor commands from a process hosting no robot", NULL);
            } else {
                named->acked_tick = m.tick;
                named->flags = m.flags;
            }
        }
        int lo = 1, hi = 0;
        if (!a->n_owners && m.n_robots > 0)
            name_range(proc, &lo, &hi);
        for (int k = 0; k < m.n_robots; k++) {
            int idx = scenario_robot_index(a->scn, m.robot_ids[k]);
            const ftb_motor_cmd_t *c = &m.motors[k];
            if (named && named->robot_index < 0)
                break;
            if (idx < 0) {
                snprintf(detail, sizeof detail, "robot %d", m.robot_ids[k]);
                rejects_add(a->rejects, channel, "robot not in the scenario", detail);
            } else if (!owns(a, proc, lo, hi, idx)) {
                snprintf(detail, sizeof detail, "robot %d", m.robot_ids[k]);
                rejects_add(a->rejects, channel, "robot hosted by another process", detail);
            } else if (c->duty_left_permille < -1000 || c->duty_left_permille > 1000 ||
                       c->duty_right_permille < -1000 || c->duty_right_permille > 1000) {
                snprintf(detail, sizeof detail, "robot %d: %d, %d permille", m.robot_ids[k],
                         c->duty_left_permille, c->duty_right_permille);
                rejects_add(a->rejects, channel, "duty out of [-1000, 1000]", detail);
            } else {
                part_t *p = &a->parts[idx];
                p->acked_tick = m.tick;
                p->duty_l = c->duty_left_permille;
                p->duty_r = c->duty_right_permille;
            }
        }
    }
    ftb_sim_ack_t_decode_cleanup(&m);
}
