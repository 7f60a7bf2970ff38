/* hal_avr: hal.h on ATmega registers, for the board the build includes
 * (AVR_BOARD_H: build/avr/<board>/board.h, which board-check wrote from
 * boards/<board>.h and its chip's row of boards/chips.h). Register names
 * come from avr-libc, so one source serves every chip of boards/chips.h:
 * the ATmega16/32 layout (TCCR0, MCUCR/GICR, UDR) and the megaAVR 48..2560
 * layout (TCCR0A/B, EICRA/B + EIMSK, UDRn).
 *
 * Resources (the board's fields, BOARD_*):
 *   Timer0   (BOARD_TICK_TIMER) CTC; AVR_T0_PER_TICK compare interrupts a
 *            tick of AVR_TICK_MS (exact: 10 x 1 ms at 8 and 16 MHz, 1 x 10
 *            ms with /1024 at 7.3728 MHz); the robot clock counts ticks:
 *            hal_time_ms() = AVR_TICK_MS * ticks
 *   TimerN   (BOARD_PWM_TIMER, a 16-bit timer) fast PWM (mode 14, TOP =
 *            ICRn), 20 kHz, non-inverting: OCNx = left motor PWM
 *            (BOARD_PWM_LEFT), OCNy = right (BOARD_PWM_RIGHT); the pins are
 *            the chip's (AVR_PWM_PINS of board.h).
 *   Motor direction: BOARD_DRIVE_TWO_IN 0: one pin per motor (1 = forward),
 *            duty 0 holds the PWM low (a PWM+DIR bridge brakes); 1: two
 *            inputs per motor (L293D): forward / reverse pin high, duty 0
 *            = both low with the PWM high (the L293D's hard stop).
 *   INTn / INTm (BOARD_ENC_LEFT_INT / _RIGHT_INT) encoder pulses, on the
 *            board's edge. Quadrature: B (BOARD_ENC_B_PORT) low at the edge
 *            = forward (+1), high = -1; single channel: the sign of the
 *            last commanded duty (a wheel coasting through a reversal
 *            counts a few pulses the wrong way). One count per pulse (x1).
 *   USARTn   (BOARD_UART) 38400 8N1 (U2X; 0.2 % error at 8 and 16 MHz,
 *            exact at 7.3728); frames as in avr_frame.h, parsed in the RX
 *            interrupt, sent from a TX ring.
 *   Fault    BOARD_FAULT_PORT / _BIT (an LED or the buzzer), set by hal_fault().
 * All mutable state here is file-scope statics: allowed in port/, this is
 * the one robot on this chip.
 */
#include <avr/io.h>
#include <avr/interrupt.h>
#include <avr/sleep.h>
#include <util/atomic.h>

#include "hal.h"
#include "err.h"
#include "avr_frame.h"

#ifndef AVR_BOARD_H
#error "AVR_BOARD_H (build/avr/<board>/board.h, from boards/<board>.h) must be set by the build"
#endif
#include AVR_BOARD_H

#ifndef F_CPU
#error "F_CPU must be set by the build"
#endif
#define AVR_TICK_MS 10u         /* control period [ms] */
/* Timer0 per tick: /64 and 10 interrupts where F_CPU allows a 1 ms period
 * (8, 16 MHz), else /1024 and one 10 ms period (7.3728 MHz: 72 counts) */
#define AVR_TICK_CYCLES (F_CPU * AVR_TICK_MS / 1000UL)
#if AVR_TICK_CYCLES % 640UL == 0 && AVR_TICK_CYCLES / 640UL <= 256UL
#define AVR_T0_PER_TICK 10u
#define AVR_T0_OCR ((uint8_t)(AVR_TICK_CYCLES / 640UL - 1UL))
#define AVR_T0_CS ((1u << CS01) | (1u << CS00))             /* clk / 64 */
#elif AVR_TICK_CYCLES % 1024UL == 0 && AVR_TICK_CYCLES / 1024UL <= 256UL
#define AVR_T0_PER_TICK 1u
#define AVR_T0_OCR ((uint8_t)(AVR_TICK_CYCLES / 1024UL - 1UL))
#define AVR_T0_CS ((1u << CS02) | (1u << CS00))             /* clk / 1024 */
#else
#error "F_CPU gives no exact 10 ms tick with Timer0 (/64 x 10 or /1024 x 1)"
#endif
#define AVR_PWM_HZ 20000UL      /* motor PWM frequency [Hz] */
#define AVR_PWM_TOP ((uint16_t)(F_CPU / AVR_PWM_HZ - 1UL))
#define AVR_BAUD 38400UL
#define AVR_UBRR ((uint16_t)((F_CPU + 4UL * AVR_BAUD) / (8UL * AVR_BAUD) - 1UL))
/* TX ring size [bytes], its RAM cost; it holds one byte less. It must take
 * the longest frame the robot sends whole: a status, 61 + 5 B (the 64-byte
 * ring of before held 63, so no status ever went out). The shell staggers
 * the state broadcast half a period from the status (robot_loop.h), so with
 * equal periods (main_avr.c) the two never share a tick; the UART drains
 * ~38 B a 10 ms tick. */
