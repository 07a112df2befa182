#!/usr/bin/python3
"""browser.live_page: the live page follows a short SIL run in headless Chromium.

    live_page_test.py --sil SYNCARM-SIL --tap SYNCARM-TAP --work DIR [--steps N]
                      [--docs-image PNG]

On a fresh SIL slot (domain D, run id 1000 + D, as tests/support/sil_slot.hpp) it
starts toolchain/view/live.py (and through it syncarm-tap), opens the page in headless
Chromium (kept running, driven over the DevTools protocol: cdp.py) BEFORE the SIL
starts, checks that the page waits ("no data yet"), runs a 60-step (18 s) SIL episode
(--steps), takes the screenshot while frames arrive (if the run is long enough), and then
checks against independent facts:
  - the tap's last telemetry line equals the launcher's own OUT/telemetry.csv last row
    (seq, mode, r_ax, r_tx, theta in deg: the launcher's Ground is another reader);
  - the page counted every telemetry frame the tap printed (frames > 0), and shows the
    last one: mode and hold reason names, r~_ax, r~_tx, theta~ (data-value exact, the
    text as formatted), executive health of every rate group, the saturation counters;
  - the event log has the episode's end; the 3D view drew frames and the screenshot
    (DIR/live_page.png, the artifact) has the arm's colour in it;
  - with the SIL gone the page says "no data for N s", and live.py is still running
    (then SIGTERM: exit 0).
A missing prerequisite fails naming it. Exit 0 pass, 1 fail.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import cdp  # noqa: E402
from browser_run import ROOT, claim_sil_slot  # noqa: E402

LIVE = os.path.join(ROOT, "toolchain", "view", "live.py")
THREE = os.path.join(ROOT, "toolchain", "view", "node_modules", "three", "build", "three.module.js")
ARM_RGB = (0xff, 0x8c, 0x42)  # scene.js COLOURS.link


def step(msg):
    print(f"browser.live_page: {msg}", file=sys.stderr, flush=True)


def fail(msg):
    raise SystemExit(f"browser.live_page: FAIL: {msg}")


def prerequisites(a):
    if shutil.which("chromium") is None:
        fail("chromium is not installed: apt-get install chromium (toolchain/bootstrap --browser)")
    if not os.path.exists(THREE):
        fail("three.js is not installed: cd toolchain/view && npm ci (toolchain/bootstrap --browser)")
    try:
        import PIL.Image  # noqa: F401
    except ImportError:
        fail("python3-pil is not installed: apt-get install python3-pil (toolchain/bootstrap --browser)")
    for exe in (a.sil, a.tap):
        if not os.access(exe, os.X_OK):
            fail(f"no executable {exe} (build targets syncarm-sil, syncarm-tap)")


def start_live(a, domain, work):
    log = os.path.join(work, "tap.jsonl")
    p = subprocess.Popen(["/usr/bin/python3", LIVE, "--domain", str(domain), "--run-id",
                          str(1000 + domain), "--port", "0", "--tap", a.tap, "--log", log],
                         stdout=subprocess.PIPE, stderr=open(os.path.join(work, "live.err"), "w"),
                         text=True)
    line = p.stdout.readline()  # "syncarm live: serving http://127.0.0.1:P/ ..."
    if "serving http://" not in line:
        p.kill()
        fail(f"live.py did not start: {line!r}; {open(os.path.join(work, 'live.err')).read()}")
    return p, line.split("serving ", 1)[1].split(" ", 1)[0], log


def wait_for(page, expr, what, timeout_s=20.0):
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if page.evaluate(expr):
            return
        time.sleep(0.1)
    state = page.evaluate("JSON.stringify({link: document.getElementById('link').textContent, "
                          "error: document.body.dataset.error || ''})")
    fail(f"{what} within {timeout_s} s (page: {state})")


def start_sil(a, domain, work):
    out = os.path.join(work, "sil")
    err = open(os.path.join(work, "sil.err"), "w")
    return subprocess.Popen([a.sil, "--seed", "1", "--steps", str(a.steps), "--no-reference",
                             "--domain", str(domain), "--run-id", str(1000 + domain), "--out",
                             out], stdout=subprocess.DEVNULL, stderr=err), out


def finish_sil(sil, out, work):
    """Waits for the launcher; its own telemetry record's last row."""
    rc = sil.wait(120)
    if rc != 0:
        fail(f"syncarm-sil exited with {rc}: {open(os.path.join(work, 'sil.err')).read()[-2000:]}")
    with open(os.path.join(out, "telemetry.csv")) as f:
        rows = [r.strip().split(",") for r in f if r.strip()]
    return dict(zip(rows[0], rows[-1]))


