// The servicer and target scene, shared by the replay page (replay.js) and the live
// page (live*.js). Frames of docs/conventions.md; the scene's world frame is I.
//
// Imports bare specifiers, so a page must map them (import map):
//   'three' -> node_modules/three/build/three.module.js
//   'three/addons/' -> node_modules/three/examples/jsm/
//   'syncarm/' -> toolchain/view/page/
// (page_build.py does it with blob: URLs; an HTTP server can map them to its paths.)
//
// API
//   const s = new ServicerScene(container, { chain, target, graspPointT });
//     container: an element the canvas fills (resized with it);
//     chain: urdf_chain.py's dict (view.py puts it in the page data);
//     target: replay.json's {radius_m, height_m, panels: [{x_extent_m, y_from_m, y_to_m}]};
//     graspPointT: optional [x, y, z] in T, drawn as a red dot on the target.
//   s.setState({ r0, qIB, qm, qIT, goal, qIG }) -> fk   (kinematics.js chainFk result)
//     r0 [3] m in I, qIB [w,x,y,z], qm [7] rad, qIT [w,x,y,z], goal [3] m in I and
//     qIG [w,x,y,z] (the capture frame); places every object; fk.ee is the EE frame.
//   s.addTrail(points, colour) -> {show(k)}: a polyline through points ([x,y,z] in I, a
//                     flat Float32Array or array), drawn up to point k by show(k).
//   s.setContact(p)   a red marker at p ([x,y,z] in I) marks a contact; null hides it.
//   s.frameView(r0)   points the orbit camera at the servicer and target from the side.
//   s.render()        draws one frame (s.framesDrawn counts them).
//   s.renderer, s.scene, s.camera, s.controls: the three.js objects, for more drawing.
//   COLOURS: the colours used (tests look for them in screenshots).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { chainFk, quatToMat } from 'syncarm/kinematics.js';

export const COLOURS = {
  background: 0x10141c, base: 0x8a9bb0, link: 0xff8c42, joint: 0x5a6270,
  target: 0xcfd6df, panel: 0x2b59c3, grasp: 0xe63946, ee: 0xffd166, goal: 0x06d6a0,
  contact: 0xff1744,
};

function setMatrix(obj, R, p) {
  obj.matrix.set(R[0], R[1], R[2], p[0], R[3], R[4], R[5], p[1], R[6], R[7], R[8], p[2], 0, 0, 0, 1);
  obj.matrixWorldNeedsUpdate = true;
}

function fixed(obj) {
  obj.matrixAutoUpdate = false;
  return obj;
}

// A cylinder between the points a and b (in the parent's frame).
function segment(a, b, radius, material) {
  const va = new THREE.Vector3(...a), vb = new THREE.Vector3(...b);
  const len = va.distanceTo(vb);
  const mesh = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, Math.max(len, 1e-6), 20), material);
  mesh.position.copy(va).add(vb).multiplyScalar(0.5);
  if (len > 0) mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), vb.clone().sub(va).normalize());
  return mesh;
}

// Three arrows x (red), y (green), z (blue) of the given length and thickness.
function triad(length, radius, accent) {
  const g = new THREE.Group();
  const axes = [[1, 0, 0, 0xff3b30], [0, 1, 0, 0x34c759], [0, 0, 1, 0x0a84ff]];
  for (const [x, y, z, c] of axes) {
    const m = new THREE.MeshBasicMaterial({ color: c });
    g.add(segment([0, 0, 0], [x * length, y * length, z * length], radius, m));
    const tip = new THREE.Mesh(new THREE.ConeGeometry(radius * 2.5, radius * 6, 12), m);
    tip.position.set(x * length, y * length, z * length);
    tip.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), new THREE.Vector3(x, y, z));
    g.add(tip);
  }
  g.add(new THREE.Mesh(new THREE.SphereGeometry(radius * 2.2, 16, 12), new THREE.MeshBasicMaterial({ color: accent })));
  return g;
}

