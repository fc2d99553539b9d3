# Drawing through the module: the same bytes as the program, arrays without
# copies, meshes from numpy, errors as silimp.Error, and the GIL let go.
import json
import struct
import subprocess
import threading

import numpy as np
import pytest

import silimp


def camera(direction, width, height):
    return silimp.Camera(direction=direction, width=width, height=height)


def test_a_drawing_is_the_programs_for_the_same_view(dinner_step, tmp_path):
    scene = silimp.load(dinner_step, style={"seed": 4, "preset": "technical"})
    drawing = silimp.render(scene, camera((-1, -0.5, -0.8), 300, 220))
    svg, lines = tmp_path / "p.svg", tmp_path / "p.json"
    subprocess.run([silimp.program(), "render", str(dinner_step), "-o", str(svg), "--lines-json", str(lines),
                    "--width", "300", "--height", "220", "--dir", "-1,-0.5,-0.8", "--seed", "4", "--style",
                    "technical", "--quiet"], check=True)
    assert drawing.svg() == svg.read_text()
    assert drawing._repr_svg_() == drawing.svg()
    assert drawing.lines_json() == lines.read_text()
    # lines() holds the same pieces as the lines JSON, as arrays.
    pieces = json.loads(lines.read_text())["strokes"]
    mine = drawing.lines()
    assert len(mine) == len(pieces) > 100
    for a, b in zip(mine, pieces):
        assert a["kind"] == b["type"]
        assert a["points"].shape == (len(b["points2d"]), 2) and a["points3d"].shape == (len(b["points3d"]), 3)
        assert np.allclose(a["points3d"], b["points3d"], rtol=0, atol=1e-6)


def test_picture_bytes_and_saved_files(dinner_step, tmp_path):
    renderer = silimp.Renderer(silimp.load(dinner_step))
    d = renderer.render(camera((0, -1, -0.4), 160, 90))
    png = d.png()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    assert struct.unpack(">II", png[16:24]) == (160, 90)
    assert d.pdf()[:5] == b"%PDF-"
    out = tmp_path / "d.png"
    d.save(str(out))
    assert out.read_bytes() == png
    renderer.render_to(camera((0, -1, -0.4), 160, 90), str(tmp_path / "e.svg"))
    assert (tmp_path / "e.svg").read_text() == d.svg()
    assert d.stats["strokes"] > 0 and d.stats["strokes_cut"] == 0


def test_importance_maps_are_numpy_views(dinner_step):
    renderer = silimp.Renderer(silimp.load(dinner_step))
    maps = renderer.importance_maps()
    assert len(maps) == 40
    for m in maps:
        values, raw = m["values"], m["raw"]
        assert values.ndim == 2 and values.dtype == np.float32
        assert not values.flags.owndata and values.base is not None  # the library's vector, not a copy
        assert values.min() >= 0.0 and values.max() <= 1.0
        assert raw.min() >= 0.0 and raw.max() <= 1.0  # probabilities
    m = max(maps, key=lambda m: float(m["values"].max()))
    j, i = np.unravel_index(int(np.argmax(m["values"])), m["values"].shape)
    u0, u1, v0, v1 = m["domain"]
    h, w = m["values"].shape
    u, v = u0 + (u1 - u0) * (i + 0.5) / w, v0 + (v1 - v0) * (j + 0.5) / h
    assert renderer.importance(m["object"], m["face"], u, v) == pytest.approx(float(m["values"][j, i]), abs=1e-5)


def test_a_mesh_from_numpy_draws_its_outline():
    v = np.array([[x, y, z] for z in (-1, 1) for y, x in ((-1, -1), (-1, 1), (1, 1), (1, -1))], dtype=float)
    f = np.array([[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4],
                  [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7]])
    cube = silimp.Scene.from_mesh(v, f, "cube")
    assert cube.objects[0].triangles == 12
    renderer = silimp.Renderer(cube)
    lines = renderer.render(camera((0, 0, -1), 200, 200)).lines()
    pts = np.concatenate([l["points3d"] for l in lines])
    assert np.allclose(np.abs(pts).max(axis=1), 1.0)  # on the cube
    assert np.allclose(pts[:, :2].min(axis=0), -1.0) and np.allclose(pts[:, :2].max(axis=0), 1.0)
    m = renderer.mesh_importance(0)
    assert m.shape == (12,) and np.allclose(m, m[0])  # every edge turns by a right angle


def test_bad_input_raises_silimp_error_naming_it(dinner_step, tmp_path):
    with pytest.raises(silimp.Error) as e:
        silimp.load(tmp_path / "nothing.step")
    assert e.value.status == 2 and "nothing.step" in str(e.value) and "\n" not in str(e.value)
    scene = silimp.load(dinner_step)
    with pytest.raises(silimp.Error, match="no_such_key") as e:
        scene.set_style('{"no_such_key": 1}')
    assert e.value.status == 2
    with pytest.raises(silimp.Error, match="outside"):
        silimp.probe(scene, 0, 0, 1e9, 0.0)
    with pytest.raises(silimp.Error, match="shape"):
        silimp.Scene.from_mesh(np.zeros((3, 2)), np.zeros((1, 3), dtype=np.int32))
    bad = tmp_path / "x.bmp"
    with pytest.raises(silimp.Error, match="x.bmp") as e:
        silimp.render(scene, camera((1, 1, 1), 64, 64), bad)
    assert e.value.status == 2 and not bad.exists()


def test_rendering_lets_other_python_threads_run(dinner_step):
    renderer = silimp.Renderer(silimp.load(dinner_step), threads=1)
    done = threading.Event()
    ticks = 0

    def draw():
        renderer.render(camera((-1, -1, -1), 1024, 1024))
        done.set()

    worker = threading.Thread(target=draw)
    worker.start()
    while not done.is_set():
        ticks += 1
        done.wait(0.001)
    worker.join()
    assert ticks > 5  # the main thread ran while the render held no GIL
