// The update path of View3D's browser half: decoding the kernel's buffers, applying the rows that
// changed, recomputing the normals of the faces around them only, uploading only the changed
// ranges, and pacing both the drag requests and the drawing.
//
// Why it is done this way (measured in headless Chromium with software WebGL, 50k vertices):
// three's computeVertexNormals over every face, a whole-buffer upload and a bounding sphere per
// update cost tens of milliseconds each; the drawing itself blocks the page's main thread far
// longer (software compositing reads every WebGL frame back synchronously, about 100 ms at
// 720 x 480 on two loaded cores). While it draws, no answer from the kernel can be applied, so a
// drag that drew after every answer applied about as many updates as frames. Here an update costs
// a fraction of a millisecond per thousand changed vertices, and while a drag is going on drawing
// takes at most DRAW_SHARE of the main thread's time: the rest is left to the kernel's answers.
// On a real GPU a frame costs a millisecond or two and the limit never bites.

/** Bytes from a message or trait (DataView, ArrayBuffer, typed array or null) as a typed array.
 *  A view on the same memory when it is aligned for Kind (no copy), else an aligned copy. */
export function typedView(view, Kind) {
  if (!view) return new Kind(0);
  const buffer = view.buffer !== undefined ? view.buffer : view;
  const offset = view.byteOffset || 0;
  const length = view.byteLength !== undefined ? view.byteLength : buffer.byteLength;
  const count = Math.floor(length / Kind.BYTES_PER_ELEMENT);
  if (offset % Kind.BYTES_PER_ELEMENT === 0) return new Kind(buffer, offset, count);
  return new Kind(buffer.slice(offset, offset + count * Kind.BYTES_PER_ELEMENT));
}

/** A fresh, owned copy (for arrays the page keeps and edits, such as the positions). */
export function typedCopy(view, Kind) {
  const v = typedView(view, Kind);
  return new Kind(v); // copies
}

/** Merge sorted-or-not item indices into few ranges [start, end) of items; gaps shorter than
 *  `gap` items are bridged (one upload of a few unchanged rows beats many small uploads). */
export function itemRanges(indices, count, gap = 256) {
  if (count === 0) return [];
  let sorted = true;
  for (let k = 1; k < count; k++) if (indices[k] < indices[k - 1]) { sorted = false; break; }
  const idx = sorted ? indices : Uint32Array.from(indices.subarray(0, count)).sort();
  const ranges = [];
  let start = idx[0], end = idx[0] + 1;
  for (let k = 1; k < count; k++) {
    const i = idx[k];
    if (i <= end + gap) { if (i + 1 > end) end = i + 1; }
    else { ranges.push([start, end]); start = i; end = i + 1; }
  }
  ranges.push([start, end]);
  return ranges;
}

/**
 * A triangle mesh's positions and vertex normals, updated in place for the rows that change.
 *
 * The vertex normal is the sum of the (area-weighted, unnormalised) normals of the faces around
 * the vertex, normalised: what three's computeVertexNormals gives. Built once: the vertex -> face
 * adjacency in compressed rows (offsets, faces; typed arrays), and each face's normal. An update
 * recomputes the faces touching a moved vertex, then the normals of those faces' corners.
 */
export class MeshDelta {
  constructor(positions, faces) {
    this.positions = positions; // Float32Array(3n), owned, edited in place
    this.faces = faces; // Uint32Array(3f)
    const n = positions.length / 3, f = faces.length / 3;
    this.n = n; this.f = f;
    this.normals = new Float32Array(3 * n);
    this.faceNormals = new Float32Array(3 * f);
    // the adjacency: offsets[i]..offsets[i+1] index the faces around vertex i
    const offsets = new Uint32Array(n + 1);
    for (let k = 0; k < faces.length; k++) offsets[faces[k] + 1] += 1;
    for (let i = 0; i < n; i++) offsets[i + 1] += offsets[i];
    const fill = offsets.slice(0, n);
    const around = new Uint32Array(faces.length);
    for (let k = 0; k < faces.length; k++) around[fill[faces[k]]++] = (k / 3) | 0;
    this.offsets = offsets; this.around = around;
    // scratch, stamped by update number so nothing needs clearing
    this.faceStamp = new Uint32Array(f);
    this.vertexStamp = new Uint32Array(n);
    this.touchedFaces = new Uint32Array(f);
    this.touchedVertices = new Uint32Array(n);
    this.stamp = 0;
    this.lastVertexCount = 0;
    for (let t = 0; t < f; t++) this.faceNormal(t);
    for (let i = 0; i < n; i++) this.vertexNormal(i);
  }

