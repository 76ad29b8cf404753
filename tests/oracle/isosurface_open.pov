// Tests: isosurface `open` (the cut shows no container wall), max_trace and all_intersections through a transmitting surface, threshold on a user function with parameters.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 2.4, -4.9> look_at <0, 0.1, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
#declare Blob = function(a, b, c, r) { sqrt(a*a + b*b + c*c) - r }
isosurface {
  function { Blob(x, y, z, 0.8) }
  contained_by { box { <-1, -1, -1>, <1, 0.3, 1> } }
  open
  pigment { rgb <0.9, 0.6, 0.2> }
  finish { ambient 0.2 }
  translate <-1.2, 0.2, 0.4>
}
isosurface {
  function { min(Blob(x - 0.3, y, z, 0.5), Blob(x + 0.3, y, z, 0.5)) }
  contained_by { box { -1, 1 } }
  threshold 0.05
  all_intersections
  pigment { rgbt <0.3, 0.6, 0.9, 0.6> }
  translate <1.0, 0.2, 0>
}
isosurface {
  function { y - 0.15*sin(5*x)*cos(4*z) }
  contained_by { box { <-3, -1, -1>, <3, 0, 3> } }
  max_trace 3
  pigment { rgb <0.5, 0.8, 0.4> }
  translate <0, -0.6, 0.8>
}
