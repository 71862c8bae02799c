// Bounds on scene-file values (docs/scene-format.md, docs/robustness.md "Scene file limits").
// Positions and lengths are bounded so that everything the camera and the lights compute from
// them stays far inside what Embree accepts for a ray (origin and direction components below
// about 1.8e18); counts are bounded so that no setting reaches an allocation or a recursion the
// process cannot afford.
#pragma once

#include <cstddef>
#include <string>

#include <glm/glm.hpp>

namespace tessera {

class JsonObject;
struct CameraDesc;

// |component| of a camera position / look_at / up, a transform's position / look_at, a light's
// position or direction, in scene units.
inline constexpr double kMaxSceneCoordinate = 1e7;
// |scale factor| of a transform and |entry| of a transform matrix.
inline constexpr double kMaxTransformScale = 1e7;
// Camera lens radius ("aperture") and "focus_distance", in scene units.
inline constexpr double kMaxCameraLength = 1e7;
// |component| of the camera's lens "shift", in units of the image's larger side (Blender allows
// ±10 in its UI; beyond about 1e3 the window is so far off axis that its rays are near-parallel
// to the image plane).
inline constexpr double kMaxCameraShift = 100.0;
// render.threads, as the command line's --threads.
inline constexpr int kMaxThreads = 4096;
// Nesting depth of a layer mask's "multiply" chain (the outermost mask is depth 1).
inline constexpr int kMaxMaskDepth = 64;
// |component| of the camera as finally placed (by the scene file, a glTF camera and its node
// transforms, or framing the scene's bounds): Embree refuses ray origins beyond about 1.8e18;
// this leaves room for the lens offset and the distance to the plane of focus.
inline constexpr double kMaxCameraCoordinate = 1e15;
// A file name in a scene (and the scene file's own path): Linux's PATH_MAX.
inline constexpr std::size_t kMaxPathBytes = 4096;

// A bound as messages print it: "1e7", "4096".
std::string boundText(double bound);

// Fails at `key` unless every component of `v` is within +-bound ("<what> must be within
// +-1e7 (...)").
void requireWithin(JsonObject& o, const std::string& key, const glm::vec3& v, double bound);
// The same for one number.
void requireWithin(JsonObject& o, const std::string& key, double v, double bound);

// A file name read from the required string `key`: at most kMaxPathBytes bytes and no NUL
// byte (an error at `key` otherwise, with an excerpt of the name).
std::string requireFileName(JsonObject& o, const std::string& key);

// Why the camera as finally placed cannot be rendered (empty: it can): a position or look_at
// beyond +-kMaxCameraCoordinate or not finite, a field of view outside (0, 180), or a view
// direction and up vector that give no image plane.
std::string cameraProblem(const CameraDesc& camera);

}  // namespace tessera