#define AVR_TX_RING 80u
typedef char avr_tx_ring_fits[AVR_TX_RING - 1u >= AVR_FRAME_OVERHEAD + 61u ? 1 : -1];

#define AVR_CAT_(a, b) a##b
#define AVR_CAT(a, b) AVR_CAT_(a, b)
#define AVR_CAT3_(a, b, c) a##b##c
#define AVR_CAT3(a, b, c) AVR_CAT3_(a, b, c)
#define AVR_CAT4_(a, b, c, d) a##b##c##d
#define AVR_CAT4(a, b, c, d) AVR_CAT4_(a, b, c, d)

/* Timer0, the tick: the m48 layout's TCCR0A/B and OCR0A, or the m16's TCCR0 */
#ifdef TCCR0A
#define AVR_T0_VECT TIMER0_COMPA_vect
#else
#define AVR_T0_VECT TIMER0_COMP_vect
#endif

/* the USART of the radio link: the m16 layout's one (UDR, URSEL), or USARTn */
#ifdef URSEL
#define AVR_USART_M16 1
#if BOARD_UART != 0
#error "this chip has one USART: BOARD_UART 0"
#endif
#define AVR_RX_VECT USART_RXC_vect
#define AVR_UDRE_VECT USART_UDRE_vect
#define AVR_UDR UDR
#define AVR_UCSRB UCSRB
#define AVR_UDRIE UDRIE
#else
#define AVR_USART_M16 0
#define AVR_U(r) AVR_CAT(r, BOARD_UART)            /* UDR -> UDR0 */
#define AVR_UB(r, b) AVR_CAT3(r, BOARD_UART, b)    /* UCSZ, 1 -> UCSZ01 */
#if BOARD_UART == 0 && !defined(USART0_RX_vect)    /* the 48/88/168/328: USART_RX_vect */
#define AVR_RX_VECT USART_RX_vect
#define AVR_UDRE_VECT USART_UDRE_vect
#else
#define AVR_RX_VECT AVR_CAT3(USART, BOARD_UART, _RX_vect)
#define AVR_UDRE_VECT AVR_CAT3(USART, BOARD_UART, _UDRE_vect)
#endif
#define AVR_UDR AVR_U(UDR)
#define AVR_UCSRB AVR_UB(UCSR, B)
#define AVR_UDRIE AVR_U(UDRIE)
#endif

/* the PWM timer's registers: TCCRnA, OCRnx, ... */
#define AVR_PT(r) AVR_CAT(r, BOARD_PWM_TIMER)                       /* ICR -> ICR1 */
#define AVR_PTB(r, b) AVR_CAT3(r, BOARD_PWM_TIMER, b)               /* TCCR, A -> TCCR1A */
#define AVR_OCR_L AVR_PTB(OCR, BOARD_PWM_LEFT)
#define AVR_OCR_R AVR_PTB(OCR, BOARD_PWM_RIGHT)
#define AVR_COM_L AVR_CAT4(COM, BOARD_PWM_TIMER, BOARD_PWM_LEFT, 1)
#define AVR_COM_R AVR_CAT4(COM, BOARD_PWM_TIMER, BOARD_PWM_RIGHT, 1)

