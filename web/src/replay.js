// The replay page: the arm in 3D (three.js), synchronized plots (uPlot), one time slider for
// every trial on the page. Data: the JSON in <script id="replay-data">, written by
// crates/replay, and for the pages of a directory the data files it names (data/*.js,
// meshes/*.js: window.REPLAY_FILES). Meshes are binary glTF, drawn by three.js's GLTFLoader.
// Any problem with the data is shown as a message, never a blank page.
import {
  AmbientLight, ArrowHelper, BoxGeometry, BufferGeometry, CapsuleGeometry, Color, CylinderGeometry, DirectionalLight,
  Float32BufferAttribute, GridHelper, Group, Line, LineBasicMaterial, Mesh, MeshStandardMaterial,
  PerspectiveCamera, Quaternion, Scene, SphereGeometry, Vector3, WebGLRenderer, EllipseCurve,
} from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import uPlot from 'uplot';

const UP = new Vector3(0, 1, 0);

function message(text) {
  const m = document.getElementById('message');
  m.textContent = text;
  m.style.display = 'block';
  document.body.dataset.state = 'error';
}

// A packed series ({step, stride, d}: integers of step, each the change from the value stride
// places before) as numbers; a plain array as it is.
function unpack(a) {
  if (!a || Array.isArray(a)) return a;
  const { step, stride, d } = a, k = new Array(d.length), out = new Array(d.length);
  for (let i = 0; i < d.length; i++) {
    k[i] = d[i] + (i >= stride ? k[i - stride] : 0);
    out[i] = k[i] * step;
  }
  return out;
}

function unpackTrace(tr) {
  for (const f of ['t', 'positions', 'rotations', 'tool', 'target', 'force']) tr[f] = unpack(tr[f]);
  const pl = tr.plots;
  if (!pl) return;
  for (const f of ['t', 'task_error_mm', 'force_n', 'expected_n', 'saturated', 'damped', 'tank_j', 'tank_valve']) pl[f] = unpack(pl[f]);
  for (const f of ['tau', 'tau_task', 'tau_null']) if (Array.isArray(pl[f])) pl[f] = pl[f].map(unpack);
}

function check(tr) {
  const f = tr.t ? tr.t.length : 0;
  if (!f) return `${tr.name}: the series is empty (the trial recorded no samples)`;
  const p = tr.points;
  const want = { positions: f * p * 3, tool: f * 3, target: f * 3, force: f * 3 };
  if (tr.shapes && tr.shapes.length) want.rotations = f * (p - 2) * 4;
  for (const [k, n] of Object.entries(want)) {
    if (!tr[k] || tr[k].length !== n) return `${tr.name}: the series is truncated (${k} has ${tr[k] ? tr[k].length : 0} values, ${n} expected)`;
  }
  const pl = tr.plots;
  if (!pl || !pl.t || !pl.t.length) return `${tr.name}: the series is empty (no plot samples)`;
  for (const k of ['task_error_mm', 'force_n', 'saturated', 'damped']) {
    if (!pl[k] || pl[k].length !== pl.t.length) return `${tr.name}: the series is truncated (${k})`;
  }
  return null;
}

function lineOf(points, color) {
  const g = new BufferGeometry();
  g.setAttribute('position', new Float32BufferAttribute(points, 3));
  return new Line(g, new LineBasicMaterial({ color }));
}

function bytes(b64) {
  const s = atob(b64), out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out.buffer;
}

// A mesh's glTF into `group`, its uncoloured parts in `color` (the URDF's, else grey).
function loadMesh(b64, group, color) {
  return new Promise((resolve, reject) => {
    new GLTFLoader().parse(bytes(b64), '', (gltf) => {
      gltf.scene.traverse((o) => {
        if (o.isMesh && o.material && o.material.name === 'default') {
          o.material = new MeshStandardMaterial({ color, roughness: 0.45, metalness: 0.1, flatShading: true });
        }
      });
      group.add(gltf.scene);
      resolve();
    }, (e) => reject(new Error(`a mesh cannot be read: ${e.message || e}`)));
  });
}

