// The rotate gizmo of geolab.viz.view3d.gizmo.GizmoView3D: turn a handle about an axis.
//
// A plain View3D has no `gizmo` trait, and then nothing here is installed. With it, the view gets
// a small bar (top left) with "move" / "rotate" and the axis x / y / z (keys r, x, y, z while
// the view has the focus), and in rotate mode a ring about the axis through `rotate_center`.
// In rotate mode a press of the left button anywhere on the canvas starts a turn: the angle is
// the one the mouse sweeps about the centre's projection on the screen, counted positive
// anticlockwise when the axis points towards the viewer (the right-hand rule, as seen), and
// accumulated without jumps at ±π. What travels:
//   browser -> kernel  {type: "rotate", axis: [x, y, z], angle, gesture, seq: "r<k>"}
//                      {type: "release", target: "rotate", index: -1}
//   kernel -> browser  an ordinary {type: "update", seq} (applied by widget.js) or {type: "ack"}.
// Pacing as for drags: one rotate request in flight, later moves replace the pending one.
import * as THREE from "three";

const AXES = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };
const ANSWER_TIMEOUT_MS = 10000;

function button(label, parent) {
  const node = document.createElement("button");
  node.textContent = label;
  Object.assign(node.style, { font: "12px sans-serif", padding: "1px 6px", margin: "0 2px 0 0",
    border: "1px solid #999", borderRadius: "3px", background: "#f4f4f4", cursor: "pointer",
    pointerEvents: "auto" });
  parent.appendChild(node);
  return node;
}

