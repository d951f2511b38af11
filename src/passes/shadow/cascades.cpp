#include "passes/shadow/cascades.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace salamander::passes {

Cascades fitCascades(const CascadeInput& input) {
  Cascades cascades;
  const std::uint32_t count = shared::kCascadeCount;
  const float nearPlane = std::max(input.znear, 1e-3f);
  const float farPlane = std::max(input.shadowDistance, nearPlane * 2.0f);
  const glm::mat4 cameraToWorld = glm::inverse(input.view);
  const float tanHalfY = std::tan(input.yfov * 0.5f);
  const float tanHalfX = tanHalfY * input.aspect;

  // A stable light basis: up is world +Y unless the sun is (nearly) vertical.
  const glm::vec3 towardsSun = glm::normalize(input.towardsSun);
  const glm::vec3 up = std::abs(towardsSun.y) > 0.99f ? glm::vec3(0.0f, 0.0f, 1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  const glm::mat4 lightRotation = glm::lookAt(glm::vec3(0.0f), -towardsSun, up);

  // The scene's extent along the light direction bounds every cascade's depth range.
  float sceneMinimum = -1.0f;
  float sceneMaximum = 1.0f;
  if (input.sceneBounds.valid()) {
    sceneMinimum = 1e30f;
    sceneMaximum = -1e30f;
    for (int corner = 0; corner < 8; ++corner) {
      const glm::vec3 point{corner & 1 ? input.sceneBounds.maximum.x : input.sceneBounds.minimum.x,
                            corner & 2 ? input.sceneBounds.maximum.y : input.sceneBounds.minimum.y,
                            corner & 4 ? input.sceneBounds.maximum.z : input.sceneBounds.minimum.z};
      const float z = (lightRotation * glm::vec4(point, 1.0f)).z;
      sceneMinimum = std::min(sceneMinimum, z);
      sceneMaximum = std::max(sceneMaximum, z);
    }
  }

  float previousSplit = nearPlane;
  for (std::uint32_t cascade = 0; cascade < count; ++cascade) {
    const float fraction = static_cast<float>(cascade + 1) / static_cast<float>(count);
    const float logarithmic = nearPlane * std::pow(farPlane / nearPlane, fraction);
    const float uniform = nearPlane + (farPlane - nearPlane) * fraction;
    const float split = input.splitLambda * logarithmic + (1.0f - input.splitLambda) * uniform;

    // Bounding sphere of the sub-frustum [previousSplit, split]: centred on the view axis at the point
    // equidistant from the near and far corners (the tightest sphere through both corner rings).
    const float cornerSquared = tanHalfX * tanHalfX + tanHalfY * tanHalfY;
    float centerDistance = 0.5f * (previousSplit + split) * (1.0f + cornerSquared);
    centerDistance = std::min(centerDistance, split);
    const float farRadiusSquared = (split - centerDistance) * (split - centerDistance) + split * split * cornerSquared;
    const float nearRadiusSquared =
        (centerDistance - previousSplit) * (centerDistance - previousSplit) + previousSplit * previousSplit * cornerSquared;
    float radius = std::sqrt(std::max(farRadiusSquared, nearRadiusSquared));
    radius = std::ceil(radius * 16.0f) / 16.0f;  // quantized so float noise never changes the texel size
    const glm::vec3 centerWorld = glm::vec3(cameraToWorld * glm::vec4(0.0f, 0.0f, -centerDistance, 1.0f));

    // Snap the centre to the texel grid in light space (to steps of `snap` texels, with that margin added
    // around the sphere: texel = 2 (radius + snap texel) / resolution).
    const float snap = static_cast<float>(std::min(input.cacheSnapTexels, input.resolution / 4));
    const float texel = 2.0f * radius / (static_cast<float>(input.resolution) - 2.0f * snap);
    const float step = std::max(snap, 1.0f) * texel;
    radius += snap * texel;
    glm::vec3 centerLight = glm::vec3(lightRotation * glm::vec4(centerWorld, 1.0f));
    centerLight.x = std::floor(centerLight.x / step) * step;
    centerLight.y = std::floor(centerLight.y / step) * step;
    // Cached: depth too, or the depth range below would follow the camera wherever the sphere reaches past
    // the scene along the light (the margin covers the offset along z as it does across).
    if (snap > 0.0f) centerLight.z = std::floor(centerLight.z / step) * step;

    // Light view looks down -Z: visible z range is [sceneMinimum, sceneMaximum] in light space; the ortho
    // near/far are distances along -Z, so they negate.
    const float zNear = -std::max(sceneMaximum, centerLight.z + radius) - 1.0f;
    const float zFar = -std::min(sceneMinimum, centerLight.z - radius) + 1.0f;
    // y is flipped like the camera's projection so that front faces keep their winding in every pass.
    const glm::mat4 flipY = glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, -1.0f, 1.0f));
    const glm::mat4 projection = flipY * glm::orthoRH_ZO(centerLight.x - radius, centerLight.x + radius, centerLight.y - radius,
                                                 centerLight.y + radius, zNear, zFar);
    cascades.viewProjection[cascade] = projection * lightRotation;
    cascades.splitDistance[cascade] = split;
    cascades.texelWorldSize[cascade] = texel;
    previousSplit = split;
  }
  return cascades;
}

}  // namespace salamander::passes
