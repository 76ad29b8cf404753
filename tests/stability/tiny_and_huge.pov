// Hard case: a sphere of radius 1e-5 resting on a sphere of radius 1e5, seen from 4e-5 away; far
// below POV-Ray's fixed tolerances (1e-4 minimum hit distance, 1e-3 shadow tolerance).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.6e-5, -4e-5> look_at <0, 0.8e-5, 0> angle 60 }
background { rgb <0.5, 0.65, 0.9> }
light_source { <-4, 7, -5> rgb 1 }
sphere { <0, 1e-5, 0>, 1e-5 pigment { rgb <0.9, 0.3, 0.1> } }
sphere { <0, -1e5, 0>, 1e5 pigment { checker rgb 0.9 rgb 0.3 scale 0.5e-5 } }
