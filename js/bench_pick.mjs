// How long one pick takes without a bounding-volume hierarchy: three.js's Raycaster against a
// torus of 20k, 100k and 200k vertices, the bounding volumes rebuilt each time (as after a drag
// update, when widget.js drops them). A pick runs once per mouse press, not per move.
// Run: node js/bench_pick.mjs   (after npm --prefix js ci)
import * as THREE from "three";

for (const n of [100, 224, 316]) {
  const geometry = new THREE.TorusGeometry(1, 0.3, n, 2 * n);
  const mesh = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial());
  const camera = new THREE.PerspectiveCamera(40, 1.5, 0.1, 100);
  camera.position.set(0, 0, 5);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  const raycaster = new THREE.Raycaster();
  const times = [];
  for (let k = 0; k < 21; k++) {
    geometry.boundingSphere = null;
    geometry.boundingBox = null;
    const t0 = performance.now();
    raycaster.setFromCamera(new THREE.Vector2(0.4, 0.3 * (k / 20 - 0.5)), camera);
    raycaster.intersectObject(mesh, false);
    times.push(performance.now() - t0);
  }
  times.sort((a, b) => a - b);
  const vertices = geometry.attributes.position.count;
  const faces = geometry.index.count / 3;
  console.log(`${vertices} vertices, ${faces} faces: pick median ${times[10].toFixed(1)} ms, worst ${times[20].toFixed(1)} ms`);
}