  faceNormal(t) {
    const P = this.positions, F = this.faces, N = this.faceNormals;
    const a = 3 * F[3 * t], b = 3 * F[3 * t + 1], c = 3 * F[3 * t + 2];
    const ux = P[b] - P[a], uy = P[b + 1] - P[a + 1], uz = P[b + 2] - P[a + 2];
    const vx = P[c] - P[a], vy = P[c + 1] - P[a + 1], vz = P[c + 2] - P[a + 2];
    N[3 * t] = uy * vz - uz * vy; N[3 * t + 1] = uz * vx - ux * vz; N[3 * t + 2] = ux * vy - uy * vx;
  }

  vertexNormal(i) {
    const N = this.faceNormals, out = this.normals, around = this.around;
    let x = 0, y = 0, z = 0;
    for (let k = this.offsets[i], end = this.offsets[i + 1]; k < end; k++) {
      const t = 3 * around[k];
      x += N[t]; y += N[t + 1]; z += N[t + 2];
    }
    const length = Math.sqrt(x * x + y * y + z * z);
    const s = length > 0 ? 1 / length : 0;
    out[3 * i] = x * s; out[3 * i + 1] = y * s; out[3 * i + 2] = z * s;
  }

  /** Write `values` (3 per index) into the rows `indices` (all rows when indices is empty and
   *  values holds every row); recompute the normals around them. Returns the changed vertex
   *  count and the two lists of rows to upload: positions, normals (sorted ranges). */
  apply(indices, values) {
    const P = this.positions;
    let count = indices.length;
    if (count === 0) {
      if (values.length !== P.length) return null;
      P.set(values);
      for (let t = 0; t < this.f; t++) this.faceNormal(t);
      for (let i = 0; i < this.n; i++) this.vertexNormal(i);
      this.lastVertexCount = this.n;
      return { count: this.n, positions: [[0, this.n]], normals: [[0, this.n]] };
    }
    if (values.length !== 3 * count) return null;
    for (let k = 0; k < count; k++) {
      const i = indices[k];
      if (i >= this.n) return null; // checked before anything is written below
    }
    for (let k = 0; k < count; k++) {
      const i = 3 * indices[k];
      P[i] = values[3 * k]; P[i + 1] = values[3 * k + 1]; P[i + 2] = values[3 * k + 2];
    }
    // the faces around the moved vertices, each once
    this.stamp += 1;
    if (this.stamp === 0xffffffff) { this.faceStamp.fill(0); this.vertexStamp.fill(0); this.stamp = 1; }
    const s = this.stamp, faceStamp = this.faceStamp, vertexStamp = this.vertexStamp;
    const offsets = this.offsets, around = this.around, F = this.faces;
    const faces = this.touchedFaces, vertices = this.touchedVertices;
    let nf = 0, nv = 0;
    for (let k = 0; k < count; k++) {
      const i = indices[k];
      for (let m = offsets[i], end = offsets[i + 1]; m < end; m++) {
        const t = around[m];
        if (faceStamp[t] !== s) { faceStamp[t] = s; faces[nf++] = t; }
      }
    }
    for (let m = 0; m < nf; m++) {
      const t = faces[m];
      this.faceNormal(t);
      for (let c = 0; c < 3; c++) {
        const v = F[3 * t + c];
        if (vertexStamp[v] !== s) { vertexStamp[v] = s; vertices[nv++] = v; }
      }
    }
    for (let m = 0; m < nv; m++) this.vertexNormal(vertices[m]);
    this.lastVertexCount = count;
    return { count, positions: itemRanges(indices, count), normals: itemRanges(vertices, nv) };
  }
}

