/* tagmap: placeholder for the RFID tag map (capacity only, for now). */
#ifndef TAGMAP_H
#define TAGMAP_H
#define TAGMAP_CAPACITY 128
#endif
