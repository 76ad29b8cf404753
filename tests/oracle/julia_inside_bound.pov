// Tests: julia_fractal seen from inside its bounding sphere (rays start at 1e-7 instead of on the sphere, whose surface sits on the escape radius): a hypercomplex reciprocal fractal around the camera, lit by two lights.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 1.9, -3.3> look_at <0.1, 0.1, 0> angle 58 }
light_source { <-4.3, 9.1, -7.9> rgb 1 }
light_source { <3.1, 2.3, -6.1> rgb 0.3 }
julia_fractal { <-0.5, 0.2, 0.1, 0> hypercomplex reciprocal max_iteration 4 precision 15
  pigment { rgb <0.95, 0.8, 0.3> } finish { phong 0.4 } }
