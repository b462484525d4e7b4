// The browser half of geolab.viz.view3d.View3D: a three.js scene driven by an anywidget model.
//
// What the kernel sends (traits, binary where they are arrays):
//   positions  float32 (#V*3)     faces   uint32 (#F*3)     colors  float32 (#V*3) or empty
//   points     float32 (#P*3)     net     uint32 (#E*2): the control net's edges, into points
//   handle, region: vertex indices drawn as red dots / tinted;  labels: [{text, at | vertex | point}]
//   title, pick ("vertices", "points", "both" or "none"), width (0: fit the cell), height
// What travels while dragging (custom messages):
//   browser -> kernel  {type: "drag", target, index, position: [x, y, z], seq}, {type: "release"}
//   kernel -> browser  {type: "update", target, seq} + buffers [indices uint32, positions float32]
//                      (no indices: every position), or {type: "ack", seq} when nothing changed.
// Pacing: at most MAX_IN_FLIGHT drag requests wait for an answer; mouse moves in between only
// replace the one pending request, so a slow kernel gets the latest position, never a queue.
// Normals are computed here, for the faces around the rows an update moves; the kernel never
// sends them. The update path and the pacing are in transport.js.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { FramePacer, MeshDelta, RequestPacer, typedCopy, typedView, uploadRanges }
  from "./transport.js";
import { ReadbackDisplay, wantsReadback } from "./display.js";
import { DRAG_FILL, FILL, FOV, fitCamera } from "./framing.js";
import { installGizmo } from "./gizmo.js";
import { renderPanels } from "./panels.js";
import { watchVisibility } from "./visibility.js";

const MAX_IN_FLIGHT = 1;
const ANSWER_TIMEOUT_MS = 10000; // a lost answer (kernel restarted) must not freeze the drag
const PICK_RADIUS_PX = 14;
// While a drag is on, software WebGL draws at half the resolution (a quarter of the pixels) and
// sharp again on release, as VTK's interactive level of detail does: at 50k vertices on two
// cores it drew 3.0-4.5 frames a second instead of 2.0-3.5, and the drag applied 34-40 updates
// a second instead of 28-44 (bench_view3d.py --browser). With a GPU nothing changes.
const DRAG_PIXEL_RATIO = 0.5;
const BASE_COLOR = [0.72, 0.78, 0.88];
const REGION_COLOR = [0.98, 0.85, 0.45];
const LABEL_OFFSET = [6, -8]; // a label's top left corner from its point, in pixels

function typed(view, Kind) {
  // A trait's or a message's bytes (DataView, ArrayBuffer or null) as a fresh typed array.
  if (!view) return new Kind(0);
  const buffer = view.buffer !== undefined ? view.buffer : view;
  const offset = view.byteOffset || 0;
  const length = view.byteLength;
  return new Kind(buffer.slice(offset, offset + length));
}

function el_(tag, style, parent) {
  const node = document.createElement(tag);
  Object.assign(node.style, style);
  if (parent) parent.appendChild(node);
  return node;
}

