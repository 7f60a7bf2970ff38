/* fuzz_radio: the robot's radio path (robot_loop: the decoding of every
 * kind radio_table.h says a robot takes, the task queue, the grid, position
 * fixes, the neighbour table) on arbitrary bytes, through a fake HAL: the
 * input is cut into radio messages (a length byte, then that many bytes),
 * one per tick, on the table's receive channels in turn, and the robot
 * steps on them. */
#include <stdint.h>
#include <string.h>

#include "hal.h"
#include "robot_loop.h"

static const uint8_t *msg;     /* the message the fake radio holds, if any */
static uint16_t msg_len;
static hal_channel_t msg_ch;
static uint32_t now_ms;

int hal_init(void) { return 0; }
uint8_t hal_robot_id(void) { return 1; }
int hal_wait_tick(void) { return 0; }
void hal_read_inputs(robot_input_t *in)
{
    in->now_ms = now_ms;
    in->enc_left_ticks = (uint16_t)(now_ms / 3);
    in->enc_right_ticks = (uint16_t)(now_ms / 3);
    in->rfid_tag_id = (uint16_t)(now_ms % 7 == 0 ? 5 : 0);
    in->rfid_read_ms = now_ms - 3;
}
void hal_motors_set(int16_t l, int16_t r) { (void)l; (void)r; }
int hal_radio_recv(hal_channel_t ch, uint8_t *buf, uint16_t max_len)
{
    if (!msg || ch != msg_ch)
        return 0;
    int n = msg_len <= max_len ? msg_len : -1;
    if (n > 0)
        memcpy(buf, msg, (size_t)n);
    msg = NULL;
    return n;
}
int hal_radio_send(hal_channel_t ch, const uint8_t *buf, uint16_t len) { (void)ch; (void)buf; (void)len; return 0; }
void hal_tick_done(void) {}
void hal_fault(int16_t err) { (void)err; }

/* the channels a robot takes, from the table */
static const hal_channel_t rx_channels[] = {
#define FUZZ_X_RX(name, prefix, type, dir, len, per_step, handler) HAL_CH_##name,
    RADIO_TABLE(FUZZ_X_RX)
#undef FUZZ_X_RX
};
static int takes(hal_channel_t ch)
{
#define FUZZ_X_DIR(name, prefix, type, dir, len, per_step, handler) \
    if (ch == HAL_CH_##name) return (dir) != RADIO_TO_CC;
    RADIO_TABLE(FUZZ_X_DIR)
#undef FUZZ_X_DIR
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static robot_cfg_t cfg = ROBOT_CFG_DEFAULTS;
    static robot_loop_t lp;
    const robot_loop_cfg_t lcfg = { .start_x_mm = 85.0f, .start_y_mm = 85.0f,
                                    .start_theta_rad = 1.5708f, .status_period_ms = 100,
                                    .radio_period_ms = 100 };
    cfg.headfix.gain = 0.5f;
    robot_loop_reset(&lp);
    now_ms = 0;
    size_t at = 0;
    unsigned c = 0;
    for (int k = 0; at < size && k < 64; k++) {
        uint16_t n = data[at++];                       /* first byte: message length */
        if (n > size - at)
            n = (uint16_t)(size - at);
        msg = data + at;
        msg_len = n;
        do                                             /* the next channel the robot takes */
            msg_ch = rx_channels[c++ % (sizeof rx_channels / sizeof rx_channels[0])];
        while (!takes(msg_ch));
        at += n;
        (void)robot_loop_step(&lp, &cfg, &lcfg);
        now_ms += 10;
    }
    return 0;
}
