// The replay page's app: the scene at one replay row, the readouts, the timeline.
// start(meta, csv): meta is run_folder.read_run() without "csv" plus "chain"; csv the
// episode's replay.csv rows (the columns the page uses, header first).
//
// URL parameters (query or hash, e.g. ?t=end or #t=420&speed=4):
//   t=end|SECONDS  show that time on load, paused; play=1 plays from there;
//   speed=X        playback speed (0.5 .. 32).
// State in the DOM for tests (chromium --dump-dom): #t, #r_ax, #r_tx, #theta (the
// file's own text), #mode, #sat_*, #clearance (the file's clearance_m text, '—' without
// collision truth), #clearance_place ("part → body"), #contact ("contact" when the
// clearance is <= 0, with the red marker in the scene), #min_clearance (the smallest
// over the rows, its t and place), #fk_err (max |FK(qm) - ee| over all rows, m),
// #fk_rot_err (rad), #frames_drawn, #load_ms (performance.now() at the first frame),
// #load_phases (ms since navigation start at: boot script, assets inflated, modules
// imported, scene built, FK checked),
// #rows; body[data-ready="1"] once the first frame is drawn.
import { COLOURS, ServicerScene } from 'syncarm/scene.js';
import { chainFk, quatToMat, angleBetween } from 'syncarm/kinematics.js';

const $ = (id) => document.getElementById(id);

// Columns as Float64Array (numbers) and as the file's strings (for the readouts).
function parseCsv(csv) {
  const lines = csv.trimEnd().split('\n');
  const names = lines[0].split(','), n = lines.length - 1;
  const col = {}, text = {};
  names.forEach((name) => { col[name] = new Float64Array(n); text[name] = new Array(n); });
  for (let i = 0; i < n; i++) {
    const f = lines[i + 1].split(',');
    if (f.length !== names.length) throw new Error(`replay data row ${i + 1}: ${f.length} fields, want ${names.length}`);
    for (let c = 0; c < names.length; c++) { col[names[c]][i] = Number(f[c]); text[names[c]][i] = f[c]; }
  }
  return { col, text, n };
}

class Replay {
  constructor(meta, csv) {
    this.meta = meta;
    ({ col: this.col, text: this.text, n: this.n } = parseCsv(csv));
    if (this.n !== meta.rows) throw new Error(`replay data: ${this.n} rows, the page expected ${meta.rows}`);
    const ep = meta.episode_meta || {};
    this.scene = new ServicerScene($('canvas_box'), { chain: meta.chain, target: meta.target, graspPointT: ep.grasp_point_T_m });
    const ee = new Float32Array(3 * this.n);
    for (let i = 0; i < this.n; i++) {
      ee[3 * i] = this.col.ee_x_m[i]; ee[3 * i + 1] = this.col.ee_y_m[i]; ee[3 * i + 2] = this.col.ee_z_m[i];
    }
    this.trail = this.scene.addTrail(ee, COLOURS.ee);  // the EE's path in I so far
    this.hasClearance = this.col.clearance_m !== undefined;
    this.index = 0;
    this.playing = false;
    this.speed = 8;
    this.lastWall = null;
  }

  state(i) {
    const c = this.col, v = (...names) => names.map((k) => c[k][i]);
    return {
      r0: v('r0_x_m', 'r0_y_m', 'r0_z_m'), qIB: v('q_IB_w', 'q_IB_x', 'q_IB_y', 'q_IB_z'),
      qm: [1, 2, 3, 4, 5, 6, 7].map((k) => c[`qm${k}_rad`][i]),
      qIT: v('q_IT_w', 'q_IT_x', 'q_IT_y', 'q_IT_z'), goal: v('goal_x_m', 'goal_y_m', 'goal_z_m'),
      qIG: v('q_IG_w', 'q_IG_x', 'q_IG_y', 'q_IG_z'),
      ee: v('ee_x_m', 'ee_y_m', 'ee_z_m'), qIEE: v('q_IEE_w', 'q_IEE_x', 'q_IEE_y', 'q_IEE_z'),
    };
  }

  // The JS FK against the flight model's EE (replay's ee_* and q_IEE), over every row.
  checkFk() {
    let pos = 0, rot = 0;
    for (let i = 0; i < this.n; i++) {
      const s = this.state(i);
      const ee = chainFk(this.meta.chain, s.r0, s.qIB, s.qm).ee;
      pos = Math.max(pos, Math.hypot(ee.p[0] - s.ee[0], ee.p[1] - s.ee[1], ee.p[2] - s.ee[2]));
      rot = Math.max(rot, angleBetween(ee.R, quatToMat(s.qIEE)));
    }
    $('fk_err').textContent = pos.toExponential(3);
    $('fk_rot_err').textContent = rot.toExponential(3);
  }

