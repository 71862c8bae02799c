// The texture sets a scene's materials and layers name ("texture_set", docs/scene-format.md
// "Texture sets"): each scanned once before the materials are parsed, its used files declared
// as scene textures, and the material inputs it fills where the material sets none itself.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/kind_table.h"
#include "tessera/renderer/scene/material.h"
#include "tessera/renderer/scene/scene_desc.h"
#include "tessera/renderer/scene/texture_set.h"

namespace tessera {

// One scanned set and the scene texture name of each kind's chosen file (empty: none).
struct SceneTextureSet {
  TextureSet set;
  std::array<std::string, kTextureMapKindCount> textures;
  const std::string& texture(TextureMapKind kind) const { return textures[static_cast<int>(kind)]; }
};

// Keyed by the set's path as written and the normal convention asked for.
struct SceneTextureSets {
  std::map<std::string, SceneTextureSet> sets;
};

// Scans every "texture_set" of the raw "materials" table (on materials and on their layers),
// prints each set's warnings to stderr, and appends one image TextureDecl per used file
// (named "texture_set:" + the file's path relative to the scene's folder, shared between sets).
// An unreadable or unrecognised set is an InputError at the material's "texture_set".
SceneTextureSets declareTextureSets(const nlohmann::json& materials, const ParseContext& context,
                                    std::vector<TextureDecl>& textures);

// A surface's inputs from the "texture_set" of `o` (a material or a layer), each only where `o`
// gives no key of its own: base_color, roughness (or inverted gloss, or the ORM file's G),
// metallic (or the ORM's B; not for diffuse and conductor), normal_map, bump_map (from the
// height map: with "height": "bump", or "auto" when the set has no normal map). `layer`: `o` is
// a layer ("height": "parallax" is refused there).
void fillSurfaceFromTextureSet(JsonObject& o, const std::string& type, bool layer, SurfaceInputs& s,
                               const SceneTextureSets& sets);

// A material's own inputs from its "texture_set": occlusion (or the ORM's R), alpha (mode mask
// unless "alpha_mode" is given), emission_texture (emission 1 unless "emission" is given),
// parallax (the height map, with "height": "parallax").
void fillMaterialFromTextureSet(JsonObject& o, Material& m, const SceneTextureSets& sets);

}  // namespace tessera