/* the board's port letters as registers: PORT, C -> PORTC */
#define AVR_PORT(c) AVR_CAT(PORT, c)
#define AVR_DDR(c) AVR_CAT(DDR, c)
#define AVR_PIN(c) AVR_CAT(PIN, c)
#define AVR_MOTOR_PORT AVR_PORT(BOARD_MOTOR_PORT)
#define AVR_L_FWD (1u << BOARD_LEFT_FWD_BIT)
#define AVR_R_FWD (1u << BOARD_RIGHT_FWD_BIT)
#if BOARD_DRIVE_TWO_IN
#define AVR_L_REV (1u << BOARD_LEFT_REV_BIT)
#define AVR_R_REV (1u << BOARD_RIGHT_REV_BIT)
#else
#define AVR_L_REV 0u
#define AVR_R_REV 0u
#endif
#define AVR_MOTOR_BITS (AVR_L_FWD | AVR_L_REV | AVR_R_FWD | AVR_R_REV)
#define AVR_FAULT_BIT (1u << BOARD_FAULT_BIT)
#define AVR_ENC_LEFT_VECT AVR_CAT3(INT, BOARD_ENC_LEFT_INT, _vect)
#define AVR_ENC_RIGHT_VECT AVR_CAT3(INT, BOARD_ENC_RIGHT_INT, _vect)
/* external interrupt sense bits of INTn: ISCn1 = falling edge, ISCn1 +
 * ISCn0 = rising; in MCUCR (m16 layout, INT0/1), EICRA (INT0-3) or EICRB
 * (INT4-7); the enable bit INTn in GICR (m16) or EIMSK */
#define AVR_ISC_N(n) ((1u << (2u * ((n) & 3u) + 1u)) | (BOARD_ENC_RISING ? (1u << (2u * ((n) & 3u))) : 0u))
#define AVR_ISC_IN(n, lo) (((n) < 4) == (lo) ? AVR_ISC_N(n) : 0u)
#define AVR_ISC_LO (AVR_ISC_IN(BOARD_ENC_LEFT_INT, 1) | AVR_ISC_IN(BOARD_ENC_RIGHT_INT, 1))
#define AVR_ISC_HI (AVR_ISC_IN(BOARD_ENC_LEFT_INT, 0) | AVR_ISC_IN(BOARD_ENC_RIGHT_INT, 0))
#define AVR_INT_MASK ((1u << AVR_CAT(INT, BOARD_ENC_LEFT_INT)) | (1u << AVR_CAT(INT, BOARD_ENC_RIGHT_INT)))
/* per port of a pin set, X(port, mask) (board.h): outputs; inputs with pull-ups */
#define AVR_OUTPUT(p, m) AVR_DDR(p) |= (uint8_t)(m);
#define AVR_PULL_UP(p, m) AVR_DDR(p) &= (uint8_t)~(m); AVR_PORT(p) |= (uint8_t)(m);

static volatile uint8_t avr_tick_pending;   /* ticks elapsed not yet taken */
static uint8_t avr_tick_div;                /* ms into the current tick (Timer0 ISR only) */
static volatile uint16_t avr_enc_left;      /* encoder counters [ticks], INT ISRs */
static volatile uint16_t avr_enc_right;
/* Receiving: the RX interrupt parses every byte as it comes (avr_frame.h)
 * and moves each whole frame for a channel the robot takes into the held
 * slot, which the loop empties (hal_radio_recv). One frame is held while
 * the next is received; a frame that completes while the slot is still
 * full is dropped and counted. */
static avr_frame_parser_t avr_parser;       /* RX ISR only */
static volatile uint8_t avr_held_full;      /* 1: avr_held* hold a frame; ISR sets, loop clears */
static uint8_t avr_held_ch, avr_held_len;
static uint8_t avr_held[AVR_FRAME_MAX_PAYLOAD];
static volatile uint8_t avr_rx_dropped;     /* frames lost to a full held slot */
static volatile uint8_t avr_tx_buf[AVR_TX_RING];
static volatile uint8_t avr_tx_head, avr_tx_tail;  /* head: writer; tail: ISR reads */
static uint32_t avr_tick_ms;                /* hal_time_ms(): clock at tick start [ms],
                                               AVR_TICK_MS * ticks since start */
static uint16_t avr_tick_overruns;          /* ticks the loop missed */
#if !BOARD_ENC_QUADRATURE
static volatile uint8_t avr_rev;            /* AVR_L_REV / AVR_R_REV: commanded backwards */
#endif

