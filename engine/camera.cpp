#include "engine/camera.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <sstream>
#include <stdexcept>

#include "util/file_util.h"

namespace ql {
namespace {

constexpr float kMaxPitch = 1.5533f; // 89 degrees

// Rotation taking +y (the internal up) to the chosen up axis.
glm::mat3 upBasis(int upAxis) {
  if (upAxis == 2) return glm::mat3(glm::vec3(0, 1, 0), glm::vec3(0, 0, 1), glm::vec3(1, 0, 0)); // y->z
  if (upAxis == 0) return glm::mat3(glm::vec3(0, 0, 1), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)); // y->x
  return glm::mat3(1.0f);
}

glm::vec3 direction(float yaw, float pitch, int upAxis) {
  glm::vec3 d(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
  return upBasis(upAxis) * d;
}

} // namespace

glm::vec3 Camera::eye() const {
  return target + distance * direction(yaw, pitch, upAxis);
}

glm::mat4 Camera::view() const {
  glm::vec3 up = upBasis(upAxis) * glm::vec3(0, 1, 0);
  return glm::lookAt(eye(), target, up);
}

void Camera::nearFar(float& zNear, float& zFar) const {
  float centreDistance = glm::length(eye() - sceneCenter);
  float r = std::max(sceneRadius, 1e-6f);
  zFar = centreDistance + 1.5f * r;
  zNear = std::max(centreDistance - 1.5f * r, zFar * 1e-4f);
}

glm::mat4 Camera::projection(float aspect) const {
  float zNear, zFar;
  nearFar(zNear, zFar);
  aspect = std::max(aspect, 1e-4f);
  if (orthographic) {
    float h = distance * std::tan(0.5f * fovY);
    return glm::ortho(-h * aspect, h * aspect, -h, h, zNear, zFar);
  }
  return glm::perspective(fovY, aspect, zNear, zFar);
}

void Camera::orbit(float dx, float dy, float pixelsPerRadian) {
  yaw -= dx / pixelsPerRadian;
  pitch = std::clamp(pitch + dy / pixelsPerRadian, -kMaxPitch, kMaxPitch);
  yaw = std::remainder(yaw, 2.0f * float(M_PI));
}

void Camera::pan(float dx, float dy, float heightPixels) {
  glm::mat4 v = view();
  glm::vec3 right(v[0][0], v[1][0], v[2][0]);
  glm::vec3 up(v[0][1], v[1][1], v[2][1]);
  float worldPerPixel = 2.0f * distance * std::tan(0.5f * fovY) / std::max(heightPixels, 1.0f);
  target += (-dx * right + dy * up) * worldPerPixel;
}

void Camera::zoom(float factor) {
  float r = std::max(sceneRadius, 1e-6f);
  distance = std::clamp(distance * factor, 0.01f * r, 100.0f * r);
}

void Camera::fit(const glm::vec3& center, float radius) {
  sceneCenter = center;
  sceneRadius = std::max(radius, 1e-6f);
  target = center;
  distance = 1.08f * sceneRadius / std::sin(0.5f * fovY);
}

void Camera::fitPoints(const std::vector<glm::vec3>& points, float aspect, float margin) {
  if (points.empty()) return;
  glm::vec3 lo = points[0], hi = points[0];
  for (const glm::vec3& p : points)
    lo = glm::min(lo, p), hi = glm::max(hi, p);
  sceneCenter = 0.5f * (lo + hi);
  sceneRadius = std::max(0.5f * glm::length(hi - lo), 1e-6f);
  target = sceneCenter;
  const glm::vec3 back = direction(yaw, pitch, upAxis); // from the target towards the eye
  const glm::vec3 up0 = upBasis(upAxis) * glm::vec3(0, 1, 0);
  const glm::vec3 right = glm::normalize(glm::cross(up0, back));
  const glm::vec3 up = glm::cross(back, right);
  const float ty = std::tan(0.5f * fovY), tx = ty * std::max(aspect, 1e-4f);
  float need = 0, halfHeight = 0;
  for (const glm::vec3& p : points) {
    glm::vec3 o = p - target;
    float x = std::fabs(glm::dot(o, right)), y = std::fabs(glm::dot(o, up)), z = glm::dot(o, back);
    need = std::max(need, z + std::max(x / tx, y / ty));
    halfHeight = std::max(halfHeight, std::max(y, x / std::max(aspect, 1e-4f)));
  }
  distance = orthographic ? margin * halfHeight / ty : margin * need;
  distance = std::max(distance, 1e-3f * sceneRadius);
}

void Camera::framePoints(const std::vector<glm::vec3>& points, float aspect, float margin) {
  if (points.empty()) return;
  aspect = std::max(aspect, 1e-4f);
  margin = std::max(margin, 1.0f);
  const glm::vec3 back = direction(yaw, pitch, upAxis); // from the target towards the eye
  const glm::vec3 up0 = upBasis(upAxis) * glm::vec3(0, 1, 0);
  const glm::vec3 right = glm::normalize(glm::cross(up0, back));
  const glm::vec3 up = glm::cross(back, right);
  const float ty = std::tan(0.5f * fovY), tx = ty * aspect;
  glm::vec3 lo = points[0], hi = points[0];
  for (const glm::vec3& p : points)
    lo = glm::min(lo, p), hi = glm::max(hi, p);
  target = 0.5f * (lo + hi);
  const float minDistance = 1e-3f * std::max(0.5f * glm::length(hi - lo), 1e-6f);
  if (orthographic) { // exact: centre the box of the view-plane coordinates
    float x0 = 1e30f, x1 = -1e30f, y0 = 1e30f, y1 = -1e30f;
    for (const glm::vec3& p : points) {
      const float x = glm::dot(p - target, right), y = glm::dot(p - target, up);
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
    target += 0.5f * (x0 + x1) * right + 0.5f * (y0 + y1) * up;
    const float halfHeight = std::max(0.5f * (y1 - y0), 0.5f * (x1 - x0) / aspect);
    distance = std::max(margin * halfHeight / ty, minDistance);
    return;
  }
  // Perspective: the nearest eye that holds every point within the shrunk frustum, then the target moved by the
  // offset of the projected box's centre (at the target's depth); a few rounds make the offset negligible.
  auto fitDistance = [&]() {
    float need = 0;
    for (const glm::vec3& p : points) {
      const glm::vec3 o = p - target;
      const float x = std::fabs(glm::dot(o, right)), y = std::fabs(glm::dot(o, up));
      need = std::max(need, glm::dot(o, back) + margin * std::max(x / tx, y / ty));
    }
    distance = std::max(need, minDistance);
  };
  for (int round = 0; round < 12; ++round) {
    fitDistance();
    float u0 = 1e30f, u1 = -1e30f, v0 = 1e30f, v1 = -1e30f;
    for (const glm::vec3& p : points) {
      const glm::vec3 o = p - target;
      const float depth = std::max(distance - glm::dot(o, back), 1e-12f);
      const float u = glm::dot(o, right) / (depth * tx), v = glm::dot(o, up) / (depth * ty);
      u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
    }
    const float cu = 0.5f * (u0 + u1), cv = 0.5f * (v0 + v1);
    if (std::fabs(cu) < 1e-3f && std::fabs(cv) < 1e-3f) break;
    target += (cu * tx * distance) * right + (cv * ty * distance) * up;
  }
  fitDistance();
}

void Camera::setDirection(const glm::vec3& towardsEye) {
  float len = glm::length(towardsEye);
  if (!(len > 0)) return;
  glm::vec3 d = glm::transpose(upBasis(upAxis)) * (towardsEye / len); // into the internal y-up frame
  pitch = std::clamp(std::asin(std::clamp(d.y, -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
  yaw = std::atan2(d.x, d.z);
}

void Camera::reset() {
  yaw = 0.6f;
  pitch = 0.45f;
  fitScene();
}

std::string Camera::toJson() const {
  char buf[768];
  std::snprintf(buf, sizeof buf,
                "{\n  \"target\": [%.9g, %.9g, %.9g],\n  \"distance\": %.9g,\n  \"yaw\": %.9g,\n  \"pitch\": %.9g,\n"
                "  \"fovY\": %.9g,\n  \"orthographic\": %s,\n  \"upAxis\": %d,\n"
                "  \"sceneCenter\": [%.9g, %.9g, %.9g],\n  \"sceneRadius\": %.9g\n}\n",
                target.x, target.y, target.z, distance, yaw, pitch, fovY, orthographic ? "true" : "false", upAxis,
                sceneCenter.x, sceneCenter.y, sceneCenter.z, sceneRadius);
  return buf;
}

Camera Camera::fromJson(const std::string& text, const Camera& defaults) {
  Camera c = defaults;
  size_t pos = 0;
  auto fail = [](const std::string& key) { throw std::runtime_error("camera: bad value for \"" + key + "\""); };
  while ((pos = text.find('"', pos)) != std::string::npos) {
    size_t end = text.find('"', pos + 1);
    if (end == std::string::npos) break;
    std::string key = text.substr(pos + 1, end - pos - 1);
    size_t colon = text.find(':', end);
    if (colon == std::string::npos) break;
    size_t valueEnd = text.find_first_of(",}\n", colon);
    if (text.find('[', colon) < valueEnd) valueEnd = text.find(']', colon) + 1;
    std::string value = text.substr(colon + 1, valueEnd - colon - 1);
    pos = valueEnd;
    for (char& ch : value)
      if (ch == '[' || ch == ']' || ch == ',') ch = ' ';
    std::istringstream in(value);
    auto readFloats = [&](float* out, int n) {
      for (int i = 0; i < n; ++i)
        if (!(in >> out[i]) || !std::isfinite(out[i])) fail(key);
    };
    if (key == "target")
      readFloats(&c.target.x, 3);
    else if (key == "sceneCenter")
      readFloats(&c.sceneCenter.x, 3);
    else if (key == "distance")
      readFloats(&c.distance, 1);
    else if (key == "yaw")
      readFloats(&c.yaw, 1);
    else if (key == "pitch")
      readFloats(&c.pitch, 1);
    else if (key == "fovY")
      readFloats(&c.fovY, 1);
    else if (key == "sceneRadius")
      readFloats(&c.sceneRadius, 1);
    else if (key == "upAxis") {
      if (!(in >> c.upAxis) || c.upAxis < 0 || c.upAxis > 2) fail(key);
    } else if (key == "orthographic") {
      std::string word;
      in >> word;
      if (word != "true" && word != "false") fail(key);
      c.orthographic = word == "true";
    }
  }
  if (!(c.distance > 0) || !(c.fovY > 0.01f && c.fovY < 3.0f) || !(c.sceneRadius > 0))
    fail("distance/fovY/sceneRadius");
  c.pitch = std::clamp(c.pitch, -kMaxPitch, kMaxPitch);
  return c;
}

Camera loadCamera(const std::string& path, const Camera& defaults) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read camera file " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return Camera::fromJson(ss.str(), defaults);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

void saveCamera(const std::string& path, const Camera& camera) {
  writeFileAtomically(path, camera.toJson());
}

} // namespace ql
