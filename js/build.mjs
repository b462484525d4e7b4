// Bundle src/widget.js and three.js into one ES module inside the Python package, and write a
// stamp beside it: the SHA-256 of the bundle, of the lock file and of every source file, so that
// tests/test_view3d.py can tell (without node or the network) that the committed bundle is the
// one this build makes from these sources and this lock file.
//
//   cd js && npm ci && npm run build        (or: npm --prefix js ci && npm --prefix js run build)
//   node build.mjs --outdir DIR             (build elsewhere: the test compares the two)
import { build } from "esbuild";
import { createHash } from "node:crypto";
import { readFileSync, writeFileSync, readdirSync, mkdirSync } from "node:fs";
import { dirname, join, relative } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const k = args.indexOf("--outdir");
const outdir = k >= 0 ? args[k + 1] : join(here, "..", "geolab", "viz", "view3d", "vendor");
mkdirSync(outdir, { recursive: true });
const outfile = join(outdir, "widget.js");

await build({
  entryPoints: [join(here, "src", "widget.js")],
  bundle: true,
  format: "esm",
  minify: true,
  legalComments: "eof",      // three.js's MIT notice stays in the bundle
  target: ["es2020"],
  outfile,
  logLevel: "warning",
});

const sha = (path) => createHash("sha256").update(readFileSync(path)).digest("hex");
const sources = readdirSync(join(here, "src")).sort().map((name) => join(here, "src", name));
const stamp = {
  bundle: sha(outfile),
  "package-lock.json": sha(join(here, "package-lock.json")),
  "build.mjs": sha(join(here, "build.mjs")),
  sources: Object.fromEntries(sources.map((p) => [relative(here, p), sha(p)])),
  node: process.version,
};
writeFileSync(join(outdir, "widget.stamp.json"), JSON.stringify(stamp, null, 2) + "\n");
console.log(`wrote ${outfile} (${readFileSync(outfile).length} bytes)`);
