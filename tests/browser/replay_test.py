#!/usr/bin/python3
"""The replay page in headless Chromium (tests/browser/README.md).

    replay_test.py --mc BIN --work DIR --case render|end [--docs-images DIR]
    replay_test.py --sil BIN --work DIR --case sil

render: screenshots of a 420 s episode's page at the first entry and at the end; the
  canvas shows the scene (most pixels differ from the background, the arm's orange and
  the panels' blue appear). Saved in DIR (paths printed); --docs-images copies them there
  as replay_first_entry.png and replay_end.png.
end: ?t=end three times; the displayed r~_ax, r~_tx, theta~, t and saturation counters
  equal the last row of replay.csv (same text) and of series.csv (to 1e-9 relative); the
  page's FK of the EE matches the flight model's (replay ee_*) to < 1e-6 m; the run's
  figures (`syncarm plot` into RUN/plots) are all on the page; the clearance readout is
  replay.csv's last clearance_m text and place, no contact shown for a positive one, and
  the page's minimum over the rows is not below episodes.csv's (every tick's). Prints the
  load time (median of 3, performance.now() at the first frame) and the HTML size:
  figures, not assertions (no test asserts on wall time).
sil: a 100-step (30 s) SIL episode's folder: at ?t=end the errors are replay.csv's last
  row's text, the mode and the saturation counters those of telemetry.csv's last row
  (the SIL replay leaves the counters to the FSW's telemetry), the FK matches, and
  telemetry.png is on the page.
"""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import browser_run as br  # noqa: E402
from cdp import Browser, BrowserError  # noqa: E402

BACKGROUND = (0x10, 0x14, 0x1c)  # page/scene.js COLOURS.background
CANVAS_BOX = (0, 40, br.WINDOW[0] - 400, br.WINDOW[1] - 50)  # inside the 3D view (replay.css)


def classify(img):
    """Counts of canvas pixels: not background, orange-ish (arm links), blue-ish (panels)."""
    px = img.convert("RGB").crop(CANVAS_BOX).getdata()
    total = len(px)
    drawn = orange = blue = 0
    for r, g, b in px:
        if abs(r - BACKGROUND[0]) + abs(g - BACKGROUND[1]) + abs(b - BACKGROUND[2]) > 30:
            drawn += 1
        if r > 110 and r - b > 70 and b < g < r:
            orange += 1
        if b > 90 and b - r > 50 and b - g > 25:
            blue += 1
    return total, drawn, orange, blue


def case_render(a, out, html):
    _, _, ep = br.last_rows(out)
    first_entry = float(ep["first_entry_s"])
    if first_entry < 0:
        raise RuntimeError("the episode never entered the thresholds; pick another seed")
    shots = [("replay_first_entry.png", f"?t={first_entry}"), ("replay_end.png", "?t=end")]
    ok = True
    with Browser(a.work, br.WINDOW) as browser:
        for name, query in shots:
            ok = shot(a, browser, html, name, query) and ok
    return ok


def shot(a, browser, html, name, query):
    """One screenshot, saved and checked; copied to --docs-images when given."""
    from PIL import Image
    png = os.path.join(a.work, name)
    browser.load(br.file_url(html, query))
    browser.screenshot(png)
    total, drawn, orange, blue = classify(Image.open(png))
    print(f"{name} ({query}): {png}\n  {drawn / total:.1%} of {total} canvas pixels drawn, "
          f"{orange} orange (arm), {blue} blue (panels)")
    if a.docs_images:
        os.makedirs(a.docs_images, exist_ok=True)
        shutil.copyfile(png, os.path.join(a.docs_images, name))
        print(f"  copied to {os.path.join(a.docs_images, name)}")
    # The target and the arm fill several per cent of the view; a blank or black canvas
    # has none of these.
    if drawn < 0.02 * total or orange < 300 or blue < 300:
        print(f"FAIL: {name} looks blank (need >= 2 % drawn, >= 300 orange and blue pixels)")
        return False
    return True


def close(a, b, rel=1e-9):
    x, y = float(a), float(b)
    return abs(x - y) <= rel * max(abs(x), abs(y)) or x == y


def case_end(a, out, html, figures):
    rep, ser, ep = br.last_rows(out)
    ids = ["t", "r_ax", "r_tx", "theta", "mode", "sat_base_torque", "sat_base_force",
           "sat_joint_torque", "fk_err", "fk_rot_err", "frames_drawn", "load_ms", "load_phases", "rows",
           "clearance", "clearance_place", "contact", "min_clearance"]
    ok, loads = True, []
    with Browser(a.work, br.WINDOW) as browser:
        for k in range(3):
            browser.load(br.file_url(html, "?t=end"))
            ok = check_end(browser.dom(), k, ids, rep, ser, ep, figures, loads) and ok
    size = os.path.getsize(html)
    print(f"load time to the first frame (performance.now(), Chromium {br.WINDOW[0]}x{br.WINDOW[1]}, "
          f"SwiftShader; load 1 cold, 2 and 3 warm): median {statistics.median(loads):.0f} ms "
          f"of {', '.join(f'{x:.0f}' for x in loads)}")
    print(f"HTML file: {html}, {size} bytes ({size / 1e6:.2f} MB)")
    return ok


