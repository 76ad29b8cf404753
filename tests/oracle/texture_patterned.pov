// Tests: patterned textures: checker with two textures (one reflective), a gradient texture_map of declared and inline textures (with normals and transforms), an average texture_map over glass, and hexagon with three textures.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 1.2, -4.1> look_at <0, 0.1, 0> angle 50 }
light_source { <-5.3, 8.1, -6.7> rgb 1 }
light_source { <6.1, 3.3, -2.9> rgb 0.4 }
#declare TA = texture { pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.8 } }
#declare TB = texture { pigment { bozo scale 0.2 } normal { bumps 0.6 scale 0.1 } }
plane { y, -1.01 texture { checker texture { pigment { rgb <0.8, 0.7, 0.6> } } texture { pigment { rgb <0.2, 0.3, 0.1> } finish { reflection 0.3 } } scale 0.53 translate 0.013 } }
sphere { <-0.9, 0.02, 0.1>, 0.95 texture { gradient x texture_map { [0.2 TA] [0.45 TB] [0.6 pigment { rgb <0.1, 0.7, 0.3> } finish { specular 0.6 }] [0.8 pigment { radial frequency 6 } normal { ripples 0.5 } rotate x*90] } scale 0.7 translate <0.31, 0, 0> } }
sphere { <1.05, 0.02, 0.3>, 0.9 texture { average texture_map { [1 TA] [2 pigment { rgbf <0.2, 0.5, 0.9, 0.7> } finish { reflection 0.2 }] } } interior { ior 1.3 } }
sphere { <0.1, -0.55, -1.4>, 0.45 texture { hexagon texture { TA } texture { TB } texture { pigment { rgb <0.9,0.9,0.2> } } scale 0.11 rotate <20, 30, 0> translate 0.013 } rotate 15*y }
