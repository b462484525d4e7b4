"""Benchmark: the resident memory a lesson's kernel holds after Run All.

Each lesson notebook runs top to bottom in a fresh kernel (``nbclient``, as a student's Run
All), with the environment the saved notebooks are made in (off-screen pyvista, the static
backend, matplotlib's Agg). After the last cell, the kernel's resident set size (RSS, what
the kernel process holds in RAM, shared libraries included: ``psutil``'s ``rss``) is read
from outside the kernel, with its USS (the part no other process shares, freed when the
kernel stops), then the kernel is shut down. The notebooks on disk are not changed.

Prints one line per lesson and the sum over the lessons run: the memory a student needs
when every lesson stays open in its own tab. The course's budget is 400 MB per lesson.

Run with ``python benchmarks/bench_memory.py`` (all ten lessons) or name some:
``python benchmarks/bench_memory.py 05 08 10``; ``--cells`` also prints the RSS after each
code cell. One run takes a few minutes; on a shared
machine the figures vary by some tens of MB from run to run (library caches, allocator).
"""

import os
import sys
import time
from pathlib import Path

import nbformat
import psutil
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"

#: The budget per lesson kernel, in MB (10^6 bytes).
BUDGET_MB = 400

ENVIRONMENT = {
    "PYVISTA_OFF_SCREEN": "true",
    "PYVISTA_JUPYTER_BACKEND": "static",
    "VTK_DEFAULT_OPENGL_WINDOW": "vtkEGLRenderWindow",
    "MPLBACKEND": "Agg",
}


def lessons(selected=()):
    """The lesson notebooks, in order; ``selected`` keeps those whose name starts with one."""
    paths = sorted(NOTEBOOKS.glob("[0-9][0-9]_*.ipynb"))
    if selected:
        paths = [p for p in paths if any(p.name.startswith(s) for s in selected)]
    return paths


def kernel_rss(path, per_cell=False):
    """(RSS, USS in bytes after Run All, seconds) for one notebook in a fresh kernel; ``per_cell``
    prints the RSS after each code cell (to find where a lesson's memory goes)."""
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(nb, timeout=600, kernel_name="python3",
                            resources={"metadata": {"path": str(path.parent)}})
    start = time.perf_counter()
    with client.setup_kernel():  # the kernel stays up until the block ends
        process = None
        for index, cell in enumerate(nb.cells):
            client.execute_cell(cell, index)
            if process is None:
                process = psutil.Process(client.km.provisioner.process.pid)
            if per_cell and cell.cell_type == "code":
                print(f"    cell {index:>3} ({cell.get('id', '')}): "
                      f"{process.memory_info().rss / 1e6:.0f} MB", flush=True)
        seconds = time.perf_counter() - start
        full = process.memory_full_info()
    return full.rss, full.uss, seconds


def main(selected=(), per_cell=False):
    os.environ.update(ENVIRONMENT)
    os.environ["PYTHONPATH"] = os.pathsep.join(
        [str(ROOT)] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p])
    total = total_uss = 0
    print(f"{'lesson':<36} {'RSS after Run All':>18} {'of it USS':>10} {'run':>8}  "
          f"budget {BUDGET_MB} MB (RSS)")
    for path in lessons(selected):
        rss, uss, seconds = kernel_rss(path, per_cell)
        total += rss
        total_uss += uss
        mb = rss / 1e6
        print(f"{path.name:<36} {mb:>15.0f} MB {uss / 1e6:>7.0f} MB {seconds:>6.1f} s  "
              f"{'within' if mb <= BUDGET_MB else 'OVER'}", flush=True)
    print(f"{'sum':<36} {total / 1e6:>15.0f} MB {total_uss / 1e6:>7.0f} MB")


if __name__ == "__main__":
    arguments = sys.argv[1:]
    main(tuple(a for a in arguments if a != "--cells"), per_cell="--cells" in arguments)
