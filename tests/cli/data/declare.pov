// declare.pov — the sphere's red comes from Declare=Red=... (default 1)
#version 3.7;
global_settings { assumed_gamma 1.0 }
#ifndef (Red) #declare Red = 1; #end
camera { location <0, 0, -4> look_at <0, 0, 0> }
light_source { <5, 5, -5> color rgb <1, 1, 1> }
sphere { <0, 0, 0>, 1 pigment { color rgb <Red, 0, 0> } finish { ambient 1 diffuse 0 } }
