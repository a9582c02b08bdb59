// The interactive part of erythro's report.html. erythro writes one self-contained page: this
// script (bundled with Chart.js and three.js by `npm run build`, see ../package.json) and the run's
// data as JSON in <script type="application/json" id="erythro-report-data">. Schema (all written
// by src/report/run_report.cpp; every label already names its unit):
//   title, subtitle: strings
//   settings, summary: JSON objects (shown as nested tables)
//   tables: [{title, caption, columns: [string], rows: [[string|number|null]], status_column?: int,
//             note_columns?: int (the last columns hold long notes: drawn small)}]
//   figures: [{name, title, x_label, y_label, log_y, equal_aspect, kind: "line"|"bar", caption,
//              categories?: [string] (bar), files?: [string] (the static SVG/PNG of the figure),
//              series: [{label, x: [number], y: [number], color, dashed, points, line,
//                        level? (bar: a horizontal level across the categories at y, not bars)}]}]
//   shapes?: {dim: 2|3, triangles: [i0,j0,k0, i1,...] (3D), frames: [{label, positions: [x,y,z,...]
//             (3 per particle, um), spheres?: [{center:[x,y,z], radius, color, label}]}],
//             fields: [{name, unit, values: [[per particle] per frame]}]}
// When done, window.erythroReport = {ready, figures, view3d, errors} tells a test what rendered.
import {
  Chart, ScatterController, BarController, LineController, LineElement, PointElement, BarElement, LinearScale,
  LogarithmicScale, CategoryScale, Legend, Title, Tooltip,
} from 'chart.js';
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

Chart.register(ScatterController, BarController, LineController, LineElement, PointElement, BarElement, LinearScale,
  LogarithmicScale, CategoryScale, Legend, Title, Tooltip);

const state = { ready: false, figures: 0, view3d: { rendered: false, particles: 0, frames: 0 }, errors: [] };
window.erythroReport = state;

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k === 'text') e.textContent = v;
    else e.setAttribute(k, v);
  }
  for (const c of children) if (c !== null && c !== undefined) e.append(c);
  return e;
}

function fail(message) {
  state.errors.push(message);
  throw new Error(`erythro report: ${message}`);
}

function check(cond, message) {
  if (!cond) fail(message);
}

function formatValue(v) {
  if (v === null || v === undefined) return '—';
  if (typeof v === 'number') {
    if (Number.isInteger(v)) return String(v);
    const a = Math.abs(v);
    return a !== 0 && (a < 1e-3 || a >= 1e6) ? v.toExponential(4) : String(Number(v.toPrecision(6)));
  }
  if (typeof v === 'boolean') return v ? 'yes' : 'no';
  return String(v);
}

// A nested JSON object as a table of dotted keys; arrays of numbers inline, arrays of objects
// (e.g. per-step minimiser summaries) as their count, expandable.
function objectTable(obj) {
  const table = el('table', { class: 'kv' });
  const rows = [];
  const walk = (prefix, v) => {
    if (v !== null && typeof v === 'object' && !Array.isArray(v)) {
      for (const [k, w] of Object.entries(v)) walk(prefix ? `${prefix}.${k}` : k, w);
    } else if (Array.isArray(v) && v.some((w) => w !== null && typeof w === 'object')) {
      const d = el('details', {}, el('summary', { text: `${v.length} entries` }), el('pre', { text: JSON.stringify(v, null, 1) }));
      rows.push([prefix, d]);
    } else if (Array.isArray(v)) {
      rows.push([prefix, v.map(formatValue).join(', ')]);
    } else {
      rows.push([prefix, formatValue(v)]);
    }
  };
  walk('', obj);
  for (const [k, v] of rows) table.append(el('tr', {}, el('th', { text: k }), el('td', {}, v)));
  return table;
}

function dataTable(t) {
  check(Array.isArray(t.columns) && Array.isArray(t.rows), `table "${t.title}" needs columns and rows`);
  const table = el('table', { class: 'data' });
  table.append(el('tr', {}, ...t.columns.map((c) => el('th', { text: c }))));
  for (const r of t.rows) {
    check(Array.isArray(r) && r.length === t.columns.length,
      `table "${t.title}": a row has ${Array.isArray(r) ? r.length : 'no'} cells for ${t.columns.length} columns`);
    const tr = el('tr');
    r.forEach((v, i) => {
      const td = el('td', { text: formatValue(v) });
      if (i === t.status_column) td.className = /^(pass|ok)\b/i.test(String(v)) ? 'pass' : 'fail';
      if (t.note_columns && i >= t.columns.length - t.note_columns) td.className = 'note';
      tr.append(td);
    });
    table.append(tr);
  }
  return el('section', { class: 'card' }, el('h2', { text: t.title }), t.caption ? el('p', { class: 'caption', text: t.caption }) : null, table);
}

