/* board uno: an Arduino Uno (ATmega328P, 16 MHz crystal) with a PWM+DIR
 * motor shield and quadrature encoders; the generic board's pins where the
 * 328P has them.
 *
 *   OC1A (PB1, D9) / OC1B (PB2, D10)  left / right PWM (duty 0 = brake)
 *   PC0 / PC1 (A0 / A1)               left / right direction, 1 = forward
 *   INT0 (PD2, D2) / INT1 (PD3, D3)   left / right encoder A, rising edge;
 *                                     PD6 / PD7 (D6 / D7) the B channels
 *   PB5 (D13)                         the Uno's LED: fault
 * Flashing over the Uno's boot loader (PROGRAMMER=arduino PORT=/dev/ttyACM0)
 * keeps its fuses; over ISP (FUSES=1) the boot loader goes: lfuse 0xFF
 * (16 MHz crystal), hfuse 0xD9 (SPI programming on, reset to 0, no boot
 * loader), efuse 0xFD (brown-out at 2.7 V).
 */
#define BOARD_MCU atmega328p
#define BOARD_F_CPU 16000000UL
#define BOARD_FUSES "-U lfuse:w:0xFF:m -U hfuse:w:0xD9:m -U efuse:w:0xFD:m"

#define BOARD_PWM_TIMER 1           /* Timer1, fast PWM at 20 kHz */
#define BOARD_PWM_LEFT A            /* OC1A: the left motor's PWM */
#define BOARD_PWM_RIGHT B           /* OC1B: the right's */
#define BOARD_DRIVE_TWO_IN 0
#define BOARD_MOTOR_PORT C
#define BOARD_LEFT_FWD_BIT 0
#define BOARD_RIGHT_FWD_BIT 1

#define BOARD_ENC_LEFT_INT 0
#define BOARD_ENC_RIGHT_INT 1
#define BOARD_ENC_QUADRATURE 1
#define BOARD_ENC_B_PORT D
#define BOARD_ENC_B_LEFT_BIT 6
#define BOARD_ENC_B_RIGHT_BIT 7
#define BOARD_ENC_RISING 1

#define BOARD_UART 0                /* USART0 (RXD PD0, TXD PD1): the radio link, 38400 8N1 */
#define BOARD_TICK_TIMER 0          /* Timer0, CTC: the 10 ms control tick */

#define BOARD_FAULT_PORT B
#define BOARD_FAULT_BIT 5
