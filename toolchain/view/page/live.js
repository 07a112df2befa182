// The live page (toolchain/view/README.md): follows a running SIL through live.py's
// WebSocket /ws, one JSON message per tap line (docs/icd/live.md). Read-only: the page
// sends nothing; it has no control that commands anything (commands stay in the CLI).
// Each shown value also sits in its cell's data-value, exactly as received (tests).
import { Chart } from 'syncarm/live_chart.js';
import { LiveView3d } from 'syncarm/live_view3d.js';

const $ = (id) => document.getElementById(id);
const STALE_S = 3;  // "no data for N s" after this long without a telemetry frame

class LivePage {
  constructor(config) {
    this.config = config;
    this.chart = new Chart($('chart'));
    this.view = new LiveView3d($('canvas_box'), $('view_note'), config);
    this.reset();
    setInterval(() => this.showFreshness(), 250);
  }

  // A (re)connection starts from live.py's snapshot: forget what was shown.
  reset() {
    this.frames = 0;
    this.lastRx = null;
    this.states = 0;
    this.chart.clear();
    $('events').replaceChildren();
    $('frames').textContent = '0';
  }

  connect() {
    const ws = new WebSocket(`ws://${location.host}/ws`);
    ws.onopen = () => {
      this.reset();
      this.setLink(`connected · domain ${this.config.domain}, run id ${this.config.run_id}`, '');
    };
    ws.onmessage = (e) => this.dispatch(JSON.parse(e.data));
    ws.onclose = () => {
      this.setLink('live server gone · retrying', 'down');
      setTimeout(() => this.connect(), 1000);
    };
  }

  setLink(text, cls) {
    $('link').textContent = text;
    $('link').className = cls;
  }

  dispatch(m) {
    if (m.type === 'telemetry') this.telemetry(m);
    else if (m.type === 'state') this.state(m);
    else if (m.type === 'event') this.event(m);
    else if (m.type === 'status') this.status(m);
    else if (m.type === 'tap') this.tap(m);
  }

  telemetry(t) {
    this.frames++;
    this.lastRx = t.rx_wall_s;
    document.body.dataset.frames = String(this.frames);
    set('frames', t.seq, `${this.frames} (seq ${t.seq})`);
    set('mode', t.mode, t.mode_name);
    set('hold_reason', t.hold_reason, t.hold_reason_name);
    set('guidance', t.guidance, `${t.guidance_name} / v${t.image_version}`);
    set('episode_t', t.t_s, `${t.episode} / ${t.t_s.toFixed(2)}`);
    set('r_ax', t.r_ax, (t.r_ax * 1000).toFixed(3));  // mm: synchronized errors are µm
    set('r_tx', t.r_tx, (t.r_tx * 1000).toFixed(3));
    set('theta', t.theta_deg, t.theta_deg.toFixed(4));
    set('inside', t.inside, `${t.inside ? 'yes' : 'no'} / ${t.first_entry < 0 ? 'never' : t.first_entry.toFixed(1)}`);
    set('sigma_min', t.sigma_min, t.sigma_min.toFixed(4));
    this.health(t);
    this.counters(t);
    this.chart.add(t);
  }

  health(t) {
    const rows = t.groups.map((g, i) => [g, t.exec_mean_us[i], t.exec_max_us[i], t.overruns[i], t.deadline_misses[i]]);
    const table = $('health');
    while (table.rows.length > 1) table.deleteRow(1);
    for (const r of rows) {
      const tr = table.insertRow();
      tr.id = `health_${r[0]}`;
      r.forEach((v, i) => {
        const c = i === 0 ? document.createElement('th') : tr.insertCell();
        if (i === 0) tr.appendChild(c);
        c.textContent = String(v);
        c.dataset.value = String(v);
      });
    }
  }

  counters(t) {
    const names = [
      ['sat_base_torque', 'saturated base-torque ticks'], ['sat_base_force', 'saturated base-force ticks'],
      ['sat_joint_torque', 'saturated joint-torque ticks'], ['sat_components', 'saturated components'],
      ['nav_stale', 'ticks on stale nav'], ['nav_age', 'nav age [ticks]'], ['nav_rejected', 'nav samples rejected'],
      ['joint_rejected', 'joint samples rejected'], ['joint_missing', 'ticks with a joint missing'],
      ['joint_faults', 'joint fault bits'], ['tc_accepted', 'telecommands accepted'],
      ['tc_rejected', 'telecommands rejected'], ['guidance_faults', 'guidance faults'],
      ['rta_mode_name', 'RTA mode'], ['rta_fired', 'RTA checks fired (bits)'],
      ['rta_to_recovery', 'RTA switches to DLS'], ['rta_to_primary', 'RTA returns to the policy'],
      ['rta_to_hold', 'RTA holds'], ['rta_clearance_margin_m', 'RTA clearance margin [m]'],
      ['events_stored', 'FSW events stored'], ['events_suppressed', 'FSW events suppressed'],
    ];
    const table = $('counters');
    if (table.rows.length === 0) {
      for (const [k, label] of names) {
        const tr = table.insertRow();
        tr.appendChild(Object.assign(document.createElement('th'), { textContent: label }));
        tr.insertCell().id = k;
      }
    }
    for (const [k] of names) set(k, t[k], String(t[k]));
  }

  state(s) {
    this.states++;
    this.view.show(s, this.states);
  }

  event(e) {
    const li = document.createElement('li');
    li.className = e.severity;
    li.textContent = `t=${e.t_s.toFixed(2)} s  ${e.text}`;
    const list = $('events');
    list.prepend(li);
    while (list.children.length > 300) list.lastChild.remove();
  }

  status(s) {
    let text = `${s.state_name} · ${s.steps}/${s.total_steps} steps`;
    if (s.state >= 2) text += ` · success ${s.success ? 'YES' : 'no'}`;
    set('episode_status', s.state, text);
  }

  tap(m) {
    const ignored = Object.entries(m).filter(([k, v]) => /^(other_run|bad_value)_/.test(k) && v > 0);
    $('tap_note').textContent = `tap: ${m.kept_telemetry} telemetry, ${m.kept_status} status, ` +
      `${m.states} states kept; ignored: ` +
      (ignored.length ? ignored.map(([k, v]) => `${k} ${v}`).join(', ') : 'none');
  }

  showFreshness() {
    const el = $('freshness');
    if (this.lastRx === null) {
      el.textContent = 'no data yet (waiting for the FSW\'s telemetry)';
      el.className = 'stale';
      return;
    }
    const age = Math.max(0, Date.now() / 1000 - this.lastRx);
    el.textContent = age > STALE_S ? `no data for ${age.toFixed(0)} s` : `last frame ${age.toFixed(1)} s ago`;
    el.className = age > STALE_S ? 'stale' : '';
    el.dataset.age = age.toFixed(3);
  }
}

function set(id, value, text) {
  const el = $(id);
  el.textContent = text;
  el.dataset.value = String(value);
}

(async () => {
  try {
    const config = await (await fetch('/live-config.json')).json();
    const page = new LivePage(config);
    window.syncarmLive = page;
    page.connect();
  } catch (e) {
    $('link').textContent = 'failed: ' + e.message;
    document.body.dataset.error = String(e.stack || e);
  }
})();