/** Ask three to upload only these rows ([start, end) of items of `itemSize` floats). */
export function uploadRanges(attribute, ranges) {
  const size = attribute.itemSize;
  attribute.clearUpdateRanges();
  for (const [start, end] of ranges) attribute.addUpdateRange(start * size, (end - start) * size);
  attribute.needsUpdate = true;
}

/**
 * Drag requests: at most `maxInFlight` wait for an answer; a move made meanwhile replaces the one
 * pending request, so a slow kernel gets the latest position and never a queue. `send(request,
 * seq)` posts one; call `answered(seq)` when its answer has been applied.
 */
export class RequestPacer {
  constructor(send, stats, { maxInFlight = 1, timeoutMs = 10000 } = {}) {
    this.send = send; this.stats = stats;
    this.maxInFlight = maxInFlight; this.timeoutMs = timeoutMs;
    this.inFlight = 0; this.pending = null; this.sentAt = new Map();
  }
  request(request) {
    if (this.pending) this.stats.dropped += 1; // replaced before it was sent: no queue builds up
    this.pending = request;
    this.pump();
  }
  /** When the move that led to answer `seq` was made (performance.now()), or undefined. */
  began(seq) { return seq === undefined ? undefined : this.sentAt.get(seq); }
  answered(seq) {
    if (seq !== undefined && this.sentAt.has(seq)) {
      this.sentAt.delete(seq);
      this.inFlight = Math.max(0, this.inFlight - 1);
      this.stats.answered += 1;
    }
    this.pump();
  }
  busy() { return this.inFlight > 0 || this.pending !== null; }
  pump() {
    while (this.inFlight < this.maxInFlight && this.pending) {
      const request = this.pending;
      this.pending = null;
      const seq = ++this.stats.sent;
      this.sentAt.set(seq, request.time);
      this.inFlight += 1;
      this.stats.maxInFlight = Math.max(this.stats.maxInFlight, this.inFlight);
      this.send(request, seq);
      setTimeout(() => { // a lost answer (kernel restarted) must not freeze the drag
        if (this.sentAt.has(seq)) {
          this.sentAt.delete(seq); this.inFlight = Math.max(0, this.inFlight - 1); this.pump();
        }
      }, this.timeoutMs);
    }
  }
}

/** The share of the main thread's time drawing may take while a drag is going on. */
export const DRAW_SHARE = 0.4;

/**
 * Drawing on demand, at most once per animation frame. While `throttled()` says so (a drag is
 * going on) the next frame waits until drawing has used no more than DRAW_SHARE of the time
 * since the last one: a frame's cost is measured from its animation-frame callback to the next
 * task, which is after the browser's commit (where software compositing reads the frame back).
 */
export class FramePacer {
  constructor(draw, throttled, share = DRAW_SHARE) {
    this.draw = draw; this.throttled = throttled; this.share = share;
    this.scheduled = false; this.cost = 0; this.readyAt = 0; this.timer = null;
    this.channel = typeof MessageChannel !== "undefined" ? new MessageChannel() : null;
    this.began = 0;
    if (this.channel) {
      this.channel.port1.onmessage = () => this.measured();
    }
    this.run = () => {
      this.scheduled = false;
      this.began = performance.now();
      this.draw();
      if (this.channel) this.channel.port2.postMessage(0);
    };
  }
  measured() {
    const now = performance.now();
    const cost = now - this.began;
    this.cost = this.cost ? 0.7 * this.cost + 0.3 * cost : cost;
    this.readyAt = now + (this.cost * (1 - this.share)) / this.share;
  }
  request() {
    if (this.scheduled) return;
    this.scheduled = true;
    const wait = this.throttled() ? this.readyAt - performance.now() : 0;
    if (wait > 1) {
      this.timer = setTimeout(() => { this.timer = null; requestAnimationFrame(this.run); }, wait);
    } else {
      requestAnimationFrame(this.run);
    }
  }
  dispose() {
    if (this.timer) clearTimeout(this.timer);
    if (this.channel) { this.channel.port1.onmessage = null; this.channel.port1.close(); }
  }
}
