"""WebSocket framing (RFC 6455) over asyncio streams, for live.py (server side) and
the browser test's DevTools client (client side). Python stdlib only.

accept_key(key): the Sec-WebSocket-Accept value of a handshake key.
encode(payload, opcode=TEXT, mask=False): one unfragmented frame (a client masks).
read_message(reader, max_bytes): the next data message (text or binary, fragments
joined) as (opcode, bytes); control frames are returned as they come (PING, PONG,
CLOSE). Raises WsError on a malformed frame or one over max_bytes, and
asyncio.IncompleteReadError when the peer closed.
"""
import base64
import hashlib
import os
import struct

TEXT, BINARY, CLOSE, PING, PONG, CONTINUATION = 0x1, 0x2, 0x8, 0x9, 0xA, 0x0
_GUID = "258EAFA5-E914-47DA-95CA-C5AB0DC85B11"  # RFC 6455 section 1.3


class WsError(Exception):
    pass


def accept_key(key):
    return base64.b64encode(hashlib.sha1((key + _GUID).encode("ascii")).digest()).decode("ascii")


def encode(payload, opcode=TEXT, mask=False):
    if isinstance(payload, str):
        payload = payload.encode("utf-8")
    n = len(payload)
    head = bytes([0x80 | opcode])
    bit = 0x80 if mask else 0
    if n < 126:
        head += bytes([bit | n])
    elif n < 1 << 16:
        head += bytes([bit | 126]) + struct.pack("!H", n)
    else:
        head += bytes([bit | 127]) + struct.pack("!Q", n)
    if not mask:
        return head + payload
    key = os.urandom(4)
    return head + key + _unmask(payload, key)


def _unmask(data, key):
    # XOR with the repeated 4-byte key, on whole integers (fast enough for 64 KiB).
    n = len(data)
    k = int.from_bytes((key * (n // 4 + 1))[:n], "big")
    return (int.from_bytes(data, "big") ^ k).to_bytes(n, "big") if n else b""


async def _read_frame(reader, max_bytes):
    b0, b1 = await reader.readexactly(2)
    fin, opcode, masked, n = b0 & 0x80, b0 & 0x0F, b1 & 0x80, b1 & 0x7F
    if b0 & 0x70:
        raise WsError("reserved bits set (no extension was negotiated)")
    if n == 126:
        n = struct.unpack("!H", await reader.readexactly(2))[0]
    elif n == 127:
        n = struct.unpack("!Q", await reader.readexactly(8))[0]
    if n > max_bytes:
        raise WsError(f"frame of {n} bytes over the limit of {max_bytes}")
    if opcode >= 0x8 and (n > 125 or not fin):
        raise WsError("malformed control frame")
    key = await reader.readexactly(4) if masked else None
    data = await reader.readexactly(n)
    return bool(fin), opcode, _unmask(data, key) if key else data


async def read_message(reader, max_bytes=1 << 20):
    fin, opcode, data = await _read_frame(reader, max_bytes)
    if opcode >= 0x8:
        return opcode, data
    if opcode not in (TEXT, BINARY):
        raise WsError(f"unexpected opcode {opcode:#x}")
    parts = [data]
    while not fin:
        fin, op, more = await _read_frame(reader, max_bytes)
        if op >= 0x8:
            continue  # a control frame between fragments: not needed by our peers
        if op != CONTINUATION:
            raise WsError("a new message inside a fragmented one")
        parts.append(more)
        if sum(map(len, parts)) > max_bytes:
            raise WsError(f"message over the limit of {max_bytes}")
    return opcode, b"".join(parts)
