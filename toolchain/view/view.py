#!/usr/bin/python3
"""syncarm view: the 3D replay of one episode of a run folder (toolchain/view/README.md).

    view.py RUN [--episode K] [--html FILE] [--port P] [--no-open]

RUN is a `syncarm mc` output folder (an episode with a series: replay.csv) or a
`syncarm sil` / `mission` one. With --html the page is written as one self-contained
file; else it is served on http://127.0.0.1:P/ (default 8765) until Ctrl-C, and a
browser opens on it unless --no-open. Exit 0 on success, 1 on a bad run folder or a
missing three.js, 2 on bad arguments.
"""
import argparse
import http.server
import os
import sys
import webbrowser

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import page_build  # noqa: E402
import run_folder  # noqa: E402
import urdf_chain  # noqa: E402


def build(run, episode):
    data = run_folder.read_run(run, episode)
    chain = urdf_chain.read_chain(data["urdf"])
    return page_build.build_html(data, chain, run_folder.figures(run)).encode("utf-8")


def serve(page, port, open_browser):
    class Handler(http.server.BaseHTTPRequestHandler):
        def do_GET(self):  # noqa: N802 (http.server's name)
            if self.path.split("?")[0].split("#")[0] not in ("/", "/index.html"):
                self.send_error(404)
                return
            self.send_response(200)
            self.send_header("Content-Type", "text/html; charset=utf-8")
            self.send_header("Content-Length", str(len(page)))
            self.end_headers()
            self.wfile.write(page)

        def log_message(self, *args):
            pass  # one line at start is enough; no per-request noise

    try:
        server = http.server.ThreadingHTTPServer(("127.0.0.1", port), Handler)
    except OSError as e:
        print(f"syncarm view: cannot listen on 127.0.0.1:{port}: {e} (try --port)", file=sys.stderr)
        return 1
    url = f"http://127.0.0.1:{server.server_address[1]}/"
    print(f"syncarm view: serving {url} (Ctrl-C stops)", flush=True)
    if open_browser:
        webbrowser.open(url)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    server.server_close()
    return 0


def main(argv):
    p = argparse.ArgumentParser(prog="syncarm view", description=__doc__.split("\n")[0])
    p.add_argument("run", help="output folder of syncarm mc / sil / mission")
    p.add_argument("--episode", type=int, help="episode index in replay.csv (default: the first)")
    p.add_argument("--html", help="write one self-contained HTML file here instead of serving")
    p.add_argument("--port", type=int, default=8765, help="port on 127.0.0.1 (default 8765)")
    p.add_argument("--no-open", action="store_true", help="do not open a browser when serving")
    a = p.parse_args(argv)
    try:
        page = build(a.run, a.episode)
    except (run_folder.RunError, urdf_chain.UrdfError, page_build.PageError) as e:
        print(f"syncarm view: {e}", file=sys.stderr)
        return 1
    if a.html:
        try:
            with open(a.html, "wb") as f:
                f.write(page)
        except OSError as e:
            print(f"syncarm view: cannot write {a.html}: {e}", file=sys.stderr)
            return 1
        print(f"syncarm view: {a.html} ({len(page)} bytes)")
        return 0
    return serve(page, a.port, not a.no_open)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
