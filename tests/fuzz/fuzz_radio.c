/* fuzz_radio: the robot's radio path (robot_loop: task and position-fix
 * decoding, the task queue, the grid) on arbitrary bytes, through a fake
 * HAL: the input is cut into radio messages, one per tick, alternately on
 * the task and the fix channel, and the robot steps on them. */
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
uint32_t hal_time_ms(void) { return now_ms; }
void hal_encoders_read(uint16_t *l, uint16_t *r) { *l = (uint16_t)(now_ms / 3); *r = (uint16_t)(now_ms / 3); }
void hal_motors_set(int16_t l, int16_t r) { (void)l; (void)r; }
uint16_t hal_rfid_read(void) { return (uint16_t)(now_ms % 7 == 0 ? 5 : 0); }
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

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const robot_cfg_t cfg = {
        { 30.0f, 120.0f, 1440, 1, 1, 4 },
        { 2.0f, 50.0f, 1.0f, 160.0f, 1000, 30 },
        { 120.0f, 80.0f, 140.0f, 400.0f, 10.0f, 6.0f, 600.0f, 0.01f, 30.0f, 0.5f, 0.0015f, 5.0f },
        { 100.0f }, { 7, 7, 170, 0, 0 }, 0, { 0.5f, 250.0f, 0.26f }, 0.0f, 0.0f };
    static robot_loop_t lp;
    const robot_loop_cfg_t lcfg = { 85.0f, 85.0f, 1.5708f, 100 };
    robot_loop_reset(&lp);
    now_ms = 0;
    size_t at = 0;
    for (int k = 0; at < size && k < 64; k++) {
        uint16_t n = data[at++];                       /* first byte: message length */
        if (n > size - at)
            n = (uint16_t)(size - at);
        msg = data + at;
        msg_len = n;
        msg_ch = (k & 1) ? HAL_CH_POSE_FIX : HAL_CH_TASK;
        at += n;
        (void)robot_loop_step(&lp, &cfg, &lcfg);
        now_ms += 10;
    }
    return 0;
}
