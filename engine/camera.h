// Turntable camera: orbit round a target about an up axis, pan, zoom, fit to a bounding sphere, perspective or
// orthographic; near/far follow the bounding radius and the distance. Saved and loaded as a small JSON text.
#pragma once
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace ql {

struct Camera {
  glm::vec3 target{0, 0, 0};      // orbit centre
  float distance = 3;             // eye to target
  float yaw = 0.6f;               // radians about the up axis
  float pitch = 0.45f;            // radians above the horizon, within (-pi/2, pi/2)
  float fovY = 0.7f;              // vertical field of view in radians (perspective)
  bool orthographic = false;      // orthographic projection (height = the view height at the target)
  int upAxis = 1;                 // 0: +x, 1: +y, 2: +z
  glm::vec3 sceneCenter{0, 0, 0}; // bounding sphere of the scene, for near/far and fit
  float sceneRadius = 1;

  // Eye position in world space.
  glm::vec3 eye() const;
  // World-to-view matrix.
  glm::mat4 view() const;
  // Projection for the given aspect ratio (width / height), near/far enclosing the scene sphere.
  glm::mat4 projection(float aspect) const;
  // Near and far distances used by projection().
  void nearFar(float& zNear, float& zFar) const;

  // Rotates by mouse motion (pixels) with `pixelsPerRadian` sensitivity.
  void orbit(float dxPixels, float dyPixels, float pixelsPerRadian = 300.f);
  // Moves the target in the view plane by mouse motion (pixels) in a viewport `heightPixels` high.
  void pan(float dxPixels, float dyPixels, float heightPixels);
  // Multiplies the distance by factor (< 1 zooms in), clamped to a sane range of the scene radius.
  void zoom(float factor);
  // Sets the scene sphere and frames it, keeping the direction.
  void fit(const glm::vec3& center, float radius);
  // Frames `points` tightly for the given aspect ratio, keeping the direction (target = their box centre);
  // `margin` > 1 leaves room around them. Also sets the scene sphere from their bounding box.
  void fitPoints(const std::vector<glm::vec3>& points, float aspect, float margin = 1.06f);
  // Frames `points` for the given aspect ratio, keeping the direction: moves the target in the view plane until
  // their projected bounding box is centred in the picture, and the distance until that box fills the picture's
  // tighter side up to 1 / `margin`. The scene sphere is not changed.
  void framePoints(const std::vector<glm::vec3>& points, float aspect, float margin);
  // Turns the camera so that the eye lies in direction `towardsEye` from the target (keeps target and distance).
  void setDirection(const glm::vec3& towardsEye);
  // Frames the scene sphere again, keeping the direction.
  void fitScene() { fit(sceneCenter, sceneRadius); }
  // Home view: default direction, framed.
  void reset();

  // Small JSON object with every field.
  std::string toJson() const;
  // Parses toJson()'s format (unknown keys ignored, missing keys keep their value); throws std::runtime_error
  // naming the key on a malformed value.
  static Camera fromJson(const std::string& text, const Camera& defaults);
};

// Reads a camera file written by saveCamera; throws std::runtime_error with the path on failure.
Camera loadCamera(const std::string& path, const Camera& defaults = Camera());
// Writes the camera as JSON (atomically: temp file + rename); throws std::runtime_error on failure.
void saveCamera(const std::string& path, const Camera& camera);

} // namespace ql
