/* board mega2560: an Arduino Mega 2560 (ATmega2560, 16 MHz crystal) with a
 * PWM+DIR motor shield and quadrature encoders. The Uno's pins D9/D10 are
 * not Timer1 on the Mega, and D2/D3 are INT4/INT5 there, so:
 *
 *   OC4A (PH3, D6) / OC4B (PH4, D7)   left / right PWM, Timer4 (duty 0 = brake)
 *   PA2 / PA3 (D24 / D25)             left / right direction, 1 = forward
 *   INT4 (PE4, D2) / INT5 (PE5, D3)   left / right encoder A, rising edge;
 *                                     PA0 / PA1 (D22 / D23) the B channels
 *   USART0 (PE0 / PE1, D0 / D1)       the radio link (the board's USB serial)
 *   PB7 (D13)                         the Mega's LED: fault
 * Flashing over the Mega's boot loader (stk500v2): PROGRAMMER=wiring
 * PORT=/dev/ttyACM0 BAUD=115200 keeps its fuses; over ISP (FUSES=1) the
 * boot loader goes: lfuse 0xFF (16 MHz crystal), hfuse 0xD9 (SPI
 * programming on, reset to 0, no boot loader), efuse 0xFD (brown-out at
 * 2.7 V).
 */
#define BOARD_MCU atmega2560
#define BOARD_F_CPU 16000000UL
#define BOARD_FUSES "-U lfuse:w:0xFF:m -U hfuse:w:0xD9:m -U efuse:w:0xFD:m"

#define BOARD_PWM_TIMER 4           /* Timer4, fast PWM at 20 kHz */
#define BOARD_PWM_LEFT A            /* OC4A (PH3, D6): the left motor's PWM */
#define BOARD_PWM_RIGHT B           /* OC4B (PH4, D7): the right's */
#define BOARD_DRIVE_TWO_IN 0        /* one direction pin per motor, 1 = forward */
#define BOARD_MOTOR_PORT A
#define BOARD_LEFT_FWD_BIT 2        /* PA2, D24 */
#define BOARD_RIGHT_FWD_BIT 3       /* PA3, D25 */

#define BOARD_ENC_LEFT_INT 4        /* INT4 (PE4, D2) */
#define BOARD_ENC_RIGHT_INT 5       /* INT5 (PE5, D3) */
#define BOARD_ENC_QUADRATURE 1
#define BOARD_ENC_B_PORT A
#define BOARD_ENC_B_LEFT_BIT 0      /* PA0, D22 */
#define BOARD_ENC_B_RIGHT_BIT 1     /* PA1, D23 */
#define BOARD_ENC_RISING 1

#define BOARD_UART 0                /* USART0 (RXD PE0, TXD PE1): the radio link, 38400 8N1 */
#define BOARD_TICK_TIMER 0          /* Timer0, CTC: the 10 ms control tick */

#define BOARD_FAULT_PORT B
#define BOARD_FAULT_BIT 7           /* PB7, D13: the LED */
