// Tests: CSG difference: a sphere with a spherical bite and a hemisphere (sphere minus a plane), with a differently textured cutter.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 2.9, -5.6> look_at <0, 0.9, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
light_source { <4.1, 3.3, -3.2> rgb 0.3 }
difference {
  sphere { <-1.3, 1, 0>, 1 pigment { rgb <0.9, 0.8, 0.3> } }
  sphere { <-1.9, 1.5, -0.6>, 0.75 pigment { rgb <0.9, 0.1, 0.1> } }
}
difference {
  sphere { <1.3, 1, 0>, 1 }
  plane { <-0.3, -1, 0.4>, -1.1 }
  pigment { rgb <0.3, 0.8, 0.5> } finish { specular 0.5 }
}
plane { y, 0 pigment { checker rgb 0.85 rgb 0.35 scale 0.77 translate <0.13, 0, 0.29> } }
