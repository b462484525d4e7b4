// Whether a view is on screen, for the views that hold a WebGL context only while it is.
//
// The browser allows only a few live WebGL contexts per page (16 in Chromium); past that it takes
// the oldest one away and that view goes blank. So a view gives its context back when it is
// scrolled away, and takes a new one when it comes back. "Shown" means: within `margin` of the
// viewport (IntersectionObserver) and laid out at all: a view in a hidden JupyterLab tab has no
// layout (zero size, offsetParent null), which a ResizeObserver notices.
//
// watchVisibility(element, { show, hide, margin }) calls show() or hide() on each change (show()
// once at the start if the element is shown then) and returns a function that stops watching.
// Without IntersectionObserver (an old browser, jsdom) the element counts as always shown.

function laidOut(element) {
  if (!element.isConnected || element.offsetParent === null) return false;
  if (element.clientWidth === 0 || element.clientHeight === 0) return false;
  const box = element.getBoundingClientRect(); // zero under a scale(0) transform
  return box.width > 0 && box.height > 0;
}

export function watchVisibility(element, { show, hide, margin = "200px 0px" }) {
  if (typeof IntersectionObserver === "undefined") {
    show();
    return () => {};
  }
  let intersecting = false;
  let shown = false;
  const settle = () => {
    const now = intersecting && laidOut(element);
    if (now === shown) return;
    shown = now;
    if (now) show(); else hide();
  };
  const crossing = new IntersectionObserver((entries) => {
    for (const entry of entries) intersecting = entry.isIntersecting;
    settle();
  }, { rootMargin: margin });
  crossing.observe(element);
  const sizing = typeof ResizeObserver !== "undefined" ? new ResizeObserver(settle) : null;
  if (sizing) sizing.observe(element);
  return () => {
    crossing.disconnect();
    if (sizing) sizing.disconnect();
  };
}
