// A whole pyvista scene in one canvas: the browser half of geolab.viz.view3d.from_plotter.
//
// The model's `panels` trait holds one entry per VTK renderer (see plotter_panels in Python):
//   viewport [x0, y0, x1, y1] (fractions of the window, from the lower left), background,
//   camera {position, focal, up, angle, parallel, scale}, group (panels of a group share one
//   camera, as pyvista's linked views do), items (mesh / lines / points with binary buffers),
//   labels (text at 3-D points), texts (text and scalar bars placed in the panel), axes.
// `window` is the plotter's size in pixels: the view keeps its aspect and fits the cell's width.
//
// One WebGL context draws every panel (three.js scissor and viewport per panel). A view that is
// scrolled off screen gives its context back (renderer disposed, context lost) and makes a new
// one when it comes back, so that a page with many views never exceeds the browser's limit.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { watchVisibility } from "./visibility.js";

const MIN_PANEL_PX = 260; // a row of narrower panels wraps into a grid
const MIN_FONT_PX = 10;
let liveContexts = 0; // the page's count, read by the browser test

function typed(view, Kind) {
  if (!view) return new Kind(0);
  const buffer = view.buffer !== undefined ? view.buffer : view;
  const offset = view.byteOffset || 0;
  return new Kind(buffer.slice(offset, offset + view.byteLength));
}

function el_(tag, style, parent, className) {
  const node = document.createElement(tag);
  Object.assign(node.style, style);
  if (className) node.className = className;
  if (parent) parent.appendChild(node);
  return node;
}

function css(rgb, alpha) {
  const [r, g, b] = rgb.map((c) => Math.round(255 * Math.min(1, Math.max(0, c))));
  return alpha === undefined ? `rgb(${r},${g},${b})` : `rgba(${r},${g},${b},${alpha})`;
}

function srgbColor(rgb) {
  return new THREE.Color().setRGB(rgb[0], rgb[1], rgb[2], THREE.SRGBColorSpace);
}

function linearColors(values) {
  // per-vertex colours come as sRGB (VTK's); three.js shades in linear space
  const out = new Float32Array(values.length);
  for (let i = 0; i < values.length; i++) {
    const c = values[i];
    out[i] = c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4);
  }
  return out;
}

let roundSprite = null;
function roundTexture() {
  // a disc, for points VTK renders as spheres
  if (roundSprite) return roundSprite;
  const c = document.createElement("canvas");
  c.width = c.height = 64;
  const g = c.getContext("2d");
  g.fillStyle = "#fff";
  g.beginPath(); g.arc(32, 32, 30, 0, 2 * Math.PI); g.fill();
  roundSprite = new THREE.CanvasTexture(c);
  return roundSprite;
}

function buildItem(item, disposables) {
  const positions = typed(item.positions, Float32Array);
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute("position", new THREE.BufferAttribute(positions, 3));
  const colors = typed(item.colors, Float32Array);
  const perVertex = colors.length === positions.length && colors.length > 0;
  if (perVertex) geometry.setAttribute("color", new THREE.BufferAttribute(linearColors(colors), 3));
  // WebGL draws every line 1 pixel wide: a thinner VTK line (edges at 0.5) is drawn fainter
  const opacity = item.kind === "lines" && item.width < 1 ? item.opacity * item.width : item.opacity;
  const transparent = opacity < 1;
  const common = { color: perVertex ? 0xffffff : srgbColor(item.color), vertexColors: perVertex,
    transparent, opacity, depthWrite: !transparent };
  let object;
  if (item.kind === "mesh") {
    geometry.setIndex(new THREE.BufferAttribute(typed(item.faces, Uint32Array), 1));
    geometry.computeVertexNormals();
    object = new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({ ...common,
      side: THREE.DoubleSide, flatShading: !!item.flat,
      polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 }));
  } else if (item.kind === "lines") {
    geometry.setIndex(new THREE.BufferAttribute(typed(item.segments, Uint32Array), 1));
    object = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ ...common,
      linewidth: item.width }));
  } else {
    const material = new THREE.PointsMaterial({ ...common, size: item.size,
      sizeAttenuation: false });
    if (item.round) { material.map = roundTexture(); material.alphaTest = 0.5; }
    // a point is a flat sprite at its vertex: drawn a little nearer, so that the faces around
    // the vertex do not cut it in half (VTK draws such points as spheres)
    material.onBeforeCompile = (shader) => {
      shader.vertexShader = shader.vertexShader.replace("#include <project_vertex>",
        "#include <project_vertex>\n  gl_Position.z -= 0.003 * gl_Position.w;");
    };
    object = new THREE.Points(geometry, material);
  }
  geometry.computeBoundingSphere();
  disposables.push(geometry, object.material);
  return object;
}