/* The ISR counts 8-bit only (no 32-bit ms counter to push, add and pop
 * every ms): hal_wait_tick() keeps the clock, in whole ticks. */
ISR(AVR_T0_VECT)
{
    if (++avr_tick_div >= AVR_T0_PER_TICK) {
        avr_tick_div = 0;
        if (avr_tick_pending < 255u)
            avr_tick_pending++;
    }
}

/* backwards: the B channel high at the edge, or the wheel commanded back */
#if BOARD_ENC_QUADRATURE
#define AVR_ENC_BACK_LEFT (AVR_PIN(BOARD_ENC_B_PORT) & (1u << BOARD_ENC_B_LEFT_BIT))
#define AVR_ENC_BACK_RIGHT (AVR_PIN(BOARD_ENC_B_PORT) & (1u << BOARD_ENC_B_RIGHT_BIT))
#else
#define AVR_ENC_BACK_LEFT (avr_rev & AVR_L_REV)
#define AVR_ENC_BACK_RIGHT (avr_rev & AVR_R_REV)
#endif

ISR(AVR_ENC_LEFT_VECT)
{
    if (AVR_ENC_BACK_LEFT)
        avr_enc_left--;
    else
        avr_enc_left++;
}

ISR(AVR_ENC_RIGHT_VECT)
{
    if (AVR_ENC_BACK_RIGHT)
        avr_enc_right--;
    else
        avr_enc_right++;
}

/* bit c set: the robot takes channel c (radio_table.h); frames for any
 * other channel are dropped */