def check_end(dom, k, ids, rep, ser, ep, figures, loads):
    """Load k's displayed state against the run's last rows; prints what differs."""
    v = br.dom_values(dom, ids)
    loads.append(float(v["load_ms"]))
    shown = sorted(re.findall(r"<figcaption>([^<]*)</figcaption>", dom))
    if k == 0:
        print("displayed at t=end: " + ", ".join(f"{i}={v[i]}" for i in ids))
        print(f"replay.csv last row: r_ax={rep['r_ax_m']} r_tx={rep['r_tx_m']} theta={rep['theta_deg']} "
              f"t={rep['t_s']}; series.csv last row: r_ax={ser['r_ax_m']} r_tx={ser['r_tx_m']} "
              f"theta={ser['theta_deg']} t={ser['t_s']}")
    errors = {"r_ax": "r_ax_m", "r_tx": "r_tx_m", "theta": "theta_deg"}
    checks = [(f"#{i} == replay.csv text {rep[c]}", v[i] == rep[c]) for i, c in errors.items()]
    checks += [(f"#{i} == series.csv {ser[c]} (1e-9 rel)", close(v[i], ser[c])) for i, c in errors.items()]
    checks += [(f"#t == {rep['t_s']} == series end {ser['t_s']}", close(v["t"], rep["t_s"]) and close(v["t"], ser["t_s"]))]
    checks += [(f"#{i} == replay {rep[i + '_ticks']}", close(v[i], rep[i + "_ticks"]))
               for i in ("sat_base_torque", "sat_base_force", "sat_joint_torque")]
    checks += [("#mode == RUN (syncarm mc)", v["mode"] == "RUN"),
               (f"max |FK - ee| {v['fk_err']} < 1e-6 m", float(v["fk_err"]) < 1e-6),
               (f"max FK - q_IEE angle {v['fk_rot_err']} < 1e-6 rad", float(v["fk_rot_err"]) < 1e-6),
               (f"frames drawn {v['frames_drawn']} >= 1", int(v["frames_drawn"]) >= 1),
               (f"figures shown {shown} == RUN/plots {figures}", shown == [f"plots/{f}" for f in figures])]
    place = f"{rep['clearance_part']} → {rep['clearance_body']}"
    shown_min = v["min_clearance"].split(" ")[0]
    checks += [(f"#clearance == replay.csv text {rep['clearance_m']}", v["clearance"] == rep["clearance_m"]),
               (f"#clearance_place == {place}", v["clearance_place"] == place),
               ("#contact empty for a positive clearance", (v["contact"] == "") == (float(rep["clearance_m"]) > 0)),
               (f"#min_clearance {shown_min} >= episodes.csv {ep['min_clearance_m']}",
                float(shown_min) >= float(ep["min_clearance_m"]))]
    for what, good in checks:
        if not good:
            print(f"FAIL (load {k + 1}): {what}")
    return all(good for _, good in checks)


MODES = {"0": "STANDBY", "1": "SYNC", "2": "HOLD"}  # fsw/exec/status.hpp


def case_sil(a):
    out, html = br.make_sil_run(a.sil, a.work)
    rep, tm = br.last_rows(out)
    ids = ["t", "r_ax", "r_tx", "theta", "mode", "sat_base_torque", "sat_base_force",
           "sat_joint_torque", "fk_err", "fk_rot_err", "status"]
    with Browser(a.work, br.WINDOW) as browser:
        browser.load(br.file_url(html, "?t=end"))
        dom = browser.dom()
    v = br.dom_values(dom, ids)
    print("displayed at t=end: " + ", ".join(f"{i}={v[i]}" for i in ids))
    print(f"telemetry.csv last row: t={tm['t_s']} mode={tm['mode']} sat={tm['sat_base_torque']},"
          f"{tm['sat_base_force']},{tm['sat_joint_torque']}; replay.csv last row t={rep['t_s']}")
    checks = [(f"#{i} == replay.csv text {rep[c]}", v[i] == rep[c])
              for i, c in (("r_ax", "r_ax_m"), ("r_tx", "r_tx_m"), ("theta", "theta_deg"))]
    checks += [(f"#t == {rep['t_s']}", close(v["t"], rep["t_s"])),
               (f"#mode == telemetry's {MODES.get(tm['mode'])}", v["mode"] == MODES.get(tm["mode"])),
               (f"max |FK - ee| {v['fk_err']} < 1e-6 m", float(v["fk_err"]) < 1e-6),
               (f"max FK - q_IEE angle {v['fk_rot_err']} < 1e-6 rad", float(v["fk_rot_err"]) < 1e-6),
               ("telemetry.png on the page", "<figcaption>telemetry.png</figcaption>" in dom),
               ("status says a sil run", "sil run" in v["status"])]
    checks += [(f"#{g} == telemetry's {tm[g]}", v[g] == tm[g])
               for g in ("sat_base_torque", "sat_base_force", "sat_joint_torque")]
    for what, good in checks:
        if not good:
            print(f"FAIL: {what}")
    return all(good for _, good in checks)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--mc", help="the syncarm-mc binary (render, end)")
    p.add_argument("--sil", help="the syncarm-sil binary (sil)")
    p.add_argument("--work", required=True, help="folder for the run, the page and the screenshots")
    p.add_argument("--case", required=True, choices=["render", "end", "sil"])
    p.add_argument("--docs-images", help="also copy the screenshots here (render)")
    a = p.parse_args(argv)
    if not (a.sil if a.case == "sil" else a.mc):
        p.error("--case sil needs --sil, the others --mc")
    try:
        br.check_prerequisites()
        os.makedirs(a.work, exist_ok=True)
        if a.case == "sil":
            ok = case_sil(a)
        else:
            out, html, figures = br.make_episode(a.mc, a.work)
            ok = case_render(a, out, html) if a.case == "render" else case_end(a, out, html, figures)
    except br.Missing as e:
        print(f"replay_test: cannot run: {e}", file=sys.stderr)
        return 1
    except (RuntimeError, OSError, ValueError, subprocess.SubprocessError, BrowserError) as e:
        print(f"replay_test: FAIL: {e}", file=sys.stderr)
        return 1
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
