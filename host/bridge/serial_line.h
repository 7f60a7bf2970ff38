/* serial_line: a serial device (a USB-serial adapter, a radio modem, the
 * pty of avr-robot --uart-pty) opened raw 8N1 at a baud rate, non-blocking;
 * shared by serial-bridge and the relay's host build. */
#ifndef SERIAL_LINE_H
#define SERIAL_LINE_H

/* 1 if baud is one of 9600 19200 38400 57600 115200 */
int serial_line_baud_ok(int baud);
/* The open device, or -1 after saying why on stderr as who. */
int serial_line_open(const char *who, const char *path, int baud);

#endif
