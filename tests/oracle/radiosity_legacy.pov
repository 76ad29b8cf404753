// Tests: radiosity in a #version 3.5 scene: ambient is still added beside the gathered light (3.7 scenes drop it), emission too.
#version 3.5;
global_settings { assumed_gamma 1.0 radiosity { count 200 error_bound 0.5 pretrace_end 0.02 } }
camera { location <0.03, 1.5, -4.02> look_at <0, 0.9, 0> }
light_source { <0.51, 2.83, -2.47> rgb 0.8 }
plane { y, 0 pigment { rgb 0.8 } finish { ambient 0.2 } }
plane { y, 3 pigment { rgb 0.8 } }
plane { z, 2.5 pigment { rgb <0.4, 0.5, 0.9> } finish { ambient 0.05 } }
plane { z, -4.5 pigment { rgb 0.6 } }
plane { x, -2.4 pigment { rgb 0.8 } }
plane { x, 2.4 pigment { rgb 0.8 } }
sphere { <0.01, 0.8, 0.01>, 0.8 pigment { rgb <0.9, 0.6, 0.3> } finish { ambient 0 emission 0.2 } }
