// Tests: reflection interactions: fresnel with metallic, a mirror seeing a glass sphere and a shadowed floor, and reflection with a phong highlight.
#version 3.7;
global_settings { assumed_gamma 1.0 }
global_settings { max_trace_level 8 }
camera { location <0.3, 2.3, -6.4> look_at <0, 0.8, 0> }
background { rgb <0.3, 0.5, 0.8> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <-2.2, 0.9, 0>, 0.9 pigment { rgb <0.9, 0.6, 0.2> } finish { reflection { 0.1, 1 fresnel metallic } diffuse 0.3 } interior { ior 2.0 } }
sphere { < 0.0, 0.9, 1.2>, 0.9 pigment { rgb 0.05 } finish { reflection 0.9 phong 0.8 phong_size 80 } }
sphere { < 1.1, 0.6, -1.0>, 0.6 pigment { rgbf <0.9, 1, 0.9, 0.9> } finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel } conserve_energy } interior { ior 1.5 } }
sphere { < 2.4, 0.5, 0.4>, 0.5 pigment { rgb <0.2, 0.7, 0.3> } }
plane { y, 0 pigment { checker rgb 0.85 rgb 0.35 scale 0.77 translate <0.13, 0, 0.29> } }