function figureCard(f, index) {
  check(Array.isArray(f.series) && f.series.length > 0, `figure "${f.name}" has no series`);
  const canvas = el('canvas', { id: `figure-${index}`, 'data-figure': f.name });
  const links = (f.files || []).map((p) => el('a', { href: p, text: p.split('/').pop() }));
  const card = el('section', { class: 'card figure' }, el('h3', { text: f.title || f.name }),
    el('div', { class: 'plot' }, canvas),
    f.caption ? el('p', { class: 'caption', text: f.caption }) : null,
    links.length ? el('p', { class: 'files' }, 'static: ', ...links.flatMap((a, i) => (i ? [' · ', a] : [a]))) : null);
  return { card, canvas };
}

function drawFigure(f, canvas) {
  const bar = f.kind === 'bar';
  let datasets;
  if (bar) {
    check(Array.isArray(f.categories), `bar figure "${f.name}" needs categories`);
    datasets = f.series.map((s) => {
      check(Array.isArray(s.y) && s.y.length === f.categories.length,
        `figure "${f.name}", series "${s.label}": ${s.y ? s.y.length : 'no'} values for ${f.categories.length} categories`);
      if (s.level) {
        return {
          type: 'line', label: s.label, data: s.y, borderColor: s.color, backgroundColor: s.color, borderWidth: 2,
          borderDash: s.dashed ? [6, 4] : [], pointRadius: 0, stepped: 'middle', spanGaps: false, order: -1,
        };
      }
      return { label: s.label, data: s.y, backgroundColor: s.color };
    });
  } else {
    datasets = f.series.map((s) => {
      check(Array.isArray(s.x) && Array.isArray(s.y) && s.x.length === s.y.length,
        `figure "${f.name}", series "${s.label}": x and y must be arrays of one length`);
      const data = [];
      for (let i = 0; i < s.x.length; ++i) {
        if (s.x[i] === null || s.y[i] === null || !Number.isFinite(s.x[i]) || !Number.isFinite(s.y[i])) continue;
        if (f.log_y && s.y[i] <= 0) continue;
        data.push({ x: s.x[i], y: s.y[i] });
      }
      return {
        label: s.label, data, borderColor: s.color, backgroundColor: s.color, showLine: s.line !== false,
        borderDash: s.dashed ? [6, 4] : [], pointRadius: s.points ? 3 : 0, borderWidth: 1.8, tension: 0,
      };
    });
  }
  const scales = bar
    ? { x: { type: 'category', labels: f.categories, title: { display: true, text: f.x_label } },
      y: { type: f.log_y ? 'logarithmic' : 'linear', title: { display: true, text: f.y_label } } }
    : { x: { type: 'linear', title: { display: true, text: f.x_label } },
      y: { type: f.log_y ? 'logarithmic' : 'linear', title: { display: true, text: f.y_label } } };
  const tick = (v) => {
    const a = Math.abs(v);
    return a !== 0 && (a < 1e-3 || a >= 1e5) ? Number(v).toExponential(2) : String(Number(Number(v).toPrecision(4)));
  };
  if (!f.log_y) scales.y.ticks = { callback: tick };
  if (!bar) scales.x.ticks = { callback: tick };
  if (f.log_y) {
    // Log axes: label the decades as 1e-15, ... (and 2, 5 between them when few decades are shown).
    let ymin = Infinity, ymax = -Infinity;
    for (const d of datasets) for (const p of d.data) { const y = bar ? p : p.y; if (y > 0) { ymin = Math.min(ymin, y); ymax = Math.max(ymax, y); } }
    const mantissas = Math.log10(ymax / ymin) > 3 ? [1] : [1, 2, 5];
    scales.y.ticks = {
      callback: (v) => {
        const m = v / 10 ** Math.floor(Math.log10(v) + 1e-9);
        return mantissas.some((k) => Math.abs(m - k) < 1e-6) ? Number(v).toExponential(0) : '';
      },
      autoSkip: false,
    };
  }
  if (f.equal_aspect && !bar) {
    // Same um per pixel on both axes (cross-sections): a square box around the data.
    let lo = [Infinity, Infinity], hi = [-Infinity, -Infinity];
    for (const d of datasets) for (const p of d.data) {
      lo = [Math.min(lo[0], p.x), Math.min(lo[1], p.y)];
      hi = [Math.max(hi[0], p.x), Math.max(hi[1], p.y)];
    }
    const half = 0.55 * Math.max(hi[0] - lo[0], hi[1] - lo[1]);
    const c = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2];
    scales.x.min = c[0] - half; scales.x.max = c[0] + half;
    scales.y.min = c[1] - half / 2; scales.y.max = c[1] + half / 2;
  }
  new Chart(canvas, {
    type: bar ? 'bar' : 'scatter',
    data: bar ? { labels: f.categories, datasets } : { datasets },
    options: {
      animation: false, responsive: true, maintainAspectRatio: true, aspectRatio: f.equal_aspect ? 2 : 1.6,
      plugins: { legend: { position: 'bottom' }, title: { display: false } },
      scales,
    },
  });
  state.figures += 1;
}

