// Edits of a light that keep it valid (unit direction, up orthogonal to it): used by the light
// panel's sliders and by dragging the light in the view.
#pragma once
#include "scene/light.h"

namespace penumbra::ui {

// Azimuth (about +y, from +z towards +x) and elevation (above the horizon) of the light's
// direction, degrees.
glm::vec2 directionAngles(const scene::Light& light);
// Points the light along (azimuth, elevation) in degrees; elevation is clamped to +-90.
void setDirectionAngles(scene::Light& light, glm::vec2 azimuthElevationDeg);
// Sets the direction (any non-zero vector) and re-orthogonalizes up, picking a new up when
// the old one is parallel to the new direction.
void setDirection(scene::Light& light, const glm::vec3& direction);
// Moves the light by (dx, dy) metres along its right and up axes (its own plane).
void moveInPlane(scene::Light& light, float dx, float dy);
// Turns the direction by yaw about world up and pitch about the light's right axis, radians.
void turnLight(scene::Light& light, float yaw, float pitch);

}  // namespace penumbra::ui
