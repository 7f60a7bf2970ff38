#!/usr/bin/env python3
"""include_check.py: proto/ is below the firmware and the hosts; it includes
nothing from above it.

  include_check.py [DIR]     (default proto)

Every `#include "x.h"` of DIR/*.c and DIR/*.h must name a file of DIR or a
header generated from lcmtypes/ (msg_*.h by proto/msggen.py, ftb_*.h by
lcm-gen); <...> system headers are free. Exit 0 and one line saying how
many includes were checked, or exit 1 and one line per include from above:
file:line: "header" is not proto's.
"""
import glob
import os
import re
import sys

GENERATED = re.compile(r'^(msg_\w+|ftb_\w+)\.h$')


def main(argv):
    if len(argv) > 1 and argv[1] in ('-h', '--help'):
        print(__doc__.strip())
        return 0
    top = argv[1] if len(argv) > 1 else 'proto'
    files = sorted(glob.glob(os.path.join(top, '*.c')) + glob.glob(os.path.join(top, '*.h')))
    if not files:
        print('include_check: %s: no .c or .h files' % top, file=sys.stderr)
        return 2
    bad, n = [], 0
    for path in files:
        with open(path) as f:
            for line_no, line in enumerate(f, 1):
                m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
                if not m:
                    continue
                n += 1
                h = m.group(1)
                if not (os.path.exists(os.path.join(top, h)) or GENERATED.match(h)):
                    bad.append('%s:%d: "%s" is not proto\'s (a header from above it)' % (path, line_no, h))
    for b in bad:
        print('include_check: ' + b, file=sys.stderr)
    if bad:
        return 1
    print('include_check: %s: %d includes in %d files, none from above it' % (top, n, len(files)))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
