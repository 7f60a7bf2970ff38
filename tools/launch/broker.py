"""The run's MQTT broker (Mosquitto) for robots on `link: mqtt` (docs/mqtt.md).

    b = Broker(run_dir, run_id, ids, listen="127.0.0.1")   # writes mqtt/ in the run folder
    b.argv()            # mosquitto -c <run>/mqtt/mosquitto.conf
    b.watch(proc.stdout, say)   # its log (stdout): into broker.log, the ACL's refusals counted
    b.wait_ready(proc)  # until it takes connections (or it died: RuntimeError naming it)
    b.denied            # {login: {topic under the root: publishes the ACL refused}}

Everything the broker reads is written into the run folder's mqtt/:
mosquitto.conf (one listener on `listen` only, no anonymous login, no
persistence, its log in broker.log), passwd (mosquitto_passwd's hashes;
the plain passwords only in each user's <user>.cred, mode 0600, read by
the relay or the bridge it belongs to), and acl:

    user rNN    write <root>/RNN/status, /radio, /heartbeat
                read  <root>/RNN/task, /pose_fix, /peers, /formation, <root>/cc/heartbeat
    user bridge readwrite <root>/#

so a robot's login can publish only its own topics and read only its own
commands and its radio. <root> is ftb/<run id, 16 hex digits>.

Mosquitto says that its ACL refused a publish only in its debug log, which
also has a line per packet (tens a second). So the broker logs at debug
level to its stdout, and watch() keeps every line but the per-packet ones
(PUBLISH, PUBACK, PINGREQ, PINGRESP received or sent) in broker.log and
counts each "Denied PUBLISH" by the login of the client (from its connect
line) and the topic; the first of each pair is said through say().
"""
import getpass
import os
import secrets
import shutil
import socket
import re
import subprocess
import threading
import time

USERS_ROBOT_UP = ("status", "radio", "heartbeat")
USERS_ROBOT_DOWN = ("task", "pose_fix", "peers", "formation")


PER_PACKET = re.compile(r"^\S+: (Received|Sending) (PUBLISH|PUBACK|PINGREQ|PINGRESP) ")
CONNECTED = re.compile(r"New client connected from \S+ as (.+) \(p\d+, c\d+, k\d+(?:, u'([^']*)')?\)")
DENIED = re.compile(r"Denied PUBLISH from (.+) \(d\d, q\d, r\d, m\d+, '([^']*)'")


def topic_root(run_id):
    return "ftb/%016x" % (run_id & 0xFFFFFFFFFFFFFFFF)


def free_port(host):
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    s.bind((host, 0))
    port = s.getsockname()[1]
    s.close()
    return port


