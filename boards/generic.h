/* board generic: an ATmega16A at 8 MHz on a PWM+DIR motor driver (one
 * direction pin per motor, e.g. a DRV8801) and quadrature encoders.
 *
 *   OC1A (PD5) / OC1B (PD4)  left / right PWM; duty 0 holds it low, which a
 *                            PWM+DIR bridge turns into brake (slow decay)
 *   PC0 / PC1                left / right direction, 1 = forward
 *   INT0 (PD2) / INT1 (PD3)  left / right encoder A, rising edge; PD6 / PD7
 *                            the B channels: B low at the A edge = forward
 *   PB0                      fault LED
 * Fuses (make flash FUSES=1): lfuse 0xE4 (internal RC oscillator 8 MHz,
 * brown-out detection off), hfuse 0xD9 (JTAG off: PC2-PC5 are I/O, SPI
 * programming on, no boot loader).
 */
#define BOARD_MCU atmega16
#define BOARD_F_CPU 8000000UL
#define BOARD_FUSES "-U lfuse:w:0xE4:m -U hfuse:w:0xD9:m"

#define BOARD_PWM_TIMER 1           /* Timer1, fast PWM at 20 kHz */
#define BOARD_PWM_LEFT A            /* OC1A: the left motor's PWM */
#define BOARD_PWM_RIGHT B           /* OC1B: the right's */
#define BOARD_DRIVE_TWO_IN 0        /* one direction pin per motor, 1 = forward */
#define BOARD_MOTOR_PORT C
#define BOARD_LEFT_FWD_BIT 0
#define BOARD_RIGHT_FWD_BIT 1

#define BOARD_ENC_LEFT_INT 0
#define BOARD_ENC_RIGHT_INT 1       /* left encoder A on INT0 (PD2), right on INT1 (PD3) */
#define BOARD_ENC_QUADRATURE 1      /* B channels on port D */
#define BOARD_ENC_B_PORT D
#define BOARD_ENC_B_LEFT_BIT 6
#define BOARD_ENC_B_RIGHT_BIT 7
#define BOARD_ENC_RISING 1

#define BOARD_UART 0                /* USART0 (RXD PD0, TXD PD1): the radio link, 38400 8N1 */
#define BOARD_TICK_TIMER 0          /* Timer0, CTC: the 10 ms control tick */

#define BOARD_FAULT_PORT B
#define BOARD_FAULT_BIT 0
