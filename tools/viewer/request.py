"""The viewer's checks of an HTTP request (tools/viewer/viewer.py), pure
functions of the request's headers and body, so that a fuzz target
(tests/fuzz/fuzz_viewer_request.py) can drive them without a server.

The viewer takes controls only from its own page:
  - Host must name the viewer itself (127.0.0.1, localhost or the --bind
    address, with its port): a page of another site that makes the browser
    resolve its own name to 127.0.0.1 (DNS rebinding) is refused, 421;
  - an Origin, when the browser sends one, must be the viewer's own, 403;
  - POST /control needs Content-Type application/json (which a page of
    another site cannot send without asking first, and we never answer
    such a question), 415, and the per-run token the page got with the
    page in the X-FTB-Token header, 403;
  - the body is one JSON object of at most MAX_BODY bytes whose fields are
    numbers, strings or booleans of the types each action names, 400.
Every refusal is RequestError(code, message): the server answers with that
code and {"error": message}, never a traceback.
"""
import hmac
import json

MAX_BODY = 4096
ACTIONS = {   # action -> {field: type} (besides "action")
    "pause": {}, "resume": {}, "play": {},
    "speed": {"speed": "number"},
    "seek": {"t_s": "number"},
    "formation": {"shape": "string"},
    "task": {"robot": "integer", "kind": "string", "value": "number", "speed_mm_s": "number"},
}
OPTIONAL = {"speed_mm_s"}


class RequestError(Exception):
    def __init__(self, code, message):
        Exception.__init__(self, message)
        self.code, self.message = code, message


def own_hosts(bind, port):
    """The Host values that name this viewer."""
    names = {"127.0.0.1", "localhost", bind}
    return {"%s:%d" % (n, port) for n in names} | ({"[::1]:%d" % port} if bind in ("::1", "::") else set())


def check_host(headers, hosts):
    """Host one of hosts (a bind to 0.0.0.0 takes any), Origin, if any, http://<Host>."""
    host = headers.get("Host") or ""
    if hosts is not None and host not in hosts:
        raise RequestError(421, "Host %r is not this viewer (%s)" % (host[:80], ", ".join(sorted(hosts))))
    origin = headers.get("Origin")
    if origin is not None and origin != "http://" + host:
        raise RequestError(403, "a control from another page (Origin %r) is refused: only the viewer's own "
                                "page (http://%s) may send controls" % (origin[:80], host[:80]))


def _kind(v):
    if isinstance(v, bool):
        return "boolean"
    if isinstance(v, int):
        return "integer"
    if isinstance(v, float):
        return "number"
    if isinstance(v, str):
        return "string"
    return "list or object" if isinstance(v, (list, dict)) else "null"


def parse_control(headers, body, token, hosts):
    """The control a POST /control asks for, as a dict of typed fields; or RequestError."""
    check_host(headers, hosts)
    ctype = (headers.get("Content-Type") or "").split(";")[0].strip().lower()
    if ctype != "application/json":
        raise RequestError(415, "a control is sent as Content-Type application/json (got %r)" % ctype[:60])
    got = headers.get("X-FTB-Token") or ""
    if not token or not hmac.compare_digest(got.encode("utf-8", "replace"), token.encode()):
        raise RequestError(403, "no or a wrong X-FTB-Token: controls come only from the viewer's own page "
                                "(it carries the run's token)")
    if not 0 < len(body) <= MAX_BODY:
        raise RequestError(413 if body else 400, "a control is a JSON object of 1 to %d bytes (got %d)"
                           % (MAX_BODY, len(body)))
    if body.count(b"[") + body.count(b"{") > 1:   # before json.loads: no nesting to recurse into
        raise RequestError(400, "a control's fields are numbers, strings or booleans, not lists or objects")
    try:
        req = json.loads(body.decode("utf-8"))
    except (ValueError, RecursionError) as e:
        raise RequestError(400, "not JSON: %s" % str(e)[:120])
    if not isinstance(req, dict):
        raise RequestError(400, "a control is a JSON object such as {\"action\": \"pause\"}")
    action = req.get("action")
    if not isinstance(action, str) or action not in ACTIONS:
        raise RequestError(400, "action must be one of %s, got %r" % (", ".join(sorted(ACTIONS)), action))
    fields = ACTIONS[action]
    for k, v in req.items():
        if k == "action":
            continue
        if k not in fields:
            raise RequestError(400, "%s takes no field %r (its fields: %s)" % (
                action, k[:40], ", ".join(sorted(fields)) or "none"))
        want, have = fields[k], _kind(v)
        if not (have == want or (want == "number" and have == "integer")):
            raise RequestError(400, "%s: %s must be a %s, got a %s" % (action, k, want, have))
    missing = [k for k in fields if k not in req and k not in OPTIONAL]
    if missing:
        raise RequestError(400, "%s needs %s" % (action, ", ".join(missing)))
    return req


if __name__ == "__main__":
    import sys
    print("usage: request is a module of tools/viewer/viewer.py (from request import parse_control)\n"
          + __doc__.strip())
    sys.exit(0 if sys.argv[1:] in (["--help"], ["-h"]) else 2)
