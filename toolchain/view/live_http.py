"""The live server's HTTP side (toolchain/view/README.md): a minimal GET-only server on
asyncio streams and the WebSocket upgrade of /ws.

  /, /live.html          the page (page/live.html)
  /page/NAME             a file of toolchain/view/page (no subfolders)
  /three/build/..., /three/examples/jsm/...   three.js from toolchain/view/node_modules
  /live-config.json      domain, run id, and the 3D scene (chain, target) or why none
  /ws                    the WebSocket: the Hub's snapshot, then every tap line

Nothing a client sends reaches the tap or DDS: a page's data frames are counted and
dropped. Every response closes its connection (no keep-alive to get wrong).
"""
import asyncio
import os
import re

import live_ws

HERE = os.path.dirname(os.path.abspath(__file__))
PAGE = os.path.join(HERE, "page")
THREE = os.path.join(HERE, "node_modules", "three")
TYPES = {".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8",
         ".css": "text/css; charset=utf-8", ".json": "application/json", ".png": "image/png"}
_NAME = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.-]*$")


def _three_file(rest):
    """The file under node_modules/three for /three/REST, or None outside build/ and jsm/."""
    parts = rest.split("/")
    if not all(_NAME.match(p) for p in parts) or not (
            rest.startswith("build/") or rest.startswith("examples/jsm/")):
        return None
    return os.path.join(THREE, *parts)


class Handler:
    def __init__(self, hub, config_json):
        self.hub = hub
        self.config = config_json
        self.client_frames = 0

    async def serve(self, reader, writer):
        try:
            head = await asyncio.wait_for(reader.readuntil(b"\r\n\r\n"), 10)
            lines = head.decode("latin-1").split("\r\n")
            method, target, _ = (lines[0].split(" ") + ["", "", ""])[:3]
            headers = {}
            for line in lines[1:]:
                if ":" in line:
                    k, v = line.split(":", 1)
                    headers[k.strip().lower()] = v.strip()
            path = target.split("?", 1)[0]
            if method != "GET":
                await self._reply(writer, 405, b"GET only\n", "text/plain")
            elif path == "/ws":
                await self._websocket(reader, writer, headers)
            else:
                await self._file(writer, path)
        except (asyncio.IncompleteReadError, asyncio.LimitOverrunError, asyncio.TimeoutError,
                ConnectionError, live_ws.WsError):
            pass  # a client gone or broken: nothing to answer
        finally:
            self.hub.clients.discard(writer)
            writer.close()

    async def _reply(self, writer, code, body, ctype):
        reason = {200: "OK", 400: "Bad Request", 404: "Not Found", 405: "Method Not Allowed"}
        writer.write(f"HTTP/1.1 {code} {reason.get(code, '')}\r\nContent-Type: {ctype}\r\n"
                     f"Content-Length: {len(body)}\r\nCache-Control: no-store\r\n"
                     f"Connection: close\r\n\r\n".encode("latin-1") + body)
        await writer.drain()

    async def _file(self, writer, path):
        if path == "/live-config.json":
            await self._reply(writer, 200, self.config, TYPES[".json"])
            return
        if path in ("/", "/live.html"):
            full = os.path.join(PAGE, "live.html")
        elif path.startswith("/page/") and _NAME.match(path[6:]):
            full = os.path.join(PAGE, path[6:])
        elif path.startswith("/three/"):
            full = _three_file(path[7:])
        else:
            full = None
        if not full or not os.path.isfile(full):
            await self._reply(writer, 404, f"no {path}\n".encode(), "text/plain")
            return
        with open(full, "rb") as f:
            body = f.read()
        ctype = TYPES.get(os.path.splitext(full)[1], "application/octet-stream")
        await self._reply(writer, 200, body, ctype)

    async def _websocket(self, reader, writer, headers):
        key = headers.get("sec-websocket-key", "")
        if "websocket" not in headers.get("upgrade", "").lower() or not key or \
                headers.get("sec-websocket-version") != "13":
            await self._reply(writer, 400, b"a WebSocket (version 13) upgrade only\n",
                              "text/plain")
            return
        writer.write(("HTTP/1.1 101 Switching Protocols\r\nUpgrade: websocket\r\n"
                      "Connection: Upgrade\r\nSec-WebSocket-Accept: "
                      f"{live_ws.accept_key(key)}\r\n\r\n").encode("latin-1"))
        for text in self.hub.snapshot():
            writer.write(live_ws.encode(text))
        await writer.drain()
        self.hub.clients.add(writer)
        while True:
            opcode, data = await live_ws.read_message(reader, max_bytes=1 << 16)
            if opcode == live_ws.CLOSE:
                writer.write(live_ws.encode(data[:2], live_ws.CLOSE))
                await writer.drain()
                return
            if opcode == live_ws.PING:
                writer.write(live_ws.encode(data, live_ws.PONG))
            elif opcode in (live_ws.TEXT, live_ws.BINARY):
                self.client_frames += 1  # read-only: a page's words go nowhere