// Colour maps: sequential (viridis, sampled) for non-negative fields, diverging (blue-white-red)
// for signed ones.
const VIRIDIS = [[0.267, 0.005, 0.329], [0.283, 0.141, 0.458], [0.254, 0.265, 0.530], [0.207, 0.372, 0.553],
  [0.164, 0.471, 0.558], [0.128, 0.567, 0.551], [0.135, 0.659, 0.518], [0.267, 0.749, 0.441],
  [0.478, 0.821, 0.318], [0.741, 0.873, 0.150], [0.993, 0.906, 0.144]];
function colour(t, diverging) {
  t = Math.min(1, Math.max(0, t));
  if (diverging) {
    const blue = [0.231, 0.298, 0.753], red = [0.706, 0.016, 0.149], white = [0.95, 0.95, 0.95];
    return t < 0.5 ? blue.map((b, i) => b + (white[i] - b) * (t / 0.5)) : white.map((w, i) => w + (red[i] - w) * ((t - 0.5) / 0.5));
  }
  const x = t * (VIRIDIS.length - 1), i = Math.min(VIRIDIS.length - 2, Math.floor(x)), u = x - i;
  return VIRIDIS[i].map((a, k) => a + (VIRIDIS[i + 1][k] - a) * u);
}

function shapeView(shapes, container) {
  check(shapes.dim === 2 || shapes.dim === 3, `shapes.dim must be 2 or 3, not ${shapes.dim}`);
  check(Array.isArray(shapes.frames) && shapes.frames.length > 0, 'shapes.frames must be a non-empty array');
  // Each frame may have its own mesh (a rest run refines it): frame.triangles, else shapes.triangles.
  const counts = shapes.frames.map((fr, k) => {
    check(Array.isArray(fr.positions) && fr.positions.length > 0 && fr.positions.length % 3 === 0,
      `shapes.frames[${k}].positions must hold 3 numbers per particle (has ${fr.positions ? fr.positions.length : 'none'})`);
    const m = fr.positions.length / 3;
    if (shapes.dim === 3) {
      const tri = fr.triangles || shapes.triangles;
      check(Array.isArray(tri) && tri.length % 3 === 0 && tri.length > 0, `shapes.frames[${k}]: 3 indices per triangle needed`);
      for (const i of tri) check(Number.isInteger(i) && i >= 0 && i < m, `shapes.frames[${k}]: triangle index ${i} outside 0..${m - 1}`);
    }
    return m;
  });
  const fields = shapes.fields || [];
  for (const f of fields) {
    check(Array.isArray(f.values) && f.values.length === shapes.frames.length, `field "${f.name}" needs one array per frame`);
    f.values.forEach((v, k) => check(Array.isArray(v) && v.length === counts[k], `field "${f.name}", frame ${k}: ${v ? v.length : 'no'} values for ${counts[k]} particles`));
  }
  const n = Math.max(...counts);

  const controlsBar = el('div', { class: 'controls' });
  const fieldSelect = el('select', { id: 'field-select' }, el('option', { value: '', text: 'uniform colour' }),
    ...fields.map((f, i) => el('option', { value: String(i), text: `${f.name} (${f.unit})` })));
  if (fields.length) fieldSelect.value = '0';
  const slider = el('input', { id: 'frame-slider', type: 'range', min: '0', max: String(shapes.frames.length - 1), value: String(shapes.frames.length - 1), step: '1' });
  const play = el('button', { type: 'button', text: '▶ play' });
  const frameLabel = el('span', { class: 'frame-label' });
  const fixedRange = el('input', { type: 'checkbox', id: 'fixed-range' });
  fixedRange.checked = true;
  controlsBar.append(el('label', {}, 'colour by ', fieldSelect), el('label', {}, 'step ', slider), play, frameLabel,
    el('label', {}, fixedRange, ' one colour range for all steps'));
  const canvasBox = el('div', { class: 'view3d' });
  const legend = el('div', { class: 'legend' });
  container.append(controlsBar, canvasBox, legend);

  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    fail(`WebGL is not available: ${e.message}`);
  }
  const width = Math.max(320, canvasBox.clientWidth || 800), height = Math.round(width * 0.6);
  renderer.setPixelRatio(1);
  renderer.setSize(width, height);
  renderer.setClearColor(0xffffff);
  renderer.domElement.id = 'view3d-canvas';
  canvasBox.append(renderer.domElement);
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(35, width / height, 0.01, 1000);
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  const light = new THREE.DirectionalLight(0xffffff, 1.6);
  light.position.set(-3, 5, 8);
  camera.add(light);
  scene.add(camera);

  const geometry = new THREE.BufferGeometry();
  let pos = null, col = null, meshKey = null;
  const useMesh = (frame) => {
    const fr = shapes.frames[frame], m = counts[frame];
    const key = shapes.dim === 3 ? (fr.triangles ? `f${frame}` : 'shared') : `ring${m}`;
    if (key === meshKey) return m;
    pos = new Float32Array(3 * m);
    col = new Float32Array(3 * m);
    geometry.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    geometry.setAttribute('color', new THREE.BufferAttribute(col, 3));
    if (shapes.dim === 3) {
      geometry.setIndex(fr.triangles || shapes.triangles);
    } else {
      const ring = [];
      for (let i = 0; i < m; ++i) ring.push(i, (i + 1) % m);
      geometry.setIndex(ring);
    }
    meshKey = key;
    return m;
  };
  let object;
  if (shapes.dim === 3) {
    object = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.65, metalness: 0.0, side: THREE.DoubleSide }));
  } else {
    object = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ vertexColors: true }));
    const dots = new THREE.Points(geometry, new THREE.PointsMaterial({ vertexColors: true, size: 5, sizeAttenuation: false }));
    scene.add(dots);
  }
  scene.add(object);
  const sphereGroup = new THREE.Group();
  scene.add(sphereGroup);

  // Frame the camera on the union of all frames' bounding boxes (so stepping does not jump).
  const box = new THREE.Box3();
  for (const fr of shapes.frames) {
    for (let i = 0; i < fr.positions.length / 3; ++i) box.expandByPoint(new THREE.Vector3(fr.positions[3 * i], fr.positions[3 * i + 1], fr.positions[3 * i + 2]));
    for (const s of fr.spheres || []) box.union(new THREE.Sphere(new THREE.Vector3(...s.center), s.radius).getBoundingBox(new THREE.Box3()));
  }
  const centre = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3()).length();
  camera.position.copy(centre).add(shapes.dim === 3 ? new THREE.Vector3(0.6, -1.5, 1.1).normalize().multiplyScalar(1.25 * size) : new THREE.Vector3(0, 0, 1.3 * size));
  camera.up.set(0, shapes.dim === 3 ? 0 : 1, shapes.dim === 3 ? 1 : 0);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(centre);
  controls.update();

  const range = (fi, frame) => {
    const f = fields[fi];
    const lists = fixedRange.checked ? f.values : [f.values[frame]];
    let lo = Infinity, hi = -Infinity;
    for (const v of lists) for (const x of v) if (Number.isFinite(x)) { lo = Math.min(lo, x); hi = Math.max(hi, x); }
    if (!(lo <= hi)) { lo = 0; hi = 1; }
    const diverging = lo < 0 && hi > 0;
    if (diverging) { const m = Math.max(-lo, hi); lo = -m; hi = m; }
    if (hi === lo) hi = lo + 1;
    return { lo, hi, diverging };
  };

  const show = (frame) => {
    const fr = shapes.frames[frame];
    const m = useMesh(frame);
    for (let i = 0; i < 3 * m; ++i) pos[i] = fr.positions[i];
    geometry.attributes.position.needsUpdate = true;
    if (shapes.dim === 3) geometry.computeVertexNormals();
    geometry.computeBoundingSphere();
    const fi = fieldSelect.value === '' ? -1 : Number(fieldSelect.value);
    if (fi < 0) {
      for (let i = 0; i < m; ++i) col.set([0.78, 0.27, 0.24], 3 * i);
      legend.replaceChildren();
    } else {
      const { lo, hi, diverging } = range(fi, frame);
      const v = fields[fi].values[frame];
      for (let i = 0; i < m; ++i) col.set(Number.isFinite(v[i]) ? colour((v[i] - lo) / (hi - lo), diverging) : [0.6, 0.6, 0.6], 3 * i);
      const stops = [];
      for (let k = 0; k <= 10; ++k) stops.push(`rgb(${colour(k / 10, diverging).map((c) => Math.round(255 * c)).join(',')}) ${k * 10}%`);
      legend.replaceChildren(el('span', { text: formatValue(lo) }), el('span', { class: 'bar', style: `background: linear-gradient(to right, ${stops.join(',')})` }),
        el('span', { text: `${formatValue(hi)} ${fields[fi].unit}` }), el('span', { class: 'field-name', text: fields[fi].name }));
    }
    geometry.attributes.color.needsUpdate = true;
    sphereGroup.clear();
    for (const s of fr.spheres || []) {
      const m = new THREE.Mesh(new THREE.SphereGeometry(s.radius, 48, 24), new THREE.MeshStandardMaterial({ color: s.color || '#888888', transparent: true, opacity: 0.55, roughness: 0.4 }));
      m.position.set(s.center[0], s.center[1], s.center[2]);
      sphereGroup.add(m);
    }
    frameLabel.textContent = `${frame + 1}/${shapes.frames.length}: ${fr.label}`;
    renderer.render(scene, camera);
  };
  let timer = null;
  play.addEventListener('click', () => {
    if (timer) { clearInterval(timer); timer = null; play.textContent = '▶ play'; return; }
    play.textContent = '❚❚ pause';
    timer = setInterval(() => { slider.value = String((Number(slider.value) + 1) % shapes.frames.length); show(Number(slider.value)); }, 600);
  });
  slider.addEventListener('input', () => show(Number(slider.value)));
  fieldSelect.addEventListener('change', () => show(Number(slider.value)));
  fixedRange.addEventListener('change', () => show(Number(slider.value)));
  controls.addEventListener('change', () => renderer.render(scene, camera));
  show(Number(slider.value));
  state.view3d = { rendered: true, particles: n, frames: shapes.frames.length, dim: shapes.dim };
}

