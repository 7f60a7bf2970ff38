/* mqtt_link: the MQTT client side shared by build/bin/mqtt-bridge and the
 * relay's host build (build/bin/relay), on libmosquitto: the login from a
 * credential file, the first connection, reconnecting every 200 ms while
 * the broker is away, and the lines that say so on stderr (the loss and
 * the gap are said even with --quiet: the run's record shows them). */
#ifndef MQTT_LINK_H
#define MQTT_LINK_H

#include <mosquitto.h>

/* --cred FILE (user name on line 1, password on line 2), --host H, --port P */
typedef struct {
    const char *cred, *host;
    int port;
} mqtt_opts_t;
#define MQTT_OPTS_DEFAULT { NULL, "127.0.0.1", 1883 }
#define MQTT_OPTS_USAGE                                                           \
    "  --cred FILE     user name (line 1) and password (line 2) for the broker\n" \
    "  --host H        the broker (default 127.0.0.1)\n"                          \
    "  --port P        its port (default 1883)\n"

/* The three options as rows of a cli_opt_t table (common/cli.h). */
#define MQTT_OPT_ROWS(o)                                                  \
    { .name = "--cred", .str = &(o)->cred }, { .name = "--host", .str = &(o)->host }, \
    { .name = "--port", .num = &(o)->port, .lo = 1, .hi = 65535 }

typedef struct {
    struct mosquitto *m;
    char who[32];                  /* "mqtt-bridge", "relay R01": its stderr lines */
    int up, refused, quiet, closing;
    double start_s, lost_s, retry_s;
    long gaps;                     /* reconnections after a loss */
    double gap_total_s, gap_worst_s;
    void (*on_up)(void *user);     /* connected: subscribe */
    void (*on_down)(void *user);   /* the broker lost */
    void *user;
} mqtt_link_t;

/* Log in as the credential file says and connect (a broker not there yet
 * is retried by mqtt_link_step()). 0, 2 (bad options or credential file,
 * said on stderr) or 3 (libmosquitto failed). */
int mqtt_link_open(mqtt_link_t *l, const char *who, const char *client_id, const mqtt_opts_t *o, int quiet,
                   void (*on_message)(struct mosquitto *, void *, const struct mosquitto_message *),
                   void (*on_up)(void *), void (*on_down)(void *), void *user);
/* Network traffic, or a reconnection try every 200 ms; call every few ms. */
void mqtt_link_step(mqtt_link_t *l);
/* Publish (QoS 0, not retained) while connected; 0 sent. */
int mqtt_link_publish(mqtt_link_t *l, const char *topic, const void *data, int len);
void mqtt_link_close(mqtt_link_t *l);

/* Seconds on the monotonic clock. */
double mqtt_wall_s(void);

#endif
