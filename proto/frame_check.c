/* frame_check: see frame_check.h. */
#include "frame_check.h"

#include "radio_table.h"   /* hal_channel_t: the frame channel numbers */
#include "msg_formation_cmd.h"
#include "msg_pose_fix.h"
#include "msg_radio_msg.h"
#include "msg_robot_status.h"
#include "msg_task.h"

int frame_check(uint8_t ch, const uint8_t *payload, uint8_t len, uint8_t robot, uint8_t up)
{
    int rc;
    /* up: what a robot sends (its status, its broadcast); down: what it takes */
    if (up ? ch != HAL_CH_STATUS && ch != HAL_CH_PEER : ch == HAL_CH_STATUS || ch >= HAL_CH_COUNT)
        return FRAME_BAD_CHANNEL;
    if (ch == HAL_CH_STATUS) {
        msg_robot_status_t m;
        if (len != MSG_ROBOT_STATUS_SIZE)
            return PROTO_BAD_LENGTH;
        rc = msg_robot_status_decode(&m, payload, len);
        return rc ? rc : m.robot_id == robot ? 0 : FRAME_BAD_ROBOT;
    }
    if (ch == HAL_CH_PEER) {
        msg_radio_msg_t m;
        if (len != MSG_RADIO_MSG_SIZE)
            return PROTO_BAD_LENGTH;
        rc = msg_radio_msg_decode(&m, payload, len);
        return rc ? rc : (m.from_id == robot) == (up != 0) ? 0 : FRAME_BAD_ROBOT;
    }
    if (ch == HAL_CH_TASK) {
        msg_task_t m;
        return len != MSG_TASK_SIZE ? PROTO_BAD_LENGTH : msg_task_decode(&m, payload, len);
    }
    if (ch == HAL_CH_POSE_FIX) {
        msg_pose_fix_t m;
        return len != MSG_POSE_FIX_SIZE ? PROTO_BAD_LENGTH : msg_pose_fix_decode(&m, payload, len);
    }
    {   /* HAL_CH_FORMATION, where the radio table has it */
        msg_formation_cmd_t m;
        return len != MSG_FORMATION_CMD_SIZE ? PROTO_BAD_LENGTH : msg_formation_cmd_decode(&m, payload, len);
    }
}

const char *frame_check_why(int c)
{
    const char *w;
    switch (c) {
    case 0: return "ok";
    case PROTO_BAD_LENGTH: return "not the message's encoded length";
    case PROTO_BAD_HASH: return "another type's fingerprint";
    case FRAME_BAD_CHANNEL: return "a channel this direction does not carry";
    case FRAME_BAD_ROBOT: return "another robot's id";
    default: break;
    }
    if ((w = msg_robot_status_why(c)) || (w = msg_radio_msg_why(c)) || (w = msg_task_why(c)) ||
        (w = msg_pose_fix_why(c)) || (w = msg_formation_cmd_why(c)))
        return w;
    return "unknown check code";
}
