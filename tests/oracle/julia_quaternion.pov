// Tests: julia_fractal with quaternions: sqr and cube, max_iteration and precision, a slice other than the default, transformed (scaled, rotated) fractals, a glass one (inside test and refraction) and shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 3.1, -6.3> look_at <0.1, 0.2, 0> angle 52 }
light_source { <-4.9, 8.3, -7.1> rgb 1 }
light_source { <6.1, 3.9, -4.7> rgb 0.3 }
plane { y, -1.21 pigment { checker rgb 0.8 rgb 0.4 scale 0.77 } }
julia_fractal { <-0.083, 0.0, -0.83, -0.025> quaternion sqr max_iteration 8 precision 15
  pigment { rgb <0.9, 0.45, 0.3> } finish { phong 0.6 }
  rotate <20, 30, 0> translate <-1.6, 0, 0.5> }
julia_fractal { <-0.03, 0.5, -0.2, -0.5> quaternion cube max_iteration 7 precision 20
  pigment { rgb <0.35, 0.8, 0.45> } finish { phong 0.4 }
  scale 0.9 translate <1.5, 0, 0.6> }
julia_fractal { <0.02, -0.02, 0.8, 0> max_iteration 10 precision 25
  slice <0.2, 0.1, 0, 1>, 0.15
  pigment { rgbf <0.9, 0.95, 1, 0.8> } finish { phong 0.8 } interior { ior 1.4 }
  scale <0.7, 0.6, 0.7> translate <0, -0.3, -1.7> }
