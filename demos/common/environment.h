// The surroundings the reflective spheres of glshim-textures mirror, made in
// code: a sky with a sun, a ring of coloured pillars on the horizon and a
// checkered ground, as a colour for every direction; and the two ways GL 1.x
// stores such a thing as a texture. No GL here.
#pragma once
#include <glm/glm.hpp>

#include "procedural.h"

namespace glshim_demo {

// The colour seen along the (unit) direction d: y up; the ground is the
// plane y = -1, the pillars stand on a circle of radius 8 around the origin.
glm::vec3 environment(const glm::vec3& d);

// A sphere map (GL 1.5 section 2.11.4, GL_SPHERE_MAP): the environment as a
// mirrored ball shows it to a viewer looking down -z (eye space = the
// environment's space). Texel (s, t) is the ball's normal n = (2s-1, 2t-1,
// sqrt(1 - ...)); it shows the direction the view (0, 0, -1) is reflected to,
// r = (2 nz nx, 2 nz ny, 2 nz^2 - 1); outside the disc the colour of the
// ball's rim (the direction straight behind the ball).
Image sphere_map_image(int size);

// Face `face` (0..5: +X, -X, +Y, -Y, +Z, -Z, the order of
// GL_TEXTURE_CUBE_MAP_POSITIVE_X + face) of a cube map of the environment:
// texel (s, t) shows the direction that table 3.19 of GL 1.5 (section 3.8.6)
// maps to (s, t) on that face.
Image cube_face_image(int face, int size);

}  // namespace glshim_demo
