// prt-test: +W160 +H120 -A
// tests: bounded_by smaller than its object (POV-Ray's Remove_Bounds): the sphere keeps its box cut
// to the bound's box, met along the whole eye ray (its lower front shows: the ray meets the box
// below the plane); its shadow is the whole sphere's (the light's shadow cache), the same here
// whatever POV-Ray's render order
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 6, -4> look_at <0, 0, 0> angle 40 }
light_source { <0.5, 12, 1> rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
sphere { <0, 0.6, 0>, 0.6 pigment { rgb <1,0.6,0.2> } bounded_by { box { <-1, -1, 0.1>, <1, 2, 1> } } }
plane { y, 0 pigment { checker rgb 1 rgb 0.5 scale 0.5 } }
