"""A tour of the Python module, cell by cell as in a notebook (docs/python.md).
    python3 examples/python/tour.py [INPUT] [OUT_FOLDER]"""
import sys
import pathlib

import numpy as np

import silimp

# %% Load a file (any `silimp render` input) with a style, and look at it.
here = pathlib.Path(__file__).resolve().parents[2]
path = sys.argv[1] if len(sys.argv) > 1 else here / "scenes" / "dinner" / "dinner.step"
out = pathlib.Path(sys.argv[2] if len(sys.argv) > 2 else ".")
scene = silimp.load(path, style={"preset": "illustration", "seed": 3})
print(f"{scene.path}: {scene.face_count} faces in {len(scene.objects)} objects, unit {scene.unit or 'none'}")

# %% Prepare once, draw from several views.
renderer = silimp.Renderer(scene)
for k, direction in enumerate([(-1, -1, -1), (1, -0.5, -0.8), (0.2, -1, -0.3)]):
    drawing = renderer.render(silimp.Camera(direction=direction, width=640, height=480))
    drawing.save(str(out / f"tour-{k}.svg"))
    print(f"tour-{k}.svg: {len(drawing.lines())} visible lines, {drawing.stats['milliseconds']:.0f} ms")

# %% In a notebook the drawing shows itself (_repr_svg_); png() gives the bytes.
png = drawing.png()
print(f"PNG in memory: {len(png)} bytes")

# %% The importance maps are numpy arrays: which faces hold silhouettes from most views?
maps = renderer.importance_maps()
ranked = sorted(maps, key=lambda m: float(np.median(m["raw"][m["raw"] > 0])) if (m["raw"] > 0).any() else 0.0)
for m in ranked[-3:]:
    texels = m["raw"][m["raw"] > 0]
    print(f"face {m['face']}: {m['values'].shape} texels, the median one holds a silhouette from "
          f"{100 * float(np.median(texels)):.3f} % of view directions")
best = ranked[-1]

# %% The evaluator: S, its derivatives, N and its partials, the curvatures.
u0, u1, v0, v1 = silimp.face_domain(scene, best["object"], best["face"])
s = silimp.probe(scene, best["object"], best["face"], (u0 + u1) / 2, (v0 + v1) / 2)
print("N =", np.round(s["n"], 4), "k1, k2 =", round(s["k1"], 4), round(s["k2"], 4))

# %% A mesh from arrays: an octahedron, drawn to a PNG.
v = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=float)
f = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
silimp.render(silimp.Scene.from_mesh(v, f, "octahedron"), silimp.Camera(direction=(-1, -0.7, -0.4), width=300,
                                                                        height=300), out / "octahedron.png")

# %% Theorem 1 on tessellations of a torus, against the analytic importance and random views.
for level in silimp.compare("torus", [8, 16, 32], monte_carlo=2000):
    print(f"n={level['n']:3d}  mean error {level['mean_error']:.4f}  max |z| {level['edge_max_z']:.2f}")
