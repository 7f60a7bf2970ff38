#!/bin/sh
# Two "hosts" on one machine: network namespaces NAME-sim and NAME-robots
# joined by a veth pair, addresses 10.231.N.1 and 10.231.N.2, multicast
# routed over the link, so a run on udpm with ttl=1 crosses it as it would
# cross a lab's switch (docs/scale.md, "Several machines").
#
#   tools/launch/netns_pair.sh up NAME [N]     make them (root); N in 1..254, default 1
#   tools/launch/netns_pair.sh down NAME       remove them (the veth goes with them)
#
# Then, e.g.:
#   ip netns exec NAME-sim python3 tools/launch/run.py scenarios/default.yaml \
#       --lcm-url 'udpm://239.255.42.7:7667?ttl=1' --robots-netns NAME-robots
# Exit status: 0 done, 1 a command failed (its message on stderr), 2 bad arguments.
set -u
usage() { sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; }
case "${1:-}" in
-h|--help) usage; exit 0 ;;
up|down) ;;
*) echo "netns_pair.sh: expected up or down, got '${1:-}'" >&2; usage >&2; exit 2 ;;
esac
name=${2:-}
case "$name" in
''|*[!A-Za-z0-9_-]*) echo "netns_pair.sh: NAME '$name': letters, digits, _ and - only" >&2; exit 2 ;;
esac
if [ ${#name} -gt 12 ]; then echo "netns_pair.sh: NAME '$name': at most 12 characters" >&2; exit 2; fi
sim=$name-sim robots=$name-robots
if [ "$1" = down ]; then
    ip netns del "$sim" 2>/dev/null; ip netns del "$robots" 2>/dev/null
    exit 0
fi
n=${3:-1}
case "$n" in ''|*[!0-9]*) echo "netns_pair.sh: N '$n' is not a number in 1..254" >&2; exit 2 ;; esac
if [ "$n" -lt 1 ] || [ "$n" -gt 254 ]; then echo "netns_pair.sh: N $n is not in 1..254" >&2; exit 2; fi
run() { "$@" || { echo "netns_pair.sh: failed: $*" >&2; ip netns del "$sim" 2>/dev/null; ip netns del "$robots" 2>/dev/null; exit 1; }; }
run ip netns add "$sim"
run ip netns add "$robots"
# interface names: at most 15 characters
run ip link add "vs$name" type veth peer name "vr$name"
run ip link set "vs$name" netns "$sim"
run ip link set "vr$name" netns "$robots"
for side in "$sim vs$name 1" "$robots vr$name 2"; do
    set -- $side
    run ip -n "$1" link set lo up
    run ip -n "$1" addr add "10.231.$n.$3/24" dev "$2"
    run ip -n "$1" link set "$2" up
    run ip -n "$1" route add 224.0.0.0/4 dev "$2"
done
echo "netns_pair.sh: $sim (10.231.$n.1) and $robots (10.231.$n.2), multicast over vs$name-vr$name"
