// Tests: julia_fractal with hypercomplex numbers: sqr, cube (POV-Ray iterates z^2 for it too, with another distance step) and functions of z (cos, exp, pwr) whose inside test starts from (x, y, y); a sliced one; transformed ones; shadows on the floor and on themselves.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 4.9, -9.3> look_at <0.1, 0.1, 0> angle 58 }
light_source { <-4.3, 9.1, -7.9> rgb 1 }
light_source { <6.7, 4.3, -4.1> rgb 0.3 }
plane { y, -1.31 pigment { checker rgb 0.8 rgb 0.4 scale 0.87 } }
julia_fractal { <0.2, 0.1, 0.59, -0.2> hypercomplex sqr max_iteration 7 precision 20
  pigment { rgb <0.8, 0.65, 0.85> } finish { phong 0.7 }
  translate <-2.3, 0, 1.2> }
julia_fractal { <0.33, 0.54, 0.52, 0.32> hypercomplex cube max_iteration 6 precision 20
  pigment { rgb <0.35, 0.75, 0.95> }
  rotate 25*y translate <0.1, 0, 1.4> }
julia_fractal { <0.3, 0.1, 0.2, 0> hypercomplex cos max_iteration 4 precision 15
  pigment { rgb <0.9, 0.4, 0.35> }
  scale 0.6 translate <2.4, -0.2, 1.1> }
julia_fractal { <0.2, 0.1, 0.1, 0> hypercomplex exp max_iteration 6 precision 15
  slice <0, 0, 0.3, 1>, 0.1
  pigment { rgb <0.45, 0.9, 0.45> }
  scale 0.6 rotate -30*y translate <0.2, -0.3, -1.7> }
julia_fractal { <0.1, 0.3, 0.1, 0> hypercomplex pwr(2.3, 0.2) max_iteration 6 precision 15
  pigment { rgb <0.7, 0.6, 0.95> }
  scale 0.6 translate <2.3, -0.2, -1.5> }