def shoot_while_running(page, sil, png, steps):
    """The screenshot (artifact, docs/images/live_page.png) at 60 % of the episode's
    telemetry frames (1 Hz: 0.3 s per agent step), if the run is still going; else after it."""
    frames = int(0.6 * 0.3 * steps)
    while sil.poll() is None:
        if page.evaluate(f"Number(document.body.dataset.frames || 0) >= {frames}"):
            break
        time.sleep(0.05)
    page.screenshot(png)


def tap_lines(log):
    with open(log) as f:
        lines = [json.loads(x) for x in f if x.strip()]
    tm = [m for m in lines if m["type"] == "telemetry"]
    if not tm:
        fail(f"the tap printed no telemetry ({log})")
    return tm, [m for m in lines if m["type"] == "event"], [m for m in lines if m["type"] == "state"]


def check_tap_vs_csv(last, csv_row):
    """The tap's last frame is the launcher's last row (another DDS reader, exact text)."""
    for key, col in (("seq", "seq"), ("mode", "mode"), ("hold_reason", "hold_reason"),
                     ("r_ax", "r_ax_m"), ("r_tx", "r_tx_m"), ("theta_deg", "theta_deg"),
                     ("sat_joint_torque", "sat_joint_torque")):
        if float(csv_row[col]) != float(last[key]):
            fail(f"tap {key} = {last[key]!r} but OUT/telemetry.csv {col} = {csv_row[col]!r}")


SHOWN = """JSON.stringify(Object.fromEntries(['mode','hold_reason','r_ax','r_tx','theta','frames',
  'sat_base_torque','sat_base_force','sat_joint_torque','freshness'].map((id) => {
    const e = document.getElementById(id); return [id, {text: e.textContent, value: e.dataset.value}];
  }).concat([['health', [...document.querySelectorAll('#health tr[id]')].map((r) =>
    [...r.cells].map((c) => c.textContent))], ['events', [...document.querySelectorAll('#events li')]
    .map((l) => l.textContent)], ['drawn', document.body.dataset.framesDrawn || '0']])))"""


def check_page(shown, last, n_frames, events):
    def eq(id_, text, value=None):
        got = shown[id_]
        if got["text"] != text or (value is not None and float(got["value"]) != value):
            fail(f"#{id_} shows {got} but the tap's last frame gives {text!r} ({value!r})")
    eq("frames", f"{n_frames} (seq {last['seq']})")
    eq("mode", last["mode_name"], last["mode"])
    eq("hold_reason", last["hold_reason_name"], last["hold_reason"])
    eq("r_ax", f"{last['r_ax'] * 1000:.3f}", last["r_ax"])  # shown in mm
    eq("r_tx", f"{last['r_tx'] * 1000:.3f}", last["r_tx"])
    eq("theta", f"{last['theta_deg']:.4f}", last["theta_deg"])
    for k in ("sat_base_torque", "sat_base_force", "sat_joint_torque"):
        eq(k, str(last[k]), last[k])
    want = [[g, str(last["exec_mean_us"][i]), str(last["exec_max_us"][i]), str(last["overruns"][i]),
             str(last["deadline_misses"][i])] for i, g in enumerate(last["groups"])]
    if shown["health"] != want:
        fail(f"executive health shows {shown['health']}, the tap's last frame {want}")
    done = [e["text"] for e in events if "done" in e["text"]]
    if not done or not shown["events"] or done[-1] not in shown["events"][0]:
        fail(f"the event log's newest entry {shown['events'][:1]} is not the tap's {done[-1:]}")


