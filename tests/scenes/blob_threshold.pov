// prt-test: +W160 +H120 -A
// blob: one pair of components at thresholds 0.1, 0.5 and 0.9 (a declared blob copied)
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -9> look_at <0, 0, 0> angle 45 }
light_source { <-10, 20, -15> color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }
#macro Pair(T)
  blob {
    threshold T
    sphere { <0, 0.7, 0>, 1.1, 1 }
    sphere { <0, -0.7, 0>, 1.1, 1 }
    pigment { color rgb <0.4, 0.5, 1> }
  }
#end
object { Pair(0.1) translate -2.6*x }
object { Pair(0.5) }
#declare B = Pair(0.9)
object { B translate 2.6*x }
