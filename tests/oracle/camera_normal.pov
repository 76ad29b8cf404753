// Tests: a camera normal bends every camera ray: bumps, evaluated at the image-plane point of each ray.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 1.2, -4.1> look_at <0, 0.1, 0> angle 50 normal { bumps 0.15 scale 0.07 } }
light_source { <-5.3, 8.1, -6.7> rgb 1 }
plane { y, -1.01 pigment { checker rgb <0.8, 0.7, 0.6> rgb <0.2, 0.3, 0.1> scale 0.53 translate 0.013 } }
sphere { <-0.9, 0.02, 0.1>, 0.95 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
sphere { <1.05, 0.02, 0.3>, 0.9 pigment { gradient x color_map { [0 rgb <0.2,0.5,0.9>] [1 rgb 1] } scale 0.3 } }
