// Tests: no light source at all: only ambient terms, no diffuse, no highlights, no shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 2.2, -5.1> look_at <0, 0.7, 0> }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.5, 0.1> } finish { ambient 0.6 phong 1 } }
sphere { <1.8, 0.6, 0.9>, 0.6 pigment { rgb <0.1, 0.5, 0.9> } finish { ambient 0.9 } }
plane { y, 0 pigment { checker rgb 1 rgb 0.4 } finish { ambient 0.5 } }
