/* board sparkv: NEX Robotics Spark V (ATmega16A on a 7.3728 MHz crystal).
 *
 * Source: NEX Robotics, "SPARK V ATMEGA16 Hardware Manual", Table 3.2 "Pin
 * functions for the motion control" and Table 3.3 (manualslib.com manual
 * 3491400, p. 19): PD5 (OC1A) left PWM, PD4 (OC1B) right PWM, PB0/PB1 left
 * direction, PB2/PB3 right direction into an L293D; hard stop = all four
 * low with the PWM high, soft (free-running) stop = PWM low. NEX's sample
 * code for the robot ("Microcontroller: atmega16, Frequency: 7372800";
 * motion_set(0x06) = forward = PB1 + PB2; left_encoder_pin_config: PD3 /
 * INT1, right: PD2 / INT0, falling edge; buzzer on PC3) gives the clock,
 * which of each pair is forward, the encoder pins and the buzzer. The
 * position encoders are single-channel (a slotted disc and one optical
 * sensor): hal_avr.c takes each pulse's sign from the commanded direction.
 * Fuses (make flash FUSES=1): lfuse 0xFF (external crystal 3-8 MHz, slow
 * start-up, brown-out detection off), hfuse 0xD9 (JTAG off: PC2-PC5 are
 * I/O, SPI programming on, no boot loader).
 */
#define BOARD_MCU atmega16
#define BOARD_F_CPU 7372800UL
#define BOARD_FUSES "-U lfuse:w:0xFF:m -U hfuse:w:0xD9:m"

#define BOARD_PWM_TIMER 1           /* Timer1, fast PWM at 20 kHz */
#define BOARD_PWM_LEFT A            /* OC1A: the left motor's PWM */
#define BOARD_PWM_RIGHT B           /* OC1B: the right's */
#define BOARD_DRIVE_TWO_IN 1        /* two direction inputs per motor (L293D) */
#define BOARD_MOTOR_PORT B
#define BOARD_LEFT_FWD_BIT 1        /* PB1 high, PB0 low: left wheel forward */
#define BOARD_LEFT_REV_BIT 0
#define BOARD_RIGHT_FWD_BIT 2       /* PB2 high, PB3 low: right wheel forward */
#define BOARD_RIGHT_REV_BIT 3

#define BOARD_ENC_LEFT_INT 1
#define BOARD_ENC_RIGHT_INT 0       /* left encoder on INT1 (PD3), right on INT0 (PD2) */
#define BOARD_ENC_QUADRATURE 0      /* single channel: sign from the commanded direction */
#define BOARD_ENC_RISING 0          /* count falling edges, as NEX's code does */

#define BOARD_UART 0                /* USART0 (RXD PD0, TXD PD1): the radio link, 38400 8N1 */
#define BOARD_TICK_TIMER 0          /* Timer0, CTC: the 10 ms control tick */

#define BOARD_FAULT_PORT C          /* the buzzer (PC3) sounds on hal_fault() */
#define BOARD_FAULT_BIT 3
