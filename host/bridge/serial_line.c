/* serial_line: see serial_line.h. */
#include "serial_line.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <termios.h>
#include <unistd.h>

static speed_t baud_code(int baud)
{
    switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    default: return 0;
    }
}

int serial_line_baud_ok(int baud) { return baud_code(baud) != 0; }

int serial_line_open(const char *who, const char *path, int baud)
{
    struct termios tio;
    int fd = open(path, O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd < 0 || tcgetattr(fd, &tio) != 0) {
        fprintf(stderr, "%s: --device %s: %s\n", who, path, strerror(errno));
        if (fd >= 0)
            close(fd);
        return -1;
    }
    cfmakeraw(&tio);
    tio.c_cflag |= CLOCAL | CREAD;
    cfsetispeed(&tio, baud_code(baud));
    cfsetospeed(&tio, baud_code(baud));
    if (tcsetattr(fd, TCSANOW, &tio) != 0) {
        fprintf(stderr, "%s: --device %s: cannot set %d baud 8N1 raw: %s\n", who, path, baud, strerror(errno));
        close(fd);
        return -1;
    }
    return fd;
}
