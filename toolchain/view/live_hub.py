"""The live server's memory (toolchain/view/README.md): what the tap said last, so a
page that connects late (or reconnects) gets the episode so far, and the set of
connected pages to push every new line to.

Hub.ingest(raw) checks one line of syncarm-tap (a JSON object with a known "type"),
stamps it with the wall time it arrived ("rx_wall_s", for the page's "last frame N s
ago"), keeps it and returns it as text to push, or None (counted in bad_lines) when the
line is not what the tap writes. Hub.snapshot() lists the messages a new page gets
first. Hub.push(text) sends to every page, dropping a page whose socket has more than
MAX_BUFFER bytes waiting (a stalled tab must not grow the server's memory).
"""
import collections
import json
import time

import live_ws

KINDS = ("hello", "telemetry", "status", "state", "event", "tap")
MAX_BUFFER = 8 << 20


class Hub:
    def __init__(self, telemetry_kept=1500, events_kept=300):
        self.last = {}  # type -> the newest message of hello, status, state, tap
        self.telemetry = collections.deque(maxlen=telemetry_kept)
        self.events = collections.deque(maxlen=events_kept)
        self.clients = set()  # asyncio StreamWriters of the open WebSockets
        self.lines = 0
        self.bad_lines = 0
        self.dropped_clients = 0

    def ingest(self, raw):
        try:
            msg = json.loads(raw)
        except ValueError:
            msg = None
        if not isinstance(msg, dict) or msg.get("type") not in KINDS:
            self.bad_lines += 1
            return None
        self.lines += 1
        msg["rx_wall_s"] = time.time()
        text = json.dumps(msg, separators=(",", ":"))
        kind = msg["type"]
        if kind == "telemetry":
            self.telemetry.append(text)
        elif kind == "event":
            self.events.append(text)
        else:
            self.last[kind] = text
        return text

    def snapshot(self):
        out = [self.last["hello"]] if "hello" in self.last else []
        out += list(self.telemetry) + list(self.events)
        out += [self.last[k] for k in ("status", "state", "tap") if k in self.last]
        return out

    def push(self, text):
        frame = live_ws.encode(text)
        for w in list(self.clients):
            if w.transport.get_write_buffer_size() > MAX_BUFFER:
                self.clients.discard(w)
                self.dropped_clients += 1
                w.close()
                continue
            w.write(frame)