function render({ model, el }) {
  // a whole pyvista scene (geolab.viz.view3d.from_plotter): its panels are drawn by panels.js
  if ((model.get("panels") || []).length) return renderPanels({ model, el });
  const root = el_("div", { position: "relative", width: "100%", overflow: "hidden",
    background: "#ffffff", border: "1px solid #d0d0d0", boxSizing: "border-box" }, el);
  root.className = "geolab-view3d";
  const titleBox = el_("div", { position: "absolute", top: "4px", left: "0", right: "0",
    textAlign: "center", font: "600 14px sans-serif", color: "#222", pointerEvents: "none",
    zIndex: 2 }, root);
  titleBox.className = "geolab-view3d-title";
  const labelLayer = el_("div", { position: "absolute", inset: "0", pointerEvents: "none",
    overflow: "hidden", zIndex: 1 }, root);

  const stats = { updates: 0, sent: 0, answered: 0, frames: 0, picked: null, latencies: [],
    dropped: 0, maxInFlight: 0, applyMs: 0, drawMs: 0 };
  root.geolabStats = stats; // read by the browser test and the benchmark

  // The WebGL renderer exists only while the view is on screen (attach / detach below, driven
  // by visibility.js): the scene, its geometry and the camera live on without it, and a new
  // renderer uploads them again. `surface` stays in the page throughout and gets the mouse;
  // it holds the canvas shown: the WebGL one, or with software WebGL a 2D canvas the frames
  // are copied into (display.js), so that drawing does not block the page.
  let renderer = null;
  let display = null;
  const surface = el_("div", { position: "relative", display: "block" }, root);
  surface.className = "geolab-view3d-surface";
  const picture = document.createElement("canvas"); // the 2D canvas, kept across renderers
  picture.style.display = "block";
  stats.contexts = 0; stats.released = 0;

  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(FOV, 1, 0.01, 1000);
  camera.up.set(0, 0, 1);
  scene.add(camera);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 1.6));
  const headlight = new THREE.DirectionalLight(0xffffff, 1.6);
  headlight.position.set(0.3, 0.6, 1);
  camera.add(headlight);

  // the mesh, its handle dots, the control points and their net, the dragged point's marker
  const geometry = new THREE.BufferGeometry();
  const mesh = new THREE.Mesh(geometry, new THREE.MeshPhongMaterial({
    vertexColors: true, side: THREE.DoubleSide, shininess: 20,
    polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 }));
  mesh.frustumCulled = false; // its bounding sphere is refreshed only when picking needs it
  scene.add(mesh);
  const handleGeometry = new THREE.BufferGeometry();
  const handleDots = new THREE.Points(handleGeometry, new THREE.PointsMaterial({
    color: 0xd62728, size: 7, sizeAttenuation: false }));
  scene.add(handleDots);
  const pointGeometry = new THREE.BufferGeometry();
  const pointDots = new THREE.Points(pointGeometry, new THREE.PointsMaterial({
    color: 0x1f77b4, size: 10, sizeAttenuation: false }));
  const netLines = new THREE.LineSegments(pointGeometry, new THREE.LineBasicMaterial({
    color: 0x1f77b4 }));
  scene.add(pointDots, netLines);
  const markerGeometry = new THREE.BufferGeometry();
  markerGeometry.setAttribute("position", new THREE.Float32BufferAttribute([0, 0, 0], 3));
  const marker = new THREE.Points(markerGeometry, new THREE.PointsMaterial({
    color: 0x2ca02c, size: 11, sizeAttenuation: false }));
  marker.visible = false;
  scene.add(marker);

  let positions = new Float32Array(0);
  let delta = null; // the mesh's positions and normals, updated row by row (transport.js)
  // the mesh's bounding sphere, recomputed when picking needs it. Its bounding box is dropped
  // whenever positions change (three makes it again where it needs one): three's raycast tests
  // a box it finds before the faces, so a stale one made a handle dragged out of the rest
  // box impossible to grab again, and framed the camera on the rest pose
  let boundsStale = false;
  function rebound(g) { g.computeBoundingSphere(); g.boundingBox = null; }
  let points = new Float32Array(0);
  let handle = new Uint32Array(0);
  let labels = [];
  let labelNodes = [];

  // ---- drawing on demand, paced while a drag is going on (transport.js) ---------------------
  const afterFrame = []; // callbacks run once the next picture is drawn (latency measurement)
  let pacer = null; // the drag requests' RequestPacer, made below
  const frames = new FramePacer(draw, () => drag !== null || (pacer !== null && pacer.busy()));
  let frameWanted = false; // asked for while a read-back was under way: drawn once it is shown
  function requestRender() {
    if (display && display.pending) { frameWanted = true; return; }
    frames.request();
  }
  let framed = false; // sized and framed by the camera: the next picture shown makes it ready
  function shownAt(now, waiting, ready) {
    stats.frames += 1;
    placeLabels();
    if (ready && root.dataset.ready !== "1") root.dataset.ready = "1"; // for tests: drawn
    for (const callback of waiting) callback(now);
    if (frameWanted) { frameWanted = false; frames.request(); }
  }
  function draw() {
    if (!renderer) return; // released: drawn again once the view is back on screen
    const began = performance.now();
    renderer.render(scene, camera);
    const waiting = afterFrame.splice(0); // the updates this frame shows
    const ready = framed;
    if (display) display.present((now) => shownAt(now, waiting, ready));
    stats.drawMs += performance.now() - began;
    stats.frameCostMs = frames.cost;
    if (!display) shownAt(performance.now(), waiting, ready);
  }

  function size() {
    const width = model.get("width") || root.clientWidth || 600;
    const height = model.get("height") || 420;
    return [width, height];
  }
  let drawn = [600, 420]; // the drawing's size in pixels, where labels are placed
  function resize() {
    const [w, h] = size();
    drawn = [w, h];
    root.style.height = `${h}px`;
    if (model.get("width")) root.style.width = `${w}px`;
    surface.style.width = `${w}px`; surface.style.height = `${h}px`;
    if (renderer) renderer.setSize(w, h);
    if (display) {
      // the bitmap takes the drawing's size when a frame is shown (display.js): sizing it here
      // would blank the picture until the next frame (a flash when a drag ends)
      picture.style.width = `${w}px`; picture.style.height = `${h}px`;
    }
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    requestRender();
  }

  // ---- labels: HTML over the canvas, placed where their 3D point projects --------------------
  const scratch = new THREE.Vector3();
  function labelPoint(label) {
    if (label.vertex !== undefined && 3 * label.vertex + 2 < positions.length) {
      const i = 3 * label.vertex;
      return scratch.set(positions[i], positions[i + 1], positions[i + 2]);
    }
    if (label.point !== undefined && 3 * label.point + 2 < points.length) {
      const i = 3 * label.point;
      return scratch.set(points[i], points[i + 1], points[i + 2]);
    }
    const at = label.at || [0, 0, 0];
    return scratch.set(at[0], at[1], at[2]);
  }
  function placeLabels() {
    // each label right of and above its point; one that would overlap a label placed before it
    // goes just below that one (the saved picture places its labels the same way)
    const [w, h] = drawn; // drawing pixels
    const placed = [];
    labels.forEach((label, k) => {
      const p = labelPoint(label).project(camera);
      const node = labelNodes[k];
      const visible = p.z < 1 && p.z > -1;
      node.style.display = visible ? "block" : "none";
      if (!visible) return;
      if (!node.geolabSize && node.offsetWidth > 0) {
        node.geolabSize = [node.offsetWidth, node.offsetHeight]; // measured once, when laid out
      }
      const [width, height] = node.geolabSize || [0, 0];
      const left = ((p.x + 1) / 2) * w + LABEL_OFFSET[0];
      let top = ((1 - p.y) / 2) * h + LABEL_OFFSET[1];
      for (let moved = true; moved;) {
        moved = false;
        for (const b of placed) {
          if (left < b[2] && left + width > b[0] && top < b[3] && top + height > b[1]) {
            top = b[3] + 1;
            moved = true;
          }
        }
      }
      placed.push([left, top, left + width, top + height]);
      node.style.left = `${left}px`;
      node.style.top = `${top}px`;
    });
  }
  function setLabels() {
    labels = model.get("labels") || [];
    labelLayer.replaceChildren();
    labelNodes = labels.map((label) => {
      const node = el_("div", { position: "absolute", font: "12px sans-serif", color: "#111",
        background: "rgba(255,255,255,0.75)", padding: "0 2px", whiteSpace: "nowrap" },
        labelLayer);
      node.className = "geolab-view3d-label";
      node.textContent = String(label.text);
      return node;
    });
    requestRender();
  }
  function setTitle() {
    titleBox.textContent = model.get("title") || "";
  }

  // ---- geometry from the traits ------------------------------------------------------------
  function refreshHandle() {
    let attribute = handleGeometry.attributes.position;
    if (!attribute || attribute.count !== handle.length) {
      attribute = new THREE.BufferAttribute(new Float32Array(3 * handle.length), 3);
      handleGeometry.setAttribute("position", attribute);
    }
    const dots = attribute.array;
    for (let k = 0; k < handle.length; k++) {
      const i = 3 * handle[k];
      dots[3 * k] = positions[i]; dots[3 * k + 1] = positions[i + 1]; dots[3 * k + 2] = positions[i + 2];
    }
    attribute.needsUpdate = true;
    rebound(handleGeometry);
  }
  function setColors() {
    const n = positions.length / 3;
    let colors = typedCopy(model.get("colors"), Float32Array);
    if (colors.length !== 3 * n) {
      colors = new Float32Array(3 * n);
      for (let i = 0; i < n; i++) colors.set(BASE_COLOR, 3 * i);
    }
    for (const i of model.get("region") || []) {
      if (i < n) colors.set(REGION_COLOR, 3 * i);
    }
    geometry.setAttribute("color", new THREE.BufferAttribute(colors, 3));
    handle = Uint32Array.from((model.get("handle") || []).filter((i) => i < n));
    refreshHandle();
    requestRender();
  }
  function setMesh() {
    positions = typedCopy(model.get("positions"), Float32Array); // edited in place by updates
    const faces = typedView(model.get("faces"), Uint32Array);
    const valid = faces.every((i) => 3 * i < positions.length);
    delta = valid ? new MeshDelta(positions, faces) : null;
    geometry.setAttribute("position", new THREE.BufferAttribute(positions, 3));
    geometry.setIndex(new THREE.BufferAttribute(valid ? faces : new Uint32Array(0), 1));
    geometry.setAttribute("normal", new THREE.BufferAttribute(
      delta ? delta.normals : new Float32Array(positions.length), 3));
    rebound(geometry);
    boundsStale = false;
    mesh.visible = valid && faces.length > 0;
    setColors();
  }
  function refreshBounds() {
    if (boundsStale) {
      rebound(geometry);
      boundsStale = false;
    }
  }
  function setPoints() {
    points = typed(model.get("points"), Float32Array);
    const net = typed(model.get("net"), Uint32Array);
    pointGeometry.setAttribute("position", new THREE.BufferAttribute(points, 3));
    pointGeometry.setIndex(net.length ? new THREE.BufferAttribute(net, 1) : null);
    rebound(pointGeometry);
    pointDots.visible = points.length > 0;
    netLines.visible = net.length > 0;
    requestRender();
  }

  const controls = { target: new THREE.Vector3() }; // replaced by OrbitControls below
  function frameCamera() {
    // framing.js: the rule the saved picture follows too (every point inside 80% of the view,
    // 65% if it can be dragged)
    const fill = model.get("pick") === "none" ? FILL : DRAG_FILL;
    const fit = fitCamera([mesh.visible ? positions : new Float32Array(0), points], camera.aspect,
      undefined, undefined, fill);
    camera.position.fromArray(fit.position);
    const distance = camera.position.distanceTo(new THREE.Vector3().fromArray(fit.target));
    camera.near = distance / 100;
    camera.far = distance * 100;
    camera.updateProjectionMatrix();
    controls.target.fromArray(fit.target);
    camera.lookAt(controls.target);
    if (controls.update) controls.update();
    requestRender();
  }

  // ---- the kernel's answers ----------------------------------------------------------------
  let drag = null;

  function applyPoints(indices, values) {
    if (indices.length === 0 && values.length === points.length) {
      points.set(values);
      return true;
    }
    if (values.length !== 3 * indices.length) return false;
    for (let k = 0; k < indices.length; k++) {
      const i = 3 * indices[k];
      if (i + 2 >= points.length) continue;
      points[i] = values[3 * k]; points[i + 1] = values[3 * k + 1]; points[i + 2] = values[3 * k + 2];
    }
    return true;
  }

  function applyUpdate(msg, buffers) {
    const target = msg.target === "points" ? "points" : "mesh";
    const t0 = performance.now();
    const indices = typedView(buffers[0], Uint32Array); // views on the message: no copy
    const values = typedView(buffers[1], Float32Array);
    if (target === "points") {
      if (!applyPoints(indices, values)) {
        console.warn("geolab View3D: update with", indices.length, "indices and", values.length,
                     "values ignored");
        return;
      }
      pointGeometry.attributes.position.needsUpdate = true;
      rebound(pointGeometry);
    } else {
      const changed = delta ? delta.apply(indices, values) : null;
      if (!changed) {
        console.warn("geolab View3D: update with", indices.length, "indices and", values.length,
                     "values ignored");
        return;
      }
      // only the changed rows go to the GPU; the bounding sphere waits until a pick needs it
      uploadRanges(geometry.attributes.position, changed.positions);
      uploadRanges(geometry.attributes.normal, changed.normals);
      boundsStale = true;
      if (handle.length) refreshHandle();
    }
    stats.updates += 1;
    stats.applyMs += performance.now() - t0;
    const began = pacer.began(msg.seq);
    if (began !== undefined) {
      afterFrame.push((now) => {
        stats.latencies.push(now - began);
        if (stats.latencies.length > 1000) stats.latencies.shift();
      });
    }
    root.dataset.updates = String(stats.updates);
    requestRender();
  }

  pacer = new RequestPacer((request, seq) => model.send({ type: "drag", target: request.target,
    index: request.index, position: request.position, seq }), stats,
  { maxInFlight: MAX_IN_FLIGHT, timeoutMs: ANSWER_TIMEOUT_MS });

  // a small-message round trip to the kernel and back (the TCP_NODELAY measurement)
  const echoes = new Map();
  root.geolabEcho = (count) => new Promise((resolve) => {
    const times = [];
    let k = 0;
    const next = () => {
      if (k === count) { resolve(times); return; }
      const id = ++k;
      echoes.set(id, (now) => { times.push(now - began); next(); });
      const began = performance.now();
      model.send({ type: "echo", id });
    };
    next();
  });

  const onCustom = (msg, buffers) => {
    if (!msg || typeof msg !== "object") return;
    if (msg.type === "echo" && echoes.has(msg.id)) {
      const done = echoes.get(msg.id);
      echoes.delete(msg.id);
      done(performance.now());
      return;
    }
    if (msg.type === "update") applyUpdate(msg, buffers || []);
    if (msg.type === "update" || msg.type === "ack") pacer.answered(msg.seq);
  };
  model.on("msg:custom", onCustom);

  // ---- picking and dragging (registered before OrbitControls, so a pick stops the orbit) -------
  const raycaster = new THREE.Raycaster();
  const ndc = new THREE.Vector2();
  const plane = new THREE.Plane();
  const hit = new THREE.Vector3();
  const canvas = surface; // what takes the mouse, whichever canvas it holds

  function mouseRay(event) {
    const r = canvas.getBoundingClientRect();
    ndc.set(((event.clientX - r.left) / r.width) * 2 - 1, -((event.clientY - r.top) / r.height) * 2 + 1);
    raycaster.setFromCamera(ndc, camera);
    return r;
  }
  function nearestPoint(event, r) {
    // the control point nearest the mouse on screen, within PICK_RADIUS_PX
    let best = -1, bestD = PICK_RADIUS_PX * PICK_RADIUS_PX;
    const v = new THREE.Vector3();
    for (let i = 0; i < points.length / 3; i++) {
      v.set(points[3 * i], points[3 * i + 1], points[3 * i + 2]).project(camera);
      const dx = ((v.x + 1) / 2) * r.width - (event.clientX - r.left);
      const dy = ((1 - v.y) / 2) * r.height - (event.clientY - r.top);
      if (dx * dx + dy * dy < bestD && v.z < 1) { bestD = dx * dx + dy * dy; best = i; }
    }
    return best;
  }
  function nearestVertex(event, r) {
    // a handle vertex (a red dot) within PICK_RADIUS_PX of the mouse on screen, the nearest,
    // unless the surface under the mouse hides it; else the corner, nearest the hit, of the
    // first face the ray meets. (The corner alone missed the dot on the handle's rim: the ray
    // met a face whose nearest corner lies just off the handle.)
    if (!mesh.visible) return -1;
    refreshBounds();
    const hits = raycaster.intersectObject(mesh, false);
    const front = hits.length ? hits[0].distance : Infinity;
    let best = -1, bestD = PICK_RADIUS_PX * PICK_RADIUS_PX;
    const v = new THREE.Vector3();
    for (const i of handle) {
      v.set(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
      if (v.distanceTo(camera.position) > front * 1.02 + 1e-9) continue; // behind the surface
      v.project(camera);
      const dx = ((v.x + 1) / 2) * r.width - (event.clientX - r.left);
      const dy = ((1 - v.y) / 2) * r.height - (event.clientY - r.top);
      if (dx * dx + dy * dy < bestD && v.z < 1) { bestD = dx * dx + dy * dy; best = i; }
    }
    if (best >= 0 || !hits.length || !hits[0].face) return best;
    const { a, b, c } = hits[0].face;
    bestD = Infinity;
    for (const i of [a, b, c]) {
      const d = hit.set(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2])
        .distanceToSquared(hits[0].point);
      if (d < bestD) { bestD = d; best = i; }
    }
    return best;
  }

  // the rotate gizmo (GizmoView3D only): its press handler goes first, so a turn stops the pick
  const gizmo = installGizmo({ model, root, canvas, camera, scene, requestRender });

  canvas.addEventListener("pointerdown", (event) => {
    const pick = model.get("pick");
    if (event.button !== 0 || pick === "none" || event.shiftKey || event.ctrlKey) return;
    const r = mouseRay(event);
    let target = null, index = -1;
    if (pick === "points" || pick === "both") {
      index = nearestPoint(event, r);
      if (index >= 0) target = "points";
    }
    if (target === null && (pick === "vertices" || pick === "both")) {
      index = nearestVertex(event, r);
      if (index >= 0) target = "mesh";
    }
    if (target === null) return; // nothing under the mouse: orbit
    event.stopImmediatePropagation();
    event.preventDefault();
    try { canvas.setPointerCapture(event.pointerId); } catch (error) { /* a synthetic press */ }
    const array = target === "points" ? points : positions;
    const start = new THREE.Vector3(array[3 * index], array[3 * index + 1], array[3 * index + 2]);
    const normal = camera.getWorldDirection(new THREE.Vector3());
    plane.setFromNormalAndCoplanarPoint(normal, start);
    // the offset keeps the picked item where it was under the mouse, however off-centre the click
    const offset = raycaster.ray.intersectPlane(plane, hit) ? start.clone().sub(hit) : new THREE.Vector3();
    drag = { target, index, offset, pointerId: event.pointerId };
    stats.picked = { target, index };
    root.dataset.picked = `${target}:${index}`;
    markerGeometry.attributes.position.setXYZ(0, start.x, start.y, start.z);
    markerGeometry.attributes.position.needsUpdate = true;
    marker.visible = true;
    if (display && renderer) { renderer.setPixelRatio(DRAG_PIXEL_RATIO); resize(); }
    model.send({ type: "pick", target, index });
    requestRender();
  });
  canvas.addEventListener("pointermove", (event) => {
    if (!drag || event.pointerId !== drag.pointerId) return;
    event.stopImmediatePropagation();
    mouseRay(event);
    if (!raycaster.ray.intersectPlane(plane, hit)) return;
    hit.add(drag.offset);
    markerGeometry.attributes.position.setXYZ(0, hit.x, hit.y, hit.z); // follows the mouse now
    markerGeometry.attributes.position.needsUpdate = true;
    pacer.request({ target: drag.target, index: drag.index, position: [hit.x, hit.y, hit.z],
                    time: performance.now() });
    requestRender();
  });
  function release(event) {
    if (!drag || event.pointerId !== drag.pointerId) return;
    event.stopImmediatePropagation();
    model.send({ type: "release", target: drag.target, index: drag.index });
    drag = null;
    marker.visible = false;
    if (display && renderer) { renderer.setPixelRatio(1); resize(); }
    requestRender();
  }
  canvas.addEventListener("pointerup", release);
  canvas.addEventListener("pointercancel", release);

  const orbit = new OrbitControls(camera, canvas);
  orbit.enableDamping = false;
  orbit.addEventListener("change", requestRender);
  controls.target = orbit.target;
  controls.update = () => orbit.update();

  // ---- traits --------------------------------------------------------------------------------
  // (taken off again when the view goes: a closed view must not keep its scene alive)
  const listeners = [["change:positions", setMesh], ["change:faces", setMesh],
    ["change:colors", setColors], ["change:region", setColors], ["change:handle", setColors],
    ["change:points", setPoints], ["change:net", setPoints], ["change:labels", setLabels],
    ["change:title", setTitle], ["change:width", resize], ["change:height", resize],
    ["change:camera_reset", frameCamera]];
  for (const [event, fn] of listeners) model.on(event, fn);

  // ---- the WebGL context, only while the view is on screen ------------------------------------
  const materials = [mesh, handleDots, pointDots, netLines, marker].map((o) => o.material);
  const geometries = [geometry, handleGeometry, pointGeometry, markerGeometry];
  function attach() {
    if (renderer) return;
    // no multisampling and no preserved buffer: both cost a lot in software WebGL
    // (SwiftShader), which is what a CPU-only hub's browsers and the headless test use
    renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: false,
      powerPreference: "high-performance" });
    renderer.setPixelRatio(1);
    renderer.setClearColor(0xffffff, 1);
    const gl = renderer.getContext();
    display = wantsReadback(gl) ? new ReadbackDisplay(gl, picture) : null;
    const shown = display ? picture : renderer.domElement;
    shown.style.display = "block";
    surface.replaceChildren(shown);
    stats.readback = display !== null;
    stats.contexts += 1;
    root.dataset.context = "on";
    frameWanted = false;
    resize(); // sizes the new renderer and draws: the geometry is uploaded from the CPU arrays
  }
  function detach() {
    if (!renderer) return;
    if (display) display.dispose();
    display = null;
    frameWanted = false;
    // free the GPU copies (and the old renderer's listeners on them); the arrays stay here
    for (const g of geometries) g.dispose();
    for (const m of materials) m.dispose();
    if (gizmo) gizmo.dispose();
    // the canvas stays in the page (blank) until a new renderer's replaces it
    renderer.dispose();
    renderer.forceContextLoss(); // give the WebGL context back: the browser allows only a few
    renderer = null;
    stats.released += 1;
    root.dataset.context = "off";
  }
  // for the browser tests: where the items a press can pick project (page pixels, and depth:
  // smaller is nearer the camera), the control points or else the handle's vertices
  root.geolabTargets = () => {
    const r = canvas.getBoundingClientRect();
    const v = new THREE.Vector3();
    const out = [];
    const add = (target, array, indices) => {
      for (const i of indices) {
        v.set(array[3 * i], array[3 * i + 1], array[3 * i + 2]).project(camera);
        if (v.z > -1 && v.z < 1) out.push({ target, index: i, depth: v.z,
          x: r.left + ((v.x + 1) / 2) * r.width, y: r.top + ((1 - v.y) / 2) * r.height });
      }
    };
    const pick = model.get("pick");
    if (pick === "points" || pick === "both") add("points", points, [...Array(points.length / 3).keys()]);
    if (pick === "vertices" || pick === "both") add("mesh", positions, handle);
    return out;
  };
  // for the browser tests: SHA-256 of the float32 positions drawn (mesh and points), to compare
  // with the kernel's own copy bit for bit
  root.geolabDigest = async () => {
    const hex = async (array) => [...new Uint8Array(await crypto.subtle.digest("SHA-256",
      array.slice().buffer))].map((b) => b.toString(16).padStart(2, "0")).join("");
    return { mesh: await hex(positions), points: await hex(points) };
  };
  // what the browser tests read: the drawn picture's distinct colours, the share of pixels
  // that are not the white background, and their centre (fractions of the width and height)
  root.geolabProbe = () => {
    if (!renderer) return null;
    renderer.render(scene, camera);
    const gl = renderer.getContext();
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const pixels = new Uint8Array(4 * w * h);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    const seen = new Set();
    let count = 0, sx = 0, sy = 0, total = 0;
    for (let y = 0; y < h; y += 3) {
      for (let x = 0; x < w; x += 3) {
        const i = 4 * (y * w + x);
        total += 1;
        seen.add((pixels[i] << 16) | (pixels[i + 1] << 8) | pixels[i + 2]);
        if (765 - pixels[i] - pixels[i + 1] - pixels[i + 2] > 30) {
          count += 1; sx += x / w; sy += 1 - y / h;
        }
      }
    }
    return { colours: seen.size, drawn: count / total,
      centre: count ? [sx / count, sy / count] : null };
  };

  setTitle();
  setMesh();
  setPoints();
  setLabels();
  const unwatch = watchVisibility(root, { show: attach, hide: detach });
  let observer = null;
  if (typeof ResizeObserver !== "undefined") {
    observer = new ResizeObserver(() => { if (!model.get("width")) resize(); });
    observer.observe(el);
  }
  // the cell's width is known once the output is attached: size and frame then
  requestAnimationFrame(() => { resize(); frameCamera(); framed = true; requestRender(); });

  return () => {
    unwatch();
    detach();
    if (observer) observer.disconnect();
    model.off("msg:custom", onCustom);
    for (const [event, fn] of listeners) model.off(event, fn);
    frames.dispose();
    orbit.dispose(); // detach() above freed the geometries, materials and gizmo
  };
}

export default { render };
