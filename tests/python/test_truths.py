# The library's numbers through the module, against independent truth:
# Theorem 1 against Monte Carlo, and the evaluator against OpenCASCADE's
# own reading of the same files (occt_probe).
import json
import subprocess

import numpy as np
import pytest

import silimp
from conftest import BINARY, SHARED, shared_file


def test_theorem_one_agrees_with_monte_carlo():
    assert "torus" in silimp.builtin_surfaces()
    levels = silimp.compare("torus", [8, 16, 32], monte_carlo=20000, seed=5)
    assert [l["n"] for l in levels] == [8, 16, 32]
    for l in levels:
        # the largest |z| of a few hundred standard normals
        assert l["edge_max_z"] is not None and l["edge_max_z"] < 4.5
    assert levels[2]["order"] > 0.8
    assert levels[2]["mean_error"] < levels[0]["mean_error"]


def occt_reference(path, unit, uvs):
    text = "".join(f"{u!r} {v!r}\n" for u, v in uvs)
    out = subprocess.run([str(BINARY / "tests" / "occt_probe"), str(path), unit], input=text, capture_output=True,
                         text=True, check=True).stdout
    return [np.array(json.loads(line)["faces"]) for line in out.splitlines()]


def probe_against_occt(path, samples=3, max_faces=60):
    scene = silimp.load(path)
    lo, hi = scene.bounds
    scale = float(np.linalg.norm(hi - lo))
    queries = []
    for o, info in enumerate(scene.objects):
        for f in range(min(info.faces, max_faces)):
            u0, u1, v0, v1 = silimp.face_domain(scene, o, f)
            for i in range(samples):
                for j in range(samples):
                    queries.append((o, f, u0 + (u1 - u0) * (i + 0.5) / samples, v0 + (v1 - v0) * (j + 0.5) / samples))
    assert queries, f"{path}: no faces"
    reference = occt_reference(path, scene.unit, [(u, v) for _, _, u, v in queries])
    assert len(reference) == len(queries)
    checked = 0
    for (o, f, u, v), faces in zip(queries, reference):
        s = silimp.probe(scene, o, f, u, v)
        mine = np.concatenate([s["p"], s["su"], s["sv"]])
        # The OCCT face with the same (u, v) parametrisation: the one that agrees best.
        k = int(np.argmin(np.abs(faces - mine).max(axis=1)))
        p, su, sv = faces[k][:3], faces[k][3:6], faces[k][6:]
        d = max(np.linalg.norm(su), np.linalg.norm(sv), 1e-300)
        assert np.linalg.norm(s["p"] - p) <= 1e-9 * scale, (path, o, f, u, v)
        assert np.linalg.norm(s["su"] - su) <= 1e-7 * d and np.linalg.norm(s["sv"] - sv) <= 1e-7 * d, (path, f, u, v)
        cross = np.cross(su, sv)
        if not s["degenerate"] and np.linalg.norm(cross) > 1e-8 * d * d:
            assert np.linalg.norm(s["n"] - cross / np.linalg.norm(cross)) < 1e-7, (path, f, u, v)
            checked += 1
    assert checked >= len(queries) // 2, f"{path}: {checked} of {len(queries)} points had a normal"


def test_probe_agrees_with_occt_on_the_dinner_scene(dinner_step):
    probe_against_occt(dinner_step)


# Every STEP and IGES file of the shared data (without it, one case that skips).
SHARED_CAD = sorted(str(p.relative_to(SHARED / "data")) for p in (SHARED / "data" / "cad").glob("*/*")
                    if p.suffix.lower() in (".step", ".stp", ".igs", ".iges")) or ["cad/step/linkrods.step"]


@pytest.mark.parametrize("relative", SHARED_CAD)
def test_probe_agrees_with_occt_on_shared_files(relative):
    probe_against_occt(shared_file(relative), samples=2)


def test_probe_partials_of_the_normal_are_its_derivatives(dinner_step):
    # N_u, N_v against central differences of N itself (paper §2.2).
    scene = silimp.load(dinner_step)
    for f in range(0, scene.objects[0].faces, 5):
        u0, u1, v0, v1 = silimp.face_domain(scene, 0, f)
        u, v = 0.4 * u0 + 0.6 * u1, 0.7 * v0 + 0.3 * v1
        s = silimp.probe(scene, 0, f, u, v)
        if s["degenerate"]:
            continue
        h = 1e-6
        for axis, key, span in ((0, "nu", u1 - u0), (1, "nv", v1 - v0)):
            step = h * span
            a = silimp.probe(scene, 0, f, u + step * (axis == 0), v + step * (axis == 1))["n"]
            b = silimp.probe(scene, 0, f, u - step * (axis == 0), v - step * (axis == 1))["n"]
            numeric = (a - b) / (2 * step)
            assert np.linalg.norm(s[key] - numeric) <= 1e-4 * max(1.0, np.linalg.norm(numeric)), (f, key)
