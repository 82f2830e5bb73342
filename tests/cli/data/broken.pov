// broken.pov — a scene error: the sphere has no radius
#version 3.7;
camera { location <0, 0, -4> look_at <0, 0, 0> }
sphere { <0, 0, 0> pigment { color rgb 1 } }