function makeCamera(spec) {
  const camera = spec.parallel
    ? new THREE.OrthographicCamera(-1, 1, 1, -1, 0.001, 1000)
    : new THREE.PerspectiveCamera(spec.angle, 1, 0.001, 1000);
  camera.position.fromArray(spec.position);
  camera.up.fromArray(spec.up);
  camera.lookAt(new THREE.Vector3().fromArray(spec.focal));
  const distance = camera.position.distanceTo(new THREE.Vector3().fromArray(spec.focal));
  camera.near = Math.max(distance / 1000, 1e-6);
  camera.far = distance * 100;
  camera.userData.scale = spec.scale || 1;
  return camera;
}

function lightRig() {
  // a light at the camera and a key light above it, roughly as VTK's light kit shades; the rig
  // follows the panel's camera (a camera shared by linked panels can have only one parent)
  const rig = new THREE.Group();
  const aim = new THREE.Object3D();
  const head = new THREE.DirectionalLight(0xffffff, 1.3);
  head.position.set(0, 0, 1);
  const key = new THREE.DirectionalLight(0xffffff, 1.2);
  key.position.set(-0.4, 1, 0.6);
  head.target = aim;
  key.target = aim;
  rig.add(aim, head, key);
  return rig;
}

function axisLabels(axes) {
  // show_bounds' box edges with ticks and x, y, z, as VTK's "outer" cube axes: for each axis,
  // the one of its four parallel box edges that lies furthest out on screen (updated as the
  // camera turns, see placeAxes)
  const out = [];
  for (let a = 0; a < 3; a++) {
    const n = Math.max(2, axes.labels[a]);
    const lo = axes.bounds[2 * a], hi = axes.bounds[2 * a + 1];
    for (let k = 0; k < n; k++) {
      const value = lo + ((hi - lo) * k) / (n - 1);
      out.push({ text: formatNumber(axes.format, value), at: [0, 0, 0], size: axes.size,
        color: axes.color, cls: "geolab-view3d-tick", axis: a, t: k / (n - 1) });
    }
    out.push({ text: axes.titles[a], at: [0, 0, 0], size: axes.size + 2, color: axes.color,
      bold: true, cls: "geolab-view3d-axis", axis: a, t: 0.5, title: true });
  }
  return out;
}

const _a = new THREE.Vector3(), _b = new THREE.Vector3(), _c = new THREE.Vector3();
function placeAxes(p, camera) {
  // choose each axis' outer edge, move its line and its labels there
  const b = p.spec.axes.bounds;
  const lo = [b[0], b[2], b[4]], hi = [b[1], b[3], b[5]];
  const centre = _c.set((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2);
  const c2 = centre.clone().project(camera);
  const position = p.axesLine.geometry.attributes.position;
  const edges = [];
  for (let a = 0; a < 3; a++) {
    const u = (a + 1) % 3, v = (a + 2) % 3;
    let best = null, bestD = -1;
    for (const cu of [lo[u], hi[u]]) {
      for (const cv of [lo[v], hi[v]]) {
        const mid = [0, 0, 0];
        mid[a] = (lo[a] + hi[a]) / 2; mid[u] = cu; mid[v] = cv;
        const q = _a.fromArray(mid).project(camera);
        const d = (q.x - c2.x) ** 2 + (q.y - c2.y) ** 2;
        if (d > bestD) { bestD = d; best = mid; }
      }
    }
    const from = best.slice(), to = best.slice();
    from[a] = lo[a]; to[a] = hi[a];
    position.setXYZ(2 * a, from[0], from[1], from[2]);
    position.setXYZ(2 * a + 1, to[0], to[1], to[2]);
    edges.push({ from, to, mid: best });
  }
  position.needsUpdate = true;
  p.axesLine.geometry.computeBoundingSphere();
  for (const label of p.labels) {
    if (label.axis === undefined) continue;
    const e = edges[label.axis];
    const at = _b.fromArray(e.from).lerp(_a.fromArray(e.to), label.t);
    // pushed outwards from the box's centre, so the text sits beside the edge, not on it
    const away = at.clone().sub(centre);
    away.setComponent(label.axis, 0);
    const size = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) || 1;
    if (away.length() > 0) at.addScaledVector(away.normalize(), (label.title ? 0.16 : 0.06) * size);
    label.at = [at.x, at.y, at.z];
  }
}

function formatNumber(fmt, value) {
  const m = /\.(\d+)[fg]/.exec(fmt || "");
  const digits = m ? Number(m[1]) : 1;
  const text = value.toFixed(digits);
  return text === (-0).toFixed(digits) ? (0).toFixed(digits) : text;
}

