// Tests: perturbed normals in reflection (fresnel, plane), refraction with total internal reflection, and two layered textures each with its own normal.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0.3, 1.2, -4.1> look_at <0, 0.1, 0> angle 50 }
light_source { <-5.3, 8.1, -6.7> rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.9,0.8,0.6>] [1 rgb <0.2,0.3,0.8>] } } }
plane { y, -1.01 pigment { checker rgb <0.8, 0.7, 0.6> rgb <0.2,0.3,0.1> scale 0.53 translate 0.013 } normal { ripples 0.4 scale 0.7 } finish { reflection 0.3 } }
sphere { <-0.9, 0.02, 0.1>, 0.95 pigment { rgb <0.9, 0.9, 0.9> } finish { reflection { 0.2, 0.9 fresnel } phong 0.6 } normal { bumps 0.5 scale 0.21 } interior { ior 1.5 } }
sphere { <1.05, 0.02, 0.3>, 0.9 pigment { rgbf <0.8, 0.9, 1, 0.9> } finish { reflection 0.1 phong 0.8 } normal { dents 2 scale 0.3 } interior { ior 1.6 } }
sphere { <0.1, -0.5, -1.4>, 0.4 texture { pigment { rgb <0.3,0.8,0.3> } normal { bumps 0.7 scale 0.1 } finish { reflection 0.4 } }
  texture { pigment { gradient x color_map { [0.5 rgbt 1] [0.5 rgb <0.9,0.9,0.2>] } scale 0.17 } normal { wrinkles 0.9 scale 0.2 } finish { phong 1 reflection 0.2 } } }
