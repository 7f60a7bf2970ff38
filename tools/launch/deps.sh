#!/usr/bin/env bash
# deps.sh: install what the testbed needs on Debian/Ubuntu, only what is missing.
# Usage: tools/launch/deps.sh            (build + run + test packages)
# make runs it before anything else (the deps stamp in the Makefile), so the
# first `make sim`, `make test` or `make firmware` on a fresh machine installs
# and then builds. PKGS below is the one list of the Debian packages that
# every make target needs; add a new one here and nowhere else.
# As root it runs apt-get; otherwise it uses sudo if that needs no password,
# else it prints the command to run and exits 1. xvfb (xvfb-run) is for make spy
# on a machine without a display, as tools/spy.sh suggests.
set -euo pipefail
if [ "${1:-}" = --help ] || [ "${1:-}" = -h ]; then   # the comment above is the usage
    sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'
    exit 0
fi

PKGS=(build-essential pkg-config python3 python3-venv
      liblcm-dev liblcm-bin liblcm-java libode-dev libccd-dev libyaml-dev
      libcmocka-dev libsodium-dev gcc-avr avr-libc binutils-avr simavr libsimavr-dev avrdude
      default-jdk-headless libjchart2d-java libopencv-dev libapriltag-dev
      chromium chromium-driver gcc-xtensa-lx106 picolibc-xtensa-lx106-elf
      mosquitto mosquitto-clients libmosquitto-dev xvfb xauth)

# One dpkg-query for all (make runs this whenever dpkg's status changed).
# (dpkg-query exits 1 when any package is unknown: that is the point here.)
installed=" $({ dpkg-query -W -f='${Status} ${Package}\n' "${PKGS[@]}" 2>/dev/null || true; } |
              awk '$1 == "install" && $2 == "ok" && $3 == "installed" {printf "%s ", $4}')"
missing=()
for p in "${PKGS[@]}"; do
    case "$installed" in *" $p "*) ;; *) missing+=("$p");; esac
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "deps: installing missing Debian packages: ${missing[*]}"
if [ "$(id -u)" -eq 0 ]; then
    SUDO=()
elif sudo -n true 2>/dev/null; then
    SUDO=(sudo -n)
else
    echo "deps: these packages are missing; please run:" >&2
    echo "    sudo apt-get install -y ${missing[*]}" >&2
    exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${SUDO[@]}" apt-get update -qq
"${SUDO[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
