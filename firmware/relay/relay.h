/* relay: the ESP8266 between a robot's UART and the MQTT broker (paper
 * 003's Wi-Fi link), as portable C: no heap, no stdio, no OS calls, all
 * state in the caller's relay_t. A port gives it a network HAL and a UART
 * (relay_hal_t) and calls it on every event; the host build
 * (host/relay/main.c) uses libmosquitto and a pty, the ESP8266 build
 * (firmware/relay/esp8266/relay_sdk.c) the vendor SDK's MQTT and UART
 * calls (docs/hardware.md).
 *
 * Topics, under the run's root R = "ftb/<run id, 16 hex digits>"
 * (docs/mqtt.md):
 *   R/Rnn/status, R/Rnn/radio    up: the robot's STATUS and state-broadcast
 *                                frames, each message one whole AVR frame
 *                                (avr_frame.h), the bytes of the UART
 *   R/Rnn/heartbeat              up: the relay's own, every
 *                                RELAY_HEARTBEAT_MS (relay_heartbeat_t)
 *   R/Rnn/task, R/Rnn/pose_fix, R/Rnn/peers, R/Rnn/formation
 *                                down: one whole frame each, written to the
 *                                UART unchanged (peers: the other robots'
 *                                broadcasts, as the bridge forwards them)
 *   R/cc/heartbeat               down: the command center's bridge is alive
 * Every frame is checked (proto/frame_check.h) before it goes on; a bad
 * one is counted and dropped.
 *
 * Pacing to the robot: one frame, then its bytes' time at 38400 baud and a
 * robot tick (10 ms) of quiet, because the firmware holds one received
 * frame until its next tick (as serial-bridge does).
 *
 * The safety rule: when nothing has come from the command side for
 * RELAY_SILENCE_MS (no command, no bridge heartbeat: the broker or the
 * bridge is gone, or Wi-Fi), the relay drops its motor-enable line
 * (relay_hal_t.motor_enable(0): wired to the motor driver's enable beside
 * the AVR's PWM, docs/hardware.md) and the wheels stop; the first message
 * from the command side raises it again. Frames that wait for the robot
 * are dropped with it (they are stale).
 */
#ifndef RELAY_H
#define RELAY_H

#include <stdint.h>

#include "avr_frame.h"

/* silence that cuts the wheels [ms]: under the 1 s the wheels must stop
 * within, less the time the motor driver takes to act; the bridge beats
 * every 200 ms: two lost beats and a half */
#define RELAY_SILENCE_MS 500u
#define RELAY_HEARTBEAT_MS 500u
#define RELAY_QUEUE 8u                 /* frames waiting for the UART */
#define RELAY_UART_BAUD 38400u
#define RELAY_QUIET_MS 10u
#define RELAY_TOPIC_LEN 64u
/* the longest frame a relay carries [bytes]: the longest message of the
 * radio table (formation_cmd_t, 78 B) and the frame's overhead */
#define RELAY_FRAME_MAX 96u

typedef struct {
    /* publish len bytes on topic; 0 sent (or queued by the client), < 0 not */
    int (*publish)(void *ctx, const char *topic, const uint8_t *data, uint16_t len);
    /* write len bytes to the robot's UART; returns the bytes taken */
    uint16_t (*uart_write)(void *ctx, const uint8_t *data, uint16_t len);
    /* the motor-enable line: 1 the AVR's PWM reaches the wheels, 0 cut */
    void (*motor_enable)(void *ctx, uint8_t on);
    void *ctx;
} relay_hal_t;

/* what a relay counted (its heartbeat carries the first four) */
typedef struct {
    uint32_t up;            /* frames from the robot published */
    uint32_t down;          /* frames written to the robot */
    uint32_t bad_up;        /* bytes or frames from the UART dropped (checksum, channel, check) */
    uint32_t bad_down;      /* messages from the broker dropped (topic, size, framing, check) */
    uint32_t full;          /* frames dropped on a full queue */
    uint32_t stale;         /* frames dropped when the link went silent */
    uint32_t silences;      /* times the motor-enable line dropped */
    uint32_t heartbeats;    /* heartbeats published */
    uint32_t publish_failed;
} relay_counts_t;

/* The heartbeat's payload: 5 big-endian uint32: uptime [ms], up, down,
 * bad_up + bad_down, silences. */
#define RELAY_HEARTBEAT_LEN 20u

/* the down topics' suffixes after "R/Rnn/" (index = relay_down_t) */
typedef enum { RELAY_DOWN_TASK = 0, RELAY_DOWN_POSE_FIX, RELAY_DOWN_PEERS, RELAY_DOWN_FORMATION,
               RELAY_DOWN_COUNT } relay_down_t;

typedef struct {
    const relay_hal_t *hal;
    uint8_t id;                       /* the robot behind it, 1..99 */
    char root[RELAY_TOPIC_LEN];       /* "ftb/<run>" */
    char robot[RELAY_TOPIC_LEN];      /* "ftb/<run>/Rnn/" */
    uint8_t root_len, robot_len;
    avr_frame_parser_t uart;          /* the robot's bytes */
    uint8_t q[RELAY_QUEUE][RELAY_FRAME_MAX];
    uint8_t qlen[RELAY_QUEUE];
    uint8_t head, count;
    uint32_t next_tx_ms;              /* no frame to the UART before */
    uint32_t heard_ms;                /* last message from the command side */
    uint32_t beat_ms;                 /* last heartbeat */
    uint8_t connected, enabled, heard;
    relay_counts_t n;
} relay_t;

/* Set up r for robot id under root ("ftb/<run>", at most 48 characters);
 * the motor line starts cut until the command side is heard. ERR_OK or
 * ERR_RANGE (id or root). */
int relay_init(relay_t *r, const relay_hal_t *hal, uint8_t id, const char *root);

/* Topic i (0 .. RELAY_DOWN_COUNT: the last is the bridge's heartbeat) to
 * subscribe to, written into out (RELAY_TOPIC_LEN); 0 past the last. */
uint8_t relay_sub_topic(const relay_t *r, uint8_t i, char *out);
/* An up topic: "status", "radio", "heartbeat" after the robot's prefix. */
void relay_up_topic(const relay_t *r, const char *suffix, char *out);

void relay_connected(relay_t *r, uint8_t up, uint32_t now_ms);
/* Bytes from the robot's UART. */
void relay_uart_rx(relay_t *r, const uint8_t *data, uint16_t len, uint32_t now_ms);
/* A message from the broker. */
void relay_message(relay_t *r, const char *topic, const uint8_t *data, uint32_t len, uint32_t now_ms);
/* Call every few ms: pacing to the UART, the heartbeat, the silence rule. */
void relay_poll(relay_t *r, uint32_t now_ms);

#endif
