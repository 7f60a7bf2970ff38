#!/usr/bin/env bash
# spy.sh: lcm-spy that decodes the testbed's types. Debian's lcm-spy wrapper passes
# -Xincgc (gone since Java 9) and leaves jchart2d's own dependencies off the
# class path, so we start lcm.spy.Spy ourselves.
# usage: tools/launch/spy.sh build/ftb_types.jar [extra lcm-spy options]   (make spy)
# The bus, first found of: LCM_DEFAULT_URL; RUN=runs/<run> (its bus.url);
# the newest run folder under runs/ whose launcher is still running (every
# run has a bus of its own, tools/launch/run.py); else LCM's default.
#   tools/launch/spy.sh --print-url   only print the URL it would watch
#   tools/launch/spy.sh --help        this text
set -euo pipefail
if [ "${1:-}" = --help ] || [ "${1:-}" = -h ]; then   # the comment above is the usage
    sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'
    exit 0
fi
root=$(cd "$(dirname "$0")/.." && pwd)

live_run() {    # newest run folder with a bus.url and a live launcher.pid
    local d pid
    for d in $(ls -1dt "${RUNS_DIR:-$root/runs}"/*/ 2>/dev/null); do
        [ -r "$d/bus.url" ] && [ -r "$d/launcher.pid" ] || continue
        pid=$(cat "$d/launcher.pid")
        if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then echo "${d%/}"; return 0; fi
    done
    return 1
}

if [ -n "${LCM_DEFAULT_URL:-}" ]; then
    url=$LCM_DEFAULT_URL; from="LCM_DEFAULT_URL"
elif [ -n "${RUN:-}" ]; then
    [ -r "$RUN/bus.url" ] || { echo "spy: $RUN/bus.url: no such file (RUN must be a run folder, runs/<run>)" >&2; exit 2; }
    url=$(head -n1 "$RUN/bus.url"); from="$RUN"
elif run=$(live_run); then
    url=$(head -n1 "$run/bus.url"); from="$run (the newest live run)"
else
    url="udpm://239.255.76.67:7667?ttl=0"; from="LCM's default: no live run found under runs/"
fi
if [ "${1:-}" = "--print-url" ]; then echo "$url"; exit 0; fi
jar=${1:?usage: spy.sh TYPES_JAR | --print-url}; shift
cp="$jar:/usr/share/java/lcm.jar:/usr/share/java/jchart2d.jar"
# commons-io: xmlgraphics-commons needs it, and without it lcm-spy's
# ClassDiscoverer (which scans every jar of the class path for LCM types)
# prints a harmless NoClassDefFoundError trace for two of its classes
for dep in jide-oss xmlgraphics-commons commons-io; do
    [ -r "/usr/share/java/$dep.jar" ] && cp="$cp:/usr/share/java/$dep.jar"
done
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
    echo "spy: no display (DISPLAY is not set); lcm-spy is a window. Run it on a desktop," >&2
    echo "     or under Xvfb: xvfb-run -a tools/launch/spy.sh $jar" >&2
    exit 2
fi
echo "spy: watching $url ($from)"
# --add-exports: jide-oss (a jchart2d dependency) reaches into Swing internals
exec java -Djava.net.preferIPv4Stack=true --add-exports java.desktop/sun.swing=ALL-UNNAMED \
    -cp "$cp" lcm.spy.Spy --lcm-url="$url" "$@"
