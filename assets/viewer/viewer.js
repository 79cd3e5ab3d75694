// nutate — the HTML viewer of `nutate export -o run.html` (docs/export.md). It reads the glb and
// the data block of this page, plays the glTF animation with three.js, and draws the overlay:
// title, legend, parameter box, readouts (t, θ, γ, |ω|) and the scenario's plots. Scripts and
// tests drive it through window.nutate: seek(t), state(), play(), pause(), showPane(i).
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const $ = (id) => document.getElementById(id);
const data = JSON.parse($('nt-data').textContent);
const bytes = Uint8Array.from(atob($('nt-glb').textContent.trim()), (c) => c.charCodeAt(0));

// The glb's own JSON chunk: node names as nutate wrote them (three.js drops the dots,
// "wheel.1" is its "wheel1", and makes repeated names unique).
const gltfJson = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + new DataView(bytes.buffer).getUint32(12, true))));

const renderer = new THREE.WebGLRenderer({ antialias: true, alpha: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
renderer.setClearColor(0x000000, 0);
renderer.setSize(window.innerWidth, window.innerHeight);
$('view').appendChild(renderer.domElement);

const gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(bytes.buffer, '', resolve, reject));

function buildPane(index) {
  const scene = gltf.scenes[index];
  // nutate's node names, by walking the glb's node tree beside three.js's (the loader keeps the
  // order of scenes' nodes and of children; its associations map holds one scene only).
  const named = {};
  const walk = (node, o) => {
    if (!o) return;
    named[gltfJson.nodes[node].name] = o;
    (gltfJson.nodes[node].children || []).forEach((c, j) => walk(c, o.children[j]));
  };
  gltfJson.scenes[index].nodes.forEach((n, j) => walk(n, scene.children[j]));
  const objectNames = new Set();
  scene.traverse((o) => objectNames.add(o.name));
  const clip = gltf.animations[0];
  const tracks = clip ? clip.tracks.filter((t) => objectNames.has(t.name.slice(0, t.name.lastIndexOf('.')))) : [];
  const mixer = new THREE.AnimationMixer(scene);
  if (tracks.length) {
    const action = mixer.clipAction(new THREE.AnimationClip('run', data.duration, tracks));
    action.setLoop(THREE.LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
  }
  // The default camera: the glTF camera's place, looking at its target with h(0) up.
  const camNode = named.camera;
  const extras = (camNode && camNode.userData) || {};
  const glCam = gltf.cameras[index] || new THREE.PerspectiveCamera(30, 16 / 9, 0.01, 100);
  scene.updateMatrixWorld(true);
  const camera = new THREE.PerspectiveCamera(glCam.fov, window.innerWidth / window.innerHeight, glCam.near, glCam.far);
  if (camNode) camNode.getWorldPosition(camera.position);
  const target = new THREE.Vector3().fromArray(extras.target || [0, 0, 0]);
  camera.up.fromArray(extras.up || [0, 1, 0]);
  camera.lookAt(target);
  // Lights ride the camera: a key from the upper left, a cool fill from the lower right.
  scene.add(new THREE.HemisphereLight(0xe8f0ff, 0x30343c, 0.55));
  const key = new THREE.DirectionalLight(0xffffff, 1.7);
  key.position.set(-1.2, 1.6, 2.0);
  const fill = new THREE.DirectionalLight(0xbfd4ff, 0.35);
  fill.position.set(1.5, -0.8, 1.0);
  camera.add(key, fill);
  scene.add(camera);
  const groups = { cones: [], traces: [], axes: [], ellipsoid: [] };
  for (const [name, o] of Object.entries(named)) {
    if (name.startsWith('cone.')) groups.cones.push(o);
    else if (name.startsWith('trace.')) groups.traces.push(o);
    else if (name.startsWith('axis.') && name.split('.').length === 2) groups.axes.push(o);
    else if (name === 'ellipsoid' || name === 'invariable_plane') groups.ellipsoid.push(o);
  }
  return { index, scene, named, mixer, camera, target, groups, info: data.panes[index] };
}

const panes = gltf.scenes.map((_, i) => buildPane(i));
let pane = panes[0];
const controls = new OrbitControls(pane.camera, renderer.domElement);
controls.target.copy(pane.target);
controls.update();
controls.addEventListener('change', () => draw());

let t = 0;
let playing = false;
let speed = 1;
let last = null;

// The sample state at t: linear between the bracketing samples, the quaternion by normalised
// lerp on the shorter arc (as nutate's nt_trajectory_sample_at); exact at a sample's time.
function sampleAt(info, time) {
  const s = info.samples;
  const n = s.t.length;
  let lo = 0;
  let hi = n - 1;
  if (time <= s.t[0]) hi = 0;
  else if (time >= s.t[n - 1]) lo = hi = n - 1;
  else {
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (s.t[mid] <= time) lo = mid; else hi = mid;
    }
  }
  const at = (k) => ({ t: s.t[k], q: [s.qw[k], s.qx[k], s.qy[k], s.qz[k]], omega: [s.wx[k], s.wy[k], s.wz[k]],
    theta: s.theta[k], gamma: s.gamma[k] });
  const a = at(lo);
  if (hi === lo || Math.abs(time - a.t) <= 1e-9 * Math.max(1, time)) return { ...a, index: lo };
  const b = at(hi);
  if (Math.abs(time - b.t) <= 1e-9 * Math.max(1, time)) return { ...b, index: hi };
  const f = (time - a.t) / (b.t - a.t);
  const dot = a.q.reduce((acc, v, i) => acc + v * b.q[i], 0);
  const sb = dot < 0 ? -1 : 1;
  const q = a.q.map((v, i) => v + f * (sb * b.q[i] - v));
  const qn = Math.hypot(...q);
  return { t: time, q: q.map((v) => v / qn), omega: a.omega.map((v, i) => v + f * (b.omega[i] - v)),
    theta: a.theta + f * (b.theta - a.theta), gamma: a.gamma + f * (b.gamma - a.gamma), index: lo };
}

function updateTraces(info, time) {
  const s = info.samples.t;
  const k1 = sampleAt(info, time).index;
  let k0 = k1;
  while (k0 > 0 && s[k0 - 1] >= time - info.trace_seconds - 1e-9) k0--;
  for (const o of pane.groups.traces) if (o.geometry) o.geometry.setDrawRange(k0, k1 - k0 + 1);
}

const deg = (r) => (r * 180 / Math.PI).toFixed(2) + '°';

function updateOverlay(st) {
  const w = Math.hypot(...st.omega);
  $('readout').textContent = `t ${st.t.toFixed(2)} s   θ ${deg(st.theta)}   γ ${deg(st.gamma)}   |ω| ${w.toFixed(4)} rad/s`;
  $('time').textContent = `${st.t.toFixed(2)} / ${data.duration.toFixed(2)} s`;
  $('slider').value = String(Math.round(100000 * (data.duration > 0 ? st.t / data.duration : 0)));
  drawChart(st.t);
}

function draw() {
  renderer.render(pane.scene, pane.camera);
}

function seek(time) {
  t = Math.min(Math.max(Number(time) || 0, 0), data.duration);
  pane.mixer.setTime(t);
  updateTraces(pane.info, t);
  updateOverlay(sampleAt(pane.info, t));
  draw();
  return t;
}

function state() {
  const st = sampleAt(pane.info, t);
  const hull = pane.named.hull;
  const hq = hull ? hull.quaternion : new THREE.Quaternion();
  return { t, q: st.q, omega: st.omega, theta: st.theta, gamma: st.gamma, omega_norm: Math.hypot(...st.omega),
    hull: [hq.w, hq.x, hq.y, hq.z], pane: pane.index, playing };
}

function tick(now) {
  if (!playing) return;
  if (last !== null) {
    const next = t + (now - last) / 1000 * data.time_scale * speed;
    seek(next);
    if (next >= data.duration) pause();
  }
  last = now;
  if (playing) requestAnimationFrame(tick);
}

function play() {
  if (t >= data.duration) seek(0);
  playing = true;
  last = null;
  $('play').textContent = 'pause';
  requestAnimationFrame(tick);
}

function pause() {
  playing = false;
  $('play').textContent = 'play';
}

// ---- The overlay: title, legend, parameters, theme, the plots' chart -----------------------

function rgba(hex, a) {
  const v = parseInt(hex.slice(1), 16);
  return `rgba(${(v >> 16) & 255}, ${(v >> 8) & 255}, ${v & 255}, ${a})`;
}

function showPane(i) {
  pane = panes[Math.min(Math.max(i | 0, 0), panes.length - 1)];
  const info = pane.info;
  controls.object = pane.camera;
  controls.target.copy(pane.target);
  controls.update();
  document.title = info.title || info.name;
  $('title').textContent = info.title || info.name;
  document.body.style.background = `linear-gradient(${info.background[0]}, ${info.background[1]})`;
  document.body.style.color = info.text;
  for (const el of document.querySelectorAll('.panel')) el.style.background = rgba(info.panel, 0.72);
  for (const id of ['title', 'readout']) $(id).style.background = 'transparent';
  $('legend').replaceChildren(...info.legend.map((e) => {
    const d = document.createElement('div');
    const sw = document.createElement('span');
    sw.style.background = e.color;
    d.append(sw, e.label);
    return d;
  }));
  $('params').replaceChildren(...info.params.map(([k, v]) => {
    const tr = document.createElement('tr');
    for (const x of [k, v]) {
      const td = document.createElement('td');
      td.textContent = x;
      tr.append(td);
    }
    return tr;
  }));
  $('chart').style.display = info.plots.length ? '' : 'none';
  for (const [group, objects] of Object.entries(pane.groups)) {
    const box = $('show-' + group);
    box.parentElement.style.display = objects.length ? '' : 'none';
    for (const o of objects) o.visible = box.checked;
  }
  seek(t);
}

function drawChart(time) {
  const plots = pane.info.plots;
  const cv = $('chart');
  if (!plots.length) return;
  const g = cv.getContext('2d');
  const W = cv.width;
  const H = cv.height;
  g.clearRect(0, 0, W, H);
  const rows = Math.min(plots.length, 3);
  const x = (tt) => 50 + (W - 60) * (data.duration > 0 ? tt / data.duration : 0);
  g.font = '20px "DejaVu Sans", sans-serif';
  for (let r = 0; r < rows; r++) {
    const p = plots[r];
    const top = r * H / rows + 26;
    const h = H / rows - 36;
    let lo = Infinity;
    let hi = -Infinity;
    for (const s of p.series) for (const v of s.y) if (Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
    if (!(hi > lo)) { hi = (Number.isFinite(hi) ? hi : 0) + 1; lo = hi - 2; }
    const y = (v) => top + h * (1 - (v - lo) / (hi - lo));
    g.fillStyle = pane.info.text;
    g.fillText(p.label, 50, top - 6);
    g.strokeStyle = rgba(pane.info.text.length === 7 ? pane.info.text : '#ffffff', 0.3);
    g.strokeRect(50, top, W - 60, h);
    for (const s of p.series) {
      g.strokeStyle = s.color;
      g.lineWidth = 2;
      g.beginPath();
      let pen = false;
      for (let k = 0; k < s.t.length; k++) {
        if (!Number.isFinite(s.y[k])) { pen = false; continue; }
        if (pen) g.lineTo(x(s.t[k]), y(s.y[k])); else g.moveTo(x(s.t[k]), y(s.y[k]));
        pen = true;
      }
      g.stroke();
    }
  }
  g.strokeStyle = pane.info.text;
  g.lineWidth = 2;
  g.beginPath();
  g.moveTo(x(time), 0);
  g.lineTo(x(time), H);
  g.stroke();
}

// ---- Controls ------------------------------------------------------------------------------

$('play').addEventListener('click', () => (playing ? pause() : play()));
$('slider').addEventListener('input', (e) => { pause(); seek(data.duration * Number(e.target.value) / 100000); });
$('speed').addEventListener('change', (e) => { speed = Number(e.target.value); });
for (const group of Object.keys(pane.groups)) {
  $('show-' + group).addEventListener('change', (e) => {
    for (const o of pane.groups[group]) o.visible = e.target.checked;
    draw();
  });
}
const paneSelect = $('pane');
paneSelect.replaceChildren(...panes.map((p, i) => {
  const o = document.createElement('option');
  o.value = String(i);
  o.textContent = p.info.title || p.info.name;
  return o;
}));
paneSelect.style.display = panes.length > 1 ? '' : 'none';
paneSelect.addEventListener('change', (e) => showPane(Number(e.target.value)));
window.addEventListener('keydown', (e) => {
  if (e.code === 'Space' && e.target === document.body) { e.preventDefault(); playing ? pause() : play(); }
});
window.addEventListener('resize', () => {
  renderer.setSize(window.innerWidth, window.innerHeight);
  for (const p of panes) {
    p.camera.aspect = window.innerWidth / window.innerHeight;
    p.camera.updateProjectionMatrix();
  }
  draw();
});

window.nutate = { seek, state, play, pause, showPane, panes: panes.length, duration: data.duration, ready: true };
// The address's fragment: #t=SECONDS opens paused there, pane=I picks a pane, overlay=0 hides
// the overlay and the controls (the 3-D view alone). It is read again when it changes.
function readHash(first) {
  const h = new URLSearchParams(location.hash.slice(1));
  document.body.classList.toggle('clean', h.get('overlay') === '0');
  showPane(Number(h.get('pane')) || 0);
  if (h.has('t')) {
    pause();
    seek(Number(h.get('t')));
  } else if (first) {
    play();
  }
}
window.addEventListener('hashchange', () => readHash(false));
readHash(true);
