#pragma once
// The white furnace for render tests: a unit sphere at the origin under
// uniform radiance 1, seen head-on from 4 units away, so that a pixel shows
// the albedo at its view angle.

#include "render/scene.h"

namespace nefbm::test {

inline SceneSpec furnace(int size) {
  SceneSpec s;
  s.name = "furnace";
  s.camera.position = {0, -4, 0};
  s.camera.look_at = {0, 0, 0};
  s.camera.up = {0, 0, 1};
  s.camera.fov_deg = 30;
  s.image = {size, size};
  s.lights.push_back(EnvironmentLight{});
  ObjectSpec o;
  o.shape = SphereObject{{0, 0, 0}, 1.0};
  s.objects.push_back(o);
  return s;
}

}  // namespace nefbm::test