  // Where to mark a contact of `part`: the link's segment midpoint (its frame
  // origin to the next frame's), the EE for the tool.
  contactPoint(fk, part) {
    if (part === 'tool' || part === this.meta.chain.ee) return fk.ee.p;
    const names = Object.keys(fk.links), i = names.indexOf(part);
    if (i < 0) return fk.ee.p;
    const a = fk.links[part].p, b = i + 1 < names.length ? fk.links[names[i + 1]].p : fk.ee.p;
    return [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])];
  }

  showClearance(k, fk) {
    if (!this.hasClearance) {
      $('clearance').textContent = '—';
      $('clearance_place').textContent = '—';
      return;
    }
    const [part, body] = this.meta.clearance_place[k] || ['', ''];
    const contact = this.col.clearance_m[k] <= 0;
    $('clearance').textContent = this.text.clearance_m[k];
    $('clearance_place').textContent = `${part} → ${body}`;
    $('contact').textContent = contact ? 'contact' : '';
    $('clearance_row').classList.toggle('contact', contact);
    this.scene.setContact(contact ? this.contactPoint(fk, part) : null);
  }

  showMinClearance() {
    if (!this.hasClearance) { $('min_clearance').textContent = '—'; return; }
    let m = 0;
    for (let i = 1; i < this.n; i++) if (this.col.clearance_m[i] < this.col.clearance_m[m]) m = i;
    const [part, body] = this.meta.clearance_place[m] || ['', ''];
    $('min_clearance').textContent = `${this.text.clearance_m[m]} at ${this.text.t_s[m]} s (${part} → ${body})`;
  }

  indexAt(t) {
    const ts = this.col.t_s;
    let lo = 0, hi = this.n - 1;
    while (lo < hi) {  // the last row with t_s <= t
      const mid = (lo + hi + 1) >> 1;
      if (ts[mid] <= t + 1e-9) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  show(i) {
    this.index = Math.max(0, Math.min(this.n - 1, i));
    const k = this.index, text = this.text;
    const fk = this.scene.setState(this.state(k));
    this.showClearance(k, fk);
    this.trail.show(k);
    $('t').textContent = Number(text.t_s[k]).toFixed(1);
    $('r_ax').textContent = text.r_ax_m[k];
    $('r_tx').textContent = text.r_tx_m[k];
    $('theta').textContent = text.theta_deg[k];
    $('mode').textContent = this.meta.mode[k];
    for (const g of ['base_torque', 'base_force', 'joint_torque']) {
      $(`sat_${g}`).textContent = text[`sat_${g}_ticks`][k].replace('nan', '—');
    }
    $('scrub').value = String(k);
    this.scene.render();
    $('frames_drawn').textContent = String(this.scene.framesDrawn);
  }

  setPlaying(on) {
    this.playing = on && this.index < this.n - 1;
    $('play').textContent = this.playing ? 'pause' : 'play';
    this.lastWall = null;
    this.playTime = this.col.t_s[this.index];
    if (this.playing) requestAnimationFrame((w) => this.tick(w));
  }

  tick(wall) {
    if (!this.playing) return;
    if (this.lastWall !== null) this.playTime += (wall - this.lastWall) / 1000 * this.speed;
    this.lastWall = wall;
    this.show(this.indexAt(this.playTime));
    if (this.index >= this.n - 1) { this.setPlaying(false); return; }
    requestAnimationFrame((w) => this.tick(w));
  }

  bind(params) {
    const ep = this.meta.episode_meta || {};
    $('rows').textContent = String(this.n);
    $('episode').textContent = String(this.meta.episode);
    $('seed').textContent = ep.seed !== undefined ? String(ep.seed) : '—';
    const fe = ep.first_entry_s;
    $('first_entry').textContent = fe === undefined ? '—' : fe < 0 ? 'never' : String(Number(fe.toPrecision(9)));
    $('mode_source').textContent = this.meta.mode_source;
    $('t_end').textContent = this.col.t_s[this.n - 1].toFixed(1);
    this.showMinClearance();
    const scrub = $('scrub');
    scrub.max = String(this.n - 1);
    scrub.addEventListener('input', () => { this.show(Number(scrub.value)); this.playTime = this.col.t_s[this.index]; });
    $('play').addEventListener('click', () => {
      if (!this.playing && this.index >= this.n - 1) this.show(0);
      this.setPlaying(!this.playing);
    });
    const speed = $('speed');
    if (params.has('speed')) speed.value = params.get('speed');
    this.speed = Number(speed.value) || 8;
    speed.addEventListener('change', () => { this.speed = Number(speed.value); });
    for (const img of document.querySelectorAll('#figures img')) {
      img.addEventListener('click', () => img.classList.toggle('big'));
    }
  }
}

function urlParams() {
  const p = new URLSearchParams(location.search);
  for (const [k, v] of new URLSearchParams(location.hash.replace(/^#/, ''))) p.set(k, v);
  return p;
}

export function start(meta, csv) {
  const r = new Replay(meta, csv);
  performance.mark('scene');
  const params = urlParams();
  r.bind(params);
  r.checkFk();
  performance.mark('fk');
  r.scene.frameView(r.state(0).r0);
  const t = params.get('t');
  const i = t === null ? 0 : t === 'end' ? r.n - 1 : r.indexAt(Number(t));
  r.show(i);
  $('load_ms').textContent = performance.now().toFixed(1);
  const at = (m) => performance.getEntriesByName(m)[0]?.startTime.toFixed(0);
  $('load_phases').textContent = ['boot', 'inflated', 'modules', 'scene', 'fk'].map((m) => `${m} ${at(m)}`).join(', ');
  $('status').textContent = `${r.n} rows at ${meta.rate_hz} Hz, ${meta.kind} run`;
  document.body.dataset.ready = '1';
  window.syncarmReplay = r;  // for the console
  r.setPlaying(t === null || params.get('play') === '1');
}
