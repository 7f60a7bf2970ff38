#!/usr/bin/env bash
# lcm-spy that decodes the testbed's types. Debian's lcm-spy wrapper passes
# -Xincgc (gone since Java 9) and leaves jchart2d's own dependencies off the
# class path, so we start lcm.spy.Spy ourselves.
#   tools/spy.sh build/ftb_types.jar [extra lcm-spy options]
# The bus is LCM_DEFAULT_URL, else LCM's default (the one `make sim` uses).
set -euo pipefail
jar=${1:?usage: spy.sh TYPES_JAR}; shift
cp="$jar:/usr/share/java/lcm.jar:/usr/share/java/jchart2d.jar"
for dep in jide-oss xmlgraphics-commons; do
    [ -r "/usr/share/java/$dep.jar" ] && cp="$cp:/usr/share/java/$dep.jar"
done
url=${LCM_DEFAULT_URL:-udpm://239.255.76.67:7667?ttl=0}
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
    echo "spy: no display (DISPLAY is not set); lcm-spy is a window. Run it on a desktop," >&2
    echo "     or under Xvfb: xvfb-run -a tools/spy.sh $jar" >&2
    exit 2
fi
echo "spy: watching $url"
# --add-exports: jide-oss (a jchart2d dependency) reaches into Swing internals
exec java -Djava.net.preferIPv4Stack=true --add-exports java.desktop/sun.swing=ALL-UNNAMED \
    -cp "$cp" lcm.spy.Spy --lcm-url="$url" "$@"
