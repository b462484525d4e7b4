// Showing three's frames without blocking the page where WebGL is drawn in software.
//
// With a software WebGL (SwiftShader in Chromium without a GPU, Mesa's llvmpipe), the browser's
// compositor reads every frame of a WebGL canvas in the page back to main memory, and the page's
// main thread waits for it: the whole rasterisation of the frame, ~100-600 ms at 50k vertices on
// two loaded cores, during which no message from the kernel is handled. Here the WebGL canvas is
// kept out of the page instead; after each frame its pixels are read into a pixel buffer
// asynchronously (WebGL 2's PIXEL_PACK_BUFFER and a fence), and once the fence has signalled
// they are copied into a plain 2D canvas, which is what the page shows and what receives the
// mouse. The main thread is free while the frame is rasterised. With a hardware GPU (or WebGL 1)
// the WebGL canvas itself is shown, as usual.

const SOFTWARE = /swiftshader|llvmpipe|softpipe|software|basic render/i;

/** The renderer string of a WebGL context ("" when the browser hides it). */
export function rendererName(gl) {
  try {
    const info = gl.getExtension("WEBGL_debug_renderer_info");
    return String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER) || "");
  } catch (error) {
    return "";
  }
}

/** Whether frames should be read back asynchronously and shown through a 2D canvas. A page may
 *  force the choice with `globalThis.geolabView3DReadback = true | false` (tests, benchmarks). */
export function wantsReadback(gl) {
  const forced = globalThis.geolabView3DReadback;
  if (forced === true || forced === false) return forced && isWebGL2(gl);
  return isWebGL2(gl) && SOFTWARE.test(rendererName(gl));
}

function isWebGL2(gl) {
  return typeof WebGL2RenderingContext !== "undefined" && gl instanceof WebGL2RenderingContext;
}

/**
 * The 2D canvas shown in place of the WebGL one, and the asynchronous read-back into it.
 * `present(done)` after a render starts one read-back; `done(now)` is called once its pixels are
 * on screen. At most one read-back is under way: `pending` says whether one is.
 */
export class ReadbackDisplay {
  constructor(gl, element) {
    this.gl = gl;
    this.element = element; // the shown <canvas>
    this.context = element.getContext("2d", { alpha: false });
    this.buffer = gl.createBuffer();
    this.bytes = 0;
    this.image = null;
    this.pixels = null;
    this.pending = false;
    this.disposed = false;
  }

  present(done) {
    const gl = this.gl;
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const bytes = 4 * w * h;
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, this.buffer);
    if (bytes !== this.bytes) {
      gl.bufferData(gl.PIXEL_PACK_BUFFER, bytes, gl.STREAM_READ);
      this.bytes = bytes;
    }
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, 0);
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
    const sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    gl.flush();
    this.pending = true;
    const poll = () => {
      if (this.disposed) { gl.deleteSync(sync); return; }
      const status = gl.getSyncParameter(sync, gl.SYNC_STATUS);
      if (status !== gl.SIGNALED && !gl.isContextLost()) { setTimeout(poll, 4); return; }
      gl.deleteSync(sync);
      if (!gl.isContextLost()) this.show(w, h);
      this.pending = false;
      done(performance.now());
    };
    setTimeout(poll, 4);
  }

  show(w, h) {
    const gl = this.gl;
    if (!this.image || this.image.width !== w || this.image.height !== h) {
      this.pixels = new Uint8Array(4 * w * h);
      this.image = new ImageData(w, h);
    }
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, this.buffer);
    gl.getBufferSubData(gl.PIXEL_PACK_BUFFER, 0, this.pixels);
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
    // GL's rows run bottom to top, the 2D canvas's top to bottom
    const out = this.image.data, row = 4 * w, src = this.pixels;
    for (let y = 0; y < h; y++) out.set(src.subarray((h - 1 - y) * row, (h - y) * row), y * row);
    if (this.element.width !== w || this.element.height !== h) {
      this.element.width = w; this.element.height = h;
    }
    this.context.putImageData(this.image, 0, 0);
  }

  dispose() {
    this.disposed = true;
    this.gl.deleteBuffer(this.buffer);
  }
}
