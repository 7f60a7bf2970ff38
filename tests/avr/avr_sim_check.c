/* avr_sim_check: runs the real AVR image (build/avr/<board>/r1/robot.elf) in
 * simavr and checks what it does on its UART radio link and how deep its
 * stack goes. The robot is sent, as frames (avr_frame.h) on its UART:
 *   at 0.35 s  a task (ftb_task_t: grid command F, the deepest call path)
 *              and a peer's state broadcast (ftb_radio_msg_t from robot 2);
 *   at 0.90 s  a position fix (ftb_pose_fix_t) for its status of 0.86 s.
 * (the times are the robot's clock: the frames go out when its statuses of
 * 0.26 s and 0.86 s have come in; the AVR's statuses come half a period
 * after its first step at 0.01 s, robot_loop.c, so at 0.06 + 0.1 k s). It must send a status frame (ftb_robot_status_t, 61 B) and a state
 * broadcast (ftb_radio_msg_t, seq +1 each) every 100 ms (the default image), each a whole frame
 * with a good checksum, decoded with lcm-gen's decoders; the last status
 * must show the task taken and running (next_task_seq 1, active_kind GRID),
 * the fix applied (pose_fixes 1) and nothing refused. Stack: the RAM above
 * the static data is painted before the run; the lowest byte the run
 * overwrote gives the stack used (ISRs included), which must leave
 * STACK_MARGIN_B untouched. The encoders do not move (no pins driven), so
 * the task never ends: motion and speed control run the whole time.
 *
 * The run lasts until the robot's status of 2.86 s (29 statuses). Clock:
 * the first byte of the last status must leave between 0 and
 * CLOCK_LAG_MAX_US of simulated time after the robot clock the status
 * carries (the tick's work before the send), i.e. the robot clock is
 * within 0.36 % of simulated time after 2.8 s. It catches simavr 1.6's
 * ATmega16 Timer0 without CTC (the robot clock at 0.49x; avrsim_fix_model
 * in sim/avrsim/avrsim.h repairs it). The first byte, not the last: simavr
 * 1.6 times UART bytes by the registers at the UBRRL write (U2X, set after
 * it, not seen; a parity bit always counted), so a frame takes 1.6x (m16)
 * to 2.2x (328p) its time on the chip; that is the model's, not ours.
 *
 * With "formation" after BOARD (an image with paper 000's formation mode,
 * ROBOT_MODES formation) the robot is sent instead, at 0.30 s, a formation command
 * (ftb_formation_cmd_t: a line, robot 1 in slot 0, target robot 2) and
 * right after it, back to back, the target's state broadcast (robot 2 at
 * (1000, 0) mm heading +x at 60 mm/s), and at 2.10 s its next one. It must
 * drive on the first (a status before 2.06 s with the motors driven): it
 * once was lost, because simavr's UART FIFO overflowed (avrsim_uart_rx_full
 * in sim/avrsim/avrsim.h; the bytes are now fed only when it has room). The robot then
 * runs coord_step() every tick (the target never comes near, so the slot
 * never stops it). The last status must show no task, nothing refused and
 * the motors driven, its broadcasts slot 0 and role follower; the stack
 * and robot_step()'s time are then the formation mode's.
 *
 * usage: avr_sim_check ROBOT.ELF CHIP F_CPU_HZ [BOARD [formation]]
 * (CHIP a row of boards/chips.h; BOARD a board name: its boards/<BOARD>.h
 * gives the USART the radio link is on, else USART0)
 * exit 0 if every check holds, 1 naming the one that failed, 2 bad usage.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <sim_avr.h>
#include <avr_uart.h>

#include "avr_frame.h"
#include "avrsim.h"
#include "board.h"
#include "ftb_formation_cmd_t.h"
#include "ftb_pose_fix_t.h"
#include "ftb_radio_msg_t.h"
#include "ftb_robot_status_t.h"
#include "ftb_task_t.h"

#define STACK_MARGIN_B 32     /* RAM that must stay untouched between the static data and the stack */
#define BYTE_CYCLES(f_hz) ((f_hz) / 3840u)   /* 38400 baud, 10 bits a byte */
#define CLOCK_LAG_MAX_US 10000   /* robot clock behind simulated time, at most [us] */

static avr_frame_parser_t parser;
static int n_status, n_state, n_bad_frames, state_seq_ok = 1, last_seq = -1;
static ftb_radio_msg_t last_state;   /* the robot's last state broadcast */
static int formation;                /* the "formation" run (see above) */
static ftb_robot_status_t last_status;
static int drove_early;   /* a status before the target's second broadcast showed the motors driven */
static int send_upto;          /* frames of wire[] the robot may be sent so far */
static avr_t *the_avr;
static avr_cycle_count_t frame_start_cycle;   /* when the frame being read began */
static avr_cycle_count_t last_status_cycle;   /* when the last status began */