function main() {
  const node = document.getElementById('erythro-report-data');
  check(node, 'the page has no <script id="erythro-report-data"> block');
  let data;
  try {
    data = JSON.parse(node.textContent);
  } catch (e) {
    fail(`the report data is not valid JSON: ${e.message}`);
  }
  check(data && typeof data === 'object', 'the report data must be a JSON object');
  const root = document.getElementById('report');
  root.replaceChildren();
  root.append(el('header', {}, el('h1', { text: data.title || 'erythro report' }), data.subtitle ? el('p', { class: 'subtitle', text: data.subtitle }) : null));
  for (const t of data.tables || []) root.append(dataTable(t));
  const figures = data.figures || [];
  const cards = figures.map(figureCard);
  if (cards.length) root.append(el('section', { class: 'figures' }, ...cards.map((c) => c.card)));
  if (data.shapes) {
    const box = el('section', { class: 'card shapes' }, el('h2', { text: data.shapes.title || 'Shapes (drag to rotate, scroll to zoom)' }));
    root.append(box);
    shapeView(data.shapes, box);
  }
  const collapsible = (title, obj, open) => {
    const d = el('details', open ? { open: '' } : {}, el('summary', { class: 'h2', text: title }), objectTable(obj));
    return el('section', { class: 'card' }, d);
  };
  if (data.settings) root.append(collapsible('Settings (the run\'s inputs)', data.settings, true));
  if (data.summary) root.append(collapsible('Summary (summary.json)', data.summary, false));
  figures.forEach((f, i) => drawFigure(f, cards[i].canvas));
  state.ready = true;
  document.body.setAttribute('data-ready', 'true');
}

try {
  main();
} catch (e) {
  if (!state.errors.length) state.errors.push(String(e && e.message ? e.message : e));
  const root = document.getElementById('report');
  if (root) root.prepend(el('div', { class: 'error', text: `This report could not be shown: ${e.message}` }));
  throw e;
}
