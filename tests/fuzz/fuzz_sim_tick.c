/* fuzz_sim_tick: the host HAL's handlers of bus input (host/robot/
 * hal_host.c: SIM_TICK with its sensors and radio deliveries, TASK_Rnn,
 * POSE_FIX_Rnn) on arbitrary bytes, over a real LCM (memq://, in process):
 * each input is published on the three channels of a HAL hosting robots 1
 * and 2, handled, and whatever the HAL accepted is read back through hal.h
 * as the firmware would. Bad input must be counted and ignored, never
 * crash (ASan + UBSan). */
#include <stdint.h>
#include <string.h>

#include <lcm/lcm.h>

#include "hal.h"
#include "hal_host.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const int ids[2] = { 1, 2 };
    lcm_t *lcm = lcm_create("memq://");
    if (!lcm)
        return 0;
    tx_t *tx = tx_lcm(lcm);
    if (!tx) {
        lcm_destroy(lcm);
        return 0;
    }
    hal_host_setup(tx, "FUZZ", ids, 2, 10, 0.0, 0);
    lcm_publish(lcm, "SIM_TICK", data, (unsigned)size);
    lcm_publish(lcm, "TASK_R01", data, (unsigned)size);
    lcm_publish(lcm, "POSE_FIX_R02", data, (unsigned)size);
    while (lcm_handle_timeout(lcm, 0) > 0)
        ;
    hal_host_poll_tick();   /* a tick the participant took: its sensors and radio into the robots */
    for (int k = 0; k < 2; k++) {
        robot_input_t in;
        uint8_t buf[RADIO_RX_MAX_LEN];
        hal_host_select(k);
        memset(&in, 0, sizeof in);
        hal_read_inputs(&in);
        for (int ch = 0; ch < HAL_CH_COUNT; ch++)
            while (hal_radio_recv((hal_channel_t)ch, buf, sizeof buf) != 0)
                ;
    }
    tx_destroy(tx);
    lcm_destroy(lcm);
    return 0;
}
