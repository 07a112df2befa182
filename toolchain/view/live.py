#!/usr/bin/python3
"""syncarm live: the read-only live page of a running SIL (toolchain/view/README.md).

    live.py --domain D [--run-id R] [--port P] [--host H] [--tap EXE] [--scenario FILE]
            [--log FILE] [--no-states]

Starts syncarm-tap (read-only DDS readers on domain D, run id R: docs/icd/live.md) and
serves the live page on http://H:P/ (default 127.0.0.1:8766; --port 0 picks a free
port), pushing every line of the tap to every page over the WebSocket /ws. The page is
read-only: the server takes nothing from it but WebSocket control frames. Start it
before or after the SIL; it keeps running across episodes and SIL restarts until
SIGINT / SIGTERM (exit 0). --log appends every tap line as received. Exit 1 when the
tap cannot start or exits (its message is printed), 2 on bad arguments.
"""
import argparse
import asyncio
import json
import os
import signal
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import live_http  # noqa: E402
import live_hub  # noqa: E402
import live_scene  # noqa: E402


def parse_args(argv):
    p = argparse.ArgumentParser(description="the live page of a running SIL (read-only)")
    p.add_argument("--domain", type=int, required=True, help="the SIL's DDS domain 1..232")
    p.add_argument("--run-id", type=int, default=1, help="the SIL's run id (default 1)")
    p.add_argument("--port", type=int, default=8766, help="HTTP port (0: any free one)")
    p.add_argument("--host", default="127.0.0.1", help="address to listen on")
    p.add_argument("--tap", default=os.path.join(ROOT, "build/default/bin/syncarm-tap"))
    p.add_argument("--scenario", default=os.path.join(ROOT, "sim/models/scenario.json"),
                   help="the SIL's scenario file (the 3D view's URDF and target)")
    p.add_argument("--log", help="append every tap line to this file")
    p.add_argument("--no-states", action="store_true", help="no 3D view (no 100 Hz readers)")
    a = p.parse_args(argv)
    if not 1 <= a.domain <= 232:
        p.error("--domain must be 1..232")
    if not 0 <= a.run_id <= 0xFFFFFFFF:
        p.error("--run-id must be 0..4294967295")
    if not 0 <= a.port <= 65535:
        p.error("--port must be 0..65535")
    return a


def page_config(a):
    """/live-config.json: what the page shows before the first frame, and its 3D scene."""
    cfg = {"domain": a.domain, "run_id": a.run_id, "states": not a.no_states, "scene": None,
           "scene_error": None,
           "three": os.path.isfile(os.path.join(live_http.THREE, "build/three.module.js"))}
    if not cfg["three"]:
        cfg["scene_error"] = ("three.js is not installed in toolchain/view/node_modules "
                              "(toolchain/bootstrap --browser)")
    elif a.no_states:
        cfg["scene_error"] = "started with --no-states"
    else:
        try:
            cfg["scene"] = live_scene.read_scene(a.scenario)
        except live_scene.SceneError as e:
            cfg["scene_error"] = str(e)
    if cfg["scene_error"]:
        print(f"syncarm live: no 3D view: {cfg['scene_error']}", file=sys.stderr)
    return json.dumps(cfg).encode("utf-8")


async def pump_tap(a, hub, log):
    """Runs the tap and pushes its lines; returns its exit status."""
    cmd = [a.tap, "--domain", str(a.domain), "--run-id", str(a.run_id)]
    if a.no_states:
        cmd.append("--no-states")
    try:
        proc = await asyncio.create_subprocess_exec(*cmd, stdout=asyncio.subprocess.PIPE,
                                                    limit=1 << 20)
    except OSError as e:
        print(f"syncarm live: cannot start {a.tap}: {e} (build target syncarm-tap)",
              file=sys.stderr)
        return 1
    try:
        while True:
            raw = await proc.stdout.readline()
            if not raw:
                break
            if log:
                log.write(raw.decode("utf-8", "replace"))
                log.flush()
            text = hub.ingest(raw)
            if text is None:
                print(f"syncarm live: not a tap line, ignored: {raw[:200]!r}", file=sys.stderr)
            else:
                hub.push(text)
        return await proc.wait()
    finally:
        if proc.returncode is None:
            proc.terminate()
            await proc.wait()


async def main_async(a):
    hub = live_hub.Hub()
    handler = live_http.Handler(hub, page_config(a))
    try:
        server = await asyncio.start_server(handler.serve, a.host, a.port)
    except OSError as e:
        print(f"syncarm live: cannot listen on {a.host}:{a.port}: {e} (try --port)",
              file=sys.stderr)
        return 1
    port = server.sockets[0].getsockname()[1]
    print(f"syncarm live: serving http://{a.host}:{port}/ (domain {a.domain}, run id "
          f"{a.run_id}; read-only; Ctrl-C stops)", flush=True)
    stop = asyncio.get_running_loop().create_future()
    for sig in (signal.SIGINT, signal.SIGTERM):
        asyncio.get_running_loop().add_signal_handler(
            sig, lambda: stop.done() or stop.set_result(None))
    log = open(a.log, "a") if a.log else None
    tap = asyncio.ensure_future(pump_tap(a, hub, log))
    try:
        await asyncio.wait([tap, stop], return_when=asyncio.FIRST_COMPLETED)
        if tap.done():
            print(f"syncarm live: syncarm-tap exited with status {tap.result()}", file=sys.stderr)
            return 1
        tap.cancel()
        await asyncio.gather(tap, return_exceptions=True)
        return 0
    finally:
        server.close()
        for w in list(hub.clients):
            w.close()
        if log:
            log.close()


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    return asyncio.run(main_async(a))


if __name__ == "__main__":
    sys.exit(main())
