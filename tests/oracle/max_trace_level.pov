// Tests: max_trace_level cut-off: two facing mirrors with a sphere between them; rays past level 4 return black.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 4 }
camera { location <1.1, 1.6, -2.9> look_at <-0.2, 1.1, 2.5> angle 62 }
light_source { <0.4, 4.3, -1.1> rgb 1 }
plane { z, 2.5 pigment { rgb <0.9, 0.95, 1> } finish { ambient 0 diffuse 0 reflection rgb <0.95, 0.97, 1> } }
plane { z, -3.5 pigment { rgb <0.9, 0.95, 1> } finish { ambient 0 diffuse 0 reflection rgb <0.95, 0.97, 1> } }
sphere { <-0.9, 1.1, 0.7>, 0.4 pigment { rgb <0.9, 0.3, 0.1> } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.3 scale 0.7 translate <0.13, 0, 0.11> } }