#define AVR_X_TAKES(name, prefix, type, dir, len, per_step, handler) \
    | ((dir) != RADIO_TO_CC ? (1u << HAL_CH_##name) : 0u)
#define AVR_RX_CHANNELS (0u RADIO_TABLE(AVR_X_TAKES))

ISR(AVR_RX_VECT)
{
    uint8_t b = AVR_UDR;   /* read first: clears the interrupt */
    uint8_t i;
    if (avr_frame_parse_byte(&avr_parser, b) != 1 || avr_parser.ch >= 8u ||
        !(AVR_RX_CHANNELS & (1u << avr_parser.ch)))
        return;                                 /* not a whole good frame we take yet */
    if (avr_held_full) {
        avr_rx_dropped++;
        return;
    }
    for (i = 0; i < avr_parser.len; i++)
        avr_held[i] = avr_parser.buf[i];
    avr_held_ch = avr_parser.ch;
    avr_held_len = avr_parser.len;
    avr_held_full = 1;
}

ISR(AVR_UDRE_VECT)
{
    if (avr_tx_tail == avr_tx_head) {
        AVR_UCSRB &= (uint8_t)~(1u << AVR_UDRIE);   /* ring empty: stop */
        return;
    }
    AVR_UDR = avr_tx_buf[avr_tx_tail];
    avr_tx_tail = avr_tx_tail + 1u == AVR_TX_RING ? 0u : (uint8_t)(avr_tx_tail + 1u);
}

int hal_init(void)
{
    cli();
    /* motors: PWM pins and direction pins out, low */
    AVR_PWM_PINS(AVR_OUTPUT)
    AVR_DDR(BOARD_MOTOR_PORT) |= AVR_MOTOR_BITS;
    AVR_MOTOR_PORT &= (uint8_t)~AVR_MOTOR_BITS;
    AVR_DDR(BOARD_FAULT_PORT) |= AVR_FAULT_BIT;
    AVR_PORT(BOARD_FAULT_PORT) &= (uint8_t)~AVR_FAULT_BIT;
    AVR_PT(ICR) = AVR_PWM_TOP;
    AVR_OCR_L = 0;
    AVR_OCR_R = 0;
    AVR_PTB(TCCR, A) = (1u << AVR_COM_L) | (1u << AVR_COM_R) | (1u << AVR_PTB(WGM, 1));
    AVR_PTB(TCCR, B) = (1u << AVR_PTB(WGM, 3)) | (1u << AVR_PTB(WGM, 2)) | (1u << AVR_PTB(CS, 0));
    /* encoders: the interrupt pins (and the B channels) inputs with pull-ups */
    AVR_ENC_IN_PINS(AVR_PULL_UP)
#ifdef EICRA
#if AVR_ISC_LO
    EICRA = AVR_ISC_LO;
#endif
#if AVR_ISC_HI
    EICRB = AVR_ISC_HI;
#endif
    EIMSK = AVR_INT_MASK;
#else
    MCUCR |= AVR_ISC_LO;
    GICR |= AVR_INT_MASK;
#endif
#ifdef TCCR0A
    /* Timer0: CTC (mode 2), AVR_T0_PER_TICK compare matches a tick */
    TCCR0A = (1u << WGM01);
    TCCR0B = AVR_T0_CS;
    OCR0A = AVR_T0_OCR;
    TIMSK0 = (1u << OCIE0A);
#else
    TCCR0 = (1u << WGM01) | AVR_T0_CS;    /* CTC (WGM01 = bit 3), as above */
    OCR0 = AVR_T0_OCR;
    TIMSK |= (1u << OCIE0);
#endif
#if AVR_USART_M16
    UBRRH = (uint8_t)(AVR_UBRR >> 8);
    UBRRL = (uint8_t)AVR_UBRR;
    UCSRA = (1u << U2X);
    UCSRC = (1u << URSEL) | (1u << UCSZ1) | (1u << UCSZ0);
    UCSRB = (1u << RXEN) | (1u << TXEN) | (1u << RXCIE);
#else
    AVR_UB(UBRR, H) = (uint8_t)(AVR_UBRR >> 8);
    AVR_UB(UBRR, L) = (uint8_t)AVR_UBRR;
    AVR_UB(UCSR, A) = (1u << AVR_U(U2X));
    AVR_UB(UCSR, C) = (1u << AVR_UB(UCSZ, 1)) | (1u << AVR_UB(UCSZ, 0));
    AVR_UB(UCSR, B) = (1u << AVR_U(RXEN)) | (1u << AVR_U(TXEN)) | (1u << AVR_U(RXCIE));
#endif
    avr_frame_parser_init(&avr_parser);
    set_sleep_mode(SLEEP_MODE_IDLE);
    sei();
    return ERR_OK;
}

/* hal_robot_id(): main_avr.c, the one object built per robot */

int hal_wait_tick(void)
{
    for (;;) {
        cli();
        uint8_t n = avr_tick_pending;
        if (n) {
            avr_tick_pending = 0;
            sei();
            if (n > 1u)
                avr_tick_overruns = (uint16_t)(avr_tick_overruns + n - 1u);
            /* the clock at the start of the latest tick (a late loop skips
             * the missed ones) */
            avr_tick_ms += (uint16_t)(n * AVR_TICK_MS);
            return 0;
        }
        /* sei; sleep: the instruction after sei runs before any interrupt,
         * so a tick cannot slip in between the test and the sleep */
        sleep_enable();
        sei();
        sleep_cpu();
        sleep_disable();
    }
}

/* No RFID reader driver yet: a UART or SPI reader (e.g. an RDM6300 or an
 * MFRC522) would report its tag id and read time here. Until then the robot
 * never reads a tag, and the tag map stays unused. No range sensors. */
void hal_read_inputs(robot_input_t *in)
{
    in->now_ms = avr_tick_ms;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
        in->enc_left_ticks = avr_enc_left;
        in->enc_right_ticks = avr_enc_right;
    }
}

/* OCRnx per permille of duty, Q16: (TOP + 1) / 1000 * 65536, rounded up so
 * that 1000 permille gives exactly TOP + 1 (always high). Exact for every
 * duty at 8 and 16 MHz ((TOP + 1) / 1000 is 0.4 or 0.8, so the true
 * product's fraction is a multiple of 0.2 and the Q16 excess, < 0.01,
 * never carries it over); within one count at 7.3728 MHz (TOP + 1 = 368). */
#define AVR_OCR_PER_PERMILLE_Q16 \
    ((uint16_t)((((uint32_t)AVR_PWM_TOP + 1UL) * 65536UL + 999UL) / 1000UL))

/* noinline: one copy for both motors (~20 B) */
__attribute__((noinline))
static uint16_t avr_duty_to_ocr(int16_t duty_permille)
{
    uint16_t mag = (uint16_t)(duty_permille < 0 ? -duty_permille : duty_permille);
    if (mag > 1000u)
        mag = 1000u;
    /* 16 x 16 -> 32-bit multiply and a shift: no 32-bit division */
    return (uint16_t)(((uint32_t)mag * AVR_OCR_PER_PERMILLE_Q16) >> 16);
}


#if BOARD_DRIVE_TWO_IN
/* the direction inputs of one motor: forward, reverse, or both low (stop) */
#define AVR_DIR_BITS(duty, fwd, rev) ((duty) > 0 ? (fwd) : (duty) < 0 ? (rev) : 0u)
#define AVR_STOP_OCR(duty, ocr) ((duty) == 0 ? AVR_PWM_TOP + 1u : (ocr))   /* hard stop */
#else
#define AVR_DIR_BITS(duty, fwd, rev) ((duty) >= 0 ? (fwd) : 0u)
#define AVR_STOP_OCR(duty, ocr) (ocr)
#endif

void hal_motors_set(int16_t duty_left_permille, int16_t duty_right_permille)
{
    uint8_t dir = AVR_MOTOR_PORT & (uint8_t)~AVR_MOTOR_BITS;
    dir |= AVR_DIR_BITS(duty_left_permille, AVR_L_FWD, AVR_L_REV);
    dir |= AVR_DIR_BITS(duty_right_permille, AVR_R_FWD, AVR_R_REV);
    AVR_MOTOR_PORT = dir;
#if !BOARD_ENC_QUADRATURE
    avr_rev = (uint8_t)((duty_left_permille < 0 ? AVR_L_REV : 0u) |
                        (duty_right_permille < 0 ? AVR_R_REV : 0u));
#endif
    /* 16-bit writes through the timer's TEMP register: safe, no ISR uses it */
    AVR_OCR_L = AVR_STOP_OCR(duty_left_permille, avr_duty_to_ocr(duty_left_permille));
    AVR_OCR_R = AVR_STOP_OCR(duty_right_permille, avr_duty_to_ocr(duty_right_permille));
}

/* A held frame for another channel than the one asked for waits until
 * that channel is read: the loop reads every channel it takes each tick
 * (radio_table.h order), so at most until later in the same tick. */
int hal_radio_recv(hal_channel_t ch, uint8_t *buf, uint16_t max_len)
{
    uint8_t i, len = avr_held_len;
    if (!avr_held_full || avr_held_ch != (uint8_t)ch)
        return 0;
    if (len <= max_len)
        for (i = 0; i < len; i++)
            buf[i] = avr_held[i];
    avr_held_full = 0;                          /* the ISR may fill it again */
    return len <= max_len ? len : ERR_FULL;
}

static void avr_tx_put(uint8_t b)
{
    avr_tx_buf[avr_tx_head] = b;
    avr_tx_head = avr_tx_head + 1u == AVR_TX_RING ? 0u : (uint8_t)(avr_tx_head + 1u);
}

int hal_radio_send(hal_channel_t ch, const uint8_t *buf, uint16_t len)
{
    uint8_t used, tail, c1 = 0, c2 = 0;
    uint16_t i;
    if (len > 255u || ch == HAL_CH_TASK || ch == HAL_CH_POSE_FIX)
        return ERR_INVAL;
    tail = avr_tx_tail;                         /* once: the ISR moves it */
    used = (uint8_t)(avr_tx_head >= tail ? (uint8_t)(avr_tx_head - tail)
                                         : (uint8_t)(AVR_TX_RING - tail + avr_tx_head));
    if ((uint16_t)(AVR_TX_RING - 1u - used) < len + AVR_FRAME_OVERHEAD)
        return ERR_FULL;   /* whole frames only: drop this one */
    avr_tx_put(AVR_FRAME_SYNC);
    avr_tx_put((uint8_t)ch);
    avr_frame_sum(&c1, &c2, (uint8_t)ch);
    avr_tx_put((uint8_t)len);
    avr_frame_sum(&c1, &c2, (uint8_t)len);
    for (i = 0; i < len; i++) {
        avr_tx_put(buf[i]);
        avr_frame_sum(&c1, &c2, buf[i]);
    }
    avr_tx_put(c1);
    avr_tx_put(c2);
    AVR_UCSRB |= (uint8_t)(1u << AVR_UDRIE);   /* start / keep sending */
    return ERR_OK;
}

void hal_tick_done(void)
{
}

void hal_fault(int16_t err)
{
    (void)err;
    AVR_PORT(BOARD_FAULT_PORT) |= AVR_FAULT_BIT;
    hal_motors_set(0, 0);
}
