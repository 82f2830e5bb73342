// uses_include.pov — needs incdir/include_me.inc through the include path
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "include_me.inc"
camera { location <0, 0, -4> look_at <0, 0, 0> }
sphere { <0, 0, 0>, 1 pigment { color IncColor } finish { ambient 1 diffuse 0 } }