function visualMesh(v, material) {
  let geom;
  if (v.box) geom = new THREE.BoxGeometry(...v.box);
  else if (v.cylinder) geom = new THREE.CylinderGeometry(v.cylinder.radius, v.cylinder.radius, v.cylinder.length, 24);
  else geom = new THREE.SphereGeometry(v.sphere.radius, 20, 14);
  const mesh = new THREE.Mesh(geom, material);
  const e = new THREE.Euler(v.rpy[0], v.rpy[1], v.rpy[2], 'ZYX');
  mesh.quaternion.setFromEuler(e);
  // URDF cylinders run along z, three.js ones along y.
  if (v.cylinder) mesh.quaternion.multiply(new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(1, 0, 0), Math.PI / 2));
  mesh.position.set(...v.xyz);
  return mesh;
}

export class ServicerScene {
  constructor(container, { chain, target, graspPointT }) {
    this.chain = chain;
    this.framesDrawn = 0;
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(COLOURS.background);
    this.scene.add(new THREE.AmbientLight(0xffffff, 1.4));
    const sun = new THREE.DirectionalLight(0xffffff, 2.2);
    sun.position.set(5, 8, 3);
    this.scene.add(sun);
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.05, 500);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.scene.add(new THREE.AxesHelper(1.0));  // I at the target's CoM
    this.links = this.#buildArm(chain);
    this.target = this.#buildTarget(target, graspPointT);
    this.eeTriad = fixed(triad(0.5, 0.02, COLOURS.ee));
    this.goalTriad = fixed(triad(0.4, 0.012, COLOURS.goal));
    this.scene.add(this.eeTriad, this.goalTriad);
    this.contact = new THREE.Mesh(new THREE.SphereGeometry(0.12, 20, 14),
      new THREE.MeshBasicMaterial({ color: COLOURS.contact, transparent: true, opacity: 0.6 }));
    this.contact.visible = false;
    this.scene.add(this.contact);
    const resize = () => {
      const w = container.clientWidth || 640, h = container.clientHeight || 480;
      this.renderer.setSize(w, h, false);
      this.camera.aspect = w / h;
      this.camera.updateProjectionMatrix();
    };
    resize();
    new ResizeObserver(() => { resize(); this.render(); }).observe(container);
    this.controls.addEventListener('change', () => this.render());
  }

  #buildArm(chain) {
    const linkMat = new THREE.MeshLambertMaterial({ color: COLOURS.link });
    const jointMat = new THREE.MeshLambertMaterial({ color: COLOURS.joint });
    const childJoint = {};
    for (const j of chain.joints) childJoint[j.parent] = j;
    const groups = {};
    for (const name of [chain.root, ...chain.joints.map((j) => j.child)]) {
      const g = fixed(new THREE.Group());
      const info = chain.links[name] || { visuals: [], radius: 0.05 };
      const next = childJoint[name];
      if (info.visuals.length) {
        for (const v of info.visuals) g.add(visualMesh(v, name === chain.root ? new THREE.MeshLambertMaterial({ color: COLOURS.base }) : linkMat));
      } else if (name === chain.root) {
        const box = new THREE.Mesh(new THREE.BoxGeometry(...chain.base_box), new THREE.MeshLambertMaterial({ color: COLOURS.base }));
        box.position.set(...chain.base_in_root);
        g.add(box);
      } else if (next) {
        g.add(segment([0, 0, 0], next.xyz, info.radius, linkMat));
      }
      const parentJoint = chain.joints.find((j) => j.child === name);
      if (parentJoint && parentJoint.type === 'revolute') {
        const r = 1.6 * info.radius, a = parentJoint.axis, n = Math.hypot(...a);
        const h = [a[0] / n * 1.5 * r, a[1] / n * 1.5 * r, a[2] / n * 1.5 * r];
        g.add(segment([-h[0], -h[1], -h[2]], h, r, jointMat));
      }
      this.scene.add(g);
      groups[name] = g;
    }
    return groups;
  }

  #buildTarget(target, graspPointT) {
    const g = fixed(new THREE.Group());
    const body = new THREE.Mesh(new THREE.CylinderGeometry(target.radius_m, target.radius_m, target.height_m, 48),
      new THREE.MeshLambertMaterial({ color: COLOURS.target }));
    body.rotation.x = Math.PI / 2;  // three's cylinder axis y -> z_T, the spin axis
    g.add(body);
    // A dark stripe along the side, so the spin shows.
    const stripe = new THREE.Mesh(new THREE.BoxGeometry(0.06, 0.02, target.height_m * 1.001),
      new THREE.MeshLambertMaterial({ color: 0x333a44 }));
    stripe.position.set(0, target.radius_m, 0);
    g.add(stripe);
    const panelMat = new THREE.MeshLambertMaterial({ color: COLOURS.panel, side: THREE.DoubleSide });
    for (const p of target.panels || []) {
      const w = p.y_to_m - p.y_from_m;
      const panel = new THREE.Mesh(new THREE.BoxGeometry(p.x_extent_m, w, 0.02), panelMat);
      panel.position.set(0, 0.5 * (p.y_from_m + p.y_to_m), 0);
      g.add(panel);
    }
    if (graspPointT) {
      const dot = new THREE.Mesh(new THREE.SphereGeometry(0.035, 16, 12), new THREE.MeshBasicMaterial({ color: COLOURS.grasp }));
      dot.position.set(...graspPointT);
      g.add(dot);
    }
    g.add(new THREE.AxesHelper(0.7));  // T's axes
    this.scene.add(g);
    return g;
  }

  setState({ r0, qIB, qm, qIT, goal, qIG }) {
    const fk = chainFk(this.chain, r0, qIB, qm);
    for (const [name, f] of Object.entries(fk.links)) {
      if (this.links[name]) setMatrix(this.links[name], f.R, f.p);
    }
    setMatrix(this.eeTriad, fk.ee.R, fk.ee.p);
    setMatrix(this.target, quatToMat(qIT), [0, 0, 0]);
    setMatrix(this.goalTriad, quatToMat(qIG), goal);
    return fk;
  }

  addTrail(points, colour) {
    const flat = Float32Array.from(points.flat ? points.flat() : points);
    const geom = new THREE.BufferGeometry();
    geom.setAttribute('position', new THREE.BufferAttribute(flat, 3));
    geom.setDrawRange(0, 0);
    const line = new THREE.Line(geom, new THREE.LineBasicMaterial({ color: colour }));
    line.frustumCulled = false;
    this.scene.add(line);
    return { line, show: (k) => geom.setDrawRange(0, k + 1) };
  }

  setContact(p) {
    this.contact.visible = p !== null;
    if (p !== null) this.contact.position.set(...p);
  }

  frameView(r0) {
    const c = new THREE.Vector3(...r0).multiplyScalar(0.5);
    const u = new THREE.Vector3(...r0).normalize();
    // Up: the I axis least aligned with the base-target line, made normal to it.
    const axes = [new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 1, 0), new THREE.Vector3(0, 0, 1)];
    axes.sort((a, b) => Math.abs(a.dot(u)) - Math.abs(b.dot(u)));
    const up = axes[0].clone().sub(u.clone().multiplyScalar(axes[0].dot(u))).normalize();
    const side = new THREE.Vector3().crossVectors(u, up);
    const dist = 1.25 * Math.hypot(...r0) + 2.5;  // base box, arm and panels in view
    this.camera.up.copy(up);
    this.camera.position.copy(c).add(side.multiplyScalar(dist)).add(up.clone().multiplyScalar(0.3 * dist));
    this.controls.target.copy(c);
    this.controls.update();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
    this.framesDrawn++;
  }
}
