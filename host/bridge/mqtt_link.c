/* mqtt_link: see mqtt_link.h. */
#include "mqtt_link.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

double mqtt_wall_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

static int read_cred(const char *path, char *user, char *pass, size_t cap)
{
    FILE *f = fopen(path, "r");
    int ok = f && fgets(user, (int)cap, f) && fgets(pass, (int)cap, f);
    if (f)
        fclose(f);
    if (!ok)
        return -1;
    user[strcspn(user, "\r\n")] = 0;
    pass[strcspn(pass, "\r\n")] = 0;
    return user[0] ? 0 : -1;
}

static void lost(mqtt_link_t *l, int rc)
{
    l->up = 0;
    if (!l->closing && l->lost_s == 0) {
        l->lost_s = mqtt_wall_s();
        fprintf(stderr, "%s: lost the broker at %.2f s (%s); reconnecting every 200 ms\n", l->who,
                l->lost_s - l->start_s, mosquitto_strerror(rc));
        if (l->on_down)
            l->on_down(l->user);
    }
}

static void on_connect(struct mosquitto *m, void *u, int rc)
{
    mqtt_link_t *l = u;
    (void)m;
    if (rc != 0) {
        fprintf(stderr, "%s: the broker refused the login: %s\n", l->who, mosquitto_connack_string(rc));
        l->refused = 1;
        return;
    }
    if (l->lost_s > 0) {
        double g = mqtt_wall_s() - l->lost_s;
        fprintf(stderr, "%s: reconnected to the broker after a gap of %.2f s\n", l->who, g);
        l->gaps++;
        l->gap_total_s += g;
        l->gap_worst_s = g > l->gap_worst_s ? g : l->gap_worst_s;
    } else if (!l->quiet) {
        fprintf(stderr, "%s: connected to the broker\n", l->who);
    }
    l->lost_s = 0;
    l->up = 1;
    if (l->on_up)
        l->on_up(l->user);
}

static void on_disconnect(struct mosquitto *m, void *u, int rc)
{
    (void)m;
    lost(u, rc);
}

int mqtt_link_open(mqtt_link_t *l, const char *who, const char *client_id, const mqtt_opts_t *o, int quiet,
                   void (*on_message)(struct mosquitto *, void *, const struct mosquitto_message *),
                   void (*on_up)(void *), void (*on_down)(void *), void *user)
{
    char name[128], pass[128];
    memset(l, 0, sizeof *l);
    snprintf(l->who, sizeof l->who, "%s", who);
    l->quiet = quiet;
    l->on_up = on_up;
    l->on_down = on_down;
    l->user = user;
    l->start_s = mqtt_wall_s();
    if (o->port < 1 || o->port > 65535) {
        fprintf(stderr, "%s: --port %d: not 1..65535\n", who, o->port);
        return 2;
    }
    if (!o->cred || read_cred(o->cred, name, pass, sizeof name)) {
        fprintf(stderr, "%s: --cred %s: cannot read a user name and a password\n", who, o->cred ? o->cred : "(none)");
        return 2;
    }
    mosquitto_lib_init();
    l->m = mosquitto_new(client_id, true, user);
    if (!l->m) {
        fprintf(stderr, "%s: mosquitto_new: %s\n", who, strerror(errno));
        return 3;
    }
    mosquitto_user_data_set(l->m, l);
    /* Nagle's algorithm held a small frame behind an unacknowledged one for
     * up to the peer's delayed ACK (40 ms on Linux): off, as the broker's */
    mosquitto_int_option(l->m, MOSQ_OPT_TCP_NODELAY, 1);
    mosquitto_username_pw_set(l->m, name, pass);
    mosquitto_connect_callback_set(l->m, on_connect);
    mosquitto_disconnect_callback_set(l->m, on_disconnect);
    mosquitto_message_callback_set(l->m, on_message);
    l->up = -1;   /* the TCP connection is up, the broker's answer not yet in */
    if (mosquitto_connect(l->m, o->host, o->port, 5) != MOSQ_ERR_SUCCESS) {
        l->up = 0;
        lost(l, MOSQ_ERR_NO_CONN);
    }
    return 0;
}

void mqtt_link_step(mqtt_link_t *l)
{
    if (l->up) {
        int rc = mosquitto_loop(l->m, 0, 1);
        if (rc != MOSQ_ERR_SUCCESS)
            lost(l, rc);
    } else if (mqtt_wall_s() >= l->retry_s) {
        l->retry_s = mqtt_wall_s() + 0.2;
        if (mosquitto_reconnect(l->m) == MOSQ_ERR_SUCCESS)
            l->up = -1;
    }
}

int mqtt_link_publish(mqtt_link_t *l, const char *topic, const void *data, int len)
{
    if (l->up != 1)
        return -1;
    return mosquitto_publish(l->m, NULL, topic, len, data, 0, false) == MOSQ_ERR_SUCCESS ? 0 : -1;
}

void mqtt_link_close(mqtt_link_t *l)
{
    l->closing = 1;   /* our own disconnect is no loss of the broker */
    if (!l->m)
        return;
    mosquitto_disconnect(l->m);
    mosquitto_destroy(l->m);
    l->m = NULL;
    mosquitto_lib_cleanup();
}
