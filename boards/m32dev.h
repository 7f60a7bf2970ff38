/* board m32dev: an ATmega32A development board (16 MHz crystal) with an
 * L298N dual H-bridge (two inputs per motor, the enable pins on the PWM)
 * and quadrature encoders, the usual student set-up of the 40-pin AVRs.
 *
 *   OC1A (PD5) / OC1B (PD4)  left / right PWM into ENA / ENB
 *   PA0 / PA1                left IN1 / IN2 (PA0 high, PA1 low: forward)
 *   PA2 / PA3                right IN3 / IN4 (PA2 high, PA3 low: forward);
 *                            both low with the enable high: the L298N's
 *                            fast stop
 *   INT0 (PD2) / INT1 (PD3)  left / right encoder A, rising edge; PC6 / PC7
 *                            the B channels (not JTAG's PC2-PC5)
 *   USART (PD0 / PD1)        the radio link
 *   PB0                      fault LED
 * Fuses (make flash FUSES=1): lfuse 0xFF (external crystal 8-16 MHz, slow
 * start-up, brown-out detection off), hfuse 0xD9 (JTAG off: PC2-PC5 are
 * I/O, SPI programming on, no boot loader).
 */
#define BOARD_MCU atmega32
#define BOARD_F_CPU 16000000UL
#define BOARD_FUSES "-U lfuse:w:0xFF:m -U hfuse:w:0xD9:m"

#define BOARD_PWM_TIMER 1           /* Timer1, fast PWM at 20 kHz */
#define BOARD_PWM_LEFT A            /* OC1A (PD5): ENA */
#define BOARD_PWM_RIGHT B           /* OC1B (PD4): ENB */
#define BOARD_DRIVE_TWO_IN 1        /* two inputs per motor (L298N) */
#define BOARD_MOTOR_PORT A
#define BOARD_LEFT_FWD_BIT 0        /* IN1 */
#define BOARD_LEFT_REV_BIT 1        /* IN2 */
#define BOARD_RIGHT_FWD_BIT 2       /* IN3 */
#define BOARD_RIGHT_REV_BIT 3       /* IN4 */

#define BOARD_ENC_LEFT_INT 0        /* INT0 (PD2) */
#define BOARD_ENC_RIGHT_INT 1       /* INT1 (PD3) */
#define BOARD_ENC_QUADRATURE 1
#define BOARD_ENC_B_PORT C
#define BOARD_ENC_B_LEFT_BIT 6
#define BOARD_ENC_B_RIGHT_BIT 7
#define BOARD_ENC_RISING 1

#define BOARD_UART 0                /* the USART (RXD PD0, TXD PD1): the radio link, 38400 8N1 */
#define BOARD_TICK_TIMER 0          /* Timer0, CTC: the 10 ms control tick */

#define BOARD_FAULT_PORT B
#define BOARD_FAULT_BIT 0
