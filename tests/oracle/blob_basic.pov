// Tests: blob: threshold, sphere components with strength written and omitted, a negative-strength component carving a dent, a cylinder component (with its hemispherical caps), the old `component` syntax, `hierarchy off` and `sturm`.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.13, 4.1, -7.3> look_at <0.07, 0.11, 0> angle 55 }
light_source { <-6.3, 9.1, -7.7> rgb 1 }
light_source { <5.1, 4.3, -3.9> rgb 0.4 }
plane { y, -1.03 pigment { checker rgb 0.8 rgb 0.35 scale 0.71 } }
blob { threshold 0.6
  sphere { <-0.5, 0, 0>, 1.0, 1 }
  sphere { <0.5, 0.1, 0>, 1.0, strength 1 }
  sphere { <0.1, 0.6, -0.3>, 0.7, -1.5 }
  cylinder { <-0.5, -0.5, 0.5>, <0.7, 0.4, 0.8>, 0.5, strength 1.2 }
  pigment { rgb <1, 0.35, 0.2> } translate <-1.8, 0, 1.1> }
blob { threshold 0.3
  cylinder { <-1, 0, 0>, <1, 0, 0>, 0.45, 1 }
  cylinder { <0, -0.6, 0>, <0, 0.8, 0>, 0.45, 1 }
  cylinder { <0, 0, -1>, <0, 0, 1>, 0.45, 1 }
  sphere { 0, 0.5, -0.6 }
  hierarchy off
  pigment { rgb <0.3, 0.8, 0.35> } rotate <20, 35, 0> translate <0.9, 0, 1.4> }
blob { threshold 0.5
  component 1, 0.8, <-0.6, 0.4, -0.3>
  component 1.2, 0.9, <0.3, 0.2, 0.1>
  component -0.8, 0.5, <0.35, 0.75, -0.35>
  sturm
  pigment { rgb <0.35, 0.4, 1> } scale 1.1 translate <-0.6, -0.3, -1.6> }