function scene3d(tr, el, meshes) {
  const scene = new Scene();
  scene.background = new Color(0xf4f5f7);
  scene.add(new AmbientLight(0xffffff, 0.6));
  const sun = new DirectionalLight(0xffffff, 1.6);
  sun.position.set(2, -3, 4);
  scene.add(sun);
  const grid = new GridHelper(2, 20, 0x999999, 0xdddddd);
  grid.rotation.x = Math.PI / 2;
  scene.add(grid);
  // Base axes: z up.
  const camera = new PerspectiveCamera(40, 1, 0.01, 20);
  camera.up.set(0, 0, 1);
  const c = tr.view_center;
  // Far enough to see the whole reach.
  const k = Math.min(Math.max(tr.reach || 1, 0.3), 3);
  camera.position.set(c[0] + 1.3 * k, c[1] - 1.55 * k, c[2] + 0.8 * k);
  camera.lookAt(c[0], c[1], c[2]);
  const renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  el.appendChild(renderer.domElement);
  const link = new MeshStandardMaterial({ color: 0xe07b24, roughness: 0.5 });
  const joint = new MeshStandardMaterial({ color: 0x37474f, roughness: 0.4 });
  const links = tr.segments.map(() => {
    const m = new Mesh(new CapsuleGeometry(tr.link_radius, 1, 4, 12), link);
    scene.add(m);
    return m;
  });
  // Points drawn by their own shapes get no joint ball.
  const joints = [];
  for (let i = 0; i < tr.points; i++) {
    const s = new Mesh(new SphereGeometry(tr.link_radius * 1.25, 16, 12), joint);
    s.visible = !(tr.shaped && tr.shaped[i]);
    scene.add(s);
    joints.push(s);
  }
  // The URDF's shapes (z is a cylinder's and a capsule's axis there, y in three.js).
  const body = new MeshStandardMaterial({ color: 0xb0bec5, roughness: 0.45, metalness: 0.1 });
  const loading = [];
  const shapes = (tr.shapes || []).map((k) => {
    if (k.kind === 'mesh') {
      const m = new Group();
      const c = k.color ? new Color(k.color[0], k.color[1], k.color[2]) : new Color(0xb0bec5);
      loading.push(loadMesh(meshes[k.mesh], m, c));
      scene.add(m);
      return { m, k, p: new Vector3(...k.p), q: new Quaternion(...k.q) };
    }
    let g;
    if (k.kind === 'box') g = new BoxGeometry(k.size[0], k.size[1], k.size[2]);
    else if (k.kind === 'sphere') g = new SphereGeometry(k.radius, 24, 16);
    else if (k.kind === 'cylinder') g = new CylinderGeometry(k.radius, k.radius, k.length, 24).rotateX(Math.PI / 2);
    else g = new CapsuleGeometry(k.radius, k.length, 6, 16).rotateX(Math.PI / 2);
    const m = new Mesh(g, k.color ? new MeshStandardMaterial({ color: new Color(k.color[0], k.color[1], k.color[2]), roughness: 0.45, metalness: 0.1 }) : body);
    scene.add(m);
    return { m, k, p: new Vector3(...k.p), q: new Quaternion(...k.q) };
  });
  const bq = new Quaternion();
  scene.add(lineOf(tr.target, 0x1e88e5));
  scene.add(lineOf(tr.tool, 0xd81b60));
  if (tr.constraint) {
    const k = tr.constraint;
    const pts = new EllipseCurve(k.center[0], k.center[1], k.radius, k.radius).getPoints(96);
    scene.add(lineOf(pts.flatMap((p) => [p.x, p.y, k.center[2]]), 0x2e7d32));
  }
  const handle = new Mesh(new SphereGeometry(tr.link_radius * 1.6, 16, 12), new MeshStandardMaterial({ color: 0x2e7d32 }));
  scene.add(handle);
  const arrow = new ArrowHelper(new Vector3(1, 0, 0), new Vector3(), 0.1, 0x6a1b9a, 0.03, 0.02);
  scene.add(arrow);
  const a = new Vector3(), b = new Vector3(), d = new Vector3(), q = new Quaternion();
  function pose(f) {
    const P = tr.positions, o = f * tr.points * 3;
    for (let i = 0; i < tr.points; i++) joints[i].position.set(P[o + 3 * i], P[o + 3 * i + 1], P[o + 3 * i + 2]);
    tr.segments.forEach(([i, j], s) => {
      a.set(P[o + 3 * i], P[o + 3 * i + 1], P[o + 3 * i + 2]);
      b.set(P[o + 3 * j], P[o + 3 * j + 1], P[o + 3 * j + 2]);
      d.subVectors(b, a);
      const len = Math.max(d.length(), 1e-6);
      links[s].position.addVectors(a, b).multiplyScalar(0.5);
      links[s].quaternion.copy(q.setFromUnitVectors(UP, d.normalize()));
      links[s].scale.set(1, len, 1);
    });
    for (const { m, k, p, q: sq } of shapes) {
      const i = k.point;
      if (i === 0) bq.identity();
      else { const r = f * (tr.points - 2) * 4 + 4 * (i - 1); bq.set(tr.rotations[r], tr.rotations[r + 1], tr.rotations[r + 2], tr.rotations[r + 3]).normalize(); }
      m.position.copy(p).applyQuaternion(bq).add(joints[i].position);
      m.quaternion.copy(bq).multiply(sq);
    }
    const T = tr.tool, F = tr.force;
    handle.position.set(T[3 * f], T[3 * f + 1], T[3 * f + 2]);
    a.set(F[3 * f], F[3 * f + 1], F[3 * f + 2]);
    const n = a.length();
    arrow.visible = n > 1e-3;
    if (arrow.visible) {
      arrow.position.copy(handle.position);
      arrow.setDirection(a.normalize());
      arrow.setLength(Math.min(0.02 * n + 0.02, 0.4), 0.03, 0.02);
    }
    renderer.render(scene, camera);
  }
  function resize() {
    const w = el.clientWidth, h = el.clientHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  return { pose, resize, ready: Promise.all(loading) };
}

function bars(tr, el) {
  const pl = tr.plots;
  // Each joint's bars on the scale of its largest |τ| part in the trial.
  const scale = tr.joints.map((_, j) => Math.max(1e-9, ...pl.tau_task[j].map(Math.abs), ...pl.tau_null[j].map(Math.abs)));
  const rows = tr.joints.map((name) => {
    const r = document.createElement('div');
    r.className = 'bar';
    r.innerHTML = `<span>${name}</span><div class="track"><div class="task"></div><div class="null"></div></div>`;
    el.appendChild(r);
    return [r.querySelector('.task'), r.querySelector('.null')];
  });
  return (k) => {
    rows.forEach(([t, n], j) => {
      const lim = scale[j];
      for (const [div, v] of [[t, pl.tau_task[j][k]], [n, pl.tau_null[j][k]]]) {
        const w = Math.min(Math.abs(v) / lim, 1) * 50;
        div.style.width = `${w}%`;
        div.style.left = v >= 0 ? '50%' : `${50 - w}%`;
      }
    });
  };
}

function plots(tr, el, onPick) {
  const pl = tr.plots;
  const width = Math.max(el.clientWidth - 10, 300);
  const charts = [];
  const mk = (title, series, data, opts = {}) => {
    const box = document.createElement('div');
    el.appendChild(box);
    const u = new uPlot({
      title, width, height: 150, series: [{}, ...series],
      scales: { x: { time: false }, ...(opts.scales || {}) },
      axes: [{ label: 't [s]' }, { label: opts.y || '' }],
      legend: { show: true }, cursor: { drag: { x: false, y: false } },
      hooks: { setCursor: [(u) => { if (u.cursor.idx != null && u.cursor.event) onPick(pl.t[u.cursor.idx]); }] },
    }, [pl.t, ...data], box);
    charts.push(u);
  };
  mk('Task error |x₀ − x|', [{ label: 'task error [mm]', stroke: '#d81b60' }], [pl.task_error_mm], { y: 'mm' });
  const fs = [{ label: tr.force_label, stroke: '#6a1b9a' }], fd = [pl.force_n];
  if (pl.expected_n) { fs.push({ label: 'expected [N]', stroke: '#2e7d32', dash: [6, 4] }); fd.push(pl.expected_n); }
  mk(tr.force_title, fs, fd, { y: 'N' });
  const colors = ['#1e88e5', '#e53935', '#43a047', '#fb8c00', '#8e24aa', '#00897b', '#6d4c41', '#546e7a'];
  mk('Joint torques τ / τ̄ (±1: the limits)', [
    ...tr.joints.map((n, j) => ({ label: n, stroke: colors[j % colors.length] })),
    { label: 'saturated', stroke: '#000', width: 2 },
  ], [...pl.tau.map((s, j) => s.map((v) => v / (tr.limits[j] || 1))), pl.saturated], { y: 'τ / τ̄', scales: { y: { range: [-1.1, 1.1] } } });
  mk('Projector: damped fallback', [{ label: 'damped (1)', stroke: '#f4511e', fill: 'rgba(244,81,30,0.2)' }], [pl.damped], { scales: { y: { range: [-0.1, 1.1] } } });
  if (pl.tank_j) {
    mk('Energy tank below Task 1', [
      { label: 'tank [J]', stroke: '#00897b' },
      { label: 'valve (1: open)', stroke: '#f4511e' },
    ], [pl.tank_j, pl.tank_valve], { y: 'J' });
  }
  return (t) => charts.forEach((u) => {
    const x = u.valToPos(t, 'x');
    if (Number.isFinite(x)) u.setCursor({ left: x, top: 20 }, false);
  });
}

function nearest(ts, t) {
  let lo = 0, hi = ts.length - 1;
  while (hi - lo > 1) { const m = (lo + hi) >> 1; if (ts[m] <= t) lo = m; else hi = m; }
  return Math.abs(ts[hi] - t) < Math.abs(ts[lo] - t) ? hi : lo;
}

function main() {
  let data;
  try {
    data = JSON.parse(document.getElementById('replay-data').textContent);
  } catch (e) {
    return message(`The replay's data cannot be read: the file is truncated or damaged (${e.message})`);
  }
  if (!data || !Array.isArray(data.traces) || !data.traces.length) return message('This replay holds no trial.');
  const files = window.REPLAY_FILES || { traces: {}, meshes: {} };
  const lost = (f) => message(`The replay's data file ${f} is missing: it lives next to this page; keep the directory together.`);
  for (let i = 0; i < data.traces.length; i++) {
    const ref = data.traces[i].ref;
    if (ref !== undefined) {
      if (!files.traces[ref]) return lost(`data/${ref}.js`);
      data.traces[i] = files.traces[ref];
    }
  }
  const meshes = Object.assign({}, files.meshes, data.meshes || {});
  for (const tr of data.traces) {
    unpackTrace(tr);
    const err = check(tr);
    if (err) return message(err);
    for (const k of tr.shapes || []) if (k.kind === 'mesh' && !meshes[k.mesh]) return lost(`meshes/${k.mesh}.js`);
  }
  document.getElementById('title').textContent = data.title;
  const root = document.getElementById('trials');
  const T = Math.max(...data.traces.map((tr) => tr.t[tr.t.length - 1]));
  const views = data.traces.map((tr) => {
    const col = document.createElement('section');
    col.className = 'trial';
    col.innerHTML = `<h2></h2><p class="summary"></p><div class="scene"></div><div class="bars"><h3>Torque parts: task Jᵀf (blue), joint N τ_q (orange), each joint on the scale of its largest part</h3></div><div class="plots"></div>`;
    col.querySelector('h2').textContent = tr.name;
    col.querySelector('.summary').textContent = tr.caption;
    root.appendChild(col);
    const s = scene3d(tr, col.querySelector('.scene'), meshes);
    return { tr, s, bars: bars(tr, col.querySelector('.bars')), plots: null, col };
  });
  const slider = document.getElementById('slider');
  const clock = document.getElementById('clock');
  slider.max = String(T);
  slider.step = String(data.traces[0].t.length > 1 ? data.traces[0].t[1] - data.traces[0].t[0] : 0.04);
  function show(t) {
    t = Math.min(Math.max(t, 0), T);
    slider.value = String(t);
    clock.textContent = `t = ${t.toFixed(2)} s / ${T.toFixed(2)} s`;
    for (const v of views) {
      v.s.pose(nearest(v.tr.t, t));
      const k = nearest(v.tr.plots.t, t);
      v.bars(k);
      if (v.plots) v.plots(t);
    }
    document.body.dataset.t = String(t);
  }
  views.forEach((v) => { v.s.resize(); v.plots = plots(v.tr, v.col.querySelector('.plots'), (t) => show(t)); });
  slider.addEventListener('input', () => show(Number(slider.value)));
  let playing = false, last = 0;
  const play = document.getElementById('play');
  const speed = document.getElementById('speed');
  play.addEventListener('click', () => { playing = !playing; play.textContent = playing ? 'Pause' : 'Play'; last = performance.now(); if (playing) requestAnimationFrame(tick); });
  function tick(now) {
    if (!playing) return;
    let t = Number(slider.value) + ((now - last) / 1000) * Number(speed.value);
    last = now;
    if (t >= T) { t = T; playing = false; play.textContent = 'Play'; }
    show(t);
    if (playing) requestAnimationFrame(tick);
  }
  window.addEventListener('resize', () => { views.forEach((v) => v.s.resize()); show(Number(slider.value)); });
  window.replay = { show, duration: T };
  show(0);
  Promise.all(views.map((v) => v.s.ready)).then(() => {
    show(Number(slider.value));
    document.body.dataset.state = 'ready';
  }, (e) => message(`The replay failed: ${e.message}`));
}

// The data follow this script in the page: read them once the document is parsed.
document.addEventListener('DOMContentLoaded', () => {
  try {
    main();
  } catch (e) {
    message(`The replay failed: ${e.message}`);
  }
});
