// Tests: CSG intersection: a lens of two spheres, and a sphere cut by two planes (each child's inside test).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 2.9, -5.6> look_at <0, 0.9, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
light_source { <4.1, 3.3, -3.2> rgb 0.3 }
intersection {
  sphere { <-1.0, 1, 0>, 1 }
  sphere { <-2.1, 1, 0>, 1 }
  pigment { rgb <0.9, 0.5, 0.2> } finish { phong 0.5 }
}
intersection {
  sphere { <1.3, 1, 0>, 1 }
  plane { y, 1.45 }
  plane { <-1, 0, -1>, -0.6 }
  pigment { rgb <0.2, 0.6, 0.9> }
}
plane { y, 0 pigment { checker rgb 0.85 rgb 0.35 scale 0.77 translate <0.13, 0, 0.29> } }
