// prt-test: +W160 +H120
// tests: object{} reuse of #declare'd shapes — untextured declared object textured at use, textured object overridden, nested declared CSG, declared then transformed
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6.5> look_at <0, 0.7, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.7 } }
#declare Bead = sphere { 0, 0.35 }
#declare RedBead = object { Bead pigment { rgb <0.9, 0.2, 0.2> } }
#declare Stack = union {
  object { RedBead translate y*0.35 }
  object { Bead translate y*0.95 pigment { rgb <0.2, 0.5, 0.9> } }
  object { RedBead scale 0.6 translate y*1.45 }
}
#declare Unused = sphere { 0, 100 pigment { rgb 0 } }
object { Stack translate x*-2 }
object { Stack rotate z*-20 translate x*0 }
object { Stack scale <1.3, 0.8, 1.3> translate x*2 pigment { rgb <0.3, 0.85, 0.3> } }
object { Bead translate <-1, 0.35, -1.5> pigment { rgb <1, 0.9, 0.2> } }
object { RedBead translate <1, 0.35, -1.5> finish { phong 0.8 } }
