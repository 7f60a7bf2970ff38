/* fuzz_msg: the generated message code (build/proto/, proto/msggen.py) on
 * arbitrary bytes, against lcm-gen's. The first input byte picks a type,
 * whose fingerprint then replaces the next 8 bytes, so every decoder sees
 * its own type's messages with any fields. Properties (abort() if not):
 *   - a fixed type decodes (msg_<type>_decode >= 0) exactly when the bytes
 *     are long enough; packing it again gives the same bytes; lcm-gen's
 *     decoder takes them too and its struct fails the same check
 *     (msg_<type>_check_lcm), so every side refuses the same messages;
 *   - SIM_TICK: whatever msg_sim_tick_fits() accepts, lcm-gen's decoder
 *     decodes (counts within their limits); what it refuses is never handed
 *     to lcm-gen's decoder (which would allocate first).
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "msg_formation_cmd_lcm.h"
#include "msg_pose_fix_lcm.h"
#include "msg_radio_msg_lcm.h"
#include "msg_robot_status_lcm.h"
#include "msg_sim_tick_lcm.h"
#include "msg_task_lcm.h"

#define FIXED_TYPE(T, U)                                                                     \
    static void fuzz_##T(const uint8_t *d, int n)                                           \
    {                                                                                        \
        msg_##T##_t m;                                                                       \
        ftb_##T##_t l;                                                                       \
        uint8_t again[MSG_##U##_SIZE];                                                       \
        int rc = msg_##T##_decode(&m, d, n);                                                 \
        if (n < (int)MSG_##U##_SIZE) {                                                       \
            if (rc != PROTO_BAD_LENGTH)                                                      \
                abort();                                                                     \
            return;                                                                          \
        }                                                                                    \
        if (rc < 0 || msg_##T##_pack(again, &m) != MSG_##U##_SIZE ||                         \
            memcmp(again, d, MSG_##U##_SIZE) != 0)                                           \
            abort();                                                                         \
        if (ftb_##T##_t_decode(d, 0, n, &l) != (int)MSG_##U##_SIZE || msg_##T##_check_lcm(&l) != rc) \
            abort();                                                                         \
    }
FIXED_TYPE(task, TASK)
FIXED_TYPE(pose_fix, POSE_FIX)
FIXED_TYPE(radio_msg, RADIO_MSG)
FIXED_TYPE(robot_status, ROBOT_STATUS)
FIXED_TYPE(formation_cmd, FORMATION_CMD)

static void fuzz_sim_tick(const uint8_t *d, int n)
{
    ftb_sim_tick_t t;
    if (msg_sim_tick_decode_lcm(&t, d, n) == 0)
        ftb_sim_tick_t_decode_cleanup(&t);
    else if (msg_sim_tick_fits(d, n))
        abort();   /* the counts fit, yet lcm-gen's decoder refused */
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const uint64_t hash[] = { MSG_TASK_HASH, MSG_POSE_FIX_HASH, MSG_RADIO_MSG_HASH, MSG_ROBOT_STATUS_HASH,
                                     MSG_FORMATION_CMD_HASH, MSG_SIM_TICK_HASH };
    static uint8_t buf[65536];
    if (size < 1 || size - 1 > sizeof buf)
        return 0;
    unsigned type = data[0] % 6u;
    int n = (int)size - 1;
    memcpy(buf, data + 1, (size_t)n);
    for (int i = 0; i < 8 && i < n; i++)
        buf[i] = (uint8_t)(hash[type] >> (56 - 8 * i));
    switch (type) {
    case 0: fuzz_task(buf, n); break;
    case 1: fuzz_pose_fix(buf, n); break;
    case 2: fuzz_radio_msg(buf, n); break;
    case 3: fuzz_robot_status(buf, n); break;
    case 4: fuzz_formation_cmd(buf, n); break;
    default: fuzz_sim_tick(buf, n); break;
    }
    return 0;
}
