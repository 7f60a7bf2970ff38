/* make_seeds: writes valid inputs for the fuzz targets, made with the real
 * encoders (lcm-gen's, the AVR framing), so mutations start from messages
 * that pass every check:
 *   DIR/radio.bin   length-prefixed task_t (a grid F), pose_fix_t, radio_msg_t,
 *                   task_t (straight): fuzz_radio's channels in turn
 *   DIR/frame.bin   two AVR radio frames carrying a task_t
 *   DIR/sim_tick.bin  a sim_tick_t for robots 1 and 2: sensors, ranges, a
 *                   radio delivery from 1 to 2 (fuzz_sim_tick)
 *   DIR/task.bin    one task_t (fuzz_sim_tick's TASK_R01)
 * usage: make_seeds DIR */
#include <stdio.h>
#include <string.h>

#include "avr_frame.h"
#include "ftb_pose_fix_t.h"
#include "ftb_radio_msg_t.h"
#include "ftb_sim_tick_t.h"
#include "ftb_task_t.h"

static int put(FILE *f, const void *b, int n)
{
    return fwrite(b, 1, (size_t)n, f) == (size_t)n ? 0 : -1;
}

int main(int argc, char **argv)
{
    char path[512];
    uint8_t task[64], task2[64], fix[64], radio[64], tick[1024];
    if (argc != 2)
        return 2;
    ftb_task_t t = { .utime = 10000, .seq = 0, .kind = FTB_TASK_T_KIND_GRID, .arg = 'F' };
    ftb_task_t t2 = { .utime = 20000, .seq = 1, .kind = FTB_TASK_T_KIND_STRAIGHT, .arg = 300, .speed_mm_s = 80 };
    ftb_pose_fix_t x = { .utime = 20000, .ref_utime = 0, .x_mm = 90, .y_mm = 80, .theta_rad = 1.5f, .has_heading = 1 };
    int nt = ftb_task_t_encode(task, 0, sizeof task, &t);
    int nt2 = ftb_task_t_encode(task2, 0, sizeof task2, &t2);
    int nx = ftb_pose_fix_t_encode(fix, 0, sizeof fix, &x);
    ftb_radio_msg_t m = { .utime = 20000, .from_id = 2, .seq = 4, .kind = FTB_RADIO_MSG_T_KIND_STATE,
                          .x_mm = 400, .y_mm = 85, .theta_rad = 0.5f, .v_mm_s = 60, .slot = -1 };
    int nm = ftb_radio_msg_t_encode(radio, 0, sizeof radio, &m);
    float ranges[2] = { 350.0f, 1200.0f };
    ftb_sim_robot_sensors_t sens[2] = {
        { .robot_id = 1, .encoder = { .utime = 30000, .left_ticks = 100, .right_ticks = 65530 },
          .rfid_tag_id = 7, .rfid_read_utime = 25000, .n_ranges = 2, .range_mm = ranges },
        { .robot_id = 2, .encoder = { .utime = 30000, .left_ticks = 5, .right_ticks = 6 } } };
    ftb_truth_pose_t truth[2] = { { .robot_id = 1 }, { .robot_id = 2 } };
    int16_t to[1] = { 0x02 };   /* robots[1], robot 2 */
    m.from_id = 1;
    ftb_sim_radio_rx_t rx = { .msg = m, .n_mask = 1, .to_mask = to };
    ftb_sim_tick_t st = { .utime = 30000, .run_id = 0, .tick = 3, .period_us = 10000, .n_robots = 2,
                          .robots = sens, .truth = truth, .n_radio = 1, .radio = &rx };
    int ns = ftb_sim_tick_t_encode(tick, 0, sizeof tick, &st);
    if (nm < 0 || ns < 0)
        return 1;
    snprintf(path, sizeof path, "%s/radio.bin", argv[1]);
    FILE *f = fopen(path, "wb");
    if (!f || nt < 0 || nx < 0 || nt2 < 0)
        return 1;
    uint8_t l;
    l = (uint8_t)nt; put(f, &l, 1); put(f, task, nt);
    l = (uint8_t)nx; put(f, &l, 1); put(f, fix, nx);
    l = (uint8_t)nm; put(f, &l, 1); put(f, radio, nm);
    l = (uint8_t)nt2; put(f, &l, 1); put(f, task2, nt2);
    fclose(f);
    snprintf(path, sizeof path, "%s/sim_tick.bin", argv[1]);
    if (!(f = fopen(path, "wb")) || put(f, tick, ns) != 0 || fclose(f) != 0)
        return 1;
    snprintf(path, sizeof path, "%s/task.bin", argv[1]);
    if (!(f = fopen(path, "wb")) || put(f, task2, nt2) != 0 || fclose(f) != 0)
        return 1;
    snprintf(path, sizeof path, "%s/frame.bin", argv[1]);
    f = fopen(path, "wb");
    if (!f)
        return 1;
    for (int k = 0; k < 2; k++) {
        uint8_t c1 = 0, c2 = 0, head[3] = { AVR_FRAME_SYNC, 0, (uint8_t)nt };
        avr_frame_sum(&c1, &c2, head[1]);
        avr_frame_sum(&c1, &c2, head[2]);
        for (int i = 0; i < nt; i++)
            avr_frame_sum(&c1, &c2, task[i]);
        put(f, head, 3);
        put(f, task, nt);
        put(f, &c1, 1);
        put(f, &c2, 1);
    }
    fclose(f);
    return 0;
}