def check_screenshot(png):
    from PIL import Image
    img = Image.open(png).convert("RGB")
    w, h = img.size
    arm = sum(1 for p in img.crop((0, 32, w - 420, h - 260)).getdata()
              if all(abs(p[i] - ARM_RGB[i]) < 60 for i in range(3)))
    if arm < 50:
        fail(f"the 3D view in {png} has {arm} pixels near the arm's colour (scene.js link)")
    return arm


def scenario(a, domain, work, url, log, live):
    with cdp.Browser(work, (1400, 900)) as page:
        step("Chromium up; loading the page before the SIL starts")
        page.call("Page.navigate", url=url)
        wait_for(page, "!!document.getElementById('link') && "
                 "document.getElementById('link').textContent.startsWith('connected')",
                 "the page did not connect to live.py")
        wait_for(page, "document.getElementById('freshness').textContent.startsWith('no data yet')",
                 "the page did not say 'no data yet' before the SIL started")
        step("the page waits for data; starting the SIL")
        t0 = time.monotonic()
        sil, out = start_sil(a, domain, work)
        png = os.path.join(work, "live_page.png")
        shoot_while_running(page, sil, png, a.steps)
        csv_row = finish_sil(sil, out, work)
        sil_s = time.monotonic() - t0
        time.sleep(0.5)  # the tap's last lines reach live.py
        tm, events, states = tap_lines(log)
        step(f"SIL done in {sil_s:.1f} s; the tap printed {len(tm)} telemetry frames")
        check_tap_vs_csv(tm[-1], csv_row)
        wait_for(page, f"document.body.dataset.frames === '{len(tm)}'",
                 f"the page did not count the tap's {len(tm)} telemetry frames", 10)
        if states:
            wait_for(page, "Number(document.body.dataset.framesDrawn || 0) > 0",
                     "the 3D view drew no frame", 10)
        shown = json.loads(page.evaluate(SHOWN))
        check_page(shown, tm[-1], len(tm), events)
        arm = check_screenshot(png) if states else 0
        wait_for(page, "document.getElementById('freshness').textContent.startsWith('no data for')",
                 "the page did not say 'no data for N s' after the SIL ended", 10)
        if live.poll() is not None:
            fail(f"live.py exited ({live.returncode}) when the SIL went away")
        print(f"browser.live_page: PASS: {len(tm)} telemetry frames, {len(states)} states, "
              f"{len(events)} events; page shows mode {shown['mode']['text']}, r_ax "
              f"{shown['r_ax']['text']} mm; 3D frames drawn {shown['drawn']}, arm pixels {arm}; "
              f"SIL {sil_s:.1f} s; screenshot {png}")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--sil", required=True)
    p.add_argument("--tap", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--steps", type=int, default=60, help="agent steps of the SIL episode")
    p.add_argument("--docs-image", help="also copy the screenshot here (docs/images/live_page.png)")
    a = p.parse_args()
    prerequisites(a)
    os.makedirs(a.work, exist_ok=True)
    for name in ("tap.jsonl", "live_page.png"):
        if os.path.exists(os.path.join(a.work, name)):
            os.remove(os.path.join(a.work, name))
    domain, _run_id, _lock = claim_sil_slot()
    live, url, log = start_live(a, domain, a.work)
    try:
        scenario(a, domain, a.work, url, log, live)
    except cdp.BrowserError as e:
        fail(f"chromium: {e}")
    finally:
        live.terminate()
        try:
            rc = live.wait(10)
        except subprocess.TimeoutExpired:
            live.kill()
            rc = "killed"
    if rc != 0:
        fail(f"live.py exited with {rc} on SIGTERM (0 expected); {a.work}/live.err")
    if a.docs_image:
        shutil.copyfile(os.path.join(a.work, "live_page.png"), a.docs_image)
    return 0


if __name__ == "__main__":
    sys.exit(main())
