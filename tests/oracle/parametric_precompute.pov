// Tests: parametric with precompute (the bounds of the first levels of the split kept for the
// named coordinates: all three, only x and z), a coarse accuracy, a reversed (u, v) rectangle,
// functions calling a declared function, and a container sphere off the origin.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.13, 3.1, -7.3> look_at <0.07, 0.31, 0> angle 50 }
light_source { <-6.3, 9.1, -7.7> rgb 1 }
light_source { <5.1, 4.3, -3.9> rgb 0.4 }
plane { y, -1.53 pigment { checker rgb 0.8 rgb 0.35 scale 0.71 } }
#declare R = function(a, b) { 0.6 + 0.25 * sin(3 * a) * sin(2 * b) }
parametric {
  function { R(u, v) * sin(v) * cos(u) }
  function { R(u, v) * cos(v) }
  function { R(u, v) * sin(v) * sin(u) }
  <2 * pi, pi>, <0, 0>
  contained_by { box { <-1, -1, -1>, <1, 1, 1> } }
  max_gradient 2.5
  accuracy 0.01
  precompute 12, x, y, z
  pigment { rgb <1, 0.45, 0.25> } finish { phong 0.4 }
  scale 1.3 translate <-1.9, 0.2, 0.4>
}
parametric {
  function { u * v * sin(15 * v) }
  function { v }
  function { u * v * cos(15 * v) }
  <0, 0>, <1, 1>
  contained_by { box { <-1, -1, -1>, <1, 1, 1> } }
  accuracy 0.01
  precompute 15 x,, z
  pigment { rgb <0.3, 0.6, 1> }
  rotate 180 * x scale 1.2 translate <0.8, 0.6, 0.3>
}
parametric {
  function { 0.8 * cos(u) }
  function { v }
  function { 0.8 * sin(u) + 0.15 * sin(6 * v) }
  <0, -0.8>, <pi, 0.8>
  contained_by { sphere { <0.1, 0, 0.05>, 1.1 } }
  accuracy 0.01
  precompute 8 y
  pigment { rgb <0.4, 0.9, 0.4> }
  rotate <0, -30, 0> translate <2.5, -0.6, -2.0>
}