static void on_uart_out(struct avr_irq_t *irq, uint32_t value, void *param)
{
    (void)irq; (void)param;
    if (parser.state == 0)                      /* hunting: this byte may start a frame */
        frame_start_cycle = the_avr->cycle;
    int rc = avr_frame_parse_byte(&parser, (uint8_t)value);
    ftb_radio_msg_t m;
    if (rc < 0)
        n_bad_frames++;
    if (rc != 1)
        return;
    if (parser.ch == 1 && ftb_robot_status_t_decode(parser.buf, 0, parser.len, &last_status) == parser.len) {
        n_status++;
        last_status_cycle = frame_start_cycle;
        if (last_status.utime < 2060000 && (last_status.duty_left_permille || last_status.duty_right_permille))
            drove_early = 1;                    /* on the broadcast sent right after the command */
        if (last_status.utime == 260000)
            send_upto = 2;                      /* the task or formation command, the peer's broadcast after it */
        else if (last_status.utime == (formation ? 2060000 : 860000))
            send_upto = 3;                      /* the fix for this status, or the target's next broadcast */
    } else if (parser.ch == 3 && ftb_radio_msg_t_decode(parser.buf, 0, parser.len, &m) == parser.len) {
        if (m.from_id != 1 || m.kind != FTB_RADIO_MSG_T_KIND_STATE || m.seq != last_seq + 1)
            state_seq_ok = 0;
        last_seq = m.seq;
        last_state = m;
        n_state++;
    } else
        n_bad_frames++;
}

/* append one frame (avr_frame.h) of an encoded message on channel ch */
static int frame(uint8_t ch, const uint8_t *msg, int len, uint8_t *out)
{
    uint8_t c1 = 0, c2 = 0;
    int n = 0;
    out[n++] = AVR_FRAME_SYNC;
    out[n++] = ch;
    avr_frame_sum(&c1, &c2, ch);
    out[n++] = (uint8_t)len;
    avr_frame_sum(&c1, &c2, (uint8_t)len);
    for (int i = 0; i < len; i++) {
        out[n++] = msg[i];
        avr_frame_sum(&c1, &c2, msg[i]);
    }
    out[n++] = c1;
    out[n++] = c2;
    return n;
}