class Broker:
    def __init__(self, run_dir, run_id, ids, listen="127.0.0.1"):
        self.dir = os.path.join(run_dir, "mqtt")
        os.makedirs(self.dir, exist_ok=True)
        self.root = topic_root(run_id)
        self.listen = listen
        self.host = "127.0.0.1" if listen in ("0.0.0.0", "127.0.0.1") else listen
        self.port = free_port(listen)
        self.ids = list(ids)
        self.conf = os.path.join(self.dir, "mosquitto.conf")
        self.log = os.path.join(self.dir, "broker.log")
        self.denied = {}   # {login: {topic under the root: publishes refused by the ACL}}
        self.logins = {}   # client id -> login, from the connect lines
        users = ["bridge"] + ["r%02d" % i for i in self.ids]
        self.cred = {}
        plain = os.path.join(self.dir, "passwd")
        with open(os.open(plain, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600), "w") as f:
            for u in users:
                pw = secrets.token_hex(16)
                f.write("%s:%s\n" % (u, pw))
                path = os.path.join(self.dir, u + ".cred")
                with open(os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600), "w") as c:
                    c.write("%s\n%s\n" % (u, pw))
                self.cred[u] = path
        p = subprocess.run(["mosquitto_passwd", "-U", plain], capture_output=True, text=True)
        if p.returncode != 0:
            raise RuntimeError("mosquitto_passwd -U %s failed: %s" % (plain, (p.stderr or p.stdout).strip()))
        self.acl = os.path.join(self.dir, "acl")
        with open(self.acl, "w") as f:
            f.write("# written by tools/launch/broker.py: each robot's own topics (docs/mqtt.md)\n")
            f.write("user bridge\ntopic readwrite %s/#\n" % self.root)
            for i in self.ids:
                f.write("\nuser r%02d\n" % i)
                for k in USERS_ROBOT_UP:
                    f.write("topic write %s/R%02d/%s\n" % (self.root, i, k))
                for k in USERS_ROBOT_DOWN:
                    f.write("topic read %s/R%02d/%s\n" % (self.root, i, k))
                f.write("topic read %s/cc/heartbeat\n" % self.root)
        with open(self.conf, "w") as f:
            f.write("# written by tools/launch/broker.py for this run (docs/mqtt.md)\n"
                    "user %s\n"   # as root, mosquitto would change to its own user, which cannot read these
                    "per_listener_settings false\n"
                    "allow_anonymous false\n"
                    "password_file %s\n"
                    "acl_file %s\n"
                    "persistence false\n"
                    "log_dest stdout\n"   # read by watch(): into broker.log, the ACL's refusals counted
                    "log_type error\nlog_type warning\nlog_type notice\nlog_type information\nlog_type debug\n"
                    "connection_messages true\n"
                    "log_timestamp_format %%Y-%%m-%%dT%%H:%%M:%%S\n"
                    "max_packet_size 8192\n"
                    "set_tcp_nodelay true\n"   # a frame goes out at once, not behind the last one's ACK
                    "listener %d %s\n" % (getpass.getuser(), plain, self.acl, self.port, listen))

    def argv(self):
        exe = shutil.which("mosquitto", path=os.environ.get("PATH", "") + os.pathsep + "/usr/sbin") or "mosquitto"
        return [exe, "-c", self.conf]

    def watch(self, pipe, say=None):
        """Read the broker's log from pipe (its stdout) in a thread of its own
        until it closes: every line but the per-packet ones appended to
        broker.log, each publish the ACL refused counted in self.denied (the
        first of each login and topic said through say(line))."""
        t = threading.Thread(target=self._watch, args=(pipe, say), daemon=True)
        t.start()
        return t

    def _watch(self, pipe, say):
        with open(self.log, "a") as f:
            for raw in iter(pipe.readline, b""):
                line = raw.decode("utf-8", "replace")
                m = CONNECTED.search(line)
                if m:
                    self.logins[m.group(1)] = m.group(2) or "(anonymous)"
                m = DENIED.search(line)
                if m:
                    login, topic = self.logins.get(m.group(1), m.group(1)), m.group(2)
                    topic = topic[len(self.root) + 1:] if topic.startswith(self.root + "/") else topic
                    per = self.denied.setdefault(login, {})
                    per[topic] = per.get(topic, 0) + 1
                    if per[topic] == 1 and say:
                        say("mqtt-broker: refused a publish by login %s on %s: not in its ACL (counted: "
                            "summary.json mqtt.acl_denied)\n" % (login, topic))
                if not PER_PACKET.search(line):
                    f.write(line)
                    f.flush()
        pipe.close()

    def wait_ready(self, proc, timeout=10.0):
        """Until a TCP connect to the listener succeeds; RuntimeError if the
        broker exits first or does not listen within timeout."""
        t0 = time.monotonic()
        while time.monotonic() - t0 < timeout:
            if proc.poll() is not None:
                tail = ""
                if os.path.exists(self.log):
                    with open(self.log, errors="replace") as f:
                        tail = f.read().strip().splitlines()[-3:]
                raise RuntimeError("the MQTT broker (mosquitto) exited with status %s before it listened on "
                                   "%s:%d: %s" % (proc.returncode, self.listen, self.port, " | ".join(tail)))
            try:
                socket.create_connection((self.host, self.port), 0.2).close()
                return time.monotonic() - t0
            except OSError:
                time.sleep(0.02)
        raise RuntimeError("the MQTT broker (mosquitto) did not listen on %s:%d within %.0f s"
                           % (self.listen, self.port, timeout))


if __name__ == "__main__":
    import sys
    if sys.argv[1:] in (["--help"], ["-h"]):
        print("usage: broker.py --help\n" + __doc__.strip() + "\n\nA module of tools/launch/run.py (a scenario with "
              "robots on link: mqtt); not a program of its own.")
        sys.exit(0)
    print("broker.py: a module of tools/launch/run.py; broker.py --help says what it writes", file=sys.stderr)
    sys.exit(2)