export function renderPanels({ model, el }) {
  const root = el_("div", { position: "relative", width: "100%", overflow: "hidden",
    background: "#ffffff", boxSizing: "border-box" }, el, "geolab-view3d geolab-view3d-panels");
  const stats = { frames: 0, contexts: 0, released: 0 };
  root.geolabStats = stats;
  const disposables = [];
  const window_ = model.get("window") || [720, 540];

  // ---- the panels: scene, camera, label layer each ----------------------------------------
  const groups = new Map(); // group -> {camera, target, controls}
  const panels = (model.get("panels") || []).map((spec, index) => {
    const scene = new THREE.Scene();
    scene.add(new THREE.AmbientLight(0xffffff, 0.55));
    for (const item of spec.items || []) scene.add(buildItem(item, disposables));
    let group = groups.get(spec.group);
    if (!group) {
      const camera = makeCamera(spec.camera);
      group = { camera, target: new THREE.Vector3().fromArray(spec.camera.focal), controls: null };
      groups.set(spec.group, group);
    }
    const rig = lightRig();
    scene.add(rig);
    const layer = el_("div", { position: "absolute", overflow: "hidden", pointerEvents: "none" },
      root, "geolab-view3d-panel");
    layer.dataset.panel = String(index);
    const labels = [...(spec.labels || []).map((l) => ({ ...l, cls: "geolab-view3d-label" }))];
    let axesLine = null;
    if (spec.axes) {
      labels.push(...axisLabels(spec.axes));
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", new THREE.Float32BufferAttribute(new Float32Array(18), 3));
      const m = new THREE.LineBasicMaterial({ color: srgbColor(spec.axes.color) });
      disposables.push(g, m);
      axesLine = new THREE.LineSegments(g, m);
      scene.add(axesLine);
    }
    const labelNodes = labels.map((label) => {
      const node = el_("div", { position: "absolute", whiteSpace: "pre", lineHeight: "1.1",
        color: css(label.color || [0, 0, 0]), fontFamily: "sans-serif",
        fontWeight: label.bold ? "bold" : "normal", padding: "0 2px",
        background: label.background ? css(label.background.slice(0, 3), label.background[3])
          : "transparent" }, layer, label.cls);
      node.textContent = String(label.text);
      return node;
    });
    const textNodes = (spec.texts || []).map((text) => placedText(text, layer));
    const v = spec.viewport;
    return { spec, scene, group, rig, layer, labels, labelNodes, textNodes, axesLine,
      home: { x: v[0], y: 1 - v[3], w: v[2] - v[0], h: v[3] - v[1] }, rect: null, scale: 1 };
  });
  root.dataset.panels = String(panels.length);

  function placedText(text, layer) {
    const node = el_("div", { position: "absolute", whiteSpace: "pre", fontFamily: "sans-serif",
      color: css(text.color || [0, 0, 0]), fontWeight: text.bold ? "bold" : "normal",
      lineHeight: "1.15" }, layer, "geolab-view3d-text");
    if (text.kind === "colorbar") {
      node.className = "geolab-view3d-colorbar";
      const ramp = text.ramp.map((c) => css(c)).join(",");
      const bar = el_("div", { background: `linear-gradient(${text.vertical ? "to top" : "to right"},${ramp})`,
        border: "1px solid #444" }, node);
      const ticks = el_("div", { display: "flex", justifyContent: "space-between",
        flexDirection: text.vertical ? "column-reverse" : "row" }, node);
      for (const t of text.ticks) el_("span", {}, ticks).textContent = t;
      if (text.text) el_("div", { textAlign: "center" }, node).textContent = text.text;
      node.userData = { bar };
    } else {
      node.textContent = String(text.text);
    }
    node.geolabSpec = text;
    return node;
  }

  // ---- layout: the window's aspect at the cell's width; a row of narrow panels wraps --------
  let width = 0, height = 0;
  function layout() {
    width = Math.max(200, Math.floor(root.clientWidth || el.clientWidth || window_[0]));
    const oneRow = panels.every((p) => Math.abs(p.home.y) < 1e-6 && Math.abs(p.home.h - 1) < 1e-6);
    const wrap = oneRow && panels.length > 1 && (width * panels[0].home.w) < MIN_PANEL_PX;
    if (wrap) {
      const cols = Math.max(1, Math.floor(width / MIN_PANEL_PX));
      const rows = Math.ceil(panels.length / cols);
      const pw = width / cols;
      const ph = pw * (window_[1] / (window_[0] * panels[0].home.w));
      height = Math.round(rows * ph);
      panels.forEach((p, k) => {
        p.rect = { x: (k % cols) * pw, y: Math.floor(k / cols) * ph, w: pw, h: ph };
      });
    } else {
      height = Math.round(width * (window_[1] / window_[0]));
      panels.forEach((p) => {
        p.rect = { x: p.home.x * width, y: p.home.y * height, w: p.home.w * width,
          h: p.home.h * height };
      });
    }
    root.style.height = `${height}px`;
    for (const p of panels) {
      // text keeps its size relative to the panel, within reason
      p.scale = Math.min(1.6, Math.max(0.75, p.rect.w / (p.home.w * window_[0])));
      Object.assign(p.layer.style, { left: `${p.rect.x}px`, top: `${p.rect.y}px`,
        width: `${p.rect.w}px`, height: `${p.rect.h}px` });
      p.labelNodes.forEach((node, k) => {
        node.style.fontSize = `${Math.max(MIN_FONT_PX, (p.labels[k].size || 12) * p.scale)}px`;
      });
      p.textNodes.forEach((node) => placeText(node, p));
    }
    if (renderer) renderer.setSize(width, height, true);
    requestRender();
  }

  function placeText(node, p) {
    const t = node.geolabSpec;
    let size = Math.max(MIN_FONT_PX, (t.size || 12) * p.scale);
    node.style.fontSize = `${size}px`;
    if (t.fit && node.offsetWidth > 0.96 * p.rect.w) {
      // VTK scales a corner annotation to fit its panel: so does this
      size = Math.max(MIN_FONT_PX, (size * 0.96 * p.rect.w) / node.offsetWidth);
      node.style.fontSize = `${size}px`;
    }
    const x = t.at[0] * p.rect.w, yUp = t.at[1] * p.rect.h;
    if (t.kind === "colorbar") {
      const w = Math.max(8, (t.to[0] - t.at[0]) * p.rect.w);
      const h = Math.max(8, (t.to[1] - t.at[1]) * p.rect.h);
      Object.assign(node.style, { left: `${x}px`, top: `${p.rect.h - yUp - h}px`,
        width: t.vertical ? "auto" : `${w}px` });
      Object.assign(node.userData.bar.style, t.vertical ? { width: "14px", height: `${h}px` }
        : { width: `${w}px`, height: "12px" });
      return;
    }
    node.style.left = node.style.right = node.style.top = node.style.bottom = "";
    const shiftX = { left: "0", center: "-50%", right: "-100%" }[t.h || "left"];
    const shiftY = { bottom: "-100%", middle: "-50%", top: "0" }[t.v || "bottom"];
    node.style.left = `${x}px`;
    node.style.top = `${p.rect.h - yUp}px`;
    node.style.transform = `translate(${shiftX}, ${shiftY})`;
    node.style.textAlign = t.h === "right" ? "right" : t.h === "center" ? "center" : "left";
  }

  // ---- drawing -------------------------------------------------------------------------------
  let renderer = null;
  let frameRequested = false;
  const scratch = new THREE.Vector3();
  function requestRender() {
    if (frameRequested || !renderer) return;
    frameRequested = true;
    requestAnimationFrame(draw);
  }
  function setProjection(camera, p) {
    const aspect = p.rect.w / Math.max(1, p.rect.h);
    if (camera.isPerspectiveCamera) {
      camera.aspect = aspect;
    } else {
      const s = camera.userData.scale / camera.zoom;
      camera.left = -s * aspect; camera.right = s * aspect; camera.top = s; camera.bottom = -s;
    }
    camera.updateProjectionMatrix();
  }
  function drawPanels() {
    renderer.setScissorTest(true);
    for (const p of panels) {
      if (p.axesLine) { setProjection(p.group.camera, p); placeAxes(p, p.group.camera); }
      const { x, y, w, h } = p.rect;
      const bottom = height - y - h;
      renderer.setViewport(x, bottom, w, h);
      renderer.setScissor(x, bottom, w, h);
      renderer.setClearColor(srgbColor(p.spec.background || [1, 1, 1]), 1);
      renderer.clear();
      setProjection(p.group.camera, p);
      p.rig.position.copy(p.group.camera.position);
      p.rig.quaternion.copy(p.group.camera.quaternion);
      renderer.render(p.scene, p.group.camera);
    }
    renderer.setScissorTest(false);
  }
  function draw() {
    frameRequested = false;
    if (!renderer) return;
    drawPanels();
    stats.frames += 1;
    root.dataset.frames = String(stats.frames);
    for (const p of panels) placeLabels(p);
  }
  function placeLabels(p) {
    const camera = p.group.camera;
    setProjection(camera, p);
    p.labels.forEach((label, k) => {
      const q = scratch.fromArray(label.at).project(camera);
      const node = p.labelNodes[k];
      const inside = q.z > -1 && q.z < 1 && Math.abs(q.x) <= 1.05 && Math.abs(q.y) <= 1.05;
      node.style.display = inside ? "block" : "none";
      // above and to the right of its point, as VTK places it, clear of the point's dot
      const nudge = label.axis === undefined ? 5 : 0;
      node.style.left = `${((q.x + 1) / 2) * p.rect.w + nudge}px`;
      node.style.top = `${((1 - q.y) / 2) * p.rect.h - nudge}px`;
      node.style.transform = label.axis === undefined ? "translateY(-100%)"
        : "translate(-50%, -50%)";
    });
  }

  // ---- the WebGL context, only while the view is on screen ----------------------------------
  function panelAt(event) {
    const r = root.getBoundingClientRect();
    const x = event.clientX - r.left, y = event.clientY - r.top;
    return panels.find((p) => x >= p.rect.x && x < p.rect.x + p.rect.w && y >= p.rect.y
      && y < p.rect.y + p.rect.h);
  }
  function choose(event) {
    // only the controls of the panel under the mouse take this press or wheel turn
    const hit = panelAt(event);
    for (const g of groups.values()) if (g.controls) g.controls.enabled = !!hit && hit.group === g;
  }
  function attach() {
    if (renderer) return;
    renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: false });
    renderer.setPixelRatio(1);
    renderer.autoClear = false;
    renderer.setSize(width || 600, height || 400, true);
    const canvas = renderer.domElement;
    canvas.style.display = "block";
    canvas.className = "geolab-view3d-canvas";
    root.prepend(canvas);
    canvas.addEventListener("pointerdown", choose, { capture: true });
    canvas.addEventListener("wheel", choose, { capture: true });
    for (const g of groups.values()) {
      g.controls = new OrbitControls(g.camera, canvas);
      g.controls.target.copy(g.target);
      g.controls.enableDamping = false;
      g.controls.addEventListener("change", requestRender);
      g.controls.update();
    }
    liveContexts += 1;
    stats.contexts += 1;
    root.dataset.context = "on";
    document.body.dataset.geolabContexts = String(liveContexts);
    layout();
  }
  function detach() {
    if (!renderer) return;
    for (const g of groups.values()) {
      g.target.copy(g.controls.target);
      g.controls.dispose();
      g.controls = null;
    }
    renderer.domElement.remove();
    renderer.dispose();
    renderer.forceContextLoss(); // the browser keeps only a few contexts: give this one back
    renderer = null;
    liveContexts -= 1;
    stats.released += 1;
    root.dataset.context = "off";
    document.body.dataset.geolabContexts = String(liveContexts);
  }

  // what the browser test reads: per panel, how many distinct colours its pixels hold
  root.geolabProbe = () => {
    if (!renderer) return null;
    drawPanels();
    const gl = renderer.getContext();
    return panels.map((p) => {
      const w = Math.max(1, Math.floor(p.rect.w)), h = Math.max(1, Math.floor(p.rect.h));
      const pixels = new Uint8Array(4 * w * h);
      gl.readPixels(Math.floor(p.rect.x), Math.floor(height - p.rect.y - p.rect.h), w, h,
        gl.RGBA, gl.UNSIGNED_BYTE, pixels);
      const seen = new Set();
      let drawn = 0;
      const bg = (p.spec.background || [1, 1, 1]).map((c) => Math.round(255 * c));
      for (let i = 0; i < pixels.length; i += 4 * 7) {
        seen.add((pixels[i] << 16) | (pixels[i + 1] << 8) | pixels[i + 2]);
        if (Math.abs(pixels[i] - bg[0]) + Math.abs(pixels[i + 1] - bg[1])
          + Math.abs(pixels[i + 2] - bg[2]) > 30) drawn += 1;
      }
      return { colours: seen.size, drawn: drawn / (pixels.length / (4 * 7)) };
    });
  };

  const unwatch = watchVisibility(root, { show: attach, hide: detach });
  let resizer = null;
  if (typeof ResizeObserver !== "undefined") {
    resizer = new ResizeObserver(() => layout());
    resizer.observe(el);
  }
  requestAnimationFrame(() => { layout(); root.dataset.ready = "1"; });

  return () => {
    unwatch();
    if (resizer) resizer.disconnect();
    detach();
    for (const d of disposables) d.dispose();
  };
}

export function livePanelContexts() {
  return liveContexts;
}
