// Hard case: two perfect parallel mirrors (reflection 1) facing each other with a ball between them,
// so the image recedes until max_trace_level 256 ends it; adc_bailout never does.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 256 }
background { rgb <0.05, 0.05, 0.1> }
camera { location <0.4, 1.2, -1.5> look_at <-0.1, 1, 2> angle 60 }
light_source { <0, 3, 0> rgb 1 }
plane { z,  2 pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection 1 } }
plane { z, -2 pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection 1 } }
sphere { <-0.4, 1, 0.5>, 0.3 pigment { rgb <0.9, 0.3, 0.1> } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.3 scale 0.5 } }
