// The public API of silimp (docs/api.md): load a scene, prepare it, draw it
// from any view to SVG, PDF or PNG (files or memory), and read its
// importance, strokes and surface data.
#pragma once

#include "silimp/error.hpp"
#include "silimp/geometry.hpp"
#include "silimp/library.hpp"
#include "silimp/render.hpp"
#include "silimp/scene.hpp"
