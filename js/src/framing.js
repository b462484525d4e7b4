// Where the camera goes: the rule of geolab/viz/view3d/framing.py (its docstring explains it),
// so that the browser's first view and the saved picture show the scene alike. Both are checked
// against each other by tests/test_view3d.py (this file run by node).

export const VIEW_DIRECTION = [1.0, -1.6, 1.1];
export const FOV = 35.0; // degrees, vertical
export const FILL = 0.8;
export const DRAG_FILL = 0.65; // a view whose points or vertices can be dragged: room to drag

function unit(v) {
  const n = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / n, v[1] / n, v[2] / n];
}
function cross(a, b) {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

/** {target, position} ([x, y, z] each) of a camera showing every point of the flat float
 *  arrays in `arrays` (x, y, z, x, y, z, ...) in a view of `aspect` = width / height. */
export function fitCamera(arrays, aspect, direction = VIEW_DIRECTION, fov = FOV, fill = FILL) {
  const d = unit(direction);
  const right = unit(cross([-d[0], -d[1], -d[2]], [0, 0, 1]));
  const up = cross(right, [-d[0], -d[1], -d[2]]);
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  let n = 0;
  for (const a of arrays) {
    for (let i = 0; i + 2 < a.length; i += 3) {
      for (let c = 0; c < 3; c++) {
        if (a[i + c] < lo[c]) lo[c] = a[i + c];
        if (a[i + c] > hi[c]) hi[c] = a[i + c];
      }
      n += 1;
    }
  }
  if (n === 0) { lo.fill(-1); hi.fill(1); arrays = [Float64Array.of(-1, -1, -1, 1, 1, 1)]; }
  const centre = [0, 1, 2].map((c) => 0.5 * (lo[c] + hi[c]));
  const dot = (a, i, v) => (a[i] - centre[0]) * v[0] + (a[i + 1] - centre[1]) * v[1]
    + (a[i + 2] - centre[2]) * v[2];
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (const a of arrays) {
    for (let i = 0; i + 2 < a.length; i += 3) {
      const x = dot(a, i, right), y = dot(a, i, up);
      if (x < x0) x0 = x; if (x > x1) x1 = x; if (y < y0) y0 = y; if (y > y1) y1 = y;
    }
  }
  const mx = 0.5 * (x0 + x1), my = 0.5 * (y0 + y1);
  const target = [0, 1, 2].map((c) => centre[c] + mx * right[c] + my * up[c]);
  const tanV = Math.tan((fov * Math.PI) / 360) * fill, tanH = tanV * aspect;
  let distance = -Infinity;
  for (const a of arrays) {
    for (let i = 0; i + 2 < a.length; i += 3) {
      const z = dot(a, i, d);
      const need = Math.max(Math.abs(dot(a, i, right) - mx) / tanH, Math.abs(dot(a, i, up) - my) / tanV) + z;
      if (need > distance) distance = need;
    }
  }
  if (!(distance > 0)) distance = 1.0; // a single point: any distance shows it
  return { target, position: target.map((t, c) => t + distance * d[c]) };
}
