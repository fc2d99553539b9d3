"""silimp: line-art drawings of CAD surfaces and meshes, guided by silhouette importance.

    import silimp
    scene = silimp.load("part.step")
    drawing = silimp.render(scene, silimp.Camera(direction=(-1, -1, -1), width=800, height=600))
    drawing.save("part.svg")

docs/python.md describes every call; the C++ library underneath is docs/api.md.
"""
import json as _json

from ._silimp import (Camera, Drawing, Error, ObjectInfo, Renderer, Scene, __version__, builtin_surfaces,
                      compare, face_domain, probe, program)

__all__ = ["Camera", "Drawing", "Error", "ObjectInfo", "Renderer", "Scene", "__version__", "builtin_surfaces",
           "compare", "face_domain", "load", "probe", "program", "render"]


def load(path, style=None):
    """A scene from any file `silimp render` reads, with an optional style (a dict of scene JSON style keys)."""
    scene = Scene.load(str(path))
    if style:
        scene.set_style(_json.dumps(style))
    return scene


def render(scene, camera=None, path=None, *, threads=0):
    """Draws one view of a scene (its own camera when none is given).

    With a path (.svg, .pdf or .png) the picture is written there atomically and None returned;
    otherwise the Drawing, whose svg(), png() and pdf() give the bytes.
    """
    if isinstance(scene, (str, bytes)) or hasattr(scene, "__fspath__"):
        scene = load(scene)
    renderer = Renderer(scene, threads=threads)
    if path is None:
        return renderer.render(camera)
    renderer.render_to(camera if camera is not None else scene.camera(), str(path))
    return None
