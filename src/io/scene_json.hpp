// The scene file (JSON; schema docs/scene.schema.json, guide docs/scenes.md):
// objects with transforms and options, camera, lights, style, output size.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <string>

#include "scene/scene.hpp"

namespace silimp {

// Parses a scene file; object files are resolved relative to the scene's
// folder and loaded. Throws InputError "<path>: <problem>".
Scene readSceneFile(const std::string& path);
Scene parseScene(const std::string& text, const std::string& path);

// Lays a scene file's "camera", "lights", "style" and "output" keys, given
// as an object (no other key), over a loaded scene, checked as in a scene
// file. Throws InputError "<key>: <problem>"; `scene` is then partly changed.
void applySceneSettings(const nlohmann::json& settings, Scene& scene);

// Lays the keys of a scene's "style" object, given as JSON text, over `style`.
// Throws InputError "style: <problem>"; `style` is then partly changed.
void applyStyleJson(const std::string& text, Style& style);

// Lays a scene's "camera" object, given as JSON text, over `camera`.
// Throws InputError "<where>: <problem>".
void applyCameraJson(const std::string& text, CameraSpec& camera, const std::string& where);
void applyCameraJson(const nlohmann::json& camera, CameraSpec& spec, const std::string& where);

// True for JSON whose top level has "objects" (a scene) rather than "faces".
bool looksLikeSceneJson(const std::string& head);

}  // namespace silimp
