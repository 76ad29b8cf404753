// Tests: [lang] [inc] user functions from math.inc and transforms.inc (even, sind, clamp, adj_range, vtransform) and of the scene's own (select, sum, parameters) placing and colouring spheres; #debug output.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 3.1, -7.1> look_at <0, 0.6, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
#include "math.inc"
#include "transforms.inc"
#declare Wave = function(a, b) { 0.4 + 0.3*sin(a*1.3) + select(b - 2, 0, 0.2, 0.5) }
#declare Tri = function(n) { sum(i, 1, n, i) }
#for (I, 0, 6)
  #declare P = vtransform(<I - 3, Wave(I, I), 0>, transform { rotate <0, 12, 0> translate <0, 0, 0.3> });
  sphere { P, 0.2 + 0.02*Tri(I)/3
    pigment { rgb <even(I), adj_range(clamp(I, 0, 5)/5, 0.2, 0.9), 0.5 + 0.5*sind(I*30)> } }
  #debug concat(vstr(3, P, ",", 0, 4), "\n")
#end
plane { y, 0 pigment { rgb 0.7 } }
