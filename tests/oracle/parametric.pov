// Tests: parametric surfaces: a Moebius band in a box container (max_gradient 1, the
// default), a torus written in u and v inside a sphere container with max_gradient 3,
// a wave sheet cut by its container's walls, a rotated, non-uniformly scaled copy, shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.13, 3.1, -7.3> look_at <0.07, 0.31, 0> angle 50 }
light_source { <-6.3, 9.1, -7.7> rgb 1 }
light_source { <5.1, 4.3, -3.9> rgb 0.4 }
plane { y, -1.53 pigment { checker rgb 0.8 rgb 0.35 scale 0.71 } }
#declare Moebius = parametric {
  function { cos(u) + v * cos(u / 2) * cos(u) }
  function { sin(u) + v * cos(u / 2) * sin(u) }
  function { v * sin(u / 2) }
  <0, -0.3>, <2 * pi, 0.3>
  contained_by { box { <-1.33, -1.33, -0.33>, <1.33, 1.33, 0.33> } }
  accuracy 0.01
}
object { Moebius pigment { rgb <1, 0.5, 0.2> } finish { specular 0.4 }
  rotate <60, 20, 0> translate <-2.1, 0.2, 0.6> }
parametric {
  function { (1 + 0.35 * cos(v)) * cos(u) }
  function { 0.35 * sin(v) }
  function { (1 + 0.35 * sin(v)) * sin(u) }
  <0, 0>, <2 * pi, 2 * pi>
  contained_by { sphere { 0, 1.36 } }
  max_gradient 3
  accuracy 0.01
  pigment { rgb <0.3, 0.6, 1> } finish { phong 0.5 }
  rotate <-25, 0, 10> translate <0.9, 0.4, 0.8>
}
parametric {
  function { u }
  function { 0.25 * sin(3 * u) * cos(2 * v) }
  function { v }
  <-1.3, -1.1>, <1.3, 1.1>
  contained_by { box { <-1.03, -1, -0.83>, <1.07, 1, 0.91> } }
  max_gradient 2
  accuracy 0.008
  pigment { rgb <0.4, 0.9, 0.4> }
  scale <0.9, 1.4, 0.7> rotate <-20, 35, 0> translate <2.3, -0.7, -2.1>
}
object { Moebius pigment { rgb <0.9, 0.8, 0.3> } scale <0.5, 0.3, 0.45> rotate 30 * y translate <-0.9, -1.2, -2.4> }