int main(int argc, char **argv)
{
    const char *usage = "usage: avr_sim_check ROBOT.ELF CHIP F_CPU_HZ [BOARD [formation]]\n"
                        "  CHIP: a chip of boards/chips.h; BOARD: a board name (boards/BOARD.h)\n";
    if (argc == 2 && strcmp(argv[1], "--help") == 0) {
        printf("%s", usage);
        return 0;
    }
    char *end = NULL;
    unsigned long f_arg = argc >= 4 ? strtoul(argv[3], &end, 10) : 0;
    formation = argc == 6 && strcmp(argv[5], "formation") == 0;
    if (argc < 4 || argc > 6 || (argc == 6 && !formation) ||
        !avr_chip_find(argv[2]) ||
        f_arg < 1000000ul || f_arg > 20000000ul || (*end && strcmp(end, "UL") != 0)) {
        fprintf(stderr, "%s", usage);
        return 2;
    }
    uint32_t f_hz = (uint32_t)f_arg;
    const char *name = argc >= 5 ? argv[4] : argv[2];
    const int64_t last_utime = 2860000;      /* the 29th status [us] */
    avrsim_t sim;
    char err[256];
    if (avrsim_open(&sim, argv[1], argv[2], f_hz, err, sizeof err) != 0) {
        fprintf(stderr, "avr_sim_check: %s\n", err);
        return 1;
    }
    avr_t *avr = sim.avr;
    the_avr = avr;
    char uart = '0', board_path[300];
    static avr_board_t board;
    snprintf(board_path, sizeof board_path, "boards/%s.h", name);
    if (argc >= 5 && avr_board_load(&board, board_path, err, sizeof err) == 0)
        uart = (char)('0' + board.uart);
    avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ(uart), UART_IRQ_OUTPUT),
                            on_uart_out, NULL);
    avr_irq_t *uart_in = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ(uart), UART_IRQ_INPUT);
    avr_frame_parser_init(&parser);

    /* what the robot is sent: channels are hal_channel_t (radio_table.h order) */
    uint8_t msg[96], wire[3][112];
    int wire_len[3];
    ftb_task_t t = { .seq = 0, .kind = FTB_TASK_T_KIND_GRID, .arg = 'F' };
    ftb_formation_cmd_t cmd = { .seq = 1, .target_id = 2, .formation = FTB_FORMATION_CMD_T_LINE, .n_slots = 1,
                                .robot_id = { 1 }, .left_mm = { -400 } };
    wire_len[0] = formation ? frame(4, msg, ftb_formation_cmd_t_encode(msg, 0, sizeof msg, &cmd), wire[0])
                            : frame(0, msg, ftb_task_t_encode(msg, 0, sizeof msg, &t), wire[0]);
    ftb_radio_msg_t peer = { .from_id = 2, .seq = 1, .kind = FTB_RADIO_MSG_T_KIND_STATE, .x_mm = 500 };
    if (formation)
        peer = (ftb_radio_msg_t){ .from_id = 2, .seq = 1, .kind = FTB_RADIO_MSG_T_KIND_STATE, .x_mm = 1000,
                                  .v_mm_s = 60, .role = FTB_RADIO_MSG_T_ROLE_TARGET };
    wire_len[1] = frame(3, msg, ftb_radio_msg_t_encode(msg, 0, sizeof msg, &peer), wire[1]);
    ftb_pose_fix_t fix = { .ref_utime = 860000, .x_mm = 20, .y_mm = 10, .has_heading = 0 };
    peer.seq = 2;
    peer.x_mm = 1102;                        /* 1.7 s later at 60 mm/s */
    wire_len[2] = formation ? frame(3, msg, ftb_radio_msg_t_encode(msg, 0, sizeof msg, &peer), wire[2])
                            : frame(2, msg, ftb_pose_fix_t_encode(msg, 0, sizeof msg, &fix), wire[2]);
    int sent_frame = 0, sent_byte = 0;
    avr_cycle_count_t next_byte = 0;

    int state = cpu_Running;
    /* until the state broadcast that follows the last status, at most 10 s */
    while (!(last_status.utime >= last_utime && n_state >= n_status) &&
           avr->cycle < (avr_cycle_count_t)10 * f_hz && state != cpu_Done && state != cpu_Crashed) {
        if (sent_frame < send_upto && avr->cycle >= next_byte && !avrsim_uart_rx_full(&sim)) {
            avr_raise_irq(uart_in, wire[sent_frame][sent_byte]);
            if (++sent_byte == wire_len[sent_frame])
                sent_frame++, sent_byte = 0;
            next_byte = avr->cycle + BYTE_CYCLES(f_hz);
        }
        state = avrsim_step(&sim) ? avr->state : cpu_Running;
    }
    int stack_b = avrsim_stack_used(&sim), free_b = avrsim_stack_room(&sim);
    char cycles[320];
    avrsim_cycles_text(&sim, cycles, sizeof cycles);
    double lag_us = (double)last_status_cycle * 1e6 / f_hz - (double)last_status.utime;
    int want = 29;                                            /* sent at 10, 110, ... 2810 ms */
    printf("avr_sim_check %s%s: %.1f s simulated, robot clock %.2f s: %d status frames, %d state broadcasts (want %d each), "
           "%d bad frames; last status: next_task_seq %d, active_kind %d, pose_fixes %d, rejected %d, "
           "last_error %d, duty %d / %d permille; last broadcast: formation %d slot %d role %d; stack %d B of the %d B above the static data (%d B), margin %d B; "
           "robot clock %.1f ms behind simulated time (max %.1f)%s; %s\n",
           name, formation ? " formation" : "", (double)avr->cycle / f_hz, (double)last_status.utime * 1e-6, n_status, n_state, want, n_bad_frames,
           last_status.next_task_seq, last_status.active_kind, last_status.pose_fixes,
           last_status.rejected, last_status.last_error, last_status.duty_left_permille,
           last_status.duty_right_permille, last_state.formation, last_state.slot, last_state.role, stack_b, free_b, sim.static_end - sim.ram_start,
           free_b - stack_b, lag_us / 1000.0, CLOCK_LAG_MAX_US / 1000.0,
           sim.model_fixed ? "; simavr's ATmega16/32 Timer0 model repaired (no CTC)" : "", cycles);
    const char *fail = NULL;
    if (state == cpu_Crashed)
        fail = "the AVR crashed";
    else if (lag_us < 0 || lag_us > CLOCK_LAG_MAX_US)
        fail = "the robot clock does not keep simulated time";
    else if (n_status != want)
        fail = "not a status every 100 ms";
    else if (n_state != want || !state_seq_ok)
        fail = "not a state broadcast (from robot 1, seq +1 each) every 100 ms";
    else if (n_bad_frames)
        fail = "bad frames on the UART";
    else if (!formation && (last_status.robot_id != 1 || last_status.next_task_seq != 1 ||
                            last_status.active_kind != FTB_TASK_T_KIND_GRID || last_status.rejected != 0 ||
                            last_status.pose_fixes != 1))
        fail = "the last status does not show the task running and the fix applied";
    else if (formation && (last_status.active_kind != 0 || last_status.rejected != 0 ||
                           (last_status.duty_left_permille == 0 && last_status.duty_right_permille == 0) ||
                           last_state.slot != 0 || last_state.role != FTB_RADIO_MSG_T_ROLE_FOLLOWER ||
                           last_state.formation != FTB_FORMATION_CMD_T_LINE))
        fail = "the last status and broadcast do not show a follower of slot 0 driving, nothing refused";
    else if (formation && !drove_early)
        fail = "the target's broadcast sent right after the formation command was not taken (no driving before 2.06 s)";
    else if (sim.step.n < 250 || sim.busy.max >= sim.tick_cycles)
        fail = "robot_step not measured every tick, or a tick's work takes the whole tick";
    else if (free_b - stack_b < STACK_MARGIN_B)
        fail = "the stack comes within STACK_MARGIN_B of the static data";
    if (fail) {
        fprintf(stderr, "avr_sim_check %s: FAILED: %s\n", name, fail);
        return 1;
    }
    return 0;
}
