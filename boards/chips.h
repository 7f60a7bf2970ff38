/* chips: the AVRs the firmware builds for and avr-robot runs, one row each.
 * The one list of chips: mk/avr.mk (make firmware, firmware-check, make
 * help), tools/launch/board_check.c (every board file is checked against
 * its chip's row at build time), the scenario loader (firmware: NAME),
 * sim/avrsim (simavr's core) and tests/avr/avr_sim_check.c all read it.
 * The HAL (firmware/port/avr/hal_avr.c) takes register names from avr-libc
 * and the pins of the board's timer and interrupts from board_check's
 * header, so a new row is all a new chip needs, if avr-gcc (-mmcu) and
 * simavr (its core) both know it.
 *
 * AVR_CHIP(name, mmcu, simavr, flash_B, ram_B, regs, part, signature, timers16, ints, uarts, ports, board)
 *   name       what a scenario's firmware: and make TARGET= say
 *   mmcu       avr-gcc's -mmcu;  simavr: simavr's core (avr_make_mcu_by_name)
 *   flash_B, ram_B   the chip's flash and SRAM [bytes]; the image's budget
 *              keeps 2048 B of flash and 320 B of RAM (the stack) free
 *   regs       register layout: m16 (ATmega16/32: TCCR0, MCUCR/GICR, UDR) or
 *              m48 (the megaAVR 48/88/168/328/164/324/644/1284/1280/2560
 *              layout: TCCR0A/B, EICRA/EIMSK, UDRn)
 *   part, signature  avrdude's -p and the device signature (flash-check)
 *   timers16   the 16-bit timers and their output-compare pins A/B[/C]:
 *              "1=D5/D4" = Timer1, OC1A on PD5, OC1B on PD4
 *   ints       the external interrupts and their pins: "0=D2 1=D3"
 *   uarts      the USARTs and their RXD/TXD pins: "0=D0/D1"
 *   ports      the I/O ports the chip has
 *   board      the board a TARGET= alone builds ("" = none: name a BOARD=)
 * Sources: the chips' datasheets (pin configurations, "Alternate Port
 * Functions"), avr-libc's io headers, avrdude.conf.
 */
AVR_CHIP(atmega16,   atmega16a,  atmega16,   16384,  1024, m16, m16,    1e9403, "1=D5/D4",                               "0=D2 1=D3 2=B2",                         "0=D0/D1",                         "ABCD",        "generic")
AVR_CHIP(atmega16a,  atmega16a,  atmega16,   16384,  1024, m16, m16,    1e9403, "1=D5/D4",                               "0=D2 1=D3 2=B2",                         "0=D0/D1",                         "ABCD",        "generic")
AVR_CHIP(atmega32,   atmega32,   atmega32,   32768,  2048, m16, m32,    1e9502, "1=D5/D4",                               "0=D2 1=D3 2=B2",                         "0=D0/D1",                         "ABCD",        "m32dev")
AVR_CHIP(atmega164p, atmega164p, atmega164p, 16384,  1024, m48, m164p,  1e940a, "1=D5/D4",                               "0=D2 1=D3 2=B2",                         "0=D0/D1 1=D2/D3",                 "ABCD",        "")
AVR_CHIP(atmega324p, atmega324p, atmega324p, 32768,  2048, m48, m324p,  1e9508, "1=D5/D4",                               "0=D2 1=D3 2=B2",                         "0=D0/D1 1=D2/D3",                 "ABCD",        "")
AVR_CHIP(atmega644p, atmega644p, atmega644p, 65536,  4096, m48, m644p,  1e960a, "1=D5/D4",                               "0=D2 1=D3 2=B2",                         "0=D0/D1 1=D2/D3",                 "ABCD",        "")
AVR_CHIP(atmega1284p,atmega1284p,atmega1284p,131072,16384, m48, m1284p, 1e9705, "1=D5/D4 3=B6/B7",                       "0=D2 1=D3 2=B2",                         "0=D0/D1 1=D2/D3",                 "ABCD",        "")
AVR_CHIP(atmega168,  atmega168,  atmega168,  16384,  1024, m48, m168,   1e9406, "1=B1/B2",                               "0=D2 1=D3",                              "0=D0/D1",                         "BCD",         "")
AVR_CHIP(atmega328p, atmega328p, atmega328p, 32768,  2048, m48, m328p,  1e950f, "1=B1/B2",                               "0=D2 1=D3",                              "0=D0/D1",                         "BCD",         "uno")
AVR_CHIP(atmega1280, atmega1280, atmega1280, 131072, 8192, m48, m1280,  1e9703, "1=B5/B6/B7 3=E3/E4/E5 4=H3/H4/H5 5=L3/L4/L5", "0=D0 1=D1 2=D2 3=D3 4=E4 5=E5 6=E6 7=E7", "0=E0/E1 1=D2/D3 2=H0/H1 3=J0/J1", "ABCDEFGHJKL", "")
AVR_CHIP(atmega2560, atmega2560, atmega2560, 262144, 8192, m48, m2560,  1e9801, "1=B5/B6/B7 3=E3/E4/E5 4=H3/H4/H5 5=L3/L4/L5", "0=D0 1=D1 2=D2 3=D3 4=E4 5=E5 6=E6 7=E7", "0=E0/E1 1=D2/D3 2=H0/H1 3=J0/J1", "ABCDEFGHJKL", "mega2560")
