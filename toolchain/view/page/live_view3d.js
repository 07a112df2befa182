// The live page's 3D view: V's ServicerScene (scene.js) fed with the tap's 10 Hz
// states. scene.js and three.js load on demand, so the rest of the page works without
// them (live.py says why there is no scene in /live-config.json). Draws at most once
// per animation frame, the newest state (a lockstep SIL runs ~30x real time).

// Row-major rotation matrix -> [w, x, y, z] (Shepperd's method, largest pivot).
export function matToQuat(R) {
  const [m00, m01, m02, m10, m11, m12, m20, m21, m22] = R;
  const tr = m00 + m11 + m22;
  let q;
  if (tr > 0) {
    const s = 2 * Math.sqrt(1 + tr);
    q = [s / 4, (m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s];
  } else if (m00 > m11 && m00 > m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    q = [(m21 - m12) / s, s / 4, (m01 + m10) / s, (m02 + m20) / s];
  } else if (m11 > m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    q = [(m02 - m20) / s, (m01 + m10) / s, s / 4, (m12 + m21) / s];
  } else {
    const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
    q = [(m10 - m01) / s, (m02 + m20) / s, (m12 + m21) / s, s / 4];
  }
  return q;
}

export class LiveView3d {
  constructor(container, note, config) {
    this.container = container;
    this.note = note;
    this.scene = null;
    this.latest = null;
    this.framed = false;
    if (!config.scene) {
      note.textContent = `no 3D view: ${config.scene_error}`;
      return;
    }
    import('syncarm/scene.js')
      .then(({ ServicerScene }) => {
        this.scene = new ServicerScene(container, { chain: config.scene.chain, target: config.scene.target });
        window.syncarmScene = this.scene;
        if (this.latest) this.request();
      })
      .catch((e) => { note.textContent = `no 3D view: ${e.message}`; });
  }

  show(s, count) {
    this.latest = s;
    this.count = count;
    this.request();
  }

  request() {
    if (this.pending || !this.scene) return;
    this.pending = true;
    requestAnimationFrame(() => { this.pending = false; this.draw(); });
  }

  draw() {
    const s = this.latest;
    this.scene.setState({ r0: s.r0, qIB: s.q_IB, qm: s.qm, qIT: s.q_IT, goal: s.goal_p, qIG: matToQuat(s.goal_R) });
    if (!this.framed) {
      this.scene.frameView(s.r0);
      this.framed = true;
    }
    this.scene.render();
    this.note.textContent = `t = ${s.t_s.toFixed(1)} s · ${this.count} states · EE frame (yellow) and capture frame (green)`;
    document.body.dataset.framesDrawn = String(this.scene.framesDrawn);
  }
}