export function installGizmo({ model, root, canvas, camera, scene, requestRender }) {
  if (model.get("gizmo") === undefined || !model.get("gizmo")) return null;
  const bar = document.createElement("div");
  Object.assign(bar.style, { position: "absolute", top: "4px", left: "4px", zIndex: 3 });
  bar.className = "geolab-view3d-gizmo";
  root.appendChild(bar);
  const moveButton = button("move", bar);
  const rotateButton = button("rotate (r)", bar);
  const axisButtons = Object.fromEntries(Object.keys(AXES).map((name) => [name, button(name, bar)]));

  const ringGeometry = new THREE.BufferGeometry();
  const ring = new THREE.LineLoop(ringGeometry, new THREE.LineBasicMaterial({ color: 0xff7f0e }));
  ring.visible = false;
  scene.add(ring);

  function axis() {
    const a = model.get("rotate_axis") || [0, 0, 1];
    return new THREE.Vector3(a[0], a[1], a[2]).normalize();
  }
  function centre() {
    const c = model.get("rotate_center") || [0, 0, 0];
    return new THREE.Vector3(c[0], c[1], c[2]);
  }
  function drawRing() {
    const n = 64, a = axis(), c = centre(), r = model.get("rotate_radius") || 0.2;
    const u = new THREE.Vector3(1, 0, 0);
    if (Math.abs(u.dot(a)) > 0.9) u.set(0, 1, 0);
    u.sub(a.clone().multiplyScalar(u.dot(a))).normalize();
    const v = a.clone().cross(u);
    const xyz = new Float32Array(3 * n);
    for (let k = 0; k < n; k++) {
      const t = (2 * Math.PI * k) / n;
      const p = c.clone().addScaledVector(u, r * Math.cos(t)).addScaledVector(v, r * Math.sin(t));
      xyz.set([p.x, p.y, p.z], 3 * k);
    }
    ringGeometry.setAttribute("position", new THREE.BufferAttribute(xyz, 3));
    ringGeometry.computeBoundingSphere();
  }
  function refresh() {
    const rotating = model.get("mode") === "rotate";
    moveButton.style.background = rotating ? "#f4f4f4" : "#cfe3ff";
    rotateButton.style.background = rotating ? "#ffd9b3" : "#f4f4f4";
    const a = model.get("rotate_axis") || [];
    for (const [name, node] of Object.entries(axisButtons)) {
      const on = AXES[name].every((x, k) => Math.abs(x - (a[k] || 0)) < 1e-9);
      node.style.background = on ? "#ffd9b3" : "#f4f4f4";
    }
    ring.visible = rotating;
    root.dataset.mode = rotating ? "rotate" : "move";
    drawRing();
    requestRender();
  }
  function setMode(mode) { model.set("mode", mode); model.save_changes(); refresh(); }
  function setAxis(name) { model.set("rotate_axis", AXES[name]); model.save_changes(); refresh(); }
  moveButton.addEventListener("click", () => setMode("move"));
  rotateButton.addEventListener("click", () => setMode("rotate"));
  for (const name of Object.keys(AXES)) axisButtons[name].addEventListener("click", () => setAxis(name));
  // keys while the view has the focus; JupyterLab's own shortcuts (r: raw cell) are held off
  root.tabIndex = 0;
  root.dataset.lmSuppressShortcuts = "true";
  root.addEventListener("keydown", (event) => {
    const key = event.key.toLowerCase();
    if (key === "r") setMode(model.get("mode") === "rotate" ? "move" : "rotate");
    else if (key in AXES) setAxis(key);
    else return;
    event.stopPropagation();
    event.preventDefault();
  });
  model.on("change:mode", refresh);
  model.on("change:rotate_axis", refresh);
  model.on("change:rotate_center", refresh);
  model.on("change:rotate_radius", refresh);

  // ---- a turn: the swept screen angle about the centre's projection --------------------------
  let turn = null;
  let inFlight = null;
  let pending = null;
  let releasing = false;
  let gestures = 0;
  let sent = 0;
  function screenAngle(event) {
    const r = canvas.getBoundingClientRect();
    const p = turn.centre.clone().project(camera);
    const cx = ((p.x + 1) / 2) * r.width + r.left, cy = ((1 - p.y) / 2) * r.height + r.top;
    return Math.atan2(-(event.clientY - cy), event.clientX - cx);
  }
  function pump() {
    if (inFlight) return;
    if (!pending) {
      // the release goes after the last turn's answer: the kernel then finishes from there
      if (releasing) { releasing = false; model.send({ type: "release", target: "rotate", index: -1 }); }
      return;
    }
    const request = pending;
    pending = null;
    const seq = `r${++sent}`;
    inFlight = seq;
    model.send({ type: "rotate", axis: request.axis, angle: request.angle, gesture: request.gesture, seq });
    setTimeout(() => { if (inFlight === seq) { inFlight = null; pump(); } }, ANSWER_TIMEOUT_MS);
  }
  model.on("msg:custom", (msg) => {
    if (msg && (msg.type === "update" || msg.type === "ack") && msg.seq === inFlight) {
      inFlight = null;
      pump();
    }
  });

  canvas.addEventListener("pointerdown", (event) => {
    if (model.get("mode") !== "rotate" || event.button !== 0) return;
    event.stopImmediatePropagation(); // no pick and no orbit while turning
    event.preventDefault();
    canvas.setPointerCapture(event.pointerId);
    const a = axis();
    turn = { pointerId: event.pointerId, centre: centre(), axis: [a.x, a.y, a.z], angle: 0,
             gesture: ++gestures };
    // seen from the camera, anticlockwise is positive about the axis when it points at us
    const towards = camera.position.clone().sub(turn.centre).dot(a);
    turn.sign = towards >= 0 ? 1 : -1;
    turn.last = screenAngle(event);
  });
  canvas.addEventListener("pointermove", (event) => {
    if (!turn || event.pointerId !== turn.pointerId) return;
    event.stopImmediatePropagation();
    const now = screenAngle(event);
    let step = now - turn.last;
    if (step > Math.PI) step -= 2 * Math.PI;
    if (step < -Math.PI) step += 2 * Math.PI;
    turn.last = now;
    turn.angle += turn.sign * step;
    pending = { axis: turn.axis, angle: turn.angle, gesture: turn.gesture };
    root.dataset.angle = String(turn.angle);
    pump();
  });
  function release(event) {
    if (!turn || event.pointerId !== turn.pointerId) return;
    event.stopImmediatePropagation();
    turn = null;
    releasing = true;
    pump();
  }
  canvas.addEventListener("pointerup", release);
  canvas.addEventListener("pointercancel", release);
  refresh();
  // dispose frees the GPU copies only: the ring is uploaded again by a new renderer
  return { dispose: () => { ringGeometry.dispose(); ring.material.dispose(); } };
}
